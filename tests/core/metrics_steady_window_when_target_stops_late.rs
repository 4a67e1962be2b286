//! The steady window starts at the first step at or after the target
//! stops, else at the last quarter (README, metrics) — also when the stop
//! lies so far beyond the run that `ts / dt` passes the `u64` range, which
//! once sent the search into an endless loop (found by the CLI fuzz test:
//! a leg of 9.2e18 s). A watchdog turns such a hang into a failure.

use std::sync::mpsc;
use std::time::Duration;

use circumnav::sim::World;
use circumnav::sim::metrics::MetricsSetup;

/// The first `k` in `1..=n` with `k·dt ≥ ts`, else the last quarter's
/// first index: the definition, by brute force.
fn by_definition(n: u64, dt: f64, ts: f64) -> u64 {
    (1..=n)
        .find(|&k| k as f64 * dt >= ts)
        .unwrap_or(n - n / 4 + 1)
}

/// Runs `f` on another thread; fails if it has not answered in 20 s.
fn within_20_s<T: Send + 'static>(what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    rx.recv_timeout(Duration::from_secs(20))
        .unwrap_or_else(|_| panic!("{what}: no answer after 20 s (an endless loop)"))
}

#[test]
fn stops_inside_the_run_as_defined() {
    for (n, dt) in [(3000_u64, 0.1), (10, 1e-9), (1, 0.5), (400, 0.3)] {
        for ts in [
            0.0,
            1e-12,
            dt,
            0.3,
            1.0,
            50.0,
            100.0,
            n as f64 * dt,
            n as f64 * dt * 0.999,
        ] {
            assert_eq!(
                MetricsSetup::steady_start(n, dt, Some(ts)),
                by_definition(n, dt, ts),
                "n {n}, dt {dt}, stop {ts}"
            );
        }
        assert_eq!(MetricsSetup::steady_start(n, dt, None), n - n / 4 + 1);
    }
}

#[test]
fn stops_far_beyond_the_run_answer_the_last_quarter() {
    for (n, dt, ts) in [
        (10_u64, 1e-9, 2e10),
        (10, 1e-9, 1e12),
        (3000, 0.1, 9.2e18),
        (3000, 0.1, 1e308),
        (100, 0.1, 10.000001),
    ] {
        let k = within_20_s("steady_start", move || {
            MetricsSetup::steady_start(n, dt, Some(ts))
        });
        assert_eq!(k, n - n / 4 + 1, "n {n}, dt {dt}, stop {ts}");
    }
}

#[test]
fn a_world_whose_target_stops_after_1e10_s_flies() {
    // Twenty legs of 1e9 s (each within the file's bounds) and 10 steps of
    // 1e-9 s: the stop is 2e19 steps away.
    let mut toml = String::from(
        "dt_s = 1e-9\nduration_s = 1e-8\n[guidance]\nstandoff_radius = 4.0\n\
         [vehicle]\nspeed = 1.0\nturn_rate_max_deg_s = 20.0\nstart = [-10.0, 0.0]\n\
         [target]\nafter_last_leg = \"stop\"\n",
    );
    for _ in 0..20 {
        toml.push_str("[[target.legs]]\nspeed = 0.1\nduration_s = 1e9\n");
    }
    let s = circumnav::sim::Scenario::from_toml_str(&toml, "late-stop.toml", "late-stop")
        .expect("a valid scenario");
    let metrics = within_20_s("World::new and run", move || {
        let mut w = World::new(&s);
        w.run_to_end();
        w.metrics()
    });
    for m in metrics {
        assert_eq!(m.samples, 10, "{}", m.law);
        // The last quarter of 10 steps starts at k = 10 − 2 + 1 = 9.
        assert!(
            (m.steady_window_start_s.unwrap_or(f64::NAN) - 9e-9).abs() < 1e-20,
            "{}: steady window from {} s",
            m.law,
            m.steady_window_start_s.unwrap_or(f64::NAN)
        );
    }
}
