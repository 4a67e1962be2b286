//! The quiver's arrows are src/field's vectors: for every law and every
//! part that exists for it, on the obstacle preset with a moving target,
//! each arrow's position is its grid point and its vector points within
//! 1e-3 rad of the f64 field there (where the field is not near zero), with
//! its magnitude the vector's length.

use circumnav::choice::Choice as _;
use circumnav::field::{LawKind, Part, TargetState};
use circumnav::picture::{Quiver, QuiverGrid, QuiverStyle, WorldView};
use glam::DVec2;

#[test]
fn arrows_are_the_field() {
    let scenario = circumnav::presets::load_scenario("seed-obstacles")
        .expect("preset")
        .scenario;
    let config = scenario.field_config();
    let target = TargetState {
        position: DVec2::new(3.0, 1.0),
        velocity: DVec2::new(0.2, 0.1),
    };
    let view = WorldView::from_extent(-15.0, 25.0, -15.0, 25.0);
    let grid = QuiverGrid::covering(&view, 37);
    for &law in LawKind::ALL {
        for &part in Part::ALL {
            let spec = circumnav::field::bulk::BulkSpec {
                config: &config,
                target,
                law: law.law(),
                part,
            };
            let q = Quiver::compute(&spec, &grid, &QuiverStyle::default());
            if !part.applies_to(law) {
                assert!(q.is_err(), "{law}/{}: must be refused", part.name());
                continue;
            }
            let q = q.expect("quiver");
            assert_eq!(q.arrows.len(), 37 * 37);
            let mut checked = 0;
            for j in 0..37 {
                for i in 0..37 {
                    let a = q.arrows[(j * 37 + i) as usize];
                    let p = grid.point(i, j);
                    assert!((f64::from(a.position[0]) - p.x).abs() < 1e-5);
                    assert!((f64::from(a.position[1]) - p.y).abs() < 1e-5);
                    let v = config
                        .part(law.law(), part, &target, p)
                        .expect("part exists");
                    let got = DVec2::new(f64::from(a.vector[0]), f64::from(a.vector[1]));
                    assert!(
                        (f64::from(a.magnitude) - got.length()).abs()
                            <= 1e-6 * got.length().max(1.0)
                    );
                    if v.length() < 1e-3 * (1.0 + v.length()) {
                        continue;
                    }
                    let angle = got.angle_to(v).abs();
                    assert!(
                        angle < 1e-3,
                        "{law}/{} at {p}: arrow {got} vs field {v} ({angle} rad)",
                        part.name()
                    );
                    checked += 1;
                }
            }
            assert!(
                checked > 200,
                "{law}/{}: only {checked} checked",
                part.name()
            );
        }
    }
}
