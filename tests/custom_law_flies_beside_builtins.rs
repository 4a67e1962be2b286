//! A researcher's own law flies through the same world and metrics as the
//! built-in three, and gets the same treatment (Eq. 22 normalization,
//! obstacles, metrics).

mod common;

use circumnav::field::{BuiltinLaw, FieldConfig, GuidanceLaw, LawKind, LawSample, TargetState};
use circumnav::sim::World;
use glam::DVec2;

/// Re-implements gvf-sum by hand: it must fly exactly like the built-in one.
struct HandGvfSum;

impl GuidanceLaw for HandGvfSum {
    fn name(&self) -> &str {
        "hand-gvf-sum"
    }
    fn law_vector(&self, c: &FieldConfig, t: &TargetState, p: DVec2) -> LawSample {
        let g = &c.guidance;
        let d = p - t.position;
        let a1 = d.length_squared() - g.standoff_radius * g.standoff_radius;
        let conv = -2.0 * a1 * d;
        let circ = DVec2::new(2.0 * d.y, -2.0 * d.x); // clockwise
        let rho2 = d.length_squared();
        let tv = if rho2 > 0.0 {
            d * (d.dot(t.velocity) / rho2)
        } else {
            DVec2::ZERO
        };
        LawSample {
            vector: g.g * conv + g.h * circ + g.l * tv,
            exact_fallback: false,
        }
    }
}

#[test]
fn a_hand_written_gvf_sum_flies_like_the_builtin() {
    let s = common::preset("seed-obstacles");
    let laws: Vec<Box<dyn GuidanceLaw>> =
        vec![Box::new(BuiltinLaw(LawKind::GvfSum)), Box::new(HandGvfSum)];
    let mut world = World::with_laws(&s, laws);
    world.run_to_end();
    let m = world.metrics();
    assert_eq!(m[1].law, "hand-gvf-sum");
    assert_eq!(m[1].obstacles.len(), 2);
    let (a, b) = (&m[0], &m[1]);
    let some = |v: Option<f64>| v.unwrap_or_else(|| panic!("a null metric"));
    common::assert_close(
        some(a.steady_rms_error),
        some(b.steady_rms_error),
        1e-6,
        "steady rms",
    );
    assert_eq!(a.first_entry_time_s, b.first_entry_time_s);
    common::assert_close(
        some(a.obstacles[1].min_distance),
        some(b.obstacles[1].min_distance),
        1e-6,
        "clearance",
    );
}
