//! The paper's dilemma measured (issue 21, item 5): for each heading mode
//! (bang-bang, bang-bang with a deadband, rate-limited), the fronts of
//! steady rms error against steady turn-rate sign flips on `seed-pulse`
//! found by `circumnav tune`'s swarm, on the same budget each, for
//! - gvf-sum and gvf-normalized tuned over G, H, L (the paper's two laws),
//! - the same two with G and H scheduled over two knots (each knot's value
//!   and the second knot's distance tuned, L constant and tuned),
//! - gvf-blend tuned over G, H, L, `blend_in` and `blend_out`,
//!
//! with the deadband mode's `heading_deadband_deg` tuned beside (0 to 10°),
//! and Lyapunov's two modes as points. Each front's hypervolume (the area
//! it dominates inside a box, as a share of the box: 1.5 times the larger
//! steady rms and sign-flip rate of the paper's two laws at the scenario's
//! own gains in bang-bang) ranks them; each mode's best front is then tuned
//! again on `seed-obstacles` and `ellipse-convoy` against the paper's two
//! laws there.
//!
//! ```text
//! cargo run --release --example dilemma_fronts -- [--evaluations N] [--png FILE]
//! ```
//! (`scripts/dilemma_fronts.sh` runs it and writes `docs/figures/dilemma_fronts.png`.)

use anyhow::{Context as _, bail};
use circumnav::choice::Choice as _;
use circumnav::field::LawKind;
use circumnav::field::LyapunovMode;
use circumnav::field::schedule::Schedule;
use circumnav::sim::vehicle::HeadingMode;
use circumnav::sim::{Scenario, World};
use circumnav::tune::{Goal, Tune, TuneParam};

const A: &str = "steady_rms_error";
const B: &str = "steady_turn_rate_sign_flips_per_s";

/// A heading mode's fronts (one per configuration) and Lyapunov's points.
type ModeFronts = (
    HeadingMode,
    Vec<Vec<[f64; 2]>>,
    Vec<(LyapunovMode, [f64; 2])>,
);

/// One tuned configuration.
struct Config {
    name: &'static str,
    law: LawKind,
    scheduled: bool,
}

const CONFIGS: [Config; 5] = [
    Config {
        name: "gvf-sum",
        law: LawKind::GvfSum,
        scheduled: false,
    },
    Config {
        name: "gvf-normalized",
        law: LawKind::GvfNormalized,
        scheduled: false,
    },
    Config {
        name: "gvf-sum scheduled",
        law: LawKind::GvfSum,
        scheduled: true,
    },
    Config {
        name: "gvf-normalized scheduled",
        law: LawKind::GvfNormalized,
        scheduled: true,
    },
    Config {
        name: "gvf-blend",
        law: LawKind::GvfBlend,
        scheduled: false,
    },
];

const MODES: [HeadingMode; 3] = [
    HeadingMode::BangBang,
    HeadingMode::BangBangDeadband,
    HeadingMode::RateLimited,
];

fn params(c: &Config, mode: HeadingMode) -> Vec<&'static str> {
    let mut p = if c.scheduled {
        vec![
            "guidance.g_schedule[0][1]=0:10",
            "guidance.g_schedule[1][0]=0.05:5",
            "guidance.g_schedule[1][1]=0:10",
            "guidance.h_schedule[0][1]=0:10",
            "guidance.h_schedule[1][0]=0.05:5",
            "guidance.h_schedule[1][1]=0:10",
            "guidance.l",
        ]
    } else {
        vec!["guidance.g", "guidance.h", "guidance.l"]
    };
    if c.law == LawKind::GvfBlend {
        p.extend(["guidance.blend_in", "guidance.blend_out"]);
    }
    if mode == HeadingMode::BangBangDeadband {
        p.push("vehicle.heading_deadband_deg=0:10");
    }
    p
}

/// The front (sorted by rms) of `c` tuned on `base` in `mode`.
fn front(
    base: &Scenario,
    c: &Config,
    mode: HeadingMode,
    evals: usize,
) -> anyhow::Result<Vec<[f64; 2]>> {
    let mut s = base.clone();
    s.vehicle.heading_mode = mode;
    if c.scheduled {
        let two = Schedule::new(&[[0.0, 1.0], [1.0, 1.0]]).context("knots")?;
        s.guidance.g_schedule = two;
        s.guidance.h_schedule = two;
    }
    let params = params(c, mode)
        .iter()
        .map(|p| TuneParam::parse(p))
        .collect::<Result<Vec<_>, _>>()?;
    let t = Tune::new(&s, c.law, params, Goal::pareto(A, B)?, evals, 30, 1)?;
    let out = t.run(None, None);
    let mut f: Vec<[f64; 2]> = out.front().iter().filter_map(|e| e.pair).collect();
    f.sort_by(|p, q| p[0].total_cmp(&q[0]));
    Ok(f)
}

/// The share of the box `[0, r[0]] × [0, r[1]]` that `front` dominates.
fn hypervolume(front: &[[f64; 2]], r: [f64; 2]) -> f64 {
    let mut area = 0.0;
    let mut y_prev = r[1];
    for p in front {
        if p[0] >= r[0] {
            break;
        }
        if p[1] < y_prev {
            area += (r[0] - p[0]) * (y_prev - p[1]);
            y_prev = p[1];
        }
    }
    area / (r[0] * r[1])
}

/// Whether some point of `by` dominates `p`.
fn dominated(p: [f64; 2], by: &[[f64; 2]]) -> bool {
    by.iter()
        .any(|q| q[0] <= p[0] && q[1] <= p[1] && (q[0] < p[0] || q[1] < p[1]))
}

/// The points of `f` no point of `paper` dominates, inside the box.
fn beyond(f: &[[f64; 2]], paper: &[[f64; 2]], r: [f64; 2]) -> Vec<[f64; 2]> {
    f.iter()
        .copied()
        .filter(|&p| p[0] < r[0] && p[1] < r[1] && !dominated(p, paper))
        .filter(|&p| !paper.contains(&p))
        .collect()
}

fn show(points: &[[f64; 2]], r: [f64; 2]) -> String {
    let inside: Vec<String> = points
        .iter()
        .filter(|p| p[0] < r[0] && p[1] < r[1])
        .map(|p| format!("({:.4}, {:.3})", p[0], p[1]))
        .collect();
    if inside.is_empty() {
        "none in the box".to_owned()
    } else {
        inside.join(" ")
    }
}

/// The hypervolume's box for `base`: 1.5 times the larger steady rms error
/// and the larger steady sign-flip rate of the paper's two laws at the
/// scenario's own gains in the seed's bang-bang mode.
fn reference(base: &Scenario) -> [f64; 2] {
    let mut s = base.clone();
    s.vehicle.heading_mode = HeadingMode::BangBang;
    s.laws = vec![LawKind::GvfSum, LawKind::GvfNormalized];
    let mut w = World::new(&s);
    w.run_to_end();
    let mut r = [0.0f64; 2];
    for m in w.metrics() {
        r[0] = r[0].max(m.steady_rms_error.unwrap_or(0.0));
        r[1] = r[1].max(m.steady_turn_rate_sign_flips_per_s.unwrap_or(0.0));
    }
    [1.5 * r[0], 1.5 * r[1]]
}

fn lyapunov(base: &Scenario, mode: HeadingMode, lm: LyapunovMode) -> Option<[f64; 2]> {
    let mut s = base.clone();
    s.vehicle.heading_mode = mode;
    s.guidance.lyapunov_mode = lm;
    s.laws = vec![LawKind::Lyapunov];
    let mut w = World::new(&s);
    w.run_to_end();
    let m = &w.metrics()[0];
    m.steady_rms_error
        .zip(m.steady_turn_rate_sign_flips_per_s)
        .map(|(a, b)| [a, b])
}

fn main() -> anyhow::Result<()> {
    let mut evals = 600usize;
    let mut png: Option<std::path::PathBuf> = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--evaluations" => evals = args.next().context("--evaluations N")?.parse()?,
            "--png" => png = Some(args.next().context("--png FILE")?.into()),
            other => bail!("unknown argument {other:?}"),
        }
    }
    let started = std::time::Instant::now();
    let pulse = circumnav::presets::load_scenario("seed-pulse")?.scenario;
    let r = reference(&pulse);
    println!(
        "seed-pulse, {evals} flights per front (30 particles, seed 1); hypervolume: the share of the box rms ≤ {:.4}, flips ≤ {:.3}/s dominated (1.5 × the paper's laws at the scenario's gains, bang-bang)",
        r[0], r[1]
    );
    let mut all: Vec<ModeFronts> = Vec::new();
    let mut winners = Vec::new();
    for mode in MODES {
        println!("\n== heading mode {}", mode.name());
        let mut fronts = Vec::new();
        let mut best: Option<(f64, usize)> = None;
        for (i, c) in CONFIGS.iter().enumerate() {
            let f = front(&pulse, c, mode, evals)?;
            let hv = hypervolume(&f, r);
            println!("{:26} hypervolume {hv:.4}  front: {}", c.name, show(&f, r));
            if best.is_none_or(|(b, _)| hv > b) {
                best = Some((hv, i));
            }
            fronts.push(f);
        }
        let paper: Vec<[f64; 2]> = fronts[0].iter().chain(&fronts[1]).copied().collect();
        for (c, f) in CONFIGS.iter().zip(&fronts).skip(2) {
            println!(
                "{:26} beyond both paper laws' tuned fronts: {}",
                c.name,
                show(&beyond(f, &paper, r), r)
            );
        }
        let mut lyap = Vec::new();
        for lm in [LyapunovMode::Add, LyapunovMode::Exact] {
            if let Some(p) = lyapunov(&pulse, mode, lm) {
                println!(
                    "lyapunov ({:5}) point ({:.4}, {:.3})",
                    lm.name(),
                    p[0],
                    p[1]
                );
                lyap.push((lm, p));
            }
        }
        let (hv, win) = best.context("no front")?;
        println!(
            "largest hypervolume in {}: {} ({hv:.4})",
            mode.name(),
            CONFIGS[win].name
        );
        winners.push((mode, win));
        all.push((mode, fronts, lyap));
    }
    for name in ["seed-obstacles", "ellipse-convoy"] {
        let base = circumnav::presets::load_scenario(name)?.scenario;
        let r = reference(&base);
        for &(mode, win) in &winners {
            println!(
                "\n== confirmation on {name}, heading mode {} (box rms ≤ {:.4}, flips ≤ {:.3}/s)",
                mode.name(),
                r[0],
                r[1]
            );
            let mut fronts = Vec::new();
            for i in [0, 1, win] {
                let c = &CONFIGS[i];
                if i == win && win < 2 {
                    break;
                }
                let f = front(&base, c, mode, evals)?;
                println!(
                    "{:26} hypervolume {:.4}  front: {}",
                    c.name,
                    hypervolume(&f, r),
                    show(&f, r)
                );
                fronts.push(f);
            }
            if win > 1 {
                let paper: Vec<[f64; 2]> = fronts[0].iter().chain(&fronts[1]).copied().collect();
                println!(
                    "{:26} beyond both paper laws' tuned fronts: {}",
                    CONFIGS[win].name,
                    show(&beyond(&fronts[2], &paper, r), r)
                );
            }
        }
    }
    println!("\n({:.1} s in all)", started.elapsed().as_secs_f64());
    #[cfg(feature = "app")]
    if let Some(path) = png {
        draw(&all, r, &path)?;
        println!("wrote {}", path.display());
    }
    #[cfg(not(feature = "app"))]
    if png.is_some() {
        bail!("--png needs the feature `app`");
    }
    Ok(())
}

#[cfg(feature = "app")]
fn draw(all: &[ModeFronts], r: [f64; 2], path: &std::path::Path) -> anyhow::Result<()> {
    use circumnav::picture::palette;
    use circumnav::tune::plot::{Series, fronts, staircase};
    let clip = |f: &[[f64; 2]]| -> Vec<[f64; 2]> {
        f.iter()
            .copied()
            .filter(|p| p[0] < r[0] && p[1] < r[1])
            .collect()
    };
    let mut panels = Vec::new();
    for (mode, fs, lyap) in all {
        let mut series = Vec::new();
        for (c, f) in CONFIGS.iter().zip(fs) {
            let color = palette::law_color(c.law);
            let f = clip(f);
            series.push(Series {
                label: c.name.to_owned(),
                color,
                points: staircase(&f),
                line: true,
                width_px: if c.scheduled { 1.2 } else { 2.5 },
                dot_px: 0.0,
            });
            series.push(Series {
                label: String::new(),
                color,
                points: f,
                line: false,
                width_px: 0.0,
                dot_px: if c.scheduled { 6.0 } else { 3.5 },
            });
        }
        for (lm, p) in lyap {
            series.push(Series {
                label: format!("lyapunov {}", lm.name()),
                color: palette::law_color(LawKind::Lyapunov),
                points: clip(&[*p]),
                line: false,
                width_px: 0.0,
                dot_px: if *lm == LyapunovMode::Add { 8.0 } else { 5.0 },
            });
        }
        // The box's corners, so every panel shows the same box.
        series.push(Series {
            label: String::new(),
            color: palette::GRID,
            points: vec![[0.0, 0.0], r],
            line: false,
            width_px: 0.0,
            dot_px: 0.1,
        });
        panels.push(fronts(
            &format!(
                "seed-pulse, {}: tuned fronts (thin: scheduled)",
                mode.name()
            ),
            [A, B],
            &series,
        )?);
    }
    let (w, h) = (panels[0].width(), panels[0].height());
    let mut out = image::RgbaImage::from_pixel(w, h * panels.len() as u32, image::Rgba([255; 4]));
    for (i, p) in panels.iter().enumerate() {
        image::imageops::overlay(&mut out, p, 0, i64::from(h * i as u32));
    }
    circumnav::picture::png::save_png(&out, path)?;
    Ok(())
}
