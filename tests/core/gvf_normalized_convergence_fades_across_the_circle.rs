//! gvf-normalized's convergence part (maths §2) against hand values: `û` of
//! the 3-D vector `V_conv = (−2 α1 d, −Δz)` has the horizontal length
//! `2|α1|ρ / √(4α1²ρ² + Δz²)`, pointing at the circle. With `Δz = 1` it fades
//! to zero across a thin band around the circle; with `Δz = 0` it jumps from
//! +1 to −1 there.

use crate::common;

use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Orbit, Part, TargetState};
use glam::DVec2;

fn config(r: f64, dz: f64, g: f64) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(r),
            g,
            h: 1.0,
            l: 1.0,
            plane_offset: dz,
            orbit: Orbit::Cw,
            ..Default::default()
        },
        vehicle_speed: 1.0,
        ..Default::default()
    }
}

/// A still target away from the origin.
const TARGET: TargetState = TargetState {
    position: DVec2::new(1.0, -1.0),
    velocity: DVec2::ZERO,
};

fn conv(cfg: &FieldConfig, d: DVec2) -> DVec2 {
    cfg.part(
        LawKind::GvfNormalized.law(),
        Part::Convergence,
        &TARGET,
        TARGET.position + d,
    )
    .unwrap_or_else(|| panic!("gvf-normalized has a convergence part"))
}

#[track_caller]
fn assert_vec(got: DVec2, want: DVec2, what: &str) {
    assert!(
        (got - want).length() <= 1e-12,
        "{what}: got {got}, by hand {want}"
    );
}

#[test]
fn hand_values_on_both_sides_with_unit_offset() {
    let cfg = config(1.0, 1.0, 1.0);
    // d = (2, 0), r = 1: α1 = 4 − 1 = 3, 2|α1|ρ = 12, length 12/√(144 + 1),
    // inward (−x).
    assert_vec(
        conv(&cfg, DVec2::new(2.0, 0.0)),
        DVec2::new(-12.0 / 145f64.sqrt(), 0.0),
        "outside",
    );
    // d = (0, −0.5): α1 = 0.25 − 1 = −0.75, 2|α1|ρ = 0.75,
    // length 0.75/√(0.5625 + 1) = 0.75/1.25 = 0.6, outward (−y here).
    assert_vec(
        conv(&cfg, DVec2::new(0.0, -0.5)),
        DVec2::new(0.0, -0.6),
        "inside",
    );
    // d = (0.6, 0.8), on the circle: α1 = 0, nothing horizontal.
    assert_vec(
        conv(&cfg, DVec2::new(0.6, 0.8)),
        DVec2::ZERO,
        "on the circle",
    );
    // r = √½, d = (1, 0): α1 = 1 − ½ = ½, 2|α1|ρ = 1, length 1/√2, inward.
    let cfg_half = config(0.5f64.sqrt(), 1.0, 1.0);
    assert_vec(
        conv(&cfg_half, DVec2::new(1.0, 0.0)),
        DVec2::new(-(0.5f64.sqrt()), 0.0),
        "2|α1|ρ = Δz",
    );
    // G = 2.5 scales the unit vector: 2.5 · 0.6 = 1.5.
    assert_vec(
        conv(&config(1.0, 1.0, 2.5), DVec2::new(0.0, -0.5)),
        DVec2::new(0.0, -1.5),
        "G = 2.5",
    );
}

#[test]
fn the_horizontal_length_follows_the_formula_and_fades_with_unit_offset() {
    // Along a ray at 30°, r = 1, Δz = 1: |û(V_conv)_h| = 2|α1|ρ/√(4α1²ρ² + 1),
    // towards the circle. Next to the circle (ρ = 1.001: α1 = 0.002001,
    // 2α1ρ = 0.004006002) it is about 0.004: the part has faded away.
    let cfg = config(1.0, 1.0, 1.0);
    let u = DVec2::from_angle(30f64.to_radians());
    let near = conv(&cfg, u * 1.001).length();
    let a = 0.004006002f64;
    common::assert_close(near, a / (a * a + 1.0).sqrt(), 1e-12, "ρ = 1.001");
    assert!(near < 0.005, "not faded next to the circle: {near}");
    let mut last = f64::INFINITY;
    for i in 0..=400 {
        // ρ from 0.6 to 1.4: 2ρ|ρ² − 1| falls to 0 at ρ = 1 and rises again
        // (inside it peaks at ρ = 1/√3 ≈ 0.577, below this range), so the
        // length does too.
        let rho = 0.6 + 0.8 * i as f64 / 400.0;
        let alpha1 = rho * rho - 1.0;
        let want = 2.0 * alpha1.abs() * rho / (4.0 * alpha1 * alpha1 * rho * rho + 1.0).sqrt();
        let v = conv(&cfg, u * rho);
        let len = v.length();
        common::assert_close(len, want, 1e-12, &format!("length at ρ = {rho}"));
        if rho < 1.0 {
            assert!(v.dot(u) > 0.0, "inside, not outward at ρ = {rho}: {v}");
            assert!(len < last, "not fading towards the circle at ρ = {rho}");
        } else if rho > 1.0 {
            assert!(v.dot(u) < 0.0, "outside, not inward at ρ = {rho}: {v}");
            assert!(len > last, "not growing away from the circle at ρ = {rho}");
        }
        last = len;
    }
}

#[test]
fn with_no_offset_it_jumps_across_the_circle() {
    // Δz = 0: û of a horizontal vector, length 1 on both sides however close.
    let cfg = config(1.0, 0.0, 1.0);
    let inside = conv(&cfg, DVec2::new(0.999, 0.0));
    let outside = conv(&cfg, DVec2::new(1.001, 0.0));
    assert_vec(inside, DVec2::new(1.0, 0.0), "just inside");
    assert_vec(outside, DVec2::new(-1.0, 0.0), "just outside");
    // And on the circle nothing at all (a zero-length part contributes
    // nothing).
    assert_eq!(conv(&cfg, DVec2::new(0.0, 1.0)), DVec2::ZERO);
}

#[test]
fn the_law_adds_the_unit_parts() {
    // d = (0, −0.5), r = 1, Δz = 1, cw, G = H = L = 1, still target:
    // û(V_conv)_h = (0, −0.6) (above); V_circ = (2 d_y, −2 d_x) = (−1, 0),
    // û = (−1, 0); V_tv = 0. The law: (−1, −0.6).
    let cfg = config(1.0, 1.0, 1.0);
    let p = TARGET.position + DVec2::new(0.0, -0.5);
    let law = cfg
        .part(LawKind::GvfNormalized.law(), Part::Law, &TARGET, p)
        .unwrap_or_default();
    assert_vec(law, DVec2::new(-1.0, -0.6), "law");
}
