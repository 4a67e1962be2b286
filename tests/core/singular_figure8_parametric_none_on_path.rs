//! The singularity-free parametric field on the figure-8 (maths §10.6,
//! §11.3) has no singular point on the path, where the implicit field has
//! its saddle at the crossing.

use crate::common;

use circumnav::field::singular::{self, SearchGrid};
use circumnav::field::{LawKind, Part, TargetState};
use circumnav::sim::basin::BasinGrid;

/// The parametric picture's points (discontinuities where the closest
/// path point jumps, on the medial axis) and the implicit field's, in
/// `extent` searched with 64 cells a side: no parametric point within 1 %
/// of the path's size (40) of the path; the implicit field's within one
/// cell of the crossing.
fn check(extent: [f64; 4]) {
    let s = common::preset("figure8");
    let config = s.field_config();
    let geometry = s.geometry();
    let target = TargetState {
        position: s.target.start,
        velocity: glam::DVec2::ZERO,
    };
    let grid = SearchGrid { extent, cells: 64 };
    let cell = (extent[1] - extent[0]) / 64.0;
    let distance = |p: &singular::SingularPoint| {
        geometry
            .distance(p.position - target.position)
            .map_or(f64::INFINITY, f64::abs)
    };
    let par = singular::find_in(
        &config,
        LawKind::GvfParametric.law(),
        Part::Law,
        &target,
        &grid,
    );
    assert!(
        par.iter().all(|p| distance(p) > 0.4),
        "gvf-parametric has singular points on the path: {par:?}"
    );
    let imp = singular::find_in(
        &config,
        LawKind::GvfNormalized.law(),
        Part::Law,
        &target,
        &grid,
    );
    assert!(
        imp.iter()
            .any(|p| (p.position - target.position).length() < cell),
        "gvf-normalized should have one at the crossing: {imp:?}"
    );
}

#[test]
fn whole_view() {
    check(BasinGrid::default_extent(&common::preset("figure8")));
}

#[test]
fn around_the_crossing() {
    check([-4.0, 4.0, -4.0, 4.0]);
}
