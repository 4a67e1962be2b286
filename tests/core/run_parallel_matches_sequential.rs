//! `World::run_parallel` (what `circumnav run` flies) gives the numbers of
//! the sequential `World::step` loop bit for bit, on 1, 2 and 3 threads:
//! seed-pulse, seed-obstacles and a scenario with a noisy, delayed target
//! estimate (whose generator is drawn once per step for all vehicles), in
//! many chunks and in one; an interrupt stops every vehicle at the same
//! step, equal to that many sequential steps; and the binary's
//! JSON and CSV with `--threads 1` and `--threads 2` are byte-identical to
//! the report of the sequential flight.

use crate::common;

use std::sync::atomic::{AtomicBool, Ordering};

use circumnav::report::{RunReport, write_csv};
use circumnav::sim::{EstimateConfig, PARALLEL_CHUNK, RunEnd, Scenario, World};

/// 2000 s at dt 0.1: 20 000 steps.
const DURATION_S: f64 = 2000.0;
/// Chunks of 4096 steps: five per vehicle, the last one short.
const CHUNK: u64 = 4096;

fn scenarios() -> Vec<Scenario> {
    let mut out = Vec::new();
    for name in ["seed-pulse", "seed-obstacles"] {
        let mut s = common::preset(name);
        s.duration_s = DURATION_S;
        out.push(s);
    }
    let mut s = common::preset("seed-pulse");
    s.name = "seed-pulse-estimated".to_owned();
    s.duration_s = DURATION_S;
    s.estimate = Some(EstimateConfig {
        position_noise: 0.3,
        velocity_noise: 0.05,
        delay_s: 0.5,
        seed: 7,
    });
    out.push(s);
    out
}

fn sequential(s: &Scenario, steps: u64) -> World {
    let mut w = World::new(s);
    w.record_series();
    for _ in 0..steps {
        w.step();
    }
    w
}

/// Every number of the two worlds agrees to the bit.
#[track_caller]
fn assert_same(a: &World, b: &World, what: &str) {
    assert_eq!(a.step_index(), b.step_index(), "{what}: step");
    assert_eq!(
        a.target().position.x.to_bits(),
        b.target().position.x.to_bits(),
        "{what}: target"
    );
    assert_eq!(
        format!("{:?}", a.metrics()),
        format!("{:?}", b.metrics()),
        "{what}: metrics"
    );
    for (fa, fb) in a.flights().iter().zip(b.flights()) {
        assert_eq!(fa.series().len(), fb.series().len(), "{what}: series");
        for (x, y) in fa.series().iter().zip(fb.series()) {
            // Debug prints every f64 in its shortest round-trip form: equal
            // text is equal bits (including −0).
            assert_eq!(format!("{x:?}"), format!("{y:?}"), "{what}: {}", fa.name());
        }
    }
}

#[test]
fn parallel_flight_equals_the_step_loop_on_any_thread_count() {
    for s in scenarios() {
        let n = s.steps();
        let seq = sequential(&s, n);
        for threads in [1, 2, 3] {
            let mut w = World::new(&s);
            w.record_series();
            let mut reported = Vec::new();
            let end =
                w.run_parallel_chunked(threads, CHUNK, &AtomicBool::new(false), &mut |k, t| {
                    reported.push((k, t));
                });
            assert_eq!(end, RunEnd::Finished);
            assert_same(&seq, &w, &format!("{} on {threads} threads", s.name));
            // Progress: the steps every vehicle has done, never going back,
            // up to the end, at t_k = k·dt.
            let ks: Vec<u64> = reported.iter().map(|r| r.0).collect();
            if threads == 1 {
                assert_eq!(ks, [4096, 8192, 12288, 16384, 20000], "{}", s.name);
            }
            assert!(ks.windows(2).all(|p| p[0] <= p[1]), "{ks:?}");
            assert_eq!(ks.last(), Some(&n), "{ks:?}");
            for (k, t) in reported {
                assert_eq!(t, k as f64 * s.dt_s);
            }
        }
        // The default chunk holds the whole flight.
        assert!(n < PARALLEL_CHUNK);
        for threads in [1, 2] {
            let mut w = World::new(&s);
            w.record_series();
            let end = w.run_parallel(threads, &AtomicBool::new(false), &mut |_, _| {});
            assert_eq!(end, RunEnd::Finished);
            assert_same(
                &seq,
                &w,
                &format!("{} in one chunk, {threads} threads", s.name),
            );
        }
    }
}

#[test]
fn the_estimate_changes_the_flight() {
    // Otherwise the estimated scenario above would prove nothing about the
    // estimator's draws.
    let all = scenarios();
    let (truth, estimated) = (&all[0], &all[2]);
    let a = sequential(truth, 100);
    let b = sequential(estimated, 100);
    assert_ne!(format!("{:?}", a.metrics()), format!("{:?}", b.metrics()));
}

#[test]
fn an_interrupt_stops_every_vehicle_at_the_same_step() {
    for mut s in scenarios() {
        // Long enough that no vehicle can fly to the end before the flag
        // set after the first chunk is seen: 2000 s (3–6 ms a vehicle) let
        // a helper thread finish while the reporting thread waited for a
        // core under CI's load, and the run then ended `Finished`. Now a
        // vehicle's whole flight takes hundreds of milliseconds; the
        // interrupt lands after a few thousand steps.
        s.duration_s = 200_000.0;
        for threads in [1, 2, 3] {
            let mut w = World::new(&s);
            w.record_series();
            let stop = AtomicBool::new(false);
            // Ctrl-C once the vehicles are past the first chunk; with one
            // thread it is seen at the end of the second.
            let end = w.run_parallel_chunked(threads, 1000, &stop, &mut |k, _| {
                if k > 1000 {
                    stop.store(true, Ordering::SeqCst);
                }
            });
            let k = w.step_index();
            let what = format!("{} interrupted on {threads} threads at {k}", s.name);
            assert_eq!(end, RunEnd::Interrupted, "{what}");
            assert!(k > 1000 && k < s.steps(), "{what}");
            if threads == 1 {
                assert_eq!(k, 2000, "{what}");
            }
            for f in w.flights() {
                assert_eq!(f.series().len() as u64, k, "{what}: {} at k", f.name());
            }
            assert_same(&sequential(&s, k), &w, &what);
        }
    }
    // Set before the start: nothing is flown.
    let s = &scenarios()[0];
    for threads in [1, 2] {
        let mut w = World::new(s);
        let end = w.run_parallel(threads, &AtomicBool::new(true), &mut |_, _| {});
        assert_eq!((end, w.step_index()), (RunEnd::Interrupted, 0));
    }
}

#[test]
fn the_binary_writes_the_sequential_json_and_csv_on_1_and_2_threads() {
    let dir = std::env::temp_dir().join(format!("circumnav-par-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("{e}"));
    for s in scenarios() {
        let file = dir.join(format!("{}.toml", s.name));
        std::fs::write(&file, s.to_toml_string()).unwrap_or_else(|e| panic!("{e}"));
        let seq = sequential(&s, s.steps());
        let report = RunReport::new(&seq);
        let want_json = format!("{}\n", report.to_json());
        let mut want_csv = Vec::new();
        write_csv(&seq, &report.provenance, &mut want_csv).unwrap_or_else(|e| panic!("{e}"));
        for threads in ["1", "2"] {
            let csv = dir.join(format!("{}-{threads}.csv", s.name));
            let out = std::process::Command::new(env!("CARGO_BIN_EXE_circumnav"))
                .arg("run")
                .arg(&file)
                .args(["--json", "--threads", threads, "--csv"])
                .arg(&csv)
                .output()
                .unwrap_or_else(|e| panic!("{e}"));
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(out.status.success(), "{}: {err}", s.name);
            assert!(
                err.contains(&format!("on {threads} thread")),
                "says how it flies: {err}"
            );
            assert!(
                String::from_utf8_lossy(&out.stdout) == want_json,
                "{} on {threads} threads: the JSON differs from the sequential flight's",
                s.name
            );
            let got = std::fs::read(&csv).unwrap_or_else(|e| panic!("{e}"));
            assert!(
                got == want_csv,
                "{} on {threads} threads: the CSV differs from the sequential flight's",
                s.name
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
