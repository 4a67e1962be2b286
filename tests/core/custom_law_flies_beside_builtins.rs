//! A researcher's own law flies through the same world and metrics as the
//! built-in three, and gets the same treatment (Eq. 22 normalization,
//! obstacles, metrics).

use crate::common;
use circumnav::choice::Choice as _;

use circumnav::field::{BuiltinLaw, FieldConfig, GuidanceLaw, LawKind, LawSample, TargetState};
use circumnav::sim::World;
use glam::DVec2;

/// Re-implements gvf-sum by hand from maths §2 (its three parts added, not
/// the built-in's fused form).
struct HandGvfSum;

impl GuidanceLaw for HandGvfSum {
    fn name(&self) -> &str {
        "hand-gvf-sum"
    }
    fn law_vector(&self, c: &FieldConfig, t: &TargetState, p: DVec2) -> LawSample {
        let g = &c.guidance;
        let d = p - t.position;
        let r = c.circle_radius().unwrap_or(0.0);
        let a1 = d.length_squared() - r * r;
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

/// Hands back exactly what a built-in law says, under its own name.
struct Delegate(LawKind);

impl GuidanceLaw for Delegate {
    fn name(&self) -> &str {
        "delegate"
    }
    fn law_vector(&self, c: &FieldConfig, t: &TargetState, p: DVec2) -> LawSample {
        BuiltinLaw(self.0).law_vector(c, t, p)
    }
    // A law with a virtual coordinate (gvf-parametric's η) says so through
    // these two; the world carries the coordinate for it as for its own.
    fn blend_weight(&self, c: &FieldConfig, t: &TargetState, p: DVec2) -> Option<f64> {
        BuiltinLaw(self.0).blend_weight(c, t, p)
    }
    fn start_eta(&self, c: &FieldConfig, t: &TargetState, p: DVec2) -> Option<f64> {
        BuiltinLaw(self.0).start_eta(c, t, p)
    }
    fn law_vector_with_eta(
        &self,
        c: &FieldConfig,
        t: &TargetState,
        p: DVec2,
        eta: f64,
        speed: f64,
    ) -> (LawSample, f64) {
        BuiltinLaw(self.0).law_vector_with_eta(c, t, p, eta, speed)
    }
}

#[test]
fn a_custom_law_is_flown_exactly_like_a_builtin() {
    // The same vectors in, the same flight and metrics out, to the bit: the
    // world treats a custom law as it treats its own.
    let s = common::preset("seed-obstacles");
    for &kind in LawKind::ALL {
        let laws: Vec<Box<dyn GuidanceLaw>> =
            vec![Box::new(BuiltinLaw(kind)), Box::new(Delegate(kind))];
        let mut world = World::with_laws(&s, laws);
        world.record_series();
        world.run_to_end();
        let m = world.metrics();
        assert_eq!(m[1].law, "delegate");
        assert_eq!(m[1].obstacles.len(), 2);
        let mut renamed = m[1].clone();
        renamed.law = m[0].law.clone();
        assert_eq!(m[0], renamed, "{kind}: metrics differ");
        let (a, b) = (world.flights()[0].series(), world.flights()[1].series());
        assert_eq!(a.len(), 3000);
        assert!(a == b, "{kind}: the flights differ");
    }
}

#[test]
fn a_hand_written_gvf_sum_gives_the_builtin_vectors() {
    // Along the built-in gvf-sum's whole flight on seed-obstacles (moving
    // target), the hand-written law points the same way: the two add the
    // same three terms in a different order, so they agree to rounding,
    // relative to the terms' size.
    let s = common::preset("seed-obstacles");
    let mut world = World::with_laws(
        &s,
        vec![Box::new(BuiltinLaw(LawKind::GvfSum)), Box::new(HandGvfSum)],
    );
    let cfg = s.field_config();
    let mut checked = 0;
    while !world.is_finished() {
        let target = world.target();
        for f in world.flights() {
            let p = f.vehicle.position;
            let builtin = BuiltinLaw(LawKind::GvfSum)
                .law_vector(&cfg, &target, p)
                .vector;
            let hand = HandGvfSum.law_vector(&cfg, &target, p).vector;
            let d = p - target.position;
            let g = &cfg.guidance;
            let terms = 2.0
                * g.g
                * (d.length_squared() - cfg.circle_radius().unwrap_or(0.0).powi(2)).abs()
                * d.length()
                + 2.0 * g.h * d.length()
                + g.l * target.velocity.length();
            assert!(
                (builtin - hand).length() <= 1e-13 * terms,
                "at {p}: built-in {builtin}, hand {hand}"
            );
            checked += 1;
        }
        world.step();
    }
    assert_eq!(checked, 2 * 3000);
    // Both fly and are reported side by side, under their own names.
    let m = world.metrics();
    assert_eq!(
        m.iter().map(|x| x.law.as_str()).collect::<Vec<_>>(),
        ["gvf-sum", "hand-gvf-sum"]
    );
    assert!(m.iter().all(|x| x.obstacles.len() == 2));
}
