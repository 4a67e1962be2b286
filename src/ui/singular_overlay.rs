//! Singular points (maths §11.3) of the field the quiver shows, over the
//! view: a marker per point, one glyph and one colour per kind, a legend,
//! and on hover the kind, the Poincaré index and the Jacobian's
//! eigenvalues.
//!
//! The search runs off the UI thread (gvf-parametric's closest-point `η`
//! per sample takes tens of milliseconds): at most one search is in
//! flight; when the field changes (an edit, another law or part) the
//! points shown are dropped at once and a search of the new field starts.
//! A moving target or a panned view starts a new search as soon as the
//! last one lands, the last points staying on screen meanwhile.

use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

use eframe::egui;
use egui::{Pos2, Rect, Stroke, pos2, vec2};

use crate::choice::Choice as _;
use crate::field::singular::{self, SearchGrid, SingularKind, SingularPoint};
use crate::field::{GuidanceLaw, LawKind, Part, TargetState};
use crate::picture::{WorldView, palette};
use crate::render::painter::to_color32;
use crate::sim::Scenario;

use super::basin_overlay::BasinLaw;

/// Cells a side of the search grid over the view.
pub const CELLS: u32 = 64;

/// What a search is of: the field (scenario, law, part) and where it
/// stands (the target's state, the view's extent).
#[derive(Clone, Debug, PartialEq)]
pub struct SingularKey {
    /// The scenario as edited.
    pub scenario: Scenario,
    /// The law.
    pub law: BasinLaw,
    /// Its part (`law` or `total`).
    pub part: Part,
    /// The target's state the field is taken at.
    pub target: TargetState,
    /// `[x0, x1, y0, y1]`: the view.
    pub extent: [f64; 4],
}

impl SingularKey {
    /// Whether `other` is of the same field (only the target's state or
    /// the view differ).
    pub fn same_field(&self, other: &Self) -> bool {
        self.scenario == other.scenario && self.law == other.law && self.part == other.part
    }
}

/// The law a search of `name` takes: a researcher's own of that name, else
/// the built-in law of that name.
pub fn law_named(custom: &[Arc<dyn GuidanceLaw>], name: &str) -> Option<BasinLaw> {
    custom
        .iter()
        .find(|l| l.name() == name)
        .map(|l| BasinLaw::Custom(Arc::clone(l)))
        .or_else(|| LawKind::from_name(name).map(BasinLaw::Builtin))
}

/// One landed search.
#[derive(Clone, Debug)]
pub struct SingularResult {
    /// What it searched.
    pub key: SingularKey,
    /// What it found, sorted by position.
    pub points: Vec<SingularPoint>,
    /// The search's own time, seconds.
    pub elapsed_s: f64,
}

/// Searches `key`'s field (maths §11.3) on a [`CELLS`]² grid over its
/// extent.
pub fn search(key: &SingularKey) -> Vec<SingularPoint> {
    let config = key.scenario.field_config();
    let grid = SearchGrid {
        extent: key.extent,
        cells: CELLS,
    };
    let law: &dyn GuidanceLaw = match &key.law {
        BasinLaw::Builtin(k) => k.law(),
        BasinLaw::Custom(l) => l.as_ref(),
    };
    singular::find_in(&config, law, key.part, &key.target, &grid)
}

/// The overlay: the search in flight and the points shown.
pub struct SingularOverlay {
    tx: Sender<SingularResult>,
    rx: Receiver<SingularResult>,
    in_flight: Option<SingularKey>,
    shown: Option<SingularResult>,
    searches: u64,
}

impl Default for SingularOverlay {
    fn default() -> Self {
        let (tx, rx) = channel();
        Self {
            tx,
            rx,
            in_flight: None,
            shown: None,
            searches: 0,
        }
    }
}

impl SingularOverlay {
    /// The points shown and what they are of.
    pub fn shown(&self) -> Option<&SingularResult> {
        self.shown.as_ref()
    }

    /// Searches started so far.
    pub fn searches(&self) -> u64 {
        self.searches
    }

    /// Whether a search is in flight.
    pub fn busy(&self) -> bool {
        self.in_flight.is_some()
    }

    /// Takes the searches that landed and starts the next one: `want` is
    /// what should be shown (`None`: off).
    pub fn sync(&mut self, want: Option<SingularKey>, ctx: &egui::Context) {
        while let Ok(r) = self.rx.try_recv() {
            if self.in_flight.as_ref() == Some(&r.key) {
                self.in_flight = None;
            }
            if want.as_ref().is_some_and(|w| w.same_field(&r.key)) {
                self.shown = Some(r);
            }
        }
        let Some(want) = want else {
            self.shown = None;
            return;
        };
        // Another field: its old points are never drawn.
        if self
            .shown
            .as_ref()
            .is_some_and(|s| !s.key.same_field(&want))
        {
            self.shown = None;
        }
        let current = self.shown.as_ref().is_some_and(|s| s.key == want);
        if current || self.in_flight.is_some() {
            return;
        }
        self.in_flight = Some(want.clone());
        self.searches += 1;
        let (tx, ctx) = (self.tx.clone(), ctx.clone());
        let spawned = std::thread::Builder::new()
            .name("circumnav-singular".to_owned())
            .spawn(move || {
                let t0 = std::time::Instant::now();
                let points = search(&want);
                let _ = tx.send(SingularResult {
                    key: want,
                    points,
                    elapsed_s: t0.elapsed().as_secs_f64(),
                });
                ctx.request_repaint();
            });
        if spawned.is_err() {
            self.in_flight = None;
        }
    }
}

/// The glyph's name of a kind, for the legend.
pub fn glyph_name(kind: SingularKind) -> &'static str {
    match kind {
        SingularKind::Saddle => "cross",
        SingularKind::StableNode => "disc",
        SingularKind::UnstableNode => "ring",
        SingularKind::StableFocus => "diamond",
        SingularKind::UnstableFocus => "hollow diamond",
        SingularKind::Centre => "ring and dot",
        SingularKind::Degenerate => "hollow square",
        SingularKind::Discontinuity => "triangle",
    }
}

/// Draws the glyph of `kind` centred at `c`, `r` points in radius.
pub fn glyph(painter: &egui::Painter, c: Pos2, r: f32, kind: SingularKind) {
    let col = to_color32(palette::singular_color(kind));
    let back = to_color32(palette::SINGULAR_BACKING);
    let thick = Stroke::new(2.0, col);
    painter.circle_filled(c, r + 2.5, back);
    let diamond = || {
        vec![
            c + vec2(0.0, -r),
            c + vec2(r, 0.0),
            c + vec2(0.0, r),
            c + vec2(-r, 0.0),
        ]
    };
    match kind {
        SingularKind::Saddle => {
            let d = r * 0.8;
            painter.line_segment([c + vec2(-d, -d), c + vec2(d, d)], thick);
            painter.line_segment([c + vec2(-d, d), c + vec2(d, -d)], thick);
        }
        SingularKind::StableNode => {
            painter.circle_filled(c, r * 0.8, col);
        }
        SingularKind::UnstableNode => {
            painter.circle_stroke(c, r * 0.75, thick);
        }
        SingularKind::StableFocus => {
            painter.add(egui::Shape::convex_polygon(diamond(), col, Stroke::NONE));
        }
        SingularKind::UnstableFocus => {
            painter.add(egui::Shape::closed_line(diamond(), thick));
        }
        SingularKind::Centre => {
            painter.circle_stroke(c, r * 0.8, thick);
            painter.circle_filled(c, r * 0.3, col);
        }
        SingularKind::Degenerate => {
            let d = r * 0.7;
            painter.rect_stroke(
                Rect::from_center_size(c, vec2(2.0 * d, 2.0 * d)),
                0.0,
                thick,
                egui::StrokeKind::Middle,
            );
        }
        SingularKind::Discontinuity => {
            let pts = vec![
                c + vec2(0.0, -r),
                c + vec2(0.87 * r, 0.5 * r),
                c + vec2(-0.87 * r, 0.5 * r),
            ];
            painter.add(egui::Shape::convex_polygon(pts, col, Stroke::NONE));
        }
    }
}

/// Marker radius, screen points.
pub const MARKER_POINTS: f32 = 6.0;

/// Draws every point of `shown` in the view, its legend (the kinds shown)
/// at `legend_at`, and returns the hover text of the point under `hover`.
pub fn draw(
    painter: &egui::Painter,
    rect: Rect,
    v: &WorldView,
    shown: &SingularResult,
    legend_at: Pos2,
    hover: Option<Pos2>,
) -> Option<String> {
    let mut near: Option<(f32, &SingularPoint)> = None;
    for p in &shown.points {
        let c = v.to_screen(rect, p.position);
        if !rect.contains(c) {
            continue;
        }
        glyph(painter, c, MARKER_POINTS, p.kind);
        if let Some(h) = hover {
            let d = h.distance(c);
            if d <= MARKER_POINTS + 4.0 && near.is_none_or(|(best, _)| d < best) {
                near = Some((d, p));
            }
        }
    }
    let mut kinds: Vec<SingularKind> = shown.points.iter().map(|p| p.kind).collect();
    kinds.sort_by_key(|k| SingularKind::ALL.iter().position(|x| x == k));
    kinds.dedup();
    let font = egui::FontId::proportional(11.0);
    let text = to_color32(palette::TEXT);
    let title = format!(
        "singular points: {} ({} {})",
        shown.points.len(),
        shown.key.law.name(),
        shown.key.part.name()
    );
    let rows = kinds.len() as f32;
    painter.rect_filled(
        Rect::from_min_size(legend_at, vec2(210.0, 20.0 + 16.0 * rows)),
        3.0,
        to_color32(palette::UI_READOUT_BACK),
    );
    painter.text(
        legend_at + vec2(6.0, 3.0),
        egui::Align2::LEFT_TOP,
        title,
        font.clone(),
        text,
    );
    for (i, k) in kinds.iter().enumerate() {
        let y = legend_at.y + 26.0 + 16.0 * i as f32;
        glyph(painter, pos2(legend_at.x + 14.0, y), 5.0, *k);
        painter.text(
            pos2(legend_at.x + 26.0, y),
            egui::Align2::LEFT_CENTER,
            k.name(),
            font.clone(),
            text,
        );
    }
    near.map(|(_, p)| readout(p))
}

/// The hover text of a point: kind, index, eigenvalues.
pub fn readout(p: &SingularPoint) -> String {
    let eig = match p.eigenvalues {
        Some([a, b]) => {
            let one = |e: [f64; 2]| {
                if e[1] == 0.0 {
                    format!("{:.3}", e[0])
                } else {
                    format!(
                        "{:.3} {} {:.3}i",
                        e[0],
                        if e[1] < 0.0 { '-' } else { '+' },
                        e[1].abs()
                    )
                }
            };
            format!("eigenvalues {}, {}", one(a), one(b))
        }
        None => "no zero: the field jumps here".to_owned(),
    };
    format!(
        "{} at ({:.3}, {:.3})  index {:+}  {eig}",
        p.kind, p.position.x, p.position.y, p.index
    )
}

/// A view's extent, `[x0, x1, y0, y1]`.
pub fn extent_of(v: &WorldView) -> [f64; 4] {
    [v.x[0], v.x[1], v.y[0], v.y[1]]
}
