//! The zero set of an implicit `φ` as polylines (maths §10.7), for the
//! shapes with no parametric form: `φ` on a grid, marching squares (the
//! saddle cells decided by the cell's mean), the crossings joined into
//! chains, and every vertex moved onto `φ = 0` by Newton's method along the
//! exact gradient.

use std::collections::HashMap;

use glam::DVec2;

use super::Shape;
use super::expr::tape::{Block, LANES};
use super::shapes::{Implicit, hessian};

/// A traced chain of points on `φ = 0` (a closed one repeats its first
/// point at the end).
#[derive(Clone, Debug)]
pub(crate) struct Chain {
    pub pts: Vec<DVec2>,
    pub closed: bool,
}

/// `φ` at `(xs[i], y)` for a row of grid nodes.
pub(crate) fn phi_row(shape: &Shape, xs: &[f64], y: f64, out: &mut [f64]) {
    match shape {
        Shape::Expression(e) => {
            let tape = e.tape();
            let mut blk = Block::<f64>::new(tape);
            let ys = [y; LANES];
            let (mut p, mut gx, mut gy) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            for (cx, co) in xs.chunks(LANES).zip(out.chunks_mut(LANES)) {
                blk.eval(tape, cx, &ys[..cx.len()], &mut p, &mut gx, &mut gy);
                co.copy_from_slice(&p[..cx.len()]);
            }
        }
        _ => {
            if let Some(imp) = Implicit::<f64>::new(shape) {
                for (x, o) in xs.iter().zip(out.iter_mut()) {
                    *o = imp.phi_grad(*x, y).0;
                }
            } else {
                out.fill(f64::NAN);
            }
        }
    }
}

/// `(φ, ∇φ)` in f64, for the refinement.
fn phi_grad(shape: &Shape, q: DVec2) -> (f64, DVec2) {
    match hessian(shape, q.x, q.y) {
        Some((p, g, _)) => (p, g),
        None => (f64::NAN, DVec2::ZERO),
    }
}

/// Moves `q0` onto `φ = 0` by Newton steps along `∇φ`, each at most
/// `step_max` long; returns the point and whether it converged to `tol`.
pub(crate) fn newton_onto(shape: &Shape, q0: DVec2, step_max: f64, tol: f64) -> (DVec2, bool) {
    let mut q = q0;
    let (mut phi, mut g) = phi_grad(shape, q);
    // From far off (a projection of a distant point onto an open curve) the
    // steps shrink |φ| by only a few times each until they are close.
    for _ in 0..100 {
        let g2 = g.length_squared();
        if !(phi.is_finite() && g2 > 0.0 && g2.is_finite()) {
            return (q0, false);
        }
        let mut step = g * (-phi / g2);
        let len = step.length();
        if len > step_max {
            step *= step_max / len;
        }
        let next = q + step;
        let (p2, g2v) = phi_grad(shape, next);
        if !(p2.is_finite() && p2.abs() <= phi.abs()) {
            // No progress (near a singular point of φ): keep what we have.
            return (q, phi == 0.0);
        }
        q = next;
        phi = p2;
        g = g2v;
        if len <= tol || phi == 0.0 {
            return (q, true);
        }
    }
    (q, false)
}

/// Traces `φ = 0` over the box `[lo, hi]` on a grid of about `res` cells
/// along its longer side.
pub(crate) fn trace(shape: &Shape, lo: DVec2, hi: DVec2, res: usize) -> Vec<Chain> {
    let side = (hi - lo).max_element();
    let h = side / res as f64;
    let nx = ((hi.x - lo.x) / h).ceil().max(1.0) as usize;
    let ny = ((hi.y - lo.y) / h).ceil().max(1.0) as usize;
    let w = nx + 1;
    let xs: Vec<f64> = (0..w).map(|i| lo.x + i as f64 * h).collect();
    let mut v = vec![0.0; w * (ny + 1)];
    for j in 0..=ny {
        phi_row(shape, &xs, lo.y + j as f64 * h, &mut v[j * w..(j + 1) * w]);
    }
    let node = |i: usize, j: usize| DVec2::new(xs[i], lo.y + j as f64 * h);
    let val = |i: usize, j: usize| v[j * w + i];
    // Edge ids: horizontal (i, j)–(i+1, j) is 2k, vertical (i, j)–(i, j+1)
    // is 2k + 1, with k = j·w + i.
    let crossing = |e: usize| -> DVec2 {
        let k = e / 2;
        let (i, j) = (k % w, k / w);
        let (i2, j2) = if e.is_multiple_of(2) {
            (i + 1, j)
        } else {
            (i, j + 1)
        };
        let (a, b) = (val(i, j), val(i2, j2));
        let t = (a / (a - b)).clamp(0.0, 1.0);
        node(i, j).lerp(node(i2, j2), t)
    };
    let mut segs: Vec<[usize; 2]> = Vec::new();
    for j in 0..ny {
        for i in 0..nx {
            let c = [val(i, j), val(i + 1, j), val(i + 1, j + 1), val(i, j + 1)];
            if c.iter().any(|x| !x.is_finite()) {
                continue;
            }
            let inside = c.map(|x| x <= 0.0);
            let k = j * w + i;
            // Bottom, right, top, left edges, each between two corners.
            let edges = [
                (2 * k, 0, 1),
                (2 * (k + 1) + 1, 1, 2),
                (2 * (k + w), 3, 2),
                (2 * k + 1, 0, 3),
            ];
            let cut: Vec<usize> = edges
                .iter()
                .filter(|(_, a, b)| inside[*a] != inside[*b])
                .map(|(e, _, _)| *e)
                .collect();
            match cut.len() {
                2 => segs.push([cut[0], cut[1]]),
                4 => {
                    let centre_inside = (c[0] + c[1] + c[2] + c[3]) * 0.25 <= 0.0;
                    let [b, r, t, l] = [cut[0], cut[1], cut[2], cut[3]];
                    // Cut off the two corners whose side the centre is not on.
                    if inside[0] == centre_inside {
                        // Corners 1 and 3 are cut off.
                        segs.push([b, r]);
                        segs.push([t, l]);
                    } else {
                        // Corners 0 and 2 are cut off.
                        segs.push([b, l]);
                        segs.push([r, t]);
                    }
                }
                _ => {}
            }
        }
    }
    // Join segments sharing an edge into chains.
    let mut by_edge: HashMap<usize, [u32; 2]> = HashMap::new();
    for (s, e) in segs.iter().enumerate() {
        for &edge in e {
            let slot = by_edge.entry(edge).or_insert([u32::MAX; 2]);
            if slot[0] == u32::MAX {
                slot[0] = s as u32;
            } else {
                slot[1] = s as u32;
            }
        }
    }
    let other = |edge: usize, s: usize| -> Option<usize> {
        let slot = by_edge.get(&edge)?;
        let o = if slot[0] as usize == s {
            slot[1]
        } else {
            slot[0]
        };
        (o != u32::MAX && o as usize != s).then_some(o as usize)
    };
    let mut used = vec![false; segs.len()];
    let mut chains = Vec::new();
    for s0 in 0..segs.len() {
        if used[s0] {
            continue;
        }
        used[s0] = true;
        // Forward from the segment's second edge.
        let mut edges = vec![segs[s0][0], segs[s0][1]];
        let (mut s, mut e) = (s0, segs[s0][1]);
        let mut closed = false;
        while let Some(n) = other(e, s) {
            if n == s0 {
                closed = true;
                break;
            }
            if used[n] {
                break;
            }
            used[n] = true;
            e = if segs[n][0] == e {
                segs[n][1]
            } else {
                segs[n][0]
            };
            edges.push(e);
            s = n;
        }
        if !closed {
            // Backward from its first edge.
            let mut back = Vec::new();
            let (mut s, mut e) = (s0, segs[s0][0]);
            while let Some(n) = other(e, s) {
                if used[n] {
                    break;
                }
                used[n] = true;
                e = if segs[n][0] == e {
                    segs[n][1]
                } else {
                    segs[n][0]
                };
                back.push(e);
                s = n;
            }
            back.reverse();
            back.extend(edges);
            edges = back;
        }
        let pts: Vec<DVec2> = edges.iter().map(|&e| crossing(e)).collect();
        chains.push(Chain { pts, closed });
    }
    // Onto φ = 0. Crossings on the two edges beside a grid node can lie
    // arbitrarily close together (and swap order once projected), so a
    // point closer than h/4 to the last one kept is dropped: the chords
    // stay between h/4 and about 1.5 h long.
    let tol = side * 1e-15;
    let min_gap = 0.25 * h;
    for c in &mut chains {
        let mut pts: Vec<DVec2> = Vec::with_capacity(c.pts.len() + 1);
        let last = c.pts.len().saturating_sub(1);
        for (k, &q) in c.pts.iter().enumerate() {
            if c.closed && k == last {
                break; // the repeated first point
            }
            let (p, _) = newton_onto(shape, q, 2.0 * h, tol);
            let keep = pts
                .last()
                .is_none_or(|l: &DVec2| (*l - p).length() >= min_gap);
            if keep || (!c.closed && k == last) {
                pts.push(p);
            }
        }
        if c.closed {
            while pts.len() > 2 && (pts[0] - pts[pts.len() - 1]).length() < min_gap {
                pts.pop();
            }
            if let Some(&f) = pts.first() {
                pts.push(f);
            }
        }
        c.pts = pts;
    }
    chains.retain(|c| c.pts.len() >= if c.closed { 4 } else { 2 });
    chains
}
