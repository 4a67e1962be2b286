//! A formation's vehicles hear each other every step, so one law's
//! formation flies on one thread; the laws are independent, so each law's
//! formation flies on a thread of its own. `run_parallel` with any thread
//! count and chunk size gives the numbers of the step loop, bit for bit:
//! the vehicles, every sample, the formation rows (phases, corrections,
//! radii, speeds, edge errors) and the formation metrics, with the lossy
//! radio, with the speed method on an ellipse, and with a noisy, delayed
//! target estimate (drawn once per step for every vehicle); an interrupt
//! stops every vehicle of every law at the same step, equal to that many
//! sequential steps.

use crate::common;

use std::sync::atomic::{AtomicBool, Ordering};

use circumnav::sim::{EstimateConfig, RunEnd, Scenario, World};

fn scenarios() -> Vec<Scenario> {
    let lossy = common::preset("formation-6-lossy");
    let mut estimated = lossy.clone();
    estimated.name = "formation-6-lossy-estimated".to_owned();
    estimated.duration_s = 200.0;
    estimated.estimate = Some(EstimateConfig {
        position_noise: 0.3,
        velocity_noise: 0.05,
        delay_s: 0.5,
        seed: 7,
    });
    let speed = common::formation::parse(
        r#"dt_s = 0.1
duration_s = 300.0
laws = ["gvf-sum", "gvf-normalized"]
[guidance]
g = 1.0
h = 1.0
l = 1.0
plane_offset = 1.0
orbit = "ccw"
[path]
shape = "ellipse"
a = 6.0
b = 4.0
[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.05352282957881
start = [-10.0, 0.0]
heading_deg = 0.0
[target]
start = [0.0, 0.0]
[[target.legs]]
heading_deg = 0.0
speed = 0.0
duration_s = 1.0
[formation]
vehicles = 4
graph = "all"
method = "speed"
[formation.radio]
loss = 0.2
delay_s = 0.3
seed = 5
"#,
    );
    vec![lossy, estimated, speed]
}

/// Every number of the two worlds agrees to the bit (Debug prints every
/// f64 in its shortest round-trip form: equal text is equal bits,
/// including −0).
#[track_caller]
fn assert_same(a: &World, b: &World, what: &str) {
    assert_eq!(a.step_index(), b.step_index(), "{what}: step");
    let laws = a.scenario().laws.len();
    for l in 0..laws {
        let (ma, mb) = (a.formation_metrics(l), b.formation_metrics(l));
        assert!(ma.is_some(), "{what}: law {l} has no formation");
        assert_eq!(format!("{ma:?}"), format!("{mb:?}"), "{what}: law {l}");
        let (ra, rb) = (a.formation_series(l), b.formation_series(l));
        assert_eq!(ra.len(), rb.len(), "{what}: law {l}: rows");
        for (k, (x, y)) in ra.iter().zip(&rb).enumerate() {
            assert_eq!(
                format!("{:?} {:?}", x.vehicles, x.edges),
                format!("{:?} {:?}", y.vehicles, y.edges),
                "{what}: law {l}: row {k}"
            );
        }
    }
    assert_eq!(a.flights().len(), b.flights().len(), "{what}: flights");
    for (fa, fb) in a.flights().iter().zip(b.flights()) {
        assert_eq!(
            format!("{:?}", fa.vehicle),
            format!("{:?}", fb.vehicle),
            "{what}: {:?}",
            fa.id
        );
        assert_eq!(fa.series().len(), fb.series().len(), "{what}: series");
        for (x, y) in fa.series().iter().zip(fb.series()) {
            assert_eq!(format!("{x:?}"), format!("{y:?}"), "{what}: {:?}", fa.id);
        }
    }
}

#[test]
fn any_thread_count_gives_the_step_loops_numbers() {
    for s in scenarios() {
        let mut stepped = World::new(&s);
        stepped.record_series();
        stepped.run_to_end();
        for (threads, chunk) in [(1, 1000), (2, 77), (3, 6 * 500), (4, 1 << 15)] {
            let mut w = World::new(&s);
            w.record_series();
            let never = AtomicBool::new(false);
            let end = w.run_parallel_chunked(threads, chunk, &never, &mut |_, _| {});
            assert_eq!(end, RunEnd::Finished);
            assert_same(
                &w,
                &stepped,
                &format!("{}: {threads} threads, chunks of {chunk}", s.name),
            );
        }
    }
}

#[test]
fn an_interrupt_stops_every_law_at_the_same_step() {
    let s = common::preset("formation-6-lossy");
    let mut w = World::new(&s);
    w.record_series();
    let flag = AtomicBool::new(false);
    let mut calls = 0;
    // Small chunks; the flag is raised from the progress callback.
    let end = w.run_parallel_chunked(2, 6 * 100, &flag, &mut |_, _| {
        calls += 1;
        if calls == 3 {
            flag.store(true, Ordering::Relaxed);
        }
    });
    assert_eq!(end, RunEnd::Interrupted);
    let k = w.step_index();
    assert!(k > 0 && k < w.total_steps(), "stopped at {k}");
    let mut stepped = World::new(&s);
    stepped.record_series();
    for _ in 0..k {
        stepped.step();
    }
    assert_same(&w, &stepped, "interrupted");
    // And it flies on from there to the same end.
    let never = AtomicBool::new(false);
    w.run_parallel_chunked(2, 6 * 100, &never, &mut |_, _| {});
    stepped.run_to_end();
    assert_same(&w, &stepped, "continued");
}
