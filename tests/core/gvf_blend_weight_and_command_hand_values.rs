//! gvf-blend (maths §13.1): the weight `w` and the command by hand, its two
//! limits are the paper's two GVF laws, it flies every implicit path (and
//! only those), `w` is in its series and its CSV, and a batch of it (no
//! fast path) flies as the world does.

use crate::common;

use circumnav::field::law::blend_weight;
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, TargetState};
use circumnav::sim::World;
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision, Start};
use glam::DVec2;

#[test]
fn weight_by_hand() {
    let w = |e: f64| blend_weight(e, 0.1, 1.0);
    assert_eq!(w(0.0), 0.0);
    assert_eq!(w(0.1), 0.0);
    // x = 1/4: x²(3 − 2x) = 0.0625 · 2.5.
    common::assert_close(w(0.325), 0.15625, 1e-15, "w at x = 1/4");
    common::assert_close(w(0.55), 0.5, 1e-15, "w at x = 1/2");
    common::assert_close(w(0.775), 0.84375, 1e-15, "w at x = 3/4");
    assert_eq!(w(1.0), 1.0);
    assert_eq!(w(7.0), 1.0);
    assert_eq!(w(f64::NAN), 0.0);
    // e_out ≤ e_in: a hard switch at e_in.
    assert_eq!(blend_weight(0.49, 0.5, 0.5), 0.0);
    assert_eq!(blend_weight(0.5, 0.5, 0.5), 1.0);
    assert_eq!(blend_weight(0.6, 0.5, 0.2), 1.0);
}

fn config(blend_in: f64, blend_out: f64) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(2.0),
            blend_in,
            blend_out,
            ..GuidanceParams::default()
        },
        vehicle_speed: 1.0,
        ..FieldConfig::default()
    }
}

fn angle(v: DVec2) -> f64 {
    v.y.atan2(v.x)
}

#[test]
fn command_by_hand_on_the_circle() {
    // r = 2, still target at the origin, G = H = L = 1, Δz = 1, clockwise,
    // p = (3, 0): e = 1, w = s(1/2) = 1/2 with e_in = 0, e_out = 2.
    let cfg = config(0.0, 2.0);
    let target = TargetState::default();
    let p = DVec2::new(3.0, 0.0);
    // V_sum = −2·α1·d + 2·(d_y, −d_x) = (−30, −6) (α1 = 9 − 4 = 5).
    let u_sum = DVec2::new(-30.0, -6.0) / 936f64.sqrt();
    // V_norm = (−30, 0)/|(−30, 0, −1)| + (0, −1).
    let v_norm = DVec2::new(-30.0 / 901f64.sqrt(), -1.0);
    let u_norm = v_norm / v_norm.length();
    let want = 0.5 * u_sum + 0.5 * u_norm;
    let got = LawKind::GvfBlend.law().law_vector(&cfg, &target, p).vector;
    common::assert_close(got.x, want.x, 1e-14, "V_blend.x");
    common::assert_close(got.y, want.y, 1e-14, "V_blend.y");
    let w = LawKind::GvfBlend.law().blend_weight(&cfg, &target, p);
    assert_eq!(w, Some(0.5));
    assert_eq!(LawKind::GvfSum.law().blend_weight(&cfg, &target, p), None);
}

/// Points around a path, near and far.
fn points(scale: f64) -> Vec<DVec2> {
    let mut rng = common::Rng::new(21);
    (0..400)
        .map(|_| DVec2::new(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)) * scale)
        .collect()
}

#[test]
fn limits_are_the_two_paper_laws_on_every_implicit_path() {
    for name in ["seed-pulse", "racetrack", "ellipse-convoy"] {
        let s = common::preset(name);
        let target = TargetState {
            position: DVec2::new(0.3, -0.2),
            velocity: DVec2::new(0.2, 0.1),
        };
        let scale = s.path_scale();
        for (e_in, e_out, like) in [
            (1e9, 2e9, LawKind::GvfNormalized),
            (0.0, 0.0, LawKind::GvfSum),
        ] {
            let mut cfg = s.field_config();
            cfg.guidance.blend_in = e_in;
            cfg.guidance.blend_out = e_out;
            for p in points(scale) {
                let b = LawKind::GvfBlend.law().law_vector(&cfg, &target, p).vector;
                let o = like.law().law_vector(&cfg, &target, p).vector;
                if o.length() < 1e-9 {
                    continue;
                }
                let d = circumnav::field::wrap_angle(angle(b) - angle(o)).abs();
                assert!(d < 1e-9, "{name} like {like} at {p}: {b} vs {o}");
            }
        }
    }
}

#[test]
fn flies_implicit_paths_with_its_weight_in_the_series_and_csv() {
    for name in ["seed-pulse", "racetrack", "ellipse-convoy"] {
        let mut s = common::preset(name);
        s.laws = vec![LawKind::GvfSum, LawKind::GvfBlend];
        s.duration_s = s.duration_s.min(200.0);
        s.validate(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        let mut w = World::new(&s);
        w.record_series();
        w.run_to_end();
        let cfg = s.field_config();
        let blend = &w.flights()[1];
        assert_eq!(blend.name(), "gvf-blend");
        assert!(
            w.flights()[0]
                .series()
                .iter()
                .all(|x| x.blend_weight.is_none())
        );
        let m = blend.metrics();
        assert!(m.steady_rms_error.is_some_and(f64::is_finite), "{name}");
        // The weight of each step is the one at the point commanded from,
        // against the target as the guidance saw it then.
        let track = circumnav::sim::TargetTrack::new(&s.target);
        let mut p0 = s.vehicle.start;
        let mut ws = Vec::new();
        for (k, x) in blend.series().iter().enumerate().take(500) {
            let target = track.state_at((k as f64) * s.dt_s);
            let e = cfg.path_distance_estimate(&target, p0).expect("implicit");
            let want = blend_weight(e.abs(), s.guidance.blend_in, s.guidance.blend_out);
            assert_eq!(x.blend_weight, Some(want), "{name} step {}", k + 1);
            ws.push(want);
            p0 = x.position;
        }
        assert!(ws.contains(&1.0), "{name}: starts far, w = 1");
        assert!(
            ws.iter().any(|&w| w < 1.0),
            "{name}: reaches the path, w < 1"
        );
        let mut csv = Vec::new();
        circumnav::report::write_csv(&w, &circumnav::report::Provenance::of(&s), &mut csv)
            .expect("csv");
        let csv = String::from_utf8(csv).expect("utf-8");
        let mut lines = csv.lines().skip(1);
        assert!(
            lines
                .next()
                .is_some_and(|h| h.ends_with(",radial_error,blend_weight"))
        );
        let row = lines.nth(1).expect("a gvf-blend row");
        assert!(row.contains(",gvf-blend,"), "{row}");
        let last: f64 = row
            .rsplit(',')
            .next()
            .and_then(|c| c.parse().ok())
            .expect("w");
        assert_eq!(Some(last), blend.series()[0].blend_weight);
    }
    // Not a parametric-only shape.
    let mut s = common::preset("trefoil");
    s.laws = vec![LawKind::GvfBlend];
    let e = s
        .validate("trefoil")
        .expect_err("trefoil has no implicit form");
    assert!(e.to_string().contains("implicit paths only"), "{e}");
}

#[test]
fn batch_flies_it_as_the_world_does() {
    let s = common::preset("seed-pulse");
    let setup = BatchSetup::new(&s, LawKind::GvfBlend).expect("a batch");
    assert!(!setup.has_f32_path());
    let starts = [Start {
        position: DVec2::new(-10.0, 1.0),
        heading_rad: 0.4,
    }];
    let opts = FlyOptions {
        steps: Some(400),
        stop_when_final: false,
        precision: Precision::F32,
    };
    let out = setup.fly(&starts, &opts, None, None).expect("flown");
    let mut one = s.clone();
    one.laws = vec![LawKind::GvfBlend];
    one.vehicle.start = starts[0].position;
    one.vehicle.start_heading_rad = starts[0].heading_rad;
    let mut w = World::new(&one);
    for _ in 0..400 {
        w.step();
    }
    assert_eq!(out[0].position, w.flights()[0].vehicle.position);
}
