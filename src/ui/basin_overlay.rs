//! The basin overlay (maths §11.2) of the world view: the share of headings
//! that converge from each cell, computed off the UI thread by the batch
//! evaluator ([`crate::sim::batch`]) coarse to fine (16² → 32² → … → the
//! finest level asked), each level drawn as it lands, under the quiver
//! and the flights.
//!
//! Every frame the app hands [`BasinOverlay::sync`] what the map should
//! show (the scenario, the law, headings, finest level, extent). When that
//! differs from the job in flight, the job's interrupt flag is raised (its
//! worker stops at the next chunk of 256 starts), the level shown is
//! dropped at once and a new job starts: a level is tagged with its job's
//! generation and one of an older generation is never drawn.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, OnceLock};
use std::time::Instant;

use eframe::egui;
use serde::{Deserialize, Serialize};

use crate::choice::Choice as _;
use crate::field::{GuidanceLaw, LawKind};
use crate::picture::palette;
use crate::render::painter::to_color32;
use crate::sim::Scenario;
use crate::sim::basin::{BasinGrid, CellSummary};
use crate::sim::batch::{BatchSetup, FlyOptions, Precision};

/// The coarsest level's cells a side; each next level doubles it.
pub const COARSEST: u32 = 16;
/// The finest levels offered.
pub const FINEST_CHOICES: [u32; 4] = [16, 32, 64, 128];
/// Headings per cell: the slider's range.
pub const HEADINGS_RANGE: std::ops::RangeInclusive<u32> = 1..=32;

/// The overlay's saved settings (whether it is on is not saved: it is off
/// until switched on).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BasinSettings {
    /// Shown and computed.
    #[serde(skip)]
    pub on: bool,
    /// The law mapped, by name (a flown law, a researcher's own too, or a
    /// built-in law that flies the path); empty: the first law flown.
    pub law: String,
    /// Headings per cell, `K`.
    pub headings: u32,
    /// The finest level's cells a side.
    pub finest: u32,
}

impl Default for BasinSettings {
    fn default() -> Self {
        Self {
            on: false,
            law: String::new(),
            headings: 8,
            finest: 64,
        }
    }
}

/// The levels of a map up to `finest`: 16, 32, … (at least one).
pub fn levels(finest: u32) -> Vec<u32> {
    let mut v = vec![COARSEST];
    while v.last().is_some_and(|&n| n * 2 <= finest) {
        v.push(v[v.len() - 1] * 2);
    }
    v
}

/// A law the overlay can map.
#[derive(Clone)]
pub enum BasinLaw {
    /// A built-in law (the batch evaluator's fast path).
    Builtin(LawKind),
    /// A researcher's own (flown point by point in f64).
    Custom(Arc<dyn GuidanceLaw>),
}

impl BasinLaw {
    /// Its name.
    pub fn name(&self) -> &str {
        match self {
            Self::Builtin(k) => k.name(),
            Self::Custom(l) => l.name(),
        }
    }
}

impl std::fmt::Debug for BasinLaw {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl PartialEq for BasinLaw {
    fn eq(&self, other: &Self) -> bool {
        match (self, other) {
            (Self::Builtin(a), Self::Builtin(b)) => a == b,
            (Self::Custom(a), Self::Custom(b)) => Arc::ptr_eq(a, b),
            _ => false,
        }
    }
}

/// The laws the overlay's picker offers on `scenario`: the flown built-in
/// laws, the researcher's own, then the other built-in laws that fly the
/// path.
pub fn law_choices(scenario: &Scenario, custom: &[Arc<dyn GuidanceLaw>]) -> Vec<BasinLaw> {
    let shape = scenario.path.kind();
    let mut out: Vec<BasinLaw> = scenario
        .laws
        .iter()
        .copied()
        .filter(|l| l.flies(shape))
        .map(BasinLaw::Builtin)
        .collect();
    out.extend(custom.iter().cloned().map(BasinLaw::Custom));
    for &k in LawKind::ALL {
        if k.flies(shape) && !scenario.laws.contains(&k) {
            out.push(BasinLaw::Builtin(k));
        }
    }
    out
}

/// The law named `name` among [`law_choices`], else the first of them.
pub fn pick_law(
    scenario: &Scenario,
    custom: &[Arc<dyn GuidanceLaw>],
    name: &str,
) -> Option<BasinLaw> {
    let choices = law_choices(scenario, custom);
    let found = choices.iter().find(|l| l.name() == name).cloned();
    found.or_else(|| choices.into_iter().next())
}

/// What a map is of: a job runs for exactly one of these.
#[derive(Clone, Debug, PartialEq)]
pub struct BasinKey {
    /// The scenario as edited.
    pub scenario: Scenario,
    /// The law.
    pub law: BasinLaw,
    /// Headings per cell.
    pub headings: u32,
    /// The finest level.
    pub finest: u32,
    /// `[x0, x1, y0, y1]`.
    pub extent: [f64; 4],
}

impl BasinKey {
    /// An upper bound of the job's work: every level's starts × the
    /// scenario's steps (flights that settle stop early).
    pub fn vehicle_steps_bound(&self) -> f64 {
        let starts: u64 = levels(self.finest)
            .iter()
            .map(|&n| u64::from(n) * u64::from(n) * u64::from(self.headings))
            .sum();
        starts as f64 * self.scenario.steps() as f64
    }

    /// Starts over every level.
    pub fn total_starts(&self) -> u64 {
        levels(self.finest)
            .iter()
            .map(|&n| u64::from(n) * u64::from(n) * u64::from(self.headings))
            .sum()
    }
}

/// One computed level.
#[derive(Clone, Debug)]
pub struct BasinLevel {
    /// Its job's generation.
    pub generation: u64,
    /// Its starts.
    pub grid: BasinGrid,
    /// One summary per cell, row by row from the bottom-left.
    pub cells: Vec<CellSummary>,
    /// Seconds from the job's start until this level landed.
    pub elapsed_s: f64,
}

impl BasinLevel {
    /// The cell under world point `p`, if inside.
    pub fn cell_at(&self, p: glam::DVec2) -> Option<&CellSummary> {
        let [x0, x1, y0, y1] = self.grid.extent;
        let n = self.grid.grid;
        let fx = (p.x - x0) / (x1 - x0);
        let fy = (p.y - y0) / (y1 - y0);
        if !((0.0..1.0).contains(&fx) && (0.0..1.0).contains(&fy)) {
            return None;
        }
        let ix = ((fx * f64::from(n)) as u32).min(n - 1);
        let iy = ((fy * f64::from(n)) as u32).min(n - 1);
        self.cells.get((iy * n + ix) as usize)
    }

    /// The level as an image (row 0 at the top), one pixel per cell, in
    /// the palette's basin colours
    /// ([`crate::picture::basin_map::cell_color`]).
    pub fn image(&self) -> egui::ColorImage {
        let n = self.grid.grid as usize;
        let rgba = crate::picture::basin_map::share_pixels(&self.cells, self.grid.grid);
        egui::ColorImage::from_rgba_unmultiplied([n, n], &rgba)
    }
}

enum Msg {
    Level(BasinLevel),
    Done { generation: u64, elapsed_s: f64 },
    Failed { generation: u64, error: String },
}

struct Job {
    generation: u64,
    key: BasinKey,
    cancel: Arc<AtomicBool>,
    progress: Arc<AtomicU64>,
    started: Instant,
}

/// How the overlay's work stands (the side panel shows it).
#[derive(Clone, Debug, PartialEq)]
pub enum BasinStatus {
    /// Off.
    Off,
    /// A job is computing: starts flown of all.
    Computing {
        /// Starts flown so far.
        done: u64,
        /// Starts over every level.
        total: u64,
    },
    /// Every level landed.
    Done {
        /// Seconds from the job's start to its last level.
        elapsed_s: f64,
    },
    /// The law cannot be mapped here.
    Failed(String),
}

/// The overlay: its job, the levels that landed and their texture.
pub struct BasinOverlay {
    generation: u64,
    job: Option<Job>,
    tx: Sender<Msg>,
    rx: Receiver<Msg>,
    level: Option<BasinLevel>,
    texture: Option<egui::TextureHandle>,
    status: BasinStatus,
    /// Interrupt flags of every job cancelled (tests look at them).
    cancelled: Vec<Arc<AtomicBool>>,
    /// The current job's levels as they landed: cells a side and seconds
    /// from its start.
    landed: Vec<(u32, f64)>,
}

impl Default for BasinOverlay {
    fn default() -> Self {
        let (tx, rx) = channel();
        Self {
            generation: 0,
            job: None,
            tx,
            rx,
            level: None,
            texture: None,
            status: BasinStatus::Off,
            cancelled: Vec::new(),
            landed: Vec::new(),
        }
    }
}

impl Drop for BasinOverlay {
    fn drop(&mut self) {
        self.cancel();
    }
}

/// The overlay's own thread pool (the machine's cores), so the quiver's
/// parallel evaluation on rayon's global pool never queues behind it.
fn pool() -> Option<&'static rayon::ThreadPool> {
    static POOL: OnceLock<Option<rayon::ThreadPool>> = OnceLock::new();
    POOL.get_or_init(|| {
        let n = std::thread::available_parallelism().map_or(2, |n| n.get());
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .thread_name(|i| format!("circumnav-basin-{i}"))
            .build()
            .ok()
    })
    .as_ref()
}

impl BasinOverlay {
    /// The generation of the job in flight or last run (raised by every
    /// start).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The finest level that landed for the current job.
    pub fn level(&self) -> Option<&BasinLevel> {
        self.level.as_ref()
    }

    /// How the work stands.
    pub fn status(&self) -> &BasinStatus {
        &self.status
    }

    /// What the current job maps.
    pub fn key(&self) -> Option<&BasinKey> {
        self.job.as_ref().map(|j| &j.key)
    }

    /// The interrupt flags of the jobs cancelled so far, oldest first.
    pub fn cancelled_flags(&self) -> Vec<bool> {
        self.cancelled
            .iter()
            .map(|f| f.load(Ordering::Relaxed))
            .collect()
    }

    /// The current job's levels as they landed: `(cells a side, seconds
    /// from the job's start)`.
    pub fn landed(&self) -> &[(u32, f64)] {
        &self.landed
    }

    /// The texture of [`Self::level`] (uploaded by [`Self::poll`]).
    pub fn texture(&self) -> Option<&egui::TextureHandle> {
        self.texture.as_ref()
    }

    fn cancel(&mut self) {
        if let Some(j) = self.job.take() {
            j.cancel.store(true, Ordering::Relaxed);
            self.cancelled.push(j.cancel);
        }
        self.level = None;
        self.texture = None;
        self.landed.clear();
    }

    /// Makes the job map `want` (`None`: off). A different key cancels the
    /// job in flight, drops its level at once and starts a new one.
    pub fn sync(&mut self, want: Option<BasinKey>, ctx: &egui::Context) {
        let Some(want) = want else {
            if self.job.is_some() {
                self.cancel();
            }
            self.status = BasinStatus::Off;
            return;
        };
        if let Some(j) = &self.job
            && j.key == want
        {
            if matches!(self.status, BasinStatus::Computing { .. }) {
                let total = j.key.total_starts();
                self.status = BasinStatus::Computing {
                    done: j.progress.load(Ordering::Relaxed).min(total),
                    total,
                };
            }
            return;
        }
        self.cancel();
        self.generation += 1;
        let job = Job {
            generation: self.generation,
            key: want,
            cancel: Arc::new(AtomicBool::new(false)),
            progress: Arc::new(AtomicU64::new(0)),
            started: Instant::now(),
        };
        self.status = BasinStatus::Computing {
            done: 0,
            total: job.key.total_starts(),
        };
        let (key, cancel, progress, tx, ctx) = (
            job.key.clone(),
            Arc::clone(&job.cancel),
            Arc::clone(&job.progress),
            self.tx.clone(),
            ctx.clone(),
        );
        let generation = job.generation;
        let started = job.started;
        let spawned = std::thread::Builder::new()
            .name("circumnav-basin".to_owned())
            .spawn(move || {
                let run = || work(&key, generation, started, &cancel, &progress, &tx, &ctx);
                match pool() {
                    Some(p) => p.install(run),
                    None => run(),
                }
            });
        if let Err(e) = spawned {
            self.status = BasinStatus::Failed(format!("cannot start the basin's thread: {e}"));
        }
        self.job = Some(job);
    }

    /// Takes the levels that landed: one of the current job replaces the
    /// one shown (and its texture); one of an older job is dropped.
    pub fn poll(&mut self, ctx: &egui::Context) {
        while let Ok(msg) = self.rx.try_recv() {
            let current = self.job.as_ref().map(|j| j.generation);
            match msg {
                Msg::Level(level) if Some(level.generation) == current => {
                    let image = level.image();
                    match &mut self.texture {
                        Some(t) => t.set(image, egui::TextureOptions::NEAREST),
                        None => {
                            self.texture = Some(ctx.load_texture(
                                "basin-overlay",
                                image,
                                egui::TextureOptions::NEAREST,
                            ));
                        }
                    }
                    self.landed.push((level.grid.grid, level.elapsed_s));
                    self.level = Some(level);
                }
                Msg::Done {
                    generation,
                    elapsed_s,
                } if Some(generation) == current => {
                    self.status = BasinStatus::Done { elapsed_s };
                }
                Msg::Failed { generation, error } if Some(generation) == current => {
                    self.status = BasinStatus::Failed(error);
                }
                _ => {}
            }
        }
    }
}

/// The worker: every level in turn, each sent as it lands; stops quietly
/// when cancelled.
fn work(
    key: &BasinKey,
    generation: u64,
    started: Instant,
    cancel: &AtomicBool,
    progress: &AtomicU64,
    tx: &Sender<Msg>,
    ctx: &egui::Context,
) {
    let setup = match &key.law {
        BasinLaw::Builtin(k) => BatchSetup::new(&key.scenario, *k),
        BasinLaw::Custom(l) => BatchSetup::for_law(&key.scenario, Arc::clone(l)),
    };
    let setup = match setup {
        Ok(s) => s,
        Err(e) => {
            let _ = tx.send(Msg::Failed {
                generation,
                error: e.to_string(),
            });
            ctx.request_repaint();
            return;
        }
    };
    let options = FlyOptions {
        steps: None,
        stop_when_final: true,
        precision: Precision::F32,
    };
    for n in levels(key.finest) {
        if cancel.load(Ordering::Relaxed) {
            return;
        }
        let grid = match BasinGrid::new(key.extent, n, key.headings) {
            Ok(g) => g,
            Err(e) => {
                let _ = tx.send(Msg::Failed {
                    generation,
                    error: e.to_string(),
                });
                return;
            }
        };
        let Ok(outcomes) = setup.fly(&grid.starts(), &options, Some(progress), Some(cancel)) else {
            return;
        };
        let k = key.headings as usize;
        let cells = outcomes.chunks(k).map(CellSummary::of).collect();
        let level = BasinLevel {
            generation,
            grid,
            cells,
            elapsed_s: started.elapsed().as_secs_f64(),
        };
        if tx.send(Msg::Level(level)).is_err() {
            return;
        }
        ctx.request_repaint();
    }
    let _ = tx.send(Msg::Done {
        generation,
        elapsed_s: started.elapsed().as_secs_f64(),
    });
    ctx.request_repaint();
}

/// The text of the hover read-out for a cell.
pub fn cell_readout(c: &CellSummary) -> String {
    let median = c
        .median_convergence_time_s
        .map_or_else(|| "—".to_owned(), |t| format!("{t:.1} s"));
    format!(
        "basin: converged {:.0} %  median t {median}  converged {} · collided {} · not converged {}",
        100.0 * c.converged_share,
        c.counts[0],
        c.counts[1],
        c.counts[2]
    )
}

/// The side panel's section: on/off, the law, headings, finest level, the
/// cost estimate before it starts and the progress while it runs.
pub fn controls(
    ui: &mut egui::Ui,
    settings: &mut BasinSettings,
    choices: &[BasinLaw],
    key: Option<&BasinKey>,
    status: &BasinStatus,
    level: Option<&BasinLevel>,
) {
    ui.checkbox(&mut settings.on, "basin map");
    let shown = choices
        .iter()
        .find(|l| l.name() == settings.law)
        .or(choices.first())
        .map_or("—", |l| l.name())
        .to_owned();
    egui::ComboBox::from_label("law mapped")
        .selected_text(shown)
        .show_ui(ui, |ui| {
            for l in choices {
                let n = l.name().to_owned();
                ui.selectable_value(&mut settings.law, n.clone(), n);
            }
        });
    ui.add(egui::Slider::new(&mut settings.headings, HEADINGS_RANGE).text("headings per cell"));
    ui.horizontal(|ui| {
        ui.label("finest");
        for n in FINEST_CHOICES {
            ui.radio_value(&mut settings.finest, n, format!("{n}²"));
        }
    });
    let small = |ui: &mut egui::Ui, t: String| {
        ui.label(egui::RichText::new(t).small());
    };
    if let Some(k) = key {
        let lv: Vec<String> = levels(k.finest).iter().map(|n| format!("{n}²")).collect();
        small(
            ui,
            format!(
                "cost: {} starts ({} × {} headings), at most {:.2e} vehicle-steps",
                k.total_starts(),
                lv.join(", "),
                k.headings,
                k.vehicle_steps_bound()
            ),
        );
    }
    match status {
        BasinStatus::Off => {}
        BasinStatus::Computing { done, total } => {
            let f = if *total > 0 {
                *done as f32 / *total as f32
            } else {
                0.0
            };
            let mut text = format!("computing: {done} / {total} starts");
            if let (Some(l), true) = (level, *done > 0) {
                let left = l.elapsed_s * (*total as f64 / *done as f64 - 1.0);
                text.push_str(&format!(", about {left:.1} s left"));
            }
            ui.add(egui::ProgressBar::new(f).text(text));
        }
        BasinStatus::Done { elapsed_s } => {
            small(ui, format!("done in {elapsed_s:.2} s"));
        }
        BasinStatus::Failed(e) => {
            ui.label(
                egui::RichText::new(e)
                    .color(to_color32(palette::UI_ERROR))
                    .small(),
            );
        }
    }
}

/// The legend: the share ramp and the two verdict colours, at `at` (top
/// left, screen points).
pub fn legend(painter: &egui::Painter, at: egui::Pos2, level: &BasinLevel) {
    use egui::{Rect, pos2, vec2};
    let text = to_color32(palette::TEXT);
    let font = egui::FontId::proportional(11.0);
    let w = 200.0;
    let back = Rect::from_min_size(at, vec2(w + 16.0, 78.0));
    painter.rect_filled(back, 3.0, to_color32(palette::UI_READOUT_BACK));
    let n = level.grid.grid;
    painter.text(
        at + vec2(8.0, 4.0),
        egui::Align2::LEFT_TOP,
        format!(
            "basin: converged share ({n}², {} headings)",
            level.grid.headings
        ),
        font.clone(),
        text,
    );
    let bar = Rect::from_min_size(at + vec2(8.0, 20.0), vec2(w, 10.0));
    let steps = 30;
    for i in 0..steps {
        let t = i as f32 / steps as f32;
        let r = Rect::from_min_max(
            pos2(bar.left() + t * w, bar.top()),
            pos2(
                bar.left() + (t + 1.0 / steps as f32) * w + 0.5,
                bar.bottom(),
            ),
        );
        painter.rect_filled(
            r,
            0.0,
            to_color32(palette::basin_share_color(f64::from(t) + 0.5 / 30.0)),
        );
    }
    painter.text(
        pos2(bar.left(), bar.bottom() + 1.0),
        egui::Align2::LEFT_TOP,
        "0 %",
        font.clone(),
        text,
    );
    painter.text(
        pos2(bar.right(), bar.bottom() + 1.0),
        egui::Align2::RIGHT_TOP,
        "100 %",
        font.clone(),
        text,
    );
    for (i, (c, name)) in [
        (palette::BASIN_COLLIDED, "none converges, some collide"),
        (palette::BASIN_UNSETTLED, "none converges, never settled"),
    ]
    .into_iter()
    .enumerate()
    {
        let y = bar.bottom() + 16.0 + 13.0 * i as f32;
        painter.rect_filled(
            Rect::from_min_size(pos2(bar.left(), y), vec2(10.0, 10.0)),
            0.0,
            to_color32(c),
        );
        painter.text(
            pos2(bar.left() + 14.0, y - 1.0),
            egui::Align2::LEFT_TOP,
            name,
            font.clone(),
            text,
        );
    }
}
