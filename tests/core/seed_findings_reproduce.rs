//! The paper's §VIII findings, asserted exactly as maths §9 states them and
//! no tighter, on the real simulation's metrics of `seed-pulse` and
//! `seed-obstacles`. Where the project disagrees with the paper (Lyapunov
//! against gvf-normalized in steady state, with the published Lyapunov
//! field) the test prints what it measures and pins no ordering.
//!
//! `cargo test --release --test seed_findings_reproduce -- --nocapture
//! --test-threads 1` prints every number the README's "Results" section
//! quotes.

use crate::common;
use circumnav::choice::Choice as _;

use std::sync::OnceLock;

use circumnav::field::LawKind;
use circumnav::sim::{LawMetrics, World, feasibility_warnings};

fn run(name: &str, weightless: bool) -> Vec<LawMetrics> {
    let mut s = common::preset(name);
    if weightless {
        s.obstacles.iter_mut().for_each(|o| o.weight = 0.0);
    }
    let mut w = World::new(&s);
    w.run_to_end();
    w.metrics()
}

/// Each flight once per test binary, whichever test asks first.
fn pulse() -> &'static [LawMetrics] {
    static M: OnceLock<Vec<LawMetrics>> = OnceLock::new();
    M.get_or_init(|| run("seed-pulse", false))
}

fn obstacles(weightless: bool) -> &'static [LawMetrics] {
    static WITH: OnceLock<Vec<LawMetrics>> = OnceLock::new();
    static WITHOUT: OnceLock<Vec<LawMetrics>> = OnceLock::new();
    let cell = if weightless { &WITHOUT } else { &WITH };
    cell.get_or_init(|| run("seed-obstacles", weightless))
}

fn law(m: &[LawMetrics], k: LawKind) -> &LawMetrics {
    m.iter()
        .find(|x| x.law == k.name())
        .unwrap_or_else(|| panic!("no {k}"))
}

const SUM: LawKind = LawKind::GvfSum;
const NORM: LawKind = LawKind::GvfNormalized;
const LYAP: LawKind = LawKind::Lyapunov;

/// A time as the tables show it; `—` for null.
fn secs(t: Option<f64>) -> String {
    t.map_or("—".to_owned(), |t| format!("{t:.1}"))
}

#[test]
fn finding_1_gvf_laws_reach_the_circle_alike_and_lyapunov_is_slowest() {
    // maths §9.1, on first_entry_time_s: "gvf-sum and gvf-normalized reach
    // the circle in similar time; Lyapunov is the slowest". maths §9 gives
    // "similar" no number; it is read against the finding's own contrast:
    // the two GVF laws are closer to each other than either is to Lyapunov.
    let m = pulse();
    let t = |k| law(m, k).first_entry_time_s;
    println!(
        "finding 1, first entry (s): gvf-sum {}, gvf-normalized {}, lyapunov {}",
        secs(t(SUM)),
        secs(t(NORM)),
        secs(t(LYAP))
    );
    let sum = t(SUM).unwrap_or_else(|| panic!("gvf-sum never reached the circle"));
    let norm = t(NORM).unwrap_or_else(|| panic!("gvf-normalized never reached the circle"));
    // A Lyapunov vehicle that never arrives is the slowest too.
    let lyap = t(LYAP).unwrap_or(f64::INFINITY);
    assert!(
        lyap > sum && lyap > norm,
        "Lyapunov is not the slowest: sum {sum}, normalized {norm}, lyapunov {lyap}"
    );
    assert!(
        (sum - norm).abs() < (lyap - sum).min(lyap - norm),
        "the GVF laws are not alike: sum {sum}, normalized {norm}, lyapunov {lyap}"
    );
}

#[test]
fn finding_2_gvf_sum_tracks_best_in_steady_state() {
    // maths §9.2, on steady_rms_error: gvf-sum smallest (asserted), then
    // gvf-normalized, Lyapunov the largest. The paper's Lyapunov field was
    // its mistyped Eq. 1; with the published form the second half "may not
    // hold — measure and say": printed, not asserted.
    let m = pulse();
    let e = |k| law(m, k).steady_rms_error.unwrap_or(f64::NAN);
    let (sum, norm, lyap) = (e(SUM), e(NORM), e(LYAP));
    println!(
        "finding 2, steady rms error: gvf-sum {sum:.4}, gvf-normalized {norm:.4}, lyapunov {lyap:.4}"
    );
    println!(
        "finding 2, the paper's order gvf-normalized < lyapunov: {}",
        if norm < lyap {
            "holds"
        } else {
            "does not hold"
        }
    );
    assert!(
        sum < norm && sum < lyap,
        "gvf-sum is not the smallest: sum {sum}, normalized {norm}, lyapunov {lyap}"
    );
}

#[test]
fn finding_3_gvf_sum_chatters_more_than_gvf_normalized() {
    // maths §9.3, on turn_rate_sign_flips_per_s over the whole run, both in
    // bang-bang (the preset's mode).
    let s = common::preset("seed-pulse");
    assert_eq!(
        s.vehicle.heading_mode,
        circumnav::sim::HeadingMode::BangBang
    );
    let m = pulse();
    let f = |k| law(m, k).turn_rate_sign_flips_per_s.unwrap_or(f64::NAN);
    let (sum, norm) = (f(SUM), f(NORM));
    println!("finding 3, sign flips (1/s): gvf-sum {sum:.2}, gvf-normalized {norm:.2}");
    assert!(
        sum > norm,
        "gvf-sum does not chatter more: sum {sum}, normalized {norm}"
    );
}

#[test]
fn finding_4_obstacles_divert_every_vehicle() {
    // maths §9.4: each obstacle's closest approach is at least twice what it
    // is with W = 0.
    let (with, without) = (obstacles(false), obstacles(true));
    for k in LawKind::SEED {
        let (a, b) = (&law(with, k).obstacles, &law(without, k).obstacles);
        assert_eq!(a.len(), 2);
        for (a, b) in a.iter().zip(b) {
            println!(
                "finding 4, {k}, obstacle {}: closest {:.2} with W = 50, {:.2} with W = 0 ({:.2}×)",
                a.index,
                a.min_distance.unwrap_or(f64::NAN),
                b.min_distance.unwrap_or(f64::NAN),
                a.min_distance.unwrap_or(f64::NAN) / b.min_distance.unwrap_or(f64::NAN)
            );
            assert!(
                a.min_distance.unwrap_or(f64::NAN) >= 2.0 * b.min_distance.unwrap_or(f64::NAN),
                "{k} obstacle {}: closest {} with W = 50, {} with W = 0",
                a.index,
                a.min_distance.unwrap_or(f64::NAN),
                b.min_distance.unwrap_or(f64::NAN)
            );
        }
    }
}

#[test]
fn seed_text_warns_that_the_orbit_is_not_flyable() {
    // maths §8: R_min ≈ 14.3 > r = 1, and the CLI and the app must say so
    // rather than quietly fly it.
    let s = common::preset("seed-text");
    let w = feasibility_warnings(&s);
    for w in &w {
        println!("seed-text warns: {}", w.message);
    }
    assert!(
        w.iter()
            .any(|w| w.code == circumnav::sim::WarningKind::OrbitBelowMinTurnRadius),
        "{w:?}"
    );
    let mut world = World::new(&s);
    world.run_to_end();
    assert_eq!(world.step_index(), 3000);
    for m in world.metrics() {
        println!(
            "seed-text, flown anyway: {} steady rms error {:.1}",
            m.law,
            m.steady_rms_error.unwrap_or(f64::NAN)
        );
    }
    assert!(feasibility_warnings(&common::preset("seed-pulse")).is_empty());
}

#[test]
fn the_measured_numbers() {
    // The README's tables, as markdown.
    let m = pulse();
    let row = |label: &str, f: &dyn Fn(&LawMetrics) -> String| {
        let cells: Vec<String> = [SUM, NORM, LYAP].iter().map(|&k| f(law(m, k))).collect();
        println!("| {label} | {} |", cells.join(" | "));
    };
    println!("\nseed-pulse:\n");
    println!("| metric | gvf-sum | gvf-normalized | lyapunov |");
    println!("|---|---|---|---|");
    row("first entry into ±ε (s)", &|x| secs(x.first_entry_time_s));
    row("convergence, settled for one orbit (s)", &|x| {
        secs(x.convergence_time_s)
    });
    row("steady rms error (t ≥ 200 s)", &|x| {
        format!("{:.4}", x.steady_rms_error.unwrap_or(f64::NAN))
    });
    row("steady max error", &|x| {
        format!("{:.3}", x.steady_max_error.unwrap_or(f64::NAN))
    });
    row("turn-rate sign flips (1/s)", &|x| {
        format!("{:.2}", x.turn_rate_sign_flips_per_s.unwrap_or(f64::NAN))
    });
    row("steady sign flips (1/s)", &|x| {
        format!(
            "{:.2}",
            x.steady_turn_rate_sign_flips_per_s.unwrap_or(f64::NAN)
        )
    });
    row("turn-rate total variation (rad/s²)", &|x| {
        format!(
            "{:.2}",
            x.turn_rate_total_variation_per_s.unwrap_or(f64::NAN)
        )
    });
    row("saturated fraction", &|x| {
        format!("{:.2}", x.saturated_fraction.unwrap_or(f64::NAN))
    });

    let (with, without) = (obstacles(false), obstacles(true));
    println!("\nseed-obstacles:\n");
    println!("| | gvf-sum | gvf-normalized | lyapunov |");
    println!("|---|---|---|---|");
    for (i, name) in ["(5, 10)", "(15, 5)"].iter().enumerate() {
        let cells = |f: &dyn Fn(&LawMetrics, &LawMetrics) -> String| -> String {
            [SUM, NORM, LYAP]
                .iter()
                .map(|&k| f(law(with, k), law(without, k)))
                .collect::<Vec<_>>()
                .join(" | ")
        };
        println!(
            "| obstacle {name}: closest approach, W = 50 / W = 0 | {} |",
            cells(&|a, b| format!(
                "{:.2} / {:.2}",
                a.obstacles[i].min_distance.unwrap_or(f64::NAN),
                b.obstacles[i].min_distance.unwrap_or(f64::NAN)
            ))
        );
        println!(
            "| obstacle {name}: time inside R with W = 50 (s) | {} |",
            cells(&|a, _| format!("{:.1}", a.obstacles[i].time_inside_s.unwrap_or(f64::NAN)))
        );
    }
    println!(
        "| steady rms error with W = 50 | {} |",
        [SUM, NORM, LYAP]
            .iter()
            .map(|&k| format!("{:.2}", law(with, k).steady_rms_error.unwrap_or(f64::NAN)))
            .collect::<Vec<_>>()
            .join(" | ")
    );
}
