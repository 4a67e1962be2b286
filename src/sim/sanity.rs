//! Checks of a scenario that need more than one key, or a built path:
//! small functions that the declarations' `check_more` (errors) and the
//! feasibility warnings call, so that what a contradiction is, and whether
//! it is an error or a warning, is said in one place.
//!
//! Errors, where no flight could mean what the file says:
//! - a typed φ without a zero set near the target (there is no path);
//! - two edges that ask the same pair of vehicles for different leads, or
//!   edges around a loop whose leads do not add up to a whole turn (`0→1`
//!   and `1→0` both leading by 120°): no placement satisfies them all, and
//!   the corrections would pull against each other for ever;
//! - a radio whose delay is longer than its timeout: every message is
//!   stale when it arrives, so no news is ever heard (a radio that hears
//!   nothing is said with `loss = 1`).
//!
//! Warnings, where the flight is what was asked for but likely not what
//! was meant:
//! - a lead of 0 (or a whole turn), given or implied by a loop: two
//!   vehicles asked to fly at the same place;
//! - the same edge listed twice with the same lead: that link's correction
//!   counts twice.

use crate::decl::{At, Invalid, fmt_num};
use crate::field::path::{Path, PathGeometry, Shape};
use crate::field::wrap_angle;

use super::formation::{FormationSpec, Graph};

/// Leads that differ by less than this (radians) are the same.
const SAME_LEAD_RAD: f64 = 1e-9;

/// A typed φ must have a zero set near the target: else there is no path
/// to fly (and the geometry would quietly be the unit circle). `at` is the
/// path table's key path.
pub fn check_zero_set(path: &Path, at: &At) -> Result<(), Invalid> {
    let Shape::Expression(e) = path.shape() else {
        return Ok(());
    };
    PathGeometry::new(path).map(|_| ()).map_err(|err| {
        Invalid::new(
            at.key("phi"),
            format!("\"{}\"", e.text()),
            format!("{err}: there is no path to fly"),
        )
    })
}

/// What the walk over a formation's explicit edges found: each vehicle's
/// group (its first vehicle) and desired phase relative to it (`None`: in
/// no edge).
struct EdgeWalk {
    desired: Vec<Option<(usize, f64)>>,
}

/// Takes the explicit edges in the order listed, joining groups of
/// vehicles with their phases relative to the group's first (a weighted
/// union–find: `λ_from − λ_to = σ`); the first edge that disagrees with
/// the edges before it by more than [`SAME_LEAD_RAD`] is a contradiction:
/// its index and the lead those imply.
fn walk_edges(spec: &FormationSpec) -> Result<EdgeWalk, (usize, f64)> {
    let n = spec.vehicles as usize;
    // parent[i], and λ_i − λ_parent[i].
    let mut parent: Vec<usize> = (0..n).collect();
    let mut offset = vec![0.0; n];
    let mut used = vec![false; n];
    fn find(parent: &[usize], offset: &[f64], mut i: usize) -> (usize, f64) {
        let mut o = 0.0;
        while parent[i] != i {
            o += offset[i];
            i = parent[i];
        }
        (i, o)
    }
    for (k, e) in spec.edges.iter().enumerate() {
        let (a, b) = (e.from as usize, e.to as usize);
        if a >= n || b >= n {
            continue;
        }
        used[a] = true;
        used[b] = true;
        let ((ra, oa), (rb, ob)) = (find(&parent, &offset, a), find(&parent, &offset, b));
        if ra == rb {
            if wrap_angle(oa - ob - e.lead_rad).abs() > SAME_LEAD_RAD {
                return Err((k, wrap_angle(oa - ob)));
            }
        } else {
            // λ_rb − λ_ra = (λ_b − ob) − (λ_a − oa), with λ_b = λ_a − σ.
            parent[rb] = ra;
            offset[rb] = oa - e.lead_rad - ob;
        }
    }
    let desired = (0..n)
        .map(|i| used[i].then(|| find(&parent, &offset, i)))
        .collect();
    Ok(EdgeWalk { desired })
}

/// The formation's contradictions that are errors (see the module's
/// docs); `at` is the `[formation]` table's key path.
pub fn check_formation(spec: &FormationSpec, at: &At) -> Result<(), Invalid> {
    if spec.vehicles < 2 {
        return Ok(());
    }
    let radio = &spec.radio;
    if radio.delay_s > radio.timeout_s {
        return Err(Invalid::new(
            at.sub("radio").key("delay_s"),
            fmt_num(radio.delay_s),
            format!(
                "is longer than timeout_s = {}: every message would be stale when it arrives, \
                 so no news would ever be heard (say loss = 1 for a radio that hears nothing)",
                fmt_num(radio.timeout_s)
            ),
        ));
    }
    if spec.graph == Graph::Edges
        && let Err((i, implied)) = walk_edges(spec)
    {
        let e = &spec.edges[i];
        return Err(Invalid::new(
            at.item("edges", i).key("lead_deg"),
            fmt_num(e.lead_rad.to_degrees()),
            format!(
                "contradicts the edges listed before it, which put vehicle {} {}° ahead of \
                 vehicle {}: no placement satisfies both (a pair listed both ways needs leads \
                 that add up to a whole turn)",
                e.from,
                fmt_num(implied.to_degrees()),
                e.to
            ),
        ));
    }
    Ok(())
}

/// The formation's warnings (see the module's docs): each a message.
pub fn formation_warnings(spec: &FormationSpec) -> Vec<String> {
    let mut out = Vec::new();
    if spec.vehicles < 2 || spec.graph != Graph::Edges {
        return out;
    }
    for (i, e) in spec.edges.iter().enumerate() {
        let twice = spec.edges[..i]
            .iter()
            .position(|f| (f.from, f.to) == (e.from, e.to) || (f.from, f.to) == (e.to, e.from));
        if let Some(j) = twice {
            out.push(format!(
                "formation.edges[{i}] joins vehicles {} and {} again (as edges[{j}] does): that \
                 link's correction counts twice",
                e.from, e.to
            ));
        }
    }
    let Ok(walk) = walk_edges(spec) else {
        return out;
    };
    let d = &walk.desired;
    for i in 0..d.len() {
        for j in i + 1..d.len() {
            if let (Some((gi, a)), Some((gj, b))) = (d[i], d[j])
                && gi == gj
                && wrap_angle(a - b).abs() <= SAME_LEAD_RAD
            {
                out.push(format!(
                    "formation vehicles {i} and {j} are asked for a lead of 0° (mod 360°): they \
                     would fly at the same place and collide"
                ));
            }
        }
    }
    out
}

/// The default tracking band off circles is 0.05 × the path's size: on a
/// path much larger than the vehicle's turns (1e9 across), a start far
/// from it in the vehicle's terms may already be inside the band, and
/// "first entry 0.1 s" means nothing. A warning (the flight is what was
/// asked for) when the band was not given and holds the start.
pub fn epsilon_holds_start(s: &super::Scenario, geometry: &PathGeometry) -> Option<String> {
    if s.epsilon.is_some() || geometry.path().circle_radius().is_some() {
        return None;
    }
    let eps = s.epsilon_on(geometry);
    let start = s.vehicle.start - s.target.start;
    let e = geometry.distance(start)?;
    (e.abs() <= eps).then(|| {
        format!(
            "the default tracking band ε = {} (0.05 × the path's size) already holds the start, \
             {} from the path: first entry and convergence are counted from the first step \
             (give epsilon to measure against a narrower band)",
            fmt_num(eps),
            fmt_num(e.abs())
        )
    })
}
