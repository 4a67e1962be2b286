//! Distance-scheduled gains (maths §13.2): the schedule by hand, a
//! scheduled law is the constant law at the point's gains (the distance
//! `ρ − r` on the circle, `φ/|∇φ|` on an ellipse), a one-knot schedule of
//! the constant flies the committed seed-pulse CSV to the bit, bad knots
//! name their key, and a batch (no fast path for schedules) flies as the
//! world does.

use crate::common;

use circumnav::field::schedule::Schedule;
use circumnav::field::{LawKind, TargetState};
use circumnav::sim::World;
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision, Start};
use glam::DVec2;

fn sched(k: &[[f64; 2]]) -> Schedule {
    Schedule::new(k).expect("at most 8 knots")
}

#[test]
fn schedule_by_hand() {
    let s = sched(&[[0.5, 4.0], [2.5, 0.0], [3.0, 2.0]]);
    assert_eq!(s.at(0.0, 9.0), 4.0);
    assert_eq!(s.at(0.5, 9.0), 4.0);
    assert_eq!(s.at(1.0, 9.0), 3.0);
    assert_eq!(s.at(1.5, 9.0), 2.0);
    assert_eq!(s.at(2.5, 9.0), 0.0);
    assert_eq!(s.at(2.75, 9.0), 1.0);
    assert_eq!(s.at(3.0, 9.0), 2.0);
    assert_eq!(s.at(1e6, 9.0), 2.0);
    assert_eq!(s.at(f64::NAN, 9.0), 4.0);
    assert_eq!(Schedule::default().at(1.0, 9.0), 9.0);
    assert!(Schedule::new(&[[0.0, 1.0]; 9]).is_none());
}

#[test]
fn scheduled_law_is_the_constant_law_at_the_points_gains() {
    let target = TargetState {
        position: DVec2::new(0.4, -0.3),
        velocity: DVec2::new(0.3, 0.1),
    };
    for name in ["seed-pulse", "ellipse-convoy", "racetrack"] {
        let s = common::preset(name);
        let mut cfg = s.field_config();
        cfg.guidance.g_schedule = sched(&[[0.0, 0.5], [2.0, 3.0]]);
        cfg.guidance.h_schedule = sched(&[[1.0, 2.0], [4.0, 0.25]]);
        cfg.guidance.l_schedule = sched(&[[0.0, 0.0], [1.0, 1.0]]);
        let mut rng = common::Rng::new(13);
        let scale = s.path_scale();
        for _ in 0..200 {
            let p = DVec2::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0)) * scale;
            let e = cfg.path_distance_estimate(&target, p).expect("implicit");
            if name == "seed-pulse" {
                let r = cfg.circle_radius().expect("circle");
                assert_eq!(e, (p - target.position).length() - r);
            }
            let [g, h, l] = cfg.guidance.gains_at(e.abs());
            let mut constant = cfg.clone();
            constant.guidance.g_schedule = Schedule::default();
            constant.guidance.h_schedule = Schedule::default();
            constant.guidance.l_schedule = Schedule::default();
            (
                constant.guidance.g,
                constant.guidance.h,
                constant.guidance.l,
            ) = (g, h, l);
            for law in [LawKind::GvfSum, LawKind::GvfNormalized, LawKind::GvfBlend] {
                let a = law.law().law_vector(&cfg, &target, p).vector;
                let b = law.law().law_vector(&constant, &target, p).vector;
                assert_eq!(a, b, "{name} {law} at {p} (e = {e}, gains {g} {h} {l})");
            }
        }
    }
    // On the circle, by hand: e = 1 at (3, 0) with r = 2 and a still
    // target at the origin; G = 3 there.
    let mut s = common::preset("seed-pulse");
    s.guidance.standoff_radius = Some(2.0);
    let mut cfg = s.field_config();
    cfg.guidance.g_schedule = sched(&[[0.0, 1.0], [2.0, 5.0]]);
    (cfg.guidance.h, cfg.guidance.l) = (1.0, 1.0);
    let v = LawKind::GvfSum
        .law()
        .law_vector(&cfg, &TargetState::default(), DVec2::new(3.0, 0.0))
        .vector;
    // −2·G·α1·d + 2H·(d_y, −d_x) = (−2·3·5·3, −6).
    assert_eq!(v, DVec2::new(-90.0, -6.0));
}

#[test]
fn one_knot_schedules_of_the_constants_fly_the_committed_csv() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text =
        std::fs::read_to_string(root.join("assets/scenarios/seed-pulse.toml")).expect("the preset");
    let text = text.replacen(
        "[guidance]\n",
        "[guidance]\ng_schedule = [[0.0, 1.0]]\nh_schedule = [[3.0, 1.0]]\nl_schedule = [[0.5, 1.0]]\n",
        1,
    );
    let s = common::scenario(&text, "scheduled seed-pulse");
    assert!(s.guidance.is_scheduled());
    let dir = std::env::temp_dir().join(format!("circumnav-schedule-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let (file, csv) = (dir.join("seed-pulse.toml"), dir.join("out.csv"));
    std::fs::write(&file, &text).expect("write");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_circumnav"))
        .args([
            "run",
            &file.display().to_string(),
            "--csv",
            &csv.display().to_string(),
        ])
        .output()
        .expect("run circumnav");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let got = std::fs::read_to_string(&csv).expect("the CSV");
    let want = std::fs::read_to_string(root.join("tests/golden/outputs/seed-pulse.csv"))
        .expect("the golden CSV");
    let body = |t: &str| {
        t.split_once('\n')
            .map(|(_, b)| b.to_owned())
            .unwrap_or_default()
    };
    assert!(
        body(&got) == body(&want),
        "a constant schedule moved the numbers"
    );
    let _ = std::fs::remove_dir_all(&dir);
    // Bang-bang turns by the sign of the heading error only, so a change in
    // the last bits of the command can hide there: rate-limited turns by
    // the error itself, and must agree to the bit too.
    let mut plain = common::preset("seed-pulse");
    plain.vehicle.heading_mode = circumnav::sim::HeadingMode::RateLimited;
    let mut one = plain.clone();
    one.guidance.g_schedule = sched(&[[0.0, plain.guidance.g]]);
    one.guidance.h_schedule = sched(&[[2.0, plain.guidance.h]]);
    one.guidance.l_schedule = sched(&[[0.1, plain.guidance.l]]);
    let (mut a, mut b) = (World::new(&plain), World::new(&one));
    a.run_to_end();
    b.run_to_end();
    for (x, y) in a.flights().iter().zip(b.flights()) {
        let bits = |f: &circumnav::sim::world::Flight| {
            let v = f.vehicle;
            (
                v.position.x.to_bits(),
                v.position.y.to_bits(),
                v.heading.to_bits(),
            )
        };
        assert_eq!(bits(x), bits(y), "{} rate-limited", x.name());
    }
    // And a schedule that varies changes the flight.
    let mut varied = common::preset("seed-pulse");
    varied.guidance.g_schedule = sched(&[[0.0, 0.2], [1.0, 3.0]]);
    let (mut a, mut b) = (
        World::new(&varied),
        World::new(&common::preset("seed-pulse")),
    );
    a.run_to_end();
    b.run_to_end();
    assert_ne!(
        a.metrics()[0].steady_rms_error,
        b.metrics()[0].steady_rms_error
    );
}

#[test]
fn bad_knots_name_their_key() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let text =
        std::fs::read_to_string(root.join("assets/scenarios/seed-pulse.toml")).expect("the preset");
    for (knots, key, why) in [
        (
            "[[1.0, 2.0], [0.5, 1.0]]",
            "guidance.h_schedule[1]",
            "increase",
        ),
        ("[[-1.0, 2.0]]", "guidance.h_schedule[0]", "≥ 0"),
        ("[[1.0, -2.0]]", "guidance.h_schedule[0]", "≥ 0"),
    ] {
        let t = text.replacen(
            "[guidance]\n",
            &format!("[guidance]\nh_schedule = {knots}\n"),
            1,
        );
        let e = circumnav::sim::Scenario::from_toml_str(&t, "bad.toml", "bad")
            .expect_err("refused")
            .to_string();
        assert!(e.contains(key) && e.contains(why), "{knots}: {e}");
    }
    let nine = ["[1.0, 1.0]"; 9].join(", ");
    let t = text.replacen(
        "[guidance]\n",
        &format!("[guidance]\nh_schedule = [{nine}]\n"),
        1,
    );
    let e = circumnav::sim::Scenario::from_toml_str(&t, "bad.toml", "bad")
        .expect_err("refused")
        .to_string();
    assert!(e.contains("h_schedule") && e.contains("at most 8"), "{e}");
}

#[test]
fn batch_flies_a_schedule_as_the_world_does() {
    let mut s = common::preset("seed-pulse");
    s.guidance.g_schedule = sched(&[[0.0, 0.2], [1.0, 3.0]]);
    for law in [LawKind::GvfSum, LawKind::GvfNormalized] {
        let setup = BatchSetup::new(&s, law).expect("a batch");
        assert!(!setup.has_f32_path(), "{law}");
        let start = Start {
            position: DVec2::new(-9.0, 2.0),
            heading_rad: -0.7,
        };
        let opts = FlyOptions {
            steps: Some(500),
            stop_when_final: false,
            precision: Precision::F32,
        };
        let out = setup.fly(&[start], &opts, None, None).expect("flown");
        let mut one = s.clone();
        one.laws = vec![law];
        one.vehicle.start = start.position;
        one.vehicle.start_heading_rad = start.heading_rad;
        let mut w = World::new(&one);
        for _ in 0..500 {
            w.step();
        }
        assert_eq!(out[0].position, w.flights()[0].vehicle.position, "{law}");
    }
}
