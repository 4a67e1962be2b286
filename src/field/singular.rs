//! Singular points of a horizontal field (maths §11.3): the cells of a grid
//! whose boundary winds the field's direction a nonzero number of times
//! (the Poincaré index), each refined by Newton's method with a
//! central-difference Jacobian and classified by that Jacobian's
//! eigenvalues — or, where Newton cannot make the field vanish (it jumps
//! there instead), called a discontinuity.
//!
//! The grid is offset from the extent's corner by a fixed irrational share
//! of a cell, so that a singular point at a round position (the target at
//! the origin) lies inside a cell, not on a node or an edge.

use glam::DVec2;

use super::law::{FieldConfig, GuidanceLaw, Part, TargetState};

/// What a singular point is (maths §11.3).
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Hash,
    serde::Serialize,
    serde::Deserialize,
    strum::VariantArray,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::Display,
)]
#[serde(rename_all = "kebab-case")]
#[strum(serialize_all = "kebab-case")]
pub enum SingularKind {
    /// Index −1: the Jacobian's eigenvalues are real, of opposite signs.
    Saddle,
    /// Real negative eigenvalues.
    StableNode,
    /// Real positive eigenvalues.
    UnstableNode,
    /// Complex eigenvalues with a negative real part.
    StableFocus,
    /// Complex eigenvalues with a positive real part.
    UnstableFocus,
    /// Purely imaginary eigenvalues (trace zero, determinant positive).
    Centre,
    /// A zero Jacobian determinant.
    Degenerate,
    /// The field jumps there instead of vanishing (Newton cannot reach
    /// a zero).
    Discontinuity,
}

impl crate::choice::Choice for SingularKind {}

/// One singular point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SingularPoint {
    /// Where it is (Newton's zero; for a discontinuity, the centre of its
    /// cell).
    pub position: DVec2,
    /// The Poincaré index: the winding number of the field around its cell.
    pub index: i32,
    /// What it is.
    pub kind: SingularKind,
    /// The eigenvalues of the field's Jacobian there, each `[re, im]`
    /// (the larger real part first; a complex pair with `+im` first);
    /// `None` for a discontinuity, where there is no zero to take it at.
    pub eigenvalues: Option<[[f64; 2]; 2]>,
}

/// Where and how finely to search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchGrid {
    /// `[x0, x1, y0, y1]`.
    pub extent: [f64; 4],
    /// Cells a side.
    pub cells: u32,
}

/// Samples per cell edge for the winding number: enough that the field's
/// direction turns by less than π between two of them wherever it is
/// smooth on the cell scale.
const EDGE_SAMPLES: usize = 8;
/// The grid's offset from the extent's corner, in cells (1 − 1/φ).
const OFFSET: f64 = 0.381_966_011_250_105;
/// Newton's iterations at most.
const NEWTON_ITERATIONS: usize = 60;

/// The singular points of `field` (any horizontal field) in `grid`'s
/// extent, sorted by position (x, then y).
pub fn find(field: &(dyn Fn(DVec2) -> DVec2 + Sync), grid: &SearchGrid) -> Vec<SingularPoint> {
    let [x0, x1, y0, y1] = grid.extent;
    let n = grid.cells.max(1) as usize;
    let (hx, hy) = ((x1 - x0) / n as f64, (y1 - y0) / n as f64);
    // One more cell than asked, so the offset grid still covers the extent.
    let m = n + 1;
    let ox = x0 - OFFSET * hx;
    let oy = y0 - OFFSET * hy;
    let s = EDGE_SAMPLES;
    // The lattice of edge samples has (m·s + 1)² points; only those on a
    // cell's edge are evaluated, each once: every lattice row `j = jj·s` in
    // full, and on every lattice column `i = ii·s` the points between two
    // rows.
    let side = m * s + 1;
    let point = |i: usize, j: usize| {
        DVec2::new(ox + i as f64 * hx / s as f64, oy + j as f64 * hy / s as f64)
    };
    use rayon::prelude::*;
    let lines = |row: bool| -> Vec<Vec<DVec2>> {
        (0..=m)
            .into_par_iter()
            .map(|line| {
                (0..side)
                    .map(|k| match (row, k.is_multiple_of(s)) {
                        (true, _) => field(point(k, line * s)),
                        // Taken from the rows.
                        (false, true) => DVec2::ZERO,
                        (false, false) => field(point(line * s, k)),
                    })
                    .collect()
            })
            .collect()
    };
    let lattice = Lattice {
        rows: lines(true),
        cols: lines(false),
        s,
    };
    let scale = field_scale(&lattice, m);
    let mut found: Vec<SingularPoint> = Vec::new();
    for cj in 0..m {
        for ci in 0..m {
            let Some(index) = lattice.winding(ci * s, cj * s) else {
                continue;
            };
            if index == 0 {
                continue;
            }
            let lo = point(ci * s, cj * s);
            let hi = point((ci + 1) * s, (cj + 1) * s);
            let p = classify(field, lo, hi, index, scale);
            let inside = (x0..=x1).contains(&p.position.x) && (y0..=y1).contains(&p.position.y);
            // A zero found from two cells (on their shared edge) is one.
            let dup = found.iter().any(|q| {
                (q.position - p.position)
                    .abs()
                    .cmple(DVec2::new(0.5 * hx, 0.5 * hy))
                    .all()
                    && q.kind == p.kind
            });
            if inside && !dup {
                found.push(p);
            }
        }
    }
    found.sort_by(|a, b| {
        a.position
            .x
            .total_cmp(&b.position.x)
            .then(a.position.y.total_cmp(&b.position.y))
    });
    found
}

/// The field on the edge samples of the search lattice.
struct Lattice {
    /// `rows[jj][i]`: lattice row `j = jj·s`, every `i`.
    rows: Vec<Vec<DVec2>>,
    /// `cols[ii][j]`: lattice column `i = ii·s`, the `j` off the rows.
    cols: Vec<Vec<DVec2>>,
    s: usize,
}

impl Lattice {
    /// The field at lattice point `(i, j)`, which lies on a row or a column.
    fn at(&self, i: usize, j: usize) -> DVec2 {
        if j.is_multiple_of(self.s) {
            self.rows[j / self.s][i]
        } else {
            self.cols[i / self.s][j]
        }
    }

    /// The winding number of the field's direction around the cell whose
    /// bottom-left lattice sample is `(i0, j0)` (`None` where the field is
    /// zero or not finite on its boundary): the signed quarter turns
    /// between consecutive samples, by quadrant (a step of two quadrants
    /// turns the way the cross product says; exactly opposite turns
    /// clockwise), over four. It is the sum of each step's angle wrapped
    /// to `[−π, π)`, over 2π, without an arctangent.
    fn winding(&self, i0: usize, j0: usize) -> Option<i32> {
        let s = self.s;
        let corner = [(i0, j0), (i0 + s, j0), (i0 + s, j0 + s), (i0, j0 + s)];
        let edge = |e: usize, k: usize| {
            let (a, b) = (corner[e], corner[(e + 1) % 4]);
            // Lattice steps along the edge, `k` of `s`.
            let along = |u: usize, v: usize| match v.cmp(&u) {
                std::cmp::Ordering::Greater => u + k,
                std::cmp::Ordering::Less => u - k,
                std::cmp::Ordering::Equal => u,
            };
            (along(a.0, b.0), along(a.1, b.1))
        };
        let valid = |v: DVec2| (v != DVec2::ZERO && v.is_finite()).then_some(v);
        let mut prev = valid(self.at(i0, j0))?;
        let mut q_prev = quadrant(prev);
        let mut quarters = 0i32;
        for e in 0..4 {
            for k in 1..=s {
                let (i, j) = if k == s {
                    corner[(e + 1) % 4]
                } else {
                    edge(e, k)
                };
                let v = valid(self.at(i, j))?;
                let q = quadrant(v);
                quarters += match (q - q_prev).rem_euclid(4) {
                    0 => 0,
                    1 => 1,
                    3 => -1,
                    _ => {
                        if prev.perp_dot(v) > 0.0 {
                            2
                        } else {
                            -2
                        }
                    }
                };
                (prev, q_prev) = (v, q);
            }
        }
        Some(quarters / 4)
    }
}

/// The quadrant of a nonzero vector: 0 for angles in `[0, π/2)`, 1 in
/// `[π/2, π)`, 2 in `[π, 3π/2)`, 3 in `[3π/2, 2π)`.
fn quadrant(v: DVec2) -> i32 {
    if v.x > 0.0 && v.y >= 0.0 {
        0
    } else if v.x <= 0.0 && v.y > 0.0 {
        1
    } else if v.x < 0.0 && v.y <= 0.0 {
        2
    } else {
        3
    }
}

/// A typical size of the field on the grid (the median of its lengths on
/// the corner lattice), for Newton's tolerance.
fn field_scale(lattice: &Lattice, m: usize) -> f64 {
    let s = lattice.s;
    let mut lengths: Vec<f64> = lattice
        .rows
        .iter()
        .flat_map(|row| (0..=m).map(move |ii| row[ii * s].length()))
        .filter(|l| l.is_finite())
        .collect();
    if lengths.is_empty() {
        return 1.0;
    }
    lengths.sort_by(f64::total_cmp);
    let med = lengths[lengths.len() / 2];
    if med > 0.0 { med } else { 1.0 }
}

/// The central-difference Jacobian of `field` at `p` with step `h`.
fn jacobian(field: &dyn Fn(DVec2) -> DVec2, p: DVec2, h: DVec2) -> [[f64; 2]; 2] {
    let dx = (field(p + DVec2::new(h.x, 0.0)) - field(p - DVec2::new(h.x, 0.0))) / (2.0 * h.x);
    let dy = (field(p + DVec2::new(0.0, h.y)) - field(p - DVec2::new(0.0, h.y))) / (2.0 * h.y);
    [[dx.x, dy.x], [dx.y, dy.y]]
}

/// Newton from the cell's centre, kept within the cell and half a cell
/// around it; the point's kind from the Jacobian at the zero, or
/// `discontinuity` where no zero is reached.
fn classify(
    field: &(dyn Fn(DVec2) -> DVec2 + Sync),
    lo: DVec2,
    hi: DVec2,
    index: i32,
    scale: f64,
) -> SingularPoint {
    let size = hi - lo;
    let center = 0.5 * (lo + hi);
    let h = size * 1e-6;
    let tolerance = 1e-9 * scale;
    let mut p = center;
    let mut reached = false;
    for _ in 0..NEWTON_ITERATIONS {
        let v = field(p);
        if !v.is_finite() {
            break;
        }
        if v.length() < tolerance {
            reached = true;
            break;
        }
        let [[a, b], [c, d]] = jacobian(field, p, h);
        let det = a * d - b * c;
        if det == 0.0 || !det.is_finite() {
            break;
        }
        let step = DVec2::new((d * v.x - b * v.y) / det, (a * v.y - c * v.x) / det);
        p -= step;
        if ((p - center).abs() - size).max_element() > 0.0 {
            break;
        }
    }
    if !reached {
        return SingularPoint {
            position: center,
            index,
            kind: SingularKind::Discontinuity,
            eigenvalues: None,
        };
    }
    let [[a, b], [c, d]] = jacobian(field, p, h);
    SingularPoint {
        position: p,
        index,
        kind: kind_of(a, b, c, d),
        eigenvalues: Some(eigenvalues(a, b, c, d)),
    }
}

/// The eigenvalues of `[[a, b], [c, d]]`, each `[re, im]`: `tr/2 ±
/// sqrt(tr²/4 − det)`, the larger real part (or `+im`) first.
pub fn eigenvalues(a: f64, b: f64, c: f64, d: f64) -> [[f64; 2]; 2] {
    let half = 0.5 * (a + d);
    let disc = half * half - (a * d - b * c);
    if disc >= 0.0 {
        let r = disc.sqrt();
        [[half + r, 0.0], [half - r, 0.0]]
    } else {
        let i = (-disc).sqrt();
        [[half, i], [half, -i]]
    }
}

/// The kind of a zero with Jacobian `[[a, b], [c, d]]`.
pub fn kind_of(a: f64, b: f64, c: f64, d: f64) -> SingularKind {
    let det = a * d - b * c;
    let tr = a + d;
    let norm2 = a * a + b * b + c * c + d * d;
    if norm2.is_nan() || norm2 <= 0.0 || det.abs() <= 1e-8 * norm2 {
        return SingularKind::Degenerate;
    }
    if det < 0.0 {
        return SingularKind::Saddle;
    }
    if tr.abs() <= 1e-5 * det.sqrt() {
        return SingularKind::Centre;
    }
    let disc = tr * tr - 4.0 * det;
    match (disc >= 0.0, tr < 0.0) {
        (true, true) => SingularKind::StableNode,
        (true, false) => SingularKind::UnstableNode,
        (false, true) => SingularKind::StableFocus,
        (false, false) => SingularKind::UnstableFocus,
    }
}

/// The singular points of one law's `part` (`law` or `total`) at the
/// target's state `target`.
pub fn find_in(
    config: &FieldConfig,
    law: &dyn GuidanceLaw,
    part: Part,
    target: &TargetState,
    grid: &SearchGrid,
) -> Vec<SingularPoint> {
    use super::LawKind;
    use super::V2;
    // The field's constants once for the whole search, not at every point
    // (the same numbers as `FieldConfig::part`, which builds them per call).
    let kind = law.builtin().filter(|_| law.has_part(part));
    match kind {
        Some(kind) if kind != LawKind::GvfParametric && config.circle_radius().is_some() => {
            let prepared = super::law::Prepared::<f64>::new(config, target);
            let f = |p: DVec2| {
                prepared
                    .eval(kind, part, &config.obstacles, V2::from_glam(p))
                    .to_glam()
            };
            find(&f, grid)
        }
        Some(LawKind::GvfParametric) if matches!(part, Part::Law | Part::Total) => {
            // Each point with the η of its closest path point (maths §10.6),
            // as the law's `law_vector` takes it.
            let path = config.path();
            let gains = config.guidance.parametric_gains();
            let (Ok(geometry), Some(field)) = (
                config.geometry_or_build(),
                super::path::ParametricField::new(&path, config, gains, target),
            ) else {
                let f = |p: DVec2| config.part(law, part, target, p).unwrap_or(DVec2::ZERO);
                return find(&f, grid);
            };
            let finite = |v: DVec2| if v.is_finite() { v } else { DVec2::ZERO };
            let f = |p: DVec2| {
                let eta = geometry
                    .closest_param(p - target.position)
                    .map_or(0.0, |w| field.eta_of_w(w));
                let v = finite(field.law_vector(p, eta));
                match part {
                    Part::Law => v,
                    _ => finite(v.normalize_or_zero() + config.repulsion(p)),
                }
            };
            find(&f, grid)
        }
        _ => {
            let f = |p: DVec2| config.part(law, part, target, p).unwrap_or(DVec2::ZERO);
            find(&f, grid)
        }
    }
}

/// `{"points": [{"x", "y", "index", "kind"}, ...]}` (positions are
/// finite, so Rust's shortest round-trip formatting is valid JSON).
pub fn to_json(points: &[SingularPoint]) -> String {
    let list: Vec<String> = points
        .iter()
        .map(|p| {
            format!(
                "{{\"x\": {:?}, \"y\": {:?}, \"index\": {}, \"kind\": \"{}\"}}",
                p.position.x, p.position.y, p.index, p.kind
            )
        })
        .collect();
    format!("{{\"points\": [{}]}}", list.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eigenvalues_of_textbook_matrices() {
        // A rotation-and-stretch: 1 ± 2i.
        assert_eq!(eigenvalues(1.0, -2.0, 2.0, 1.0), [[1.0, 2.0], [1.0, -2.0]]);
        // A saddle: 3 and −1.
        assert_eq!(eigenvalues(1.0, 2.0, 2.0, 1.0), [[3.0, 0.0], [-1.0, 0.0]]);
    }
}
