//! Batch flights in f64 equal `World`'s flights bit for bit (maths §11.1):
//! every law, both heading modes, obstacles, wind, an estimated target, and
//! the paths of maths §10.

use crate::common;

use circumnav::field::LawKind;
use circumnav::sim::batch::{BatchSetup, FlyOptions, Precision, Start};
use circumnav::sim::{EstimateConfig, HeadingMode, Scenario, Wind, World};
use glam::DVec2;

/// Starts around the path: inside, outside, on the far side, every heading
/// quadrant.
fn starts(scale: f64) -> Vec<Start> {
    let mut v = Vec::new();
    for (i, &(x, y)) in [
        (-2.5, 0.0),
        (0.3, 0.2),
        (1.7, -1.9),
        (0.0, 3.1),
        (-1.0, 1.0),
    ]
    .iter()
    .enumerate()
    {
        v.push(Start {
            position: DVec2::new(x * scale, y * scale),
            heading_rad: -3.0 + 1.37 * i as f64,
        });
    }
    v
}

/// Flies each start alone in a world and all together in a batch, `steps`
/// steps, and compares the state to the bit; over the whole run, the
/// convergence time and the obstacle clearance too.
fn check(s: &Scenario, law: LawKind, scale: f64, tag: &str) {
    let setup = BatchSetup::new(s, law).unwrap_or_else(|e| panic!("{tag}: {e}"));
    let starts = starts(scale);
    let n = s.steps();
    for steps in [1, 7, 333, n] {
        let opts = FlyOptions {
            steps: Some(steps),
            stop_when_final: false,
            precision: Precision::F64,
        };
        let out = setup
            .fly(&starts, &opts, None, None)
            .expect("not interrupted");
        for (i, st) in starts.iter().enumerate() {
            let mut one = s.clone();
            one.laws = vec![law];
            one.vehicle.start = st.position;
            one.vehicle.start_heading_rad = st.heading_rad;
            let mut w = World::new(&one);
            for _ in 0..steps {
                w.step();
            }
            let f = &w.flights()[0];
            let o = &out[i];
            let what = format!("{tag} {law} start {i} after {steps} steps");
            assert_eq!(o.steps, steps, "{what}");
            assert_eq!(
                (
                    o.position.x.to_bits(),
                    o.position.y.to_bits(),
                    o.heading.to_bits()
                ),
                (
                    f.vehicle.position.x.to_bits(),
                    f.vehicle.position.y.to_bits(),
                    f.vehicle.heading.to_bits()
                ),
                "{what}: batch {:?} {} vs world {:?} {}",
                o.position,
                o.heading,
                f.vehicle.position,
                f.vehicle.heading
            );
            if steps == n {
                let m = f.metrics();
                let entered = m
                    .obstacles
                    .iter()
                    .any(|c| c.time_inside_s.is_some_and(|t| t > 0.0));
                assert_eq!(
                    o.convergence_time_s.map(f64::to_bits),
                    m.convergence_time_s.filter(|_| !entered).map(f64::to_bits),
                    "{what}: convergence time"
                );
                let world_min = m
                    .obstacles
                    .iter()
                    .zip(&s.obstacles)
                    .filter_map(|(c, ob)| c.min_distance.map(|d| d - ob.radius))
                    .reduce(f64::min);
                assert_eq!(
                    o.min_obstacle_distance.map(f64::to_bits),
                    world_min.map(f64::to_bits),
                    "{what}: obstacle clearance"
                );
            }
        }
    }
}

fn circle_variants(base: &Scenario) -> Vec<(String, Scenario)> {
    let mut out = Vec::new();
    for mode in [HeadingMode::BangBang, HeadingMode::RateLimited] {
        let mut s = base.clone();
        s.vehicle.heading_mode = mode;
        out.push((format!("{mode}"), s.clone()));
        s.wind = Wind {
            speed: 0.3,
            direction_rad: 0.7,
        };
        out.push((format!("{mode}+wind"), s));
    }
    out
}

#[test]
fn seed_pulse_every_law_both_modes_with_wind() {
    let base = common::preset("seed-pulse");
    for (tag, s) in circle_variants(&base) {
        for law in LawKind::SEED {
            check(&s, law, 4.0, &format!("seed-pulse {tag}"));
        }
    }
}

#[test]
fn seed_obstacles_every_law_both_modes_with_wind() {
    let base = common::preset("seed-obstacles");
    assert!(!base.obstacles.is_empty());
    for (tag, s) in circle_variants(&base) {
        for law in LawKind::SEED {
            check(&s, law, 6.0, &format!("seed-obstacles {tag}"));
        }
    }
}

#[test]
fn lyapunov_exact_and_an_estimated_target() {
    let mut s = common::preset("seed-obstacles");
    s.guidance.lyapunov_mode = circumnav::field::LyapunovMode::Exact;
    s.wind = Wind {
        speed: 0.2,
        direction_rad: -2.0,
    };
    s.estimate = Some(EstimateConfig {
        position_noise: 0.3,
        velocity_noise: 0.05,
        delay_s: 0.5,
        seed: 7,
    });
    for law in LawKind::SEED {
        check(&s, law, 5.0, "estimated");
    }
}

#[test]
fn path_presets_every_law_they_fly() {
    for name in ["figure8", "racetrack", "ellipse-convoy", "trefoil"] {
        let mut s = common::preset(name);
        // Keep the world's per-step projections affordable in a test.
        s.duration_s = s.duration_s.min(120.0);
        let scale = s.path_scale();
        for law in s.laws.clone() {
            for mode in [HeadingMode::BangBang, HeadingMode::RateLimited] {
                s.vehicle.heading_mode = mode;
                check(&s, law, scale * 0.8, &format!("{name} {mode}"));
            }
        }
    }
}
