//! Maths §12: a vehicle ahead of its place widens its orbit (radius
//! method, `r_i = r + k Σ e_ij`) or slows down (speed method,
//! `v_i = v (1 − k_v Σ e_ij)`); the one behind does the opposite.

use crate::common;

use circumnav::sim::World;
use common::assert_close;
use common::formation::{R, on_circle, parse, still_target};

/// Two vehicles on the cw orbit: vehicle 0 at angle 0, vehicle 1 half an
/// orbit along the motion plus `ahead_deg` more (cw: the angle decreases).
fn two(method: &str, ahead_deg: f64) -> World {
    let starts = format!(
        "[{}, {}]",
        on_circle(R, 0.0),
        on_circle(R, -180.0 - ahead_deg)
    );
    let text = still_target(
        "\"gvf-sum\"",
        10.0,
        &format!(
            "[formation]\nvehicles = 2\nmethod = \"{method}\"\ngain = 0.5\nspeed_gain = 0.5\nstarts = {starts}\n"
        ),
    );
    let mut w = World::new(&parse(&text));
    // The first step hears the broadcast of t = 0 (no delay).
    w.step();
    w
}

#[test]
fn ahead_widens_behind_tightens_radius_method() {
    for ahead in [10.0f64, 30.0] {
        let w = two("radius", ahead);
        let f = w.flights();
        let lead = f[1]
            .formation_command()
            .unwrap_or_else(|| panic!("no command"));
        let back = f[0]
            .formation_command()
            .unwrap_or_else(|| panic!("no command"));
        let e = ahead.to_radians();
        assert_close(lead.correction, e, 1e-9, "vehicle 1's Σ e_ij");
        assert_close(back.correction, -e, 1e-9, "vehicle 0's Σ e_ij");
        assert!(lead.radius > R, "ahead: {} ≤ r", lead.radius);
        assert!(back.radius < R, "behind: {} ≥ r", back.radius);
        assert_close(lead.radius, R + 0.5 * e, 1e-9, "r + k e");
        assert_close(back.radius, R - 0.5 * e, 1e-9, "r − k e");
        // The speed is not touched by the radius method.
        assert_eq!(lead.speed, 1.0);
    }
}

#[test]
fn ahead_slows_behind_speeds_up_speed_method() {
    let w = two("speed", 20.0);
    let f = w.flights();
    let lead = f[1]
        .formation_command()
        .unwrap_or_else(|| panic!("no command"));
    let back = f[0]
        .formation_command()
        .unwrap_or_else(|| panic!("no command"));
    let e = 20f64.to_radians();
    assert!(lead.speed < 1.0 && back.speed > 1.0, "{lead:?} {back:?}");
    assert_close(lead.speed, 1.0 - 0.5 * e, 1e-9, "v (1 − k_v e)");
    assert_close(back.speed, 1.0 + 0.5 * e, 1e-9, "v (1 + k_v e)");
    assert_eq!(
        lead.radius, R,
        "the radius is not touched by the speed method"
    );
    // The vehicle really flies that speed: its first step is v_i dt long.
    let moved = f[1].last.map(|s| s.position).unwrap_or_default();
    let start = w
        .scenario()
        .formation
        .as_ref()
        .map(|s| s.starts[1].position);
    let step = start.map(|p| (moved - p).length()).unwrap_or(f64::NAN);
    assert_close(step, lead.speed * 0.1, 1e-12, "the step flown");
}

#[test]
fn corrections_are_clamped_to_the_limits() {
    // 90° ahead: r + k e = r + 0.785 > the default 1.5 r? No: clamp to the
    // given limits instead, so the clamp is seen.
    let starts = format!("[{}, {}]", on_circle(R, 0.0), on_circle(R, -270.0));
    let text = still_target(
        "\"gvf-sum\"",
        10.0,
        &format!(
            "[formation]\nvehicles = 2\ngain = 2.0\nradius_limits = [4.0, 4.5]\nstarts = {starts}\n"
        ),
    );
    let mut w = World::new(&parse(&text));
    w.step();
    let f = w.flights();
    assert_eq!(f[1].formation_command().map(|c| c.radius), Some(4.5));
    assert_eq!(f[0].formation_command().map(|c| c.radius), Some(4.0));
}
