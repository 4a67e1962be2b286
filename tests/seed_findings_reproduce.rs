//! The paper's §VIII findings (maths §9), asserted on the real simulation's
//! metrics. Finding 2 does not hold as printed with the published Lyapunov
//! field; the test pins down what circumnav measures (see the README).

mod common;

use circumnav::field::LawKind;
use circumnav::sim::{LawMetrics, World};

fn run(name: &str, f: impl FnOnce(&mut circumnav::sim::Scenario)) -> Vec<LawMetrics> {
    let mut s = common::preset(name);
    f(&mut s);
    let mut w = World::new(&s);
    w.run_to_end();
    w.metrics()
}

fn law(m: &[LawMetrics], k: LawKind) -> &LawMetrics {
    m.iter()
        .find(|x| x.law == k.name())
        .unwrap_or_else(|| panic!("no {k}"))
}

#[test]
fn finding_1_gvf_laws_reach_the_circle_alike_and_lyapunov_is_slowest() {
    let m = run("seed-pulse", |_| {});
    let t = |k| law(&m, k).first_entry_time_s.unwrap_or(f64::INFINITY);
    let (sum, norm, lyap) = (
        t(LawKind::GvfSum),
        t(LawKind::GvfNormalized),
        t(LawKind::Lyapunov),
    );
    assert!(
        lyap > sum && lyap > norm,
        "first entry: sum {sum}, normalized {norm}, lyapunov {lyap}"
    );
    // "Similar": within 25 % of each other, while Lyapunov takes over twice as long.
    assert!(
        (sum - norm).abs() <= 0.25 * sum.max(norm),
        "sum {sum} vs normalized {norm}"
    );
    assert!(lyap > 2.0 * sum.max(norm), "lyapunov {lyap}");
}

#[test]
fn finding_2_gvf_sum_tracks_best_in_steady_state() {
    let m = run("seed-pulse", |_| {});
    let e = |k| law(&m, k).steady_rms_error.unwrap_or(f64::INFINITY);
    let (sum, norm, lyap) = (
        e(LawKind::GvfSum),
        e(LawKind::GvfNormalized),
        e(LawKind::Lyapunov),
    );
    assert!(
        sum < norm && sum < lyap,
        "steady rms: sum {sum}, normalized {norm}, lyapunov {lyap}"
    );
    // The paper puts Lyapunov last; with the published (corrected) field it
    // tracks slightly better than gvf-normalized. Pinned so a change shows.
    assert!(
        lyap < norm,
        "steady rms: normalized {norm}, lyapunov {lyap}"
    );
}

#[test]
fn finding_3_gvf_sum_chatters_more_than_gvf_normalized() {
    let m = run("seed-pulse", |_| {});
    let f = |k| law(&m, k).turn_rate_sign_flips_per_s.unwrap_or(0.0);
    let (sum, norm) = (f(LawKind::GvfSum), f(LawKind::GvfNormalized));
    assert!(sum > norm, "sign flips per s: sum {sum}, normalized {norm}");
}

#[test]
fn finding_4_obstacles_divert_every_vehicle() {
    let with = run("seed-obstacles", |_| {});
    let without = run("seed-obstacles", |s| {
        s.obstacles.iter_mut().for_each(|o| o.weight = 0.0)
    });
    for k in LawKind::ALL {
        for (a, b) in law(&with, k)
            .obstacles
            .iter()
            .zip(&law(&without, k).obstacles)
        {
            assert!(
                a.min_distance.unwrap_or(0.0) >= 2.0 * b.min_distance.unwrap_or(f64::INFINITY),
                "{k} obstacle {}: closest {:?} with W = 50, {:?} with W = 0",
                a.index,
                a.min_distance,
                b.min_distance
            );
        }
    }
}

#[test]
fn seed_text_warns_that_the_orbit_is_not_flyable() {
    use circumnav::sim::{WarningKind, feasibility_warnings};
    let s = common::preset("seed-text");
    let w = feasibility_warnings(&s);
    assert!(
        w.iter()
            .any(|w| w.code == WarningKind::OrbitBelowMinTurnRadius),
        "{w:?}"
    );
    let mut world = World::new(&s);
    world.run_to_end();
    assert_eq!(world.step_index(), 3000);
    assert!(feasibility_warnings(&common::preset("seed-pulse")).is_empty());
}
