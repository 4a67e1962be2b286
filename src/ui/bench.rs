//! The frame benchmark (`circumnav --bench-frames N [--bench-rss S]`): the
//! real app in its real window, vsync off, repainting continuously.
//!
//! The work per frame is the interval between the starts of consecutive
//! frames: with vsync off and continuous repaint, eframe starts the next
//! frame as soon as the previous one has been submitted and presented, so
//! this covers the UI, tessellation, the field grid, GPU submission and the
//! (software) GPU's work. eframe's own CPU time for the frame (`cpu_usage`,
//! which excludes waiting for the GPU) is printed beside it.

use std::time::Instant;

use eframe::egui;

use super::state::RunMode;

/// How many frames to skip and to measure, and how long the memory phase
/// flies.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BenchConfig {
    /// Frames run (and ignored) first.
    pub warmup_frames: u32,
    /// Frames measured.
    pub frames: u32,
    /// Then fly at ×100 this long and report the resident-memory drift
    /// (0: skip).
    pub rss_seconds: f64,
}

/// Where the benchmark is.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Phase {
    Warmup,
    Frames,
    RssWarmup { until: f64 },
    Rss { start_kb: u64, until: f64 },
    Done,
}

/// The benchmark's running state.
pub struct Bench {
    config: BenchConfig,
    phase: Phase,
    frame: u32,
    last_start: Option<Instant>,
    started: Instant,
    intervals_ms: Vec<f64>,
    cpu_ms: Vec<f64>,
    /// The lines printed at the end: empty until the frames are measured.
    pub report: Vec<String>,
}

/// What the app should do after a benchmark frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BenchAction {
    /// Keep going at ×1.
    Continue,
    /// Switch to ×100 (memory phase).
    Fast,
    /// Print and exit.
    Finish,
}

impl Bench {
    /// A benchmark about to start its warm-up; its clock (for the memory
    /// phase) starts now.
    pub fn new(config: BenchConfig) -> Self {
        Self {
            config,
            phase: Phase::Warmup,
            frame: 0,
            last_start: None,
            started: Instant::now(),
            intervals_ms: Vec::with_capacity(config.frames as usize),
            cpu_ms: Vec::with_capacity(config.frames as usize),
            report: Vec::new(),
        }
    }

    /// Called at the start of every frame with the previous frame's CPU time.
    pub fn on_frame(&mut self, cpu_usage_s: Option<f32>) -> BenchAction {
        let now = Instant::now();
        let interval = self.last_start.map(|t| (now - t).as_secs_f64() * 1e3);
        self.last_start = Some(now);
        let elapsed = (now - self.started).as_secs_f64();
        self.frame += 1;
        match self.phase {
            Phase::Warmup => {
                if self.frame >= self.config.warmup_frames {
                    self.phase = Phase::Frames;
                    self.frame = 0;
                }
                BenchAction::Continue
            }
            Phase::Frames => {
                if let Some(i) = interval {
                    self.intervals_ms.push(i);
                }
                if let Some(c) = cpu_usage_s {
                    self.cpu_ms.push(f64::from(c) * 1e3);
                }
                if self.frame > self.config.frames {
                    self.report.push(format!(
                        "frames: {} measured after {} warm-up",
                        self.intervals_ms.len(),
                        self.config.warmup_frames
                    ));
                    self.report
                        .push(summary("frame work (ms)", &mut self.intervals_ms));
                    self.report.push(summary("cpu only (ms)", &mut self.cpu_ms));
                    if self.config.rss_seconds > 0.0 {
                        self.phase = Phase::RssWarmup {
                            until: elapsed + 5.0,
                        };
                        return BenchAction::Fast;
                    }
                    self.phase = Phase::Done;
                    return BenchAction::Finish;
                }
                BenchAction::Continue
            }
            Phase::RssWarmup { until } => {
                if elapsed >= until {
                    self.phase = Phase::Rss {
                        start_kb: rss_kb().unwrap_or(0),
                        until: elapsed + self.config.rss_seconds,
                    };
                }
                BenchAction::Fast
            }
            Phase::Rss { start_kb, until } => {
                if elapsed >= until {
                    let end = rss_kb().unwrap_or(0);
                    self.report.push(format!(
                        "rss over {:.0} s at x100: start {:.1} MB, end {:.1} MB, drift {:+.2} MB",
                        self.config.rss_seconds,
                        start_kb as f64 / 1024.0,
                        end as f64 / 1024.0,
                        (end as f64 - start_kb as f64) / 1024.0
                    ));
                    self.phase = Phase::Done;
                    return BenchAction::Finish;
                }
                BenchAction::Fast
            }
            Phase::Done => BenchAction::Finish,
        }
    }
}

fn summary(what: &str, xs: &mut [f64]) -> String {
    if xs.is_empty() {
        return format!("{what}: no samples");
    }
    xs.sort_by(f64::total_cmp);
    let q = |p: f64| xs[((xs.len() - 1) as f64 * p).round() as usize];
    format!(
        "{what}: median {:.2}  p95 {:.2}  min {:.2}  max {:.2}",
        q(0.5),
        q(0.95),
        xs[0],
        xs[xs.len() - 1]
    )
}

/// Resident set size of this process in kB (Linux `/proc`), if known.
pub fn rss_kb() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    s.lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
}

impl super::app::App {
    pub(super) fn bench_frame(&mut self, ctx: &egui::Context, frame: &eframe::Frame) {
        let Some(bench) = &mut self.bench else {
            return;
        };
        match bench.on_frame(frame.info().cpu_usage) {
            BenchAction::Continue => {
                // The measured set-up: the 64 × 64 quiver, ×1.
                self.settings.view.grid_density = 64;
                self.settings.view.sim_speed = 1.0;
                self.mode = RunMode::Running;
            }
            BenchAction::Fast => {
                self.settings.view.sim_speed = 100.0;
                self.mode = RunMode::Running;
                // Keep flying past the end, as a user at ×100 would.
                self.past_end = true;
                self.end_mark = None;
            }
            BenchAction::Finish => {
                if !self.closing {
                    println!("circumnav app benchmark: {} ", self.scenario.name);
                    for line in &bench.report {
                        println!("{line}");
                    }
                    self.closing = true;
                    ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                }
            }
        }
    }
}
