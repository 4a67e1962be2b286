//! The nearest segment of a set of polylines to a point: the starting guess
//! of every projection (maths §10.7).
//!
//! Consecutive segments of a polyline lie close together, so runs of them
//! make tight boxes: each chain gets a binary tree of the bounding boxes of
//! runs of 2ᵏ × [`LEAF`] consecutive segments, searched branch and bound
//! (nearer child first, boxes farther than the best so far skipped).

use glam::DVec2;

/// Segments per leaf.
const LEAF: usize = 8;

/// A polyline segment: chain `c`, from vertex `i` to `i + 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct SegId {
    pub chain: u32,
    pub seg: u32,
}

/// The nearest point of the nearest segment.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Nearest {
    pub id: SegId,
    /// Position along the segment, in [0, 1].
    pub t: f64,
    pub point: DVec2,
    pub dist2: f64,
}

/// The nearest point of segment `a`–`b` to `p`: `(t, point, dist²)`.
#[inline]
pub(crate) fn segment_foot(a: DVec2, b: DVec2, p: DVec2) -> (f64, DVec2, f64) {
    let ab = b - a;
    let l2 = ab.length_squared();
    let t = if l2 > 0.0 {
        ((p - a).dot(ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let q = a + ab * t;
    (t, q, (p - q).length_squared())
}

#[derive(Clone, Copy, Debug)]
struct Aabb {
    lo: DVec2,
    hi: DVec2,
}

impl Aabb {
    const EMPTY: Self = Self {
        lo: DVec2::splat(f64::INFINITY),
        hi: DVec2::splat(f64::NEG_INFINITY),
    };

    fn union(self, o: Self) -> Self {
        Self {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    /// Squared distance from `p` (∞ for an empty box).
    fn dist2(&self, p: DVec2) -> f64 {
        if self.lo.x > self.hi.x {
            return f64::INFINITY;
        }
        let d = (self.lo - p).max(p - self.hi).max(DVec2::ZERO);
        d.length_squared()
    }
}

/// One chain's tree, in heap order (node 1 the root, children 2k, 2k + 1;
/// the leaves are nodes `leaves..2 leaves`).
#[derive(Clone, Debug)]
struct Tree {
    leaves: usize,
    boxes: Vec<Aabb>,
}

/// The trees of every chain.
#[derive(Clone, Debug)]
pub(crate) struct SegmentIndex {
    trees: Vec<Tree>,
}

impl SegmentIndex {
    /// Indexes the segments of `chains` (each a list of vertices; segment
    /// `i` joins vertices `i` and `i + 1`).
    pub fn new(chains: &[&[DVec2]]) -> Self {
        let trees = chains
            .iter()
            .map(|c| {
                let nseg = c.len().saturating_sub(1);
                let leaves = nseg.div_ceil(LEAF).max(1).next_power_of_two();
                let mut boxes = vec![Aabb::EMPTY; 2 * leaves];
                for (j, b) in boxes[leaves..].iter_mut().enumerate() {
                    for s in (j * LEAF)..((j + 1) * LEAF).min(nseg) {
                        let seg = Aabb {
                            lo: c[s].min(c[s + 1]),
                            hi: c[s].max(c[s + 1]),
                        };
                        *b = b.union(seg);
                    }
                }
                for k in (1..leaves).rev() {
                    boxes[k] = boxes[2 * k].union(boxes[2 * k + 1]);
                }
                Tree { leaves, boxes }
            })
            .collect();
        Self { trees }
    }

    /// The nearest segment to `p` (ties: the first in chain, segment
    /// order), or `None` when there are no segments or `p` is not finite.
    #[cfg(test)]
    pub fn nearest(&self, chains: &[&[DVec2]], p: DVec2) -> Option<Nearest> {
        self.nearest_from(chains, p, None)
    }

    /// [`SegmentIndex::nearest`], starting from segment `hint` (any
    /// segment, e.g. the nearest to a point close by; ignored when out of
    /// range): its distance bounds the search from the start, so far fewer
    /// boxes are opened. The answer is the same: the least (distance,
    /// chain, segment) over every segment, whatever the hint.
    pub fn nearest_from(
        &self,
        chains: &[&[DVec2]],
        p: DVec2,
        hint: Option<SegId>,
    ) -> Option<Nearest> {
        if !p.is_finite() {
            return None;
        }
        let mut best: Option<Nearest> = hint.and_then(|id| {
            let c = chains.get(id.chain as usize)?;
            let s = id.seg as usize;
            let (t, point, dist2) = segment_foot(*c.get(s)?, *c.get(s + 1)?, p);
            Some(Nearest {
                id,
                t,
                point,
                dist2,
            })
        });
        let better = |n: &Nearest, b: &Option<Nearest>| match b {
            None => true,
            Some(b) => {
                n.dist2 < b.dist2
                    || (n.dist2 == b.dist2 && (n.id.chain, n.id.seg) < (b.id.chain, b.id.seg))
            }
        };
        let mut stack: Vec<usize> = Vec::with_capacity(64);
        for (ci, (tree, c)) in self.trees.iter().zip(chains).enumerate() {
            let nseg = c.len().saturating_sub(1);
            stack.clear();
            stack.push(1);
            while let Some(k) = stack.pop() {
                let bound = best.as_ref().map_or(f64::INFINITY, |b| b.dist2);
                if tree.boxes[k].dist2(p) > bound {
                    continue;
                }
                if k >= tree.leaves {
                    let j = k - tree.leaves;
                    for s in (j * LEAF)..((j + 1) * LEAF).min(nseg) {
                        let (t, point, dist2) = segment_foot(c[s], c[s + 1], p);
                        let n = Nearest {
                            id: SegId {
                                chain: ci as u32,
                                seg: s as u32,
                            },
                            t,
                            point,
                            dist2,
                        };
                        if better(&n, &best) {
                            best = Some(n);
                        }
                    }
                } else {
                    // The nearer child is searched first (pushed last).
                    let (a, b) = (2 * k, 2 * k + 1);
                    if tree.boxes[a].dist2(p) <= tree.boxes[b].dist2(p) {
                        stack.push(b);
                        stack.push(a);
                    } else {
                        stack.push(a);
                        stack.push(b);
                    }
                }
            }
        }
        best
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_equals_brute_force() {
        // A wobbly closed curve, a short open one, and points near and far.
        let n = 500;
        let pts: Vec<DVec2> = (0..=n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let r = 3.0 + 0.8 * (5.0 * t).sin();
                DVec2::new(r * t.cos(), 2.0 * r * t.sin())
            })
            .collect();
        let open: Vec<DVec2> = (0..37)
            .map(|i| DVec2::new(10.0 + 0.3 * i as f64, -4.0))
            .collect();
        let chains: [&[DVec2]; 2] = [&pts, &open];
        let idx = SegmentIndex::new(&chains);
        let mut s = 7u64;
        let mut u = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..4000 {
            let p = DVec2::new(u() * 80.0 - 40.0, u() * 80.0 - 40.0);
            let got = idx.nearest(&chains, p).expect("segments");
            let want = chains
                .iter()
                .flat_map(|c| c.windows(2).map(|w| segment_foot(w[0], w[1], p).2))
                .fold(f64::INFINITY, f64::min);
            assert_eq!(got.dist2, want, "at {p}");
            // Any hint (the nearest to another point, or out of range)
            // gives the same answer, to the bit.
            for hint in [
                Some(SegId {
                    chain: u32::from(p.x > 0.0),
                    seg: (p.y.abs() as u32) % 36,
                }),
                Some(got.id),
                Some(SegId {
                    chain: 5,
                    seg: 9999,
                }),
                None,
            ] {
                let h = idx.nearest_from(&chains, p, hint).expect("segments");
                assert_eq!(h.id, got.id, "at {p} from {hint:?}");
                assert_eq!(
                    (
                        h.t.to_bits(),
                        h.dist2.to_bits(),
                        h.point.x.to_bits(),
                        h.point.y.to_bits()
                    ),
                    (
                        got.t.to_bits(),
                        got.dist2.to_bits(),
                        got.point.x.to_bits(),
                        got.point.y.to_bits()
                    ),
                    "at {p} from {hint:?}"
                );
            }
        }
    }
}
