//! With a still target and no obstacles, the circle's gvf-sum law vector
//! has exactly one singular point, at the target: an unstable focus when
//! G, H > 0 (Jacobian 2r²G I + 2H J), a centre when G = 0 (maths §11.3).

use crate::common;

use circumnav::field::singular::{self, SearchGrid, SingularKind};
use circumnav::field::{LawKind, Part, TargetState};
use circumnav::sim::basin::BasinGrid;
use glam::DVec2;

fn points(g: f64, target: DVec2) -> Vec<singular::SingularPoint> {
    let mut s = common::preset("seed-pulse");
    s.target = circumnav::sim::TargetPath::still(target);
    s.guidance.g = g;
    let config = s.field_config();
    let state = TargetState {
        position: target,
        velocity: DVec2::ZERO,
    };
    let grid = SearchGrid {
        extent: BasinGrid::default_extent(&s),
        cells: 64,
    };
    singular::find_in(&config, LawKind::GvfSum.law(), Part::Law, &state, &grid)
}

#[test]
fn one_unstable_focus_at_the_target() {
    for target in [DVec2::ZERO, DVec2::new(3.25, -1.5)] {
        let p = points(1.0, target);
        assert_eq!(p.len(), 1, "{p:?}");
        assert_eq!(p[0].kind, SingularKind::UnstableFocus, "{p:?}");
        assert_eq!(p[0].index, 1);
        assert!((p[0].position - target).length() < 1e-6, "{p:?}");
    }
}

#[test]
fn a_centre_when_g_is_zero() {
    let p = points(0.0, DVec2::ZERO);
    assert_eq!(p.len(), 1, "{p:?}");
    assert_eq!(p[0].kind, SingularKind::Centre, "{p:?}");
    assert_eq!(p[0].index, 1);
    assert!(p[0].position.length() < 1e-6, "{p:?}");
}

#[test]
fn the_kinds_of_textbook_jacobians() {
    use singular::kind_of;
    assert_eq!(kind_of(1.0, 0.0, 0.0, -1.0), SingularKind::Saddle);
    assert_eq!(kind_of(-1.0, 0.0, 0.0, -2.0), SingularKind::StableNode);
    assert_eq!(kind_of(1.0, 0.0, 0.0, 2.0), SingularKind::UnstableNode);
    assert_eq!(kind_of(-0.1, 1.0, -1.0, -0.1), SingularKind::StableFocus);
    assert_eq!(kind_of(0.1, 1.0, -1.0, 0.1), SingularKind::UnstableFocus);
    assert_eq!(kind_of(0.0, 1.0, -1.0, 0.0), SingularKind::Centre);
    assert_eq!(kind_of(1.0, 0.0, 0.0, 0.0), SingularKind::Degenerate);
}

#[test]
fn json_lists_every_point() {
    let p = points(1.0, DVec2::ZERO);
    let json: serde_json::Value = serde_json::from_str(&singular::to_json(&p)).expect("valid JSON");
    let list = json["points"].as_array().expect("points");
    assert_eq!(list.len(), 1);
    assert_eq!(list[0]["kind"], "unstable-focus");
    assert_eq!(list[0]["index"], 1);
    assert!(list[0]["x"].as_f64().expect("x").abs() < 1e-6);
}
