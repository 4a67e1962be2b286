//! The singularity-free parametric field on the figure-8 (maths §10.6,
//! §11.3) has no singular point on the path, where the implicit field has
//! its saddle at the crossing.

mod common;

use circumnav::field::singular::{self, SearchGrid};
use circumnav::field::{LawKind, Part, TargetState};
use circumnav::sim::basin::BasinGrid;

#[test]
fn parametric_none_on_the_path_implicit_one_at_the_crossing() {
    let s = common::preset("figure8");
    let config = s.field_config();
    let geometry = s.geometry();
    let target = TargetState {
        position: s.target.start,
        velocity: glam::DVec2::ZERO,
    };
    let grid = SearchGrid {
        extent: BasinGrid::default_extent(&s),
        cells: 64,
    };
    let cell = (grid.extent[1] - grid.extent[0]) / 64.0;
    let near_path = |p: &singular::SingularPoint| {
        geometry
            .distance(p.position - target.position)
            .is_some_and(|d| d.abs() < cell)
    };
    let par = singular::find_in(
        &config,
        LawKind::GvfParametric.law(),
        Part::Law,
        &target,
        &grid,
    );
    assert!(
        !par.iter().any(near_path),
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
            .any(|p| near_path(p) && (p.position - target.position).length() < cell),
        "gvf-normalized should have one at the crossing: {imp:?}"
    );
}
