//! The central world view: the quiver, the flight, the obstacles (drag to
//! move, drag the rim to resize, double-click or drop from the palette to
//! add, Delete or the context menu to remove), pan, zoom and the readout
//! under the cursor.
//!
//! What is drawn is the one scene of [`crate::picture::scene`] (the same the
//! PNG figures and the recordings show), through the GPU renderer or, where
//! there is none, egui's painter ([`crate::render::painter`]); editing
//! happens in egui (hit-testing, the selection drawn with egui's painter),
//! and every edit is a [`Command`].

use crate::choice::Choice as _;
use eframe::egui;
use egui::{Pos2, Rect, Sense, Stroke, Vec2, pos2, vec2};
use glam::DVec2;

use crate::field::bulk::BulkSpec;
use crate::picture::palette;
use crate::picture::scene::{Role, Scene, Trails};
use crate::picture::{
    ArrowMode, ColorLegend, Quiver, QuiverGrid, QuiverStyle, WorldFrame, WorldView,
};
use crate::render::painter::{self, to_color32};
use crate::render::{WorldCallback, overlay};
use crate::sim::Scenario;

use super::basin_overlay::{self, BasinLevel};
use super::commands::Command;
use super::singular_overlay::{self, SingularResult};
use super::state::{Flying, ViewSettings, ZOOM_RANGE, quiver_law, quiver_part};

/// The payload of the palette's draggable obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PaletteObstacle;

/// Screen points from the rim within which a press grabs the rim.
pub const RIM_GRAB_POINTS: f32 = 6.0;

/// What an ongoing drag in the view is doing.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Drag {
    Pan,
    Move { index: usize, grab_offset: DVec2 },
    Resize { index: usize },
}

/// The quiver this frame: the grid, the field on it (also read by tests)
/// and the renderer's arrows.
#[derive(Clone, Debug, Default)]
pub struct QuiverData {
    /// Grid points, world x.
    pub xs: Vec<f32>,
    /// Grid points, world y.
    pub ys: Vec<f32>,
    /// Field x at each point.
    pub vx: Vec<f32>,
    /// Field y at each point.
    pub vy: Vec<f32>,
    /// The arrows as the renderer draws them.
    pub quiver: Option<Quiver>,
}

impl QuiverData {
    /// Evaluates the shown law and part on an `n × n` grid covering `view`.
    pub fn compute(&mut self, flying: &Flying, settings: &ViewSettings, n: u32, view: &WorldView) {
        let grid = QuiverGrid::covering(view, n.clamp(1, crate::picture::quiver::MAX_GRID));
        let (xs, ys) = grid.points_f32();
        self.xs = xs;
        self.ys = ys;
        let count = self.xs.len();
        self.vx.resize(count, 0.0);
        self.vy.resize(count, 0.0);
        let world = &flying.world;
        let law = quiver_law(world, &settings.quiver_law);
        let spec = BulkSpec {
            config: world.field_config(),
            target: world.target(),
            law,
            part: quiver_part(law, settings.quiver_part),
        };
        if spec
            .eval_par::<f32>(&self.xs, &self.ys, &mut self.vx, &mut self.vy)
            .is_err()
        {
            self.vx.fill(0.0);
            self.vy.fill(0.0);
        }
        let style = QuiverStyle {
            arrows: if settings.unit_arrows {
                ArrowMode::Unit
            } else {
                ArrowMode::Scaled
            },
            color_scale: settings.color_scale,
            ..QuiverStyle::default()
        };
        self.quiver = Some(Quiver::from_vectors(
            &grid, &self.xs, &self.ys, &self.vx, &self.vy, &style,
        ));
    }
}

/// Parts of the scene the view does not draw (by default none), by their
/// [`Role`]. Tests set it to prove that the window snapshot notices a
/// missing part; nothing else does.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LeaveOut(pub Vec<Role>);

/// The world view's own state between frames.
#[derive(Default)]
pub struct WorldViewState {
    /// Parts left undrawn (tests only).
    pub leave_out: LeaveOut,
    drag: Option<Drag>,
    /// The view's rectangle on screen and the world it shows, in the last
    /// frame (tests map world points with it).
    pub transform: Option<(Rect, WorldView)>,
    /// The quiver evaluated in the last frame.
    pub quiver: QuiverData,
    /// Fit the view to the scenario at the next frame.
    pub fit_requested: bool,
    /// Whether the quiver went through the GPU renderer (else egui's
    /// painter).
    pub gpu_quiver: bool,
    /// The basin level drawn in the last frame: `(generation, cells a
    /// side)`.
    pub basin_drawn: Option<(u64, u32)>,
    /// The radio links drawn in the last frame (half-links, every law's).
    pub links_drawn: usize,
}

/// What the world view reads.
pub struct SceneInput<'a> {
    /// The edited scenario.
    pub scenario: &'a Scenario,
    /// The flight.
    pub flying: &'a Flying,
    /// The selected obstacle.
    pub selected: Option<usize>,
    /// Paused at the end of the duration (time of the mark).
    pub end_mark: Option<f64>,
    /// Whether the renderer's resources are installed.
    pub gpu: bool,
    /// The basin overlay's level and its texture, when there is one.
    pub basin: Option<(&'a BasinLevel, &'a egui::TextureHandle)>,
    /// The singular points shown, when switched on.
    pub singular: Option<&'a SingularResult>,
    /// The ghost flights, when switched on.
    pub ghosts: Option<&'a crate::sim::ghosts::Ghosts>,
}

/// The world rectangle that shows the whole scenario.
pub fn scenario_extent(s: &Scenario) -> (DVec2, DVec2) {
    let mut lo = s.target.start.min(s.vehicle.start);
    let mut hi = s.target.start.max(s.vehicle.start);
    let mut p = s.target.start;
    for leg in &s.target.legs {
        p += leg.velocity() * leg.duration_s;
        lo = lo.min(p);
        hi = hi.max(p);
    }
    let r = s.path_scale();
    lo -= DVec2::splat(r * 1.3);
    hi += DVec2::splat(r * 1.3);
    for o in &s.obstacles {
        lo = lo.min(o.center - DVec2::splat(o.radius));
        hi = hi.max(o.center + DVec2::splat(o.radius));
    }
    (lo, hi)
}

/// Fits `view` to the scenario in a rectangle of `size` points.
pub fn fit_view(view: &mut ViewSettings, s: &Scenario, size: Vec2, target: DVec2) {
    let (lo, hi) = scenario_extent(s);
    let ext = (hi - lo).max(DVec2::splat(1e-6));
    let ppu = (f64::from(size.x) / ext.x)
        .min(f64::from(size.y) / ext.y)
        .clamp(*ZOOM_RANGE.start(), *ZOOM_RANGE.end());
    view.points_per_unit = if ppu.is_finite() { ppu * 0.95 } else { 10.0 };
    let c = (lo + hi) * 0.5;
    let c = if view.follow_target { c - target } else { c };
    view.center = [c.x, c.y];
}

fn view_center(view: &ViewSettings, target: DVec2) -> DVec2 {
    let c = DVec2::new(view.center[0], view.center[1]);
    if view.follow_target { c + target } else { c }
}

/// The view of `settings` filling `rect`.
fn placed(settings: &ViewSettings, rect: Rect, target: DVec2) -> WorldView {
    let half_width = f64::from(rect.width()) / 2.0 / settings.points_per_unit;
    WorldView::fit(
        view_center(settings, target),
        half_width,
        rect.size().into(),
    )
}

/// Index of the obstacle whose rim is under `p` (screen), nearest first.
fn rim_hit(s: &Scenario, rect: Rect, v: &WorldView, p: Pos2) -> Option<usize> {
    let w = v.to_world(rect, p);
    let per_point = v.world_per_point(rect);
    s.obstacles
        .iter()
        .enumerate()
        .map(|(i, o)| (i, ((w - o.center).length() - o.radius).abs() / per_point))
        .filter(|(_, d)| *d <= f64::from(RIM_GRAB_POINTS))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// Index of the obstacle whose disc contains `p` (screen), nearest centre
/// first.
fn body_hit(s: &Scenario, rect: Rect, v: &WorldView, p: Pos2) -> Option<usize> {
    let w = v.to_world(rect, p);
    s.obstacles
        .iter()
        .enumerate()
        .map(|(i, o)| (i, (w - o.center).length(), o.radius))
        .filter(|(_, d, r)| d <= r)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _, _)| i)
}

/// Shows the view; edits go to `cmds`.
pub fn show(
    ui: &mut egui::Ui,
    view: &mut ViewSettings,
    state: &mut WorldViewState,
    input: &SceneInput<'_>,
    cmds: &mut Vec<Command>,
) {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    let target = input.flying.world.target().position;
    if state.fit_requested && rect.width() > 10.0 && rect.height() > 10.0 {
        fit_view(view, input.scenario, rect.size(), target);
        state.fit_requested = false;
    }
    if !(view.points_per_unit.is_finite() && view.points_per_unit > 0.0) {
        view.points_per_unit = 10.0;
    }
    let mut v = placed(view, rect, target);

    // Zoom around the cursor.
    if let Some(hover) = response.hover_pos() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = f64::from(zoom) * (f64::from(scroll) * 0.002).exp();
        if (factor - 1.0).abs() > 1e-6 {
            let before = v.to_world(rect, hover);
            view.points_per_unit =
                (view.points_per_unit * factor).clamp(*ZOOM_RANGE.start(), *ZOOM_RANGE.end());
            let after = placed(view, rect, target).to_world(rect, hover);
            let c = DVec2::new(view.center[0], view.center[1]) + (before - after);
            view.center = [c.x, c.y];
            v = placed(view, rect, target);
        }
    }

    // Press: decide what the drag does, from where it started.
    let s = input.scenario;
    if response.drag_started() {
        let origin = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        state.drag = origin.map(|o| {
            if let Some(index) = rim_hit(s, rect, &v, o) {
                Drag::Resize { index }
            } else if let Some(index) = body_hit(s, rect, &v, o) {
                Drag::Move {
                    index,
                    grab_offset: s.obstacles[index].center - v.to_world(rect, o),
                }
            } else {
                Drag::Pan
            }
        });
        if let Some(Drag::Move { index, .. } | Drag::Resize { index }) = state.drag {
            cmds.push(Command::Select(Some(index)));
        }
    }
    if response.dragged() || response.drag_stopped() {
        let pointer = ui.input(|i| i.pointer.latest_pos());
        match (state.drag, pointer) {
            (Some(Drag::Pan), _) => {
                let d = response.drag_delta();
                let c = DVec2::new(view.center[0], view.center[1])
                    - DVec2::new(f64::from(d.x), -f64::from(d.y)) / view.points_per_unit;
                view.center = [c.x, c.y];
                v = placed(view, rect, target);
            }
            (Some(Drag::Move { index, grab_offset }), Some(p)) => {
                let to = v.to_world(rect, p) + grab_offset;
                if index < s.obstacles.len() && to != s.obstacles[index].center {
                    cmds.push(Command::MoveObstacle { index, to });
                }
            }
            (Some(Drag::Resize { index }), Some(p)) => {
                if let Some(o) = s.obstacles.get(index) {
                    let radius = (v.to_world(rect, p) - o.center).length();
                    if radius != o.radius {
                        cmds.push(Command::ResizeObstacle { index, radius });
                    }
                }
            }
            _ => {}
        }
        if response.drag_stopped() {
            state.drag = None;
        }
    }

    // Clicks: select, double-click adds, the context menu deletes.
    let hit = |p: Pos2| body_hit(s, rect, &v, p).or_else(|| rim_hit(s, rect, &v, p));
    if response.double_clicked() {
        if let Some(p) = response.interact_pointer_pos() {
            match body_hit(s, rect, &v, p) {
                Some(i) => cmds.push(Command::Select(Some(i))),
                None => cmds.push(Command::AddObstacle {
                    at: v.to_world(rect, p),
                }),
            }
        }
    } else if response.clicked() {
        cmds.push(Command::Select(
            response.interact_pointer_pos().and_then(hit),
        ));
    }
    if response.secondary_clicked()
        && let Some(i) = response.interact_pointer_pos().and_then(hit)
    {
        cmds.push(Command::Select(Some(i)));
    }
    let menu_at = response.interact_pointer_pos().map(|p| v.to_world(rect, p));
    response.context_menu(|ui| {
        if let Some(i) = input.selected
            && ui.button(format!("Delete obstacle {i}")).clicked()
        {
            cmds.push(Command::DeleteObstacle { index: i });
            ui.close();
        }
        if let Some(at) = menu_at
            && ui.button("Add obstacle here").clicked()
        {
            cmds.push(Command::AddObstacle { at });
            ui.close();
        }
        if ui.button("Reset view").clicked() {
            cmds.push(Command::ResetView);
            ui.close();
        }
    });
    // Drop from the palette.
    if response.dnd_release_payload::<PaletteObstacle>().is_some()
        && let Some(p) = ui.input(|i| i.pointer.latest_pos())
    {
        cmds.push(Command::AddObstacle {
            at: v.to_world(rect, p),
        });
    }
    // Delete key, unless a text field has the keyboard.
    if let Some(i) = input.selected
        && ui.memory(|m| m.focused().is_none())
        && ui.input(|inp| {
            inp.key_pressed(egui::Key::Delete) || inp.key_pressed(egui::Key::Backspace)
        })
    {
        cmds.push(Command::DeleteObstacle { index: i });
    }

    state.transform = Some((rect, v));
    draw(ui, view, state, input, rect, &v, response.hover_pos());
}

/// A trail as a contiguous list, dropping points closer than about a screen
/// point (`min` world units) to the last kept one (what is drawn cannot tell
/// them apart).
fn decimated(points: &std::collections::VecDeque<DVec2>, min: f64) -> Vec<DVec2> {
    let min2 = min * min;
    let mut out: Vec<DVec2> = Vec::with_capacity(points.len().min(2048));
    for p in points {
        if !(p.x.is_finite() && p.y.is_finite()) {
            continue;
        }
        if out.last().is_none_or(|l| l.distance_squared(*p) >= min2) {
            out.push(*p);
        }
    }
    if let (Some(last), Some(end)) = (points.back(), out.last_mut())
        && *end != *last
        && last.is_finite()
    {
        out.push(*last);
    }
    out
}

fn draw(
    ui: &mut egui::Ui,
    view: &ViewSettings,
    state: &mut WorldViewState,
    input: &SceneInput<'_>,
    rect: Rect,
    v: &WorldView,
    hover: Option<Pos2>,
) {
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, to_color32(palette::BACKGROUND));
    // The basin map first: under the quiver and the flights.
    state.basin_drawn = None;
    if let Some((level, texture)) = input.basin {
        let [x0, x1, y0, y1] = level.grid.extent;
        let r = Rect::from_two_pos(
            v.to_screen(rect, DVec2::new(x0, y1)),
            v.to_screen(rect, DVec2::new(x1, y0)),
        );
        painter.image(
            texture.id(),
            r,
            Rect::from_min_max(pos2(0.0, 0.0), pos2(1.0, 1.0)),
            to_color32(palette::IMAGE_AS_IS),
        );
        state.basin_drawn = Some((level.generation, level.grid.grid));
    }
    let flying = input.flying;
    let world = &flying.world;
    let s = input.scenario;

    let n = view.grid_density.clamp(2, 512);
    state.quiver.compute(flying, view, n, v);
    let min = v.world_per_point(rect);
    let target_trail = decimated(flying.target_trail.points(), min);
    let trails: Vec<Vec<DVec2>> = flying
        .trails
        .iter()
        .map(|tr| decimated(tr.points(), min))
        .collect();
    let mut scene = Scene::world(
        world,
        Trails::Given {
            target: &target_trail,
            flights: &trails,
        },
        true,
    );
    scene.grid(v);
    if let Some(g) = input.ghosts {
        let limit = if input.gpu {
            usize::MAX
        } else {
            super::ghost_overlay::PAINTER_GHOSTS
        };
        scene.ghost_trails(g, limit);
    }
    scene.retain(|role| !state.leave_out.0.contains(&role));
    state.links_drawn = scene
        .items
        .iter()
        .filter(|i| matches!(i.role, Role::Links(_)))
        .count();
    let frame = std::sync::Arc::new(WorldFrame {
        view: *v,
        quiver: state.quiver.quiver.clone(),
        scene,
    });

    state.gpu_quiver = input.gpu;
    if input.gpu {
        painter.add(WorldCallback::new(rect, std::sync::Arc::clone(&frame)).into_shape());
    } else {
        painter::paint_frame(&painter, rect, &frame);
    }
    overlay::labels(&painter, rect, v, &frame.scene.labels);

    // The editing overlay: the selected obstacle and its rim handle.
    let selection = to_color32(palette::SELECTION);
    if let Some(o) = input.selected.and_then(|i| s.obstacles.get(i)) {
        let center = v.to_screen(rect, o.center);
        let radius = (o.radius / v.world_per_point(rect)) as f32;
        painter.circle_stroke(center, radius, Stroke::new(3.0, selection));
        painter.circle_filled(center + vec2(radius, 0.0), 4.0, selection);
    }

    if let Some(q) = &frame.quiver {
        let lr = Rect::from_min_size(
            pos2(rect.right() - 78.0, rect.top() + 32.0),
            vec2(16.0, (rect.height() * 0.4).clamp(60.0, 240.0)),
        );
        overlay::color_legend(&painter, lr, &ColorLegend::of(q));
    }
    overlay::line_legend(&painter, rect.min + vec2(8.0, 8.0), &frame.scene.legend);
    if let Some((level, _)) = input.basin {
        basin_overlay::legend(
            &painter,
            pos2(rect.right() - 226.0, rect.bottom() - 128.0),
            level,
        );
    }
    let singular = input.singular.and_then(|shown| {
        let at = rect.min + vec2(8.0, 16.0 * frame.scene.legend.len() as f32 + 24.0);
        singular_overlay::draw(&painter, rect, v, shown, at, hover)
    });
    if let Some(h) = hover {
        let basin = input.basin.and_then(|(level, _)| {
            level
                .cell_at(v.to_world(rect, h))
                .map(basin_overlay::cell_readout)
        });
        let vehicle = vehicle_at(world, rect, v, h);
        let extra = [vehicle, singular, basin]
            .into_iter()
            .flatten()
            .reduce(|a, b| format!("{a}\n{b}"));
        readout(&painter, rect, v, world, view, h, extra);
    }
    if let Some(end) = input.end_mark {
        let text = format!("End of scenario at t = {end:.1} s: Continue or Reset");
        let galley = painter.layout_no_wrap(
            text,
            egui::FontId::proportional(18.0),
            to_color32(palette::UI_END),
        );
        let pos = pos2(rect.center().x - galley.size().x / 2.0, rect.top() + 40.0);
        painter.rect_filled(
            Rect::from_min_size(pos, galley.size()).expand(6.0),
            4.0,
            to_color32(palette::UI_BANNER),
        );
        painter.galley(pos, galley, to_color32(palette::UI_BANNER_TEXT));
    }
}

/// Screen points from a vehicle within which the hover names it.
pub const VEHICLE_HOVER_POINTS: f32 = 10.0;

/// The vehicle nearest the cursor `at`, within [`VEHICLE_HOVER_POINTS`]:
/// its label (in a formation with its index, `gvf-sum #2`) and what it
/// flies.
pub fn vehicle_at(
    world: &crate::sim::World,
    rect: Rect,
    v: &WorldView,
    at: Pos2,
) -> Option<String> {
    let n = world.vehicles_per_law();
    let (f, d) = world
        .flights()
        .iter()
        .map(|f| (f, v.to_screen(rect, f.vehicle.position).distance(at)))
        .filter(|(_, d)| d.is_finite())
        .min_by(|a, b| a.1.total_cmp(&b.1))?;
    if d > VEHICLE_HOVER_POINTS {
        return None;
    }
    let label = crate::picture::scene::flight_label(f.name(), f.id, n);
    let flown = f
        .formation_command()
        .map(|c| {
            format!(
                "  radius {:.3}  speed {:.3}  Σe {:.1}°",
                c.radius,
                c.speed,
                c.correction.to_degrees()
            )
        })
        .unwrap_or_default();
    Some(format!(
        "{label}: x {:.2}  y {:.2}{flown}",
        f.vehicle.position.x, f.vehicle.position.y
    ))
}

fn readout(
    painter: &egui::Painter,
    rect: Rect,
    v: &WorldView,
    world: &crate::sim::World,
    view: &ViewSettings,
    at: Pos2,
    basin: Option<String>,
) {
    let p = v.to_world(rect, at);
    let law = quiver_law(world, &view.quiver_law);
    let part = quiver_part(law, view.quiver_part);
    let field = match world.field_config().part(law, part, &world.target(), p) {
        Some(f) => format!(
            "{} {}: ({:.3}, {:.3})  |v| {:.3}  angle {:.1}°",
            law.name(),
            part.name(),
            f.x,
            f.y,
            f.length(),
            f.y.atan2(f.x).to_degrees()
        ),
        None => "field: —".to_owned(),
    };
    let mut text = format!("x {:.2}  y {:.2}    {field}", p.x, p.y);
    if let Some(b) = basin {
        text = format!("{b}\n{text}");
    }
    let galley = painter.layout_no_wrap(
        text,
        egui::FontId::monospace(12.0),
        to_color32(palette::UI_READOUT_TEXT),
    );
    let pos = pos2(rect.left() + 10.0, rect.bottom() - galley.size().y - 10.0);
    painter.rect_filled(
        Rect::from_min_size(pos, galley.size()).expand(4.0),
        3.0,
        to_color32(palette::UI_READOUT_BACK),
    );
    painter.galley(pos, galley, to_color32(palette::UI_READOUT_TEXT));
}
