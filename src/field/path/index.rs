//! A uniform grid over the segments of polylines, for the nearest segment
//! to a point: the starting guess of every projection (maths §10.7).

use glam::DVec2;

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

/// Segments binned by the grid cells their bounding boxes touch
/// (compressed rows: `cells[start[k]..start[k + 1]]` for cell `k`).
#[derive(Clone, Debug)]
pub(crate) struct SegmentIndex {
    lo: DVec2,
    hi: DVec2,
    cell: f64,
    nx: usize,
    ny: usize,
    start: Vec<u32>,
    cells: Vec<SegId>,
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

impl SegmentIndex {
    /// Indexes the segments of `chains` (each a list of vertices; segment
    /// `i` joins vertices `i` and `i + 1`).
    pub fn new(chains: &[&[DVec2]]) -> Self {
        let mut lo = DVec2::splat(f64::INFINITY);
        let mut hi = DVec2::splat(f64::NEG_INFINITY);
        let mut n_seg = 0usize;
        for c in chains {
            for p in c.iter() {
                lo = lo.min(*p);
                hi = hi.max(*p);
            }
            n_seg += c.len().saturating_sub(1);
        }
        if !(lo.is_finite() && hi.is_finite()) {
            lo = DVec2::ZERO;
            hi = DVec2::ZERO;
        }
        let side = (hi - lo).max_element().max(f64::MIN_POSITIVE);
        let pad = side * 1e-9;
        lo -= DVec2::splat(pad);
        hi += DVec2::splat(pad);
        let g = ((n_seg as f64).sqrt().ceil() as usize).clamp(1, 1024);
        let cell = (hi - lo).max_element() / g as f64;
        let nx = (((hi.x - lo.x) / cell).ceil() as usize).max(1);
        let ny = (((hi.y - lo.y) / cell).ceil() as usize).max(1);
        let mut idx = Self {
            lo,
            hi,
            cell,
            nx,
            ny,
            start: Vec::new(),
            cells: Vec::new(),
        };
        // Two passes: count per cell, then fill.
        let mut count = vec![0u32; nx * ny + 1];
        let each = |f: &mut dyn FnMut(usize, SegId)| {
            for (ci, c) in chains.iter().enumerate() {
                for s in 0..c.len().saturating_sub(1) {
                    let (a, b) = (c[s], c[s + 1]);
                    let (i0, j0) = idx.cell_of(a.min(b));
                    let (i1, j1) = idx.cell_of(a.max(b));
                    for j in j0..=j1 {
                        for i in i0..=i1 {
                            f(
                                j * nx + i,
                                SegId {
                                    chain: ci as u32,
                                    seg: s as u32,
                                },
                            );
                        }
                    }
                }
            }
        };
        each(&mut |k, _| count[k + 1] += 1);
        for k in 0..nx * ny {
            count[k + 1] += count[k];
        }
        let mut fill = count.clone();
        let mut cells = vec![SegId { chain: 0, seg: 0 }; count[nx * ny] as usize];
        each(&mut |k, id| {
            cells[fill[k] as usize] = id;
            fill[k] += 1;
        });
        idx.start = count;
        idx.cells = cells;
        idx
    }

    fn cell_of(&self, p: DVec2) -> (usize, usize) {
        let q = (p - self.lo) / self.cell;
        let i = (q.x.max(0.0) as usize).min(self.nx - 1);
        let j = (q.y.max(0.0) as usize).min(self.ny - 1);
        (i, j)
    }

    /// The nearest segment to `p` (ties: the first in chain, segment
    /// order), or `None` when there are no segments.
    pub fn nearest(&self, chains: &[&[DVec2]], p: DVec2) -> Option<Nearest> {
        if self.cells.is_empty() || !p.is_finite() {
            return None;
        }
        let pc = p.clamp(self.lo, self.hi);
        let out2 = (p - pc).length_squared();
        let (ci, cj) = self.cell_of(pc);
        let mut best: Option<Nearest> = None;
        let better = |n: &Nearest, b: &Option<Nearest>| match b {
            None => true,
            Some(b) => {
                n.dist2 < b.dist2
                    || (n.dist2 == b.dist2 && (n.id.chain, n.id.seg) < (b.id.chain, b.id.seg))
            }
        };
        let max_ring = self.nx.max(self.ny);
        for k in 0..=max_ring {
            let gap = (k.saturating_sub(1)) as f64 * self.cell;
            if let Some(b) = &best
                && out2 + gap * gap > b.dist2
            {
                break;
            }
            let (i0, i1) = (ci as isize - k as isize, ci as isize + k as isize);
            let (j0, j1) = (cj as isize - k as isize, cj as isize + k as isize);
            for j in j0..=j1 {
                if j < 0 || j >= self.ny as isize {
                    continue;
                }
                let on_edge_row = j == j0 || j == j1;
                let mut i = i0;
                while i <= i1 {
                    if i >= 0 && i < self.nx as isize {
                        let cell = j as usize * self.nx + i as usize;
                        let range = self.start[cell] as usize..self.start[cell + 1] as usize;
                        for id in &self.cells[range] {
                            let c = chains[id.chain as usize];
                            let (a, b) = (c[id.seg as usize], c[id.seg as usize + 1]);
                            let (t, point, dist2) = segment_foot(a, b, p);
                            let n = Nearest {
                                id: *id,
                                t,
                                point,
                                dist2,
                            };
                            if better(&n, &best) {
                                best = Some(n);
                            }
                        }
                    }
                    // Inside the ring only its two end columns matter.
                    i = if on_edge_row || i == i1 { i + 1 } else { i1 };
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
        // A wobbly closed curve and a scatter of points, near and far.
        let n = 500;
        let pts: Vec<DVec2> = (0..=n)
            .map(|i| {
                let t = std::f64::consts::TAU * i as f64 / n as f64;
                let r = 3.0 + 0.8 * (5.0 * t).sin();
                DVec2::new(r * t.cos(), 2.0 * r * t.sin())
            })
            .collect();
        let chains: [&[DVec2]; 1] = [&pts];
        let idx = SegmentIndex::new(&chains);
        let mut s = 7u64;
        let mut u = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..2000 {
            let p = DVec2::new(u() * 60.0 - 30.0, u() * 60.0 - 30.0);
            let got = idx.nearest(&chains, p).expect("segments");
            let want = (0..n)
                .map(|i| segment_foot(pts[i], pts[i + 1], p).2)
                .fold(f64::INFINITY, f64::min);
            assert_eq!(got.dist2, want, "at {p}");
        }
    }
}
