//! How much faster `circumnav run` flies a formation scenario's laws side
//! by side than one after another: each law's formation (its N vehicles
//! hear each other every step, so they fly together) on a thread of its
//! own. A long formation scenario (default `formation-6-lossy` for
//! 20 000 s: 200 000 steps of three laws × six vehicles, with the lossy,
//! late radio) flown by the sequential `World::step` loop and by
//! `World::run_parallel`, alternately, in rounds.
//!
//! ```text
//! cargo run --release --example formation_speed -- [--rounds R] [--duration S] [--threads N] [--chunk VEHICLE_STEPS] [SCENARIO]
//! ```
//! Prints each round, then `sequential X s, parallel Y s, ratio Z` with the
//! medians over the rounds (the ratio is the median of the rounds' ratios)
//! and their min–max. Every round also checks that both flights end with
//! the same formation metrics and vehicles, to the bit. The target (issue
//! 19): ratio ≥ 1.6 on two idle cores.
//!
//! As `run_speed` does, each round also measures what the machine gives
//! two threads at that moment: a one-law flight alone, then two of them
//! at once on two threads. `capacity` is how many one-thread flights'
//! worth of work the pair got done in that time: 2.0 on two free cores,
//! less when other work runs. Three laws on two threads can reach at most
//! about the capacity: read the two side by side.

use std::sync::atomic::AtomicBool;
use std::time::Instant;

use anyhow::{Context as _, bail};
use circumnav::presets::load_scenario;
use circumnav::sim::World;

/// CPU seconds this process has used so far, all threads (Linux: from
/// `/proc/self/stat`, in USER_HZ = 100 ticks; `None` elsewhere).
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    let rest = stat.rsplit_once(')')?.1;
    let f: Vec<&str> = rest.split_whitespace().collect();
    let ticks = f.get(11)?.parse::<f64>().ok()? + f.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn median_spread(v: &[f64]) -> (f64, f64, f64) {
    let mut v = v.to_vec();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    let m = if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    };
    (m, v[0], v[n - 1])
}

/// Everything a formation flight measured, as text (Debug prints each f64
/// in its shortest round-trip form: equal text is equal bits).
fn fingerprint(w: &World) -> String {
    let laws = w.scenario().laws.len();
    let metrics: Vec<_> = (0..laws).map(|l| w.formation_metrics(l)).collect();
    let vehicles: Vec<_> = w.flights().iter().map(|f| f.vehicle).collect();
    format!("{metrics:?} {vehicles:?}")
}

fn main() -> anyhow::Result<()> {
    let mut rounds = 5usize;
    let mut duration_s = 20_000.0;
    let mut threads: Option<usize> = None;
    let mut chunk = circumnav::sim::PARALLEL_CHUNK;
    let mut scenario = "formation-6-lossy".to_owned();
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().with_context(|| format!("{a} needs a value"));
        match a.as_str() {
            "--rounds" => rounds = value()?.parse().context("--rounds")?,
            "--duration" => duration_s = value()?.parse().context("--duration")?,
            "--threads" => threads = Some(value()?.parse().context("--threads")?),
            "--chunk" => chunk = value()?.parse().context("--chunk")?,
            s if !s.starts_with('-') => scenario = s.to_owned(),
            _ => bail!(
                "unknown option {a} (--rounds R, --duration S, --threads N, --chunk VEHICLE_STEPS, SCENARIO)"
            ),
        }
    }
    if rounds == 0 || threads == Some(0) {
        bail!("--rounds and --threads must be at least 1");
    }
    let mut s = load_scenario(&scenario)?.scenario;
    s.duration_s = duration_s;
    s.validate("--duration")?;
    let laws = s.laws.len();
    let probe = World::new(&s);
    let per_law = probe.vehicles_per_law();
    if probe.formation_plan().is_none() {
        bail!("{scenario} has no formation (use run_speed for plain runs)");
    }
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    // As `circumnav run` does: a thread per law at most.
    let threads = threads.unwrap_or(cores).clamp(1, laws);
    println!(
        "{}: {} steps × {laws} laws × {per_law} vehicles; parallel on {threads} threads in chunks \
         of {chunk} vehicle-steps, {cores} cores available",
        s.name,
        s.steps()
    );

    let never = AtomicBool::new(false);
    let mut one = s.clone();
    one.laws.truncate(1);
    let fly_one = || {
        let mut w = World::new(&one);
        w.run_to_end();
        w.formation_metrics(0)
    };
    let (mut seq, mut par, mut ratio, mut capacity) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for round in 1..=rounds {
        let t0 = Instant::now();
        let mut a = World::new(&s);
        a.run_to_end();
        let ts = t0.elapsed().as_secs_f64();

        let (t0, c0) = (Instant::now(), cpu_seconds());
        let mut b = World::new(&s);
        b.run_parallel_chunked(threads, chunk, &never, &mut |_, _| {});
        let tp = t0.elapsed().as_secs_f64();
        let busy = c0.zip(cpu_seconds()).map_or(String::new(), |(a, b)| {
            format!(", {:.2} cores busy", (b - a) / tp)
        });

        let t0 = Instant::now();
        fly_one();
        let alone = t0.elapsed().as_secs_f64();
        let t0 = Instant::now();
        std::thread::scope(|sc| {
            let other = sc.spawn(fly_one);
            fly_one();
            other.join().is_ok()
        });
        let pair = t0.elapsed().as_secs_f64();
        let cap = 2.0 * alone / pair;

        if fingerprint(&a) != fingerprint(&b) {
            bail!("round {round}: the parallel flight's numbers differ from the sequential one's");
        }
        println!(
            "round {round}: sequential {ts:.3} s, parallel {tp:.3} s{busy}, ratio {:.2}; \
             capacity {cap:.2}",
            ts / tp
        );
        seq.push(ts);
        par.push(tp);
        ratio.push(ts / tp);
        capacity.push(cap);
    }
    let (sm, s0, s1) = median_spread(&seq);
    let (pm, p0, p1) = median_spread(&par);
    let (rm, r0, r1) = median_spread(&ratio);
    let (cm, c0, c1) = median_spread(&capacity);
    println!(
        "sequential {sm:.3} s, parallel {pm:.3} s, ratio {rm:.2} \
         (medians of {rounds} rounds; sequential {s0:.3}–{s1:.3} s, parallel {p0:.3}–{p1:.3} s, \
         ratio {r0:.2}–{r1:.2}; target ≥ 1.6 on two idle cores); two-thread capacity {cm:.2} \
         ({c0:.2}–{c1:.2})"
    );
    Ok(())
}
