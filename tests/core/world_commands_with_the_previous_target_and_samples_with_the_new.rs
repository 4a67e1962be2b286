//! The world's step order (maths §5): the command of step k is computed at
//! `p_{k−1}` with the target at `t_{k−1}`; the vehicle turns and moves; the
//! target moves to `t_k`; then `e_k = |p_k − c_k| − r` is sampled (maths §7),
//! and the metrics are built from those `e_k`.
//!
//! The target runs north at 0.5 from the origin, `c(t) = (0, 0.5 t)`, so it
//! moves 0.05 per step: using `c_k` for the command, or `c_{k−1}` for the
//! error, is off by far more than the 1e-12 these checks allow.

use crate::common;

use circumnav::field::{FieldConfig, GuidanceLaw, LawSample, TargetState};
use circumnav::sim::World;
use glam::DVec2;

/// Heads straight for where the guidance is told the target is.
struct Pursuit;

impl GuidanceLaw for Pursuit {
    fn name(&self) -> &str {
        "pursuit"
    }

    fn law_vector(&self, _: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample {
        LawSample {
            vector: target.position - p,
            exact_fallback: false,
        }
    }
}

const R: f64 = 2.0;
const DT: f64 = 0.1;

fn target_at(t: f64) -> DVec2 {
    DVec2::new(0.0, 0.5 * t)
}

/// `V_L` (cw) as maths §3 prints it.
fn v_l_cw(d: DVec2, r: f64, v: f64) -> DVec2 {
    let rho2 = d.length_squared();
    let rho = rho2.sqrt();
    let k = -v / (rho * (rho2 + r * r));
    let cross = -2.0 * rho * r;
    k * DVec2::new(
        d.x * (rho2 - r * r) + cross * d.y,
        d.y * (rho2 - r * r) - cross * d.x,
    )
}

#[test]
fn command_from_the_target_before_the_step_error_from_the_target_after() {
    let s = common::scenario(
        r#"
dt_s = 0.1
duration_s = 20.0
laws = ["lyapunov"]
[guidance]
standoff_radius = 2.0
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 40.0
start = [-5.0, 0.0]
heading_deg = 0.0
heading_mode = "rate-limited"
[target]
start = [0.0, 0.0]
[[target.legs]]
heading_deg = 90.0
speed = 0.5
duration_s = 100.0
"#,
        "step-order",
    );
    let mut world = World::with_laws(
        &s,
        vec![
            Box::new(Pursuit),
            Box::new(circumnav::field::BuiltinLaw(
                circumnav::field::LawKind::Lyapunov,
            )),
        ],
    );
    world.record_series();
    world.run_to_end();
    let cdot = DVec2::new(0.0, 0.5);
    for (f, flight) in world.flights().iter().enumerate() {
        let series = flight.series();
        assert_eq!(series.len(), 200);
        let mut p_prev = s.vehicle.start;
        let mut first_entry = None;
        let mut peak = 0.0f64;
        for (i, sample) in series.iter().enumerate() {
            let k = i as u64 + 1;
            let (t_prev, t) = ((k - 1) as f64 * DT, k as f64 * DT);
            common::assert_close(sample.t, t, 0.0, "t_k = k dt");
            // 1. The command: the field at p_{k−1}, target at t_{k−1}.
            let c_prev = target_at(t_prev);
            let want = if f == 0 {
                c_prev - p_prev
            } else {
                // Lyapunov `add`: V_L + ċ (no wind), ċ of t_{k−1}.
                v_l_cw(p_prev - c_prev, R, 1.0) + cdot
            };
            let got = sample
                .commanded_heading
                .unwrap_or_else(|| panic!("{}: no command at step {k}", flight.name()));
            let diff = circumnav::field::wrap_angle(got - want.y.atan2(want.x));
            assert!(
                diff.abs() <= 1e-12,
                "{} step {k}: commanded {got}, by hand {} (target at t_(k-1) = {c_prev})",
                flight.name(),
                want.y.atan2(want.x)
            );
            // 4. The sample: the target at t_k, e_k from it.
            let c = target_at(t);
            assert!(
                (sample.target - c).length() <= 1e-12,
                "{} step {k}: target {}, by hand {c}",
                flight.name(),
                sample.target
            );
            let e = (sample.position - c).length() - R;
            common::assert_close(
                sample.radial_error,
                e,
                1e-12,
                &format!("{} e_{k}", flight.name()),
            );
            if first_entry.is_none() && e.abs() <= 0.1 * R {
                first_entry = Some(t);
            }
            peak = peak.max(e.abs());
            p_prev = sample.position;
        }
        // The metrics are built from the same e_k.
        let m = flight.metrics();
        assert!(first_entry.is_some(), "{}: never entered", flight.name());
        assert_eq!(m.first_entry_time_s, first_entry, "{}", flight.name());
        common::assert_close(
            m.peak_abs_error.unwrap_or(f64::NAN),
            peak,
            1e-12,
            "peak |e_k|",
        );
    }
}
