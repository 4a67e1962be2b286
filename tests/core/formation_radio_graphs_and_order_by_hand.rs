//! Maths §12's radio and graphs, step by step through the public
//! `Coordinator`, against corrections worked by hand:
//! - news older than `timeout_s` is ignored; a delayed message arrives at
//!   the first step at or after `sent + delay_s`, never before, never later;
//! - `graph = "all"` and explicit `edges` link and lead as documented;
//! - off circles, the nominal phase rate is `2π v / L` with `L` the path's
//!   length (here by quadrature in the test), the phase is `2π s / L` along
//!   the motion, and extrapolated news moves on by `age × rate`;
//! - `order_ok` follows the leads, not the indices.

use crate::common;

use std::f64::consts::{PI, TAU};

use circumnav::field::wrap_angle;
use circumnav::sim::Scenario;
use circumnav::sim::formation::{Coordinator, Plan, order_ok};
use common::assert_close;
use common::formation::{parse, still_target};
use glam::DVec2;

fn plan(text: &str) -> (Scenario, Plan) {
    let s = parse(text);
    let g = s.geometry();
    let p = Plan::of(&s, &g).expect("a formation of several vehicles");
    (s, p)
}

fn formation(body: &str) -> String {
    still_target("\"gvf-sum\"", 10.0, body)
}

#[test]
fn news_older_than_the_timeout_is_ignored_and_the_delay_is_exact() {
    // Two vehicles (ring of 2: each leads the other by π); messages every
    // 0.2 s, delay 0.45 s, timeout 0.55 s, no extrapolation. Phases held at
    // λ0 = 0.3, λ1 = 0.3 − π + 0.1, so vehicle 0's error is
    // wrap(λ0 − λ1 − π) = wrap(−0.1) = −0.1 and vehicle 1's is
    // wrap(λ1 − λ0 − π) = wrap(0.1 − 2π) = 0.1, whenever news is fresh.
    //
    // Steps at t = 0, 0.1, …: the message sent at 0 arrives at the first
    // step ≥ 0.45, i.e. 0.5 (age 0.5 ≤ 0.55: used); at 0.6 the latest is
    // still the one of t = 0 (the next, sent at 0.2, arrives at 0.7), age
    // 0.6 > 0.55: ignored, no correction; at 0.7 the one of 0.2 (age 0.5);
    // at 0.8 age 0.6 again: ignored; and so on.
    let (_, p) = plan(&formation(
        "[formation]\nvehicles = 2\nextrapolate = false\ngain = 0.5\n\
         [formation.radio]\nperiod_s = 0.2\ndelay_s = 0.45\ntimeout_s = 0.55\n",
    ));
    let phases = [0.3, 0.3 - PI + 0.1];
    let mut c = Coordinator::new(&p);
    for k in 0..=12u32 {
        let t = f64::from(k) * 0.1;
        c.update(&p, t, &phases);
        let ages: Vec<Option<f64>> = c.news_ages(t).collect();
        let fresh = k >= 5 && k % 2 == 1;
        if k < 5 {
            // Nothing can have arrived before 0.45 s.
            assert!(
                ages.iter().all(Option::is_none),
                "t = {t}: news before the delay: {ages:?}"
            );
        } else {
            // The latest message was sent at the last broadcast at or
            // before t − 0.45: its age is 0.5 (odd k) or 0.6 (even k).
            let want = if fresh { 0.5 } else { 0.6 };
            for a in &ages {
                assert_close(a.expect("news"), want, 1e-9, &format!("age at t = {t}"));
            }
        }
        let (c0, c1) = (c.commands()[0].correction, c.commands()[1].correction);
        let (w0, w1) = if fresh { (-0.1, 0.1) } else { (0.0, 0.0) };
        assert_close(c0, w0, 1e-12, &format!("vehicle 0's Σ e at t = {t}"));
        assert_close(c1, w1, 1e-12, &format!("vehicle 1's Σ e at t = {t}"));
        // Radius method: r + k Σ e (r = 4.2857, k = 0.5, within the limits).
        assert_close(
            c.commands()[0].radius,
            common::formation::R + 0.5 * w0,
            1e-12,
            &format!("vehicle 0's radius at t = {t}"),
        );
    }
}

#[test]
fn graph_all_links_every_pair_with_the_index_spacing() {
    // Four vehicles, every one hears every other, σ_ij = wrap(2π(i − j)/4).
    // Phases λ_i = iπ/2 + δ_i: each error is wrap(δ_i − δ_j), so vehicle
    // i's correction is Σ_{j≠i} (δ_i − δ_j) for these small δ.
    let (_, p) = plan(&formation(
        "[formation]\nvehicles = 4\ngraph = \"all\"\ngain = 0.01\n",
    ));
    assert_eq!(p.links.len(), 12, "4 × 3 directed links");
    let delta = [0.01, -0.02, 0.03, 0.005];
    let phases: Vec<f64> = (0..4)
        .map(|i| wrap_angle(i as f64 * PI / 2.0 + delta[i]))
        .collect();
    let mut c = Coordinator::new(&p);
    c.update(&p, 0.0, &phases);
    for i in 0..4 {
        let want: f64 = (0..4)
            .filter(|&j| j != i)
            .map(|j| delta[i] - delta[j])
            .sum();
        assert_close(
            c.commands()[i].correction,
            want,
            1e-12,
            &format!("vehicle {i}"),
        );
    }
    // The edges reported once each, i < j: 6 of them.
    assert_eq!(p.edges.len(), 6);
}

#[test]
fn explicit_edges_link_both_ways_with_opposite_leads() {
    // Edges 0→1 lead 90°, 1→2 lead 150°: vehicle 0 hears 1 wanting
    // λ0 − λ1 = 90°; 1 hears 0 (−90°) and 2 (150°); 2 hears 1 (−150°).
    // Vehicle 0 and 2 do not hear each other.
    let (_, p) = plan(&formation(
        "[formation]\nvehicles = 3\ngraph = \"edges\"\ngain = 0.01\n\
         [[formation.edges]]\nfrom = 0\nto = 1\nlead_deg = 90.0\n\
         [[formation.edges]]\nfrom = 1\nto = 2\nlead_deg = 150.0\n",
    ));
    assert_eq!(p.links.len(), 4);
    let d = |x: f64| x.to_radians();
    // λ = (100°, 0°, −140°): e(0←1) = 100 − 0 − 90 = 10°;
    // e(1←0) = 0 − 100 + 90 = −10°; e(1←2) = 0 + 140 − 150 = −10°;
    // e(2←1) = −140 − 0 + 150 = 10°.
    let phases = [d(100.0), 0.0, d(-140.0)];
    let mut c = Coordinator::new(&p);
    c.update(&p, 0.0, &phases);
    let got: Vec<f64> = c
        .commands()
        .iter()
        .map(|c| c.correction.to_degrees())
        .collect();
    for (i, want) in [10.0, -20.0, 10.0].into_iter().enumerate() {
        assert_close(got[i], want, 1e-9, &format!("vehicle {i}'s Σ e (degrees)"));
    }
}

#[test]
fn order_ok_follows_the_leads_not_the_indices() {
    // Ring of 3 (cw): σ = 120° on the link from the previous vehicle, so
    // λ1 = λ0 + 120°, λ2 = λ0 + 240°: the index order along the motion.
    let (_, ring) = plan(&formation("[formation]\nvehicles = 3\n"));
    let d = |x: f64| wrap_angle(x.to_radians());
    let index_order = [0.0, d(120.0), d(240.0)];
    let reversed = [0.0, d(-120.0), d(-240.0)];
    assert!(order_ok(&ring, &index_order));
    assert!(!order_ok(&ring, &reversed));
    // Edges 0→1 and 1→2 both leading by 120°: λ1 = λ0 − 120°,
    // λ2 = λ0 − 240°: the other cyclic order (0, 2, 1).
    let (_, edges) = plan(&formation(
        "[formation]\nvehicles = 3\ngraph = \"edges\"\n\
         [[formation.edges]]\nfrom = 0\nto = 1\nlead_deg = 120.0\n\
         [[formation.edges]]\nfrom = 1\nto = 2\nlead_deg = 120.0\n",
    ));
    assert!(order_ok(&edges, &reversed));
    assert!(!order_ok(&edges, &index_order));
    // Four vehicles, edges 0→2, 2→1, 1→3 each 90°: λ2 = λ0 − 90°,
    // λ1 = λ0 − 180°, λ3 = λ0 − 270° = λ0 + 90°: the order 0, 3, 1, 2
    // going up in phase.
    let (_, four) = plan(&formation(
        "[formation]\nvehicles = 4\ngraph = \"edges\"\n\
         [[formation.edges]]\nfrom = 0\nto = 2\nlead_deg = 90.0\n\
         [[formation.edges]]\nfrom = 2\nto = 1\nlead_deg = 90.0\n\
         [[formation.edges]]\nfrom = 1\nto = 3\nlead_deg = 90.0\n",
    ));
    let want = [0.0, d(180.0), d(270.0), d(90.0)];
    assert!(order_ok(&four, &want));
    // Shifted as a whole, still fine; by index, not.
    let shifted: Vec<f64> = want.iter().map(|l| wrap_angle(l + 1.0)).collect();
    assert!(order_ok(&four, &shifted));
    assert!(!order_ok(&four, &[0.0, d(90.0), d(180.0), d(270.0)]));
}

/// The ellipse's perimeter by the trapezoid rule on
/// `∫₀^{2π} √(a² sin² w + b² cos² w) dw` (spectrally accurate for a
/// periodic integrand), and the arclength from w = w0 to w1.
fn ellipse_arc(a: f64, b: f64, w0: f64, w1: f64, n: usize) -> f64 {
    let h = (w1 - w0) / n as f64;
    let f = |w: f64| (a * a * w.sin().powi(2) + b * b * w.cos().powi(2)).sqrt();
    // Simpson (the sub-arc is not a whole period).
    let mut s = f(w0) + f(w1);
    for k in 1..n {
        s += f(w0 + k as f64 * h) * if k % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

#[test]
fn off_circles_the_nominal_rate_and_arclength_phases_with_corrections() {
    // An ellipse a = 12, b = 8, speed method, v = 1, cw (ς = −1).
    let text = still_target(
        "\"gvf-sum\"",
        10.0,
        "[formation]\nvehicles = 2\nmethod = \"speed\"\nspeed_gain = 0.5\n\
         [formation.radio]\ndelay_s = 0.4\n",
    )
    .replace(
        "[guidance]\nstandoff_radius = 4.285714285714286",
        "[path]\nshape = \"ellipse\"\na = 12.0\nb = 8.0\n[guidance]",
    );
    let (s, p) = plan(&text);
    let g = s.geometry();
    let length = ellipse_arc(12.0, 8.0, 0.0, TAU, 20_000);
    assert_close(
        p.nominal_rate,
        TAU * 1.0 / length,
        1e-9,
        "nominal rate 2πv/L",
    );
    assert_eq!(p.sign, -1.0, "cw");
    // Phases of the points at w = 0.3 and w = 1.1 on the ellipse differ by
    // ς 2π × (the arc between them)/L (ccw along w; cw flips the sign).
    let at = |w: f64| DVec2::new(12.0 * w.cos(), 8.0 * w.sin());
    let arc = ellipse_arc(12.0, 8.0, 0.3, 1.1, 2_000);
    let (l0, l1) = (p.phase(&g, at(0.3)), p.phase(&g, at(1.1)));
    assert_close(
        wrap_angle(l1 - l0),
        -TAU * arc / length,
        1e-6,
        "phase difference along the ellipse",
    );
    // With extrapolation (the default), news of age a is moved on by
    // a × rate along the motion: at t = 0.4 the message of t = 0 arrives
    // (age 0.4), so vehicle 0's error is wrap(λ0 − (λ1 + 0.4 rate) − π).
    let phases = [l0, wrap_angle(l0 - PI + 0.2)];
    let mut c = Coordinator::new(&p);
    for k in 0..=4u32 {
        c.update(&p, f64::from(k) * 0.1, &phases);
    }
    let want0 = wrap_angle(phases[0] - (phases[1] + 0.4 * p.nominal_rate) - PI);
    let want1 = wrap_angle(phases[1] - (phases[0] + 0.4 * p.nominal_rate) - PI);
    assert_close(c.commands()[0].correction, want0, 1e-9, "vehicle 0's Σ e");
    assert_close(c.commands()[1].correction, want1, 1e-9, "vehicle 1's Σ e");
    // The speed method: v (1 − k_v Σ e), inside [0.8 v, 1.2 v].
    assert_close(
        c.commands()[0].speed,
        (1.0 - 0.5 * want0).clamp(0.8, 1.2),
        1e-12,
        "vehicle 0's speed",
    );
    assert!(want0.abs() > 0.05, "the test needs a correction: {want0}");
}

#[test]
fn a_formation_with_an_estimated_target() {
    // formation-3 for 60 s. An estimate without noise or delay is the
    // truth: the same flights to the bit. With noise, the estimate (one
    // draw a step, shared by every vehicle) reaches every vehicle's
    // command: the flights differ, and stay finite and apart.
    let mut s = common::preset("formation-3");
    s.duration_s = 60.0;
    let fly = |s: &Scenario| {
        let mut w = circumnav::sim::World::new(s);
        w.run_to_end();
        w.flights()
            .iter()
            .map(|f| {
                (
                    f.vehicle.position.x.to_bits(),
                    f.vehicle.position.y.to_bits(),
                )
            })
            .collect::<Vec<_>>()
    };
    let truth = fly(&s);
    assert_eq!(truth.len(), 9, "three laws × three vehicles");
    let mut exact = s.clone();
    exact.estimate = Some(circumnav::sim::EstimateConfig {
        position_noise: 0.0,
        velocity_noise: 0.0,
        delay_s: 0.0,
        seed: 1,
    });
    assert_eq!(fly(&exact), truth, "a perfect estimate is the truth");
    let mut noisy = s.clone();
    noisy.estimate = Some(circumnav::sim::EstimateConfig {
        position_noise: 0.3,
        velocity_noise: 0.05,
        delay_s: 0.5,
        seed: 1,
    });
    let got = fly(&noisy);
    for (i, (a, b)) in got.iter().zip(&truth).enumerate() {
        assert_ne!(a, b, "flight {i}: the estimate changed nothing");
        let p = DVec2::new(f64::from_bits(a.0), f64::from_bits(a.1));
        assert!(p.is_finite() && p.length() < 50.0, "flight {i} at {p}");
    }
}
