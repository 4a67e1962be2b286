//! The central world view: the quiver, the flight, the obstacles (drag to
//! move, drag the rim to resize, double-click or drop from the palette to
//! add, Delete or the context menu to remove), pan, zoom and the readout
//! under the cursor.
//!
//! Editing happens in egui (hit-testing, the overlay drawn with egui's
//! painter); every edit is a [`Command`].

use eframe::egui;
use egui::{Color32, Pos2, Rect, Sense, Shape, Stroke, Vec2, pos2, vec2};
use glam::DVec2;

use crate::field::batch::BatchSpec;
use crate::field::{LawKind, Part};
use crate::sim::Scenario;

use super::commands::Command;
use crate::render::palette;
use crate::render::{
    ArrowMode, Quiver, QuiverGrid, QuiverStyle, Scene, WorldCallback, WorldFrame, WorldView,
};

use super::state::{Flying, ViewSettings, ZOOM_RANGE};

/// The payload of the palette's draggable obstacle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PaletteObstacle;

/// Screen points from the rim within which a press grabs the rim.
pub const RIM_GRAB_POINTS: f32 = 6.0;

/// The colour of each law's vehicle, trail and plot line (the renderer's
/// palette, so the GPU scene and egui's overlay agree).
pub fn law_color(law: LawKind) -> Color32 {
    palette::to_color32(palette::law_color(law))
}

/// The target's colour.
pub fn target_color() -> Color32 {
    palette::to_color32(palette::TARGET)
}

/// The world view's background (the renderer's figure background).
pub fn background() -> Color32 {
    palette::to_color32(palette::BACKGROUND)
}

/// World ↔ screen for one frame of the view (x east, y north: screen y is
/// flipped).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ViewTransform {
    /// The view's rectangle on screen.
    pub rect: Rect,
    /// World point at the rectangle's centre.
    pub center: DVec2,
    /// Screen points per world unit.
    pub points_per_unit: f64,
}

impl ViewTransform {
    /// World → screen.
    pub fn to_screen(&self, w: DVec2) -> Pos2 {
        let d = (w - self.center) * self.points_per_unit;
        self.rect.center() + vec2(d.x as f32, -d.y as f32)
    }

    /// Screen → world.
    pub fn to_world(&self, p: Pos2) -> DVec2 {
        let d = p - self.rect.center();
        self.center + DVec2::new(f64::from(d.x), -f64::from(d.y)) / self.points_per_unit
    }

    /// The visible world rectangle, `(min, max)`.
    pub fn world_bounds(&self) -> (DVec2, DVec2) {
        let a = self.to_world(self.rect.left_bottom());
        let b = self.to_world(self.rect.right_top());
        (a.min(b), a.max(b))
    }
}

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
        let grid = QuiverGrid::covering(view, n.clamp(1, crate::render::quiver::MAX_GRID));
        let (xs, ys) = grid.points_f32();
        self.xs = xs;
        self.ys = ys;
        let count = self.xs.len();
        self.vx.resize(count, 0.0);
        self.vy.resize(count, 0.0);
        let law = settings.quiver_law;
        let part = if settings.quiver_part.applies_to(law) {
            settings.quiver_part
        } else {
            Part::Total
        };
        let world = &flying.world;
        let spec = BatchSpec {
            config: world.field_config(),
            target: world.target(),
            law: law.law(),
            part,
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

/// Parts of the world the view does not draw (by default none). Tests set
/// it to prove that the window snapshot notices a missing part; nothing
/// else does.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LeaveOut {
    /// Flights (by index) whose vehicle marker is not drawn.
    pub vehicles: Vec<usize>,
    /// Flights (by index) whose trail is not drawn.
    pub trails: Vec<usize>,
    /// The target's marker is not drawn (its trail is).
    pub target: bool,
    /// Obstacles (by index) not drawn (their editing labels still are).
    pub obstacles: Vec<usize>,
}

/// The world view's own state between frames.
#[derive(Default)]
pub struct WorldViewState {
    /// Parts left undrawn (tests only).
    pub leave_out: LeaveOut,
    drag: Option<Drag>,
    /// The view's transform in the last frame (tests map world points with
    /// it).
    pub transform: Option<ViewTransform>,
    /// The quiver evaluated in the last frame.
    pub quiver: QuiverData,
    /// Fit the view to the scenario at the next frame.
    pub fit_requested: bool,
    /// Whether the quiver went through the GPU renderer (else egui's
    /// painter).
    pub gpu_quiver: bool,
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

/// Index of the obstacle whose rim is under `p` (screen), nearest first.
fn rim_hit(s: &Scenario, t: &ViewTransform, p: Pos2) -> Option<usize> {
    let w = t.to_world(p);
    s.obstacles
        .iter()
        .enumerate()
        .map(|(i, o)| {
            (
                i,
                ((w - o.center).length() - o.radius).abs() * t.points_per_unit,
            )
        })
        .filter(|(_, d)| *d <= f64::from(RIM_GRAB_POINTS))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(i, _)| i)
}

/// Index of the obstacle whose disc contains `p` (screen), nearest centre
/// first.
fn body_hit(s: &Scenario, t: &ViewTransform, p: Pos2) -> Option<usize> {
    let w = t.to_world(p);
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
    let mut t = ViewTransform {
        rect,
        center: view_center(view, target),
        points_per_unit: view.points_per_unit,
    };

    // Zoom around the cursor.
    if let Some(hover) = response.hover_pos() {
        let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        let factor = f64::from(zoom) * (f64::from(scroll) * 0.002).exp();
        if (factor - 1.0).abs() > 1e-6 {
            let before = t.to_world(hover);
            view.points_per_unit =
                (view.points_per_unit * factor).clamp(*ZOOM_RANGE.start(), *ZOOM_RANGE.end());
            t.points_per_unit = view.points_per_unit;
            let after = t.to_world(hover);
            let c = DVec2::new(view.center[0], view.center[1]) + (before - after);
            view.center = [c.x, c.y];
            t.center = view_center(view, target);
        }
    }

    // Press: decide what the drag does, from where it started.
    if response.drag_started() {
        let origin = ui
            .input(|i| i.pointer.press_origin())
            .or(response.interact_pointer_pos());
        state.drag = origin.map(|o| {
            if let Some(index) = rim_hit(input.scenario, &t, o) {
                Drag::Resize { index }
            } else if let Some(index) = body_hit(input.scenario, &t, o) {
                Drag::Move {
                    index,
                    grab_offset: input.scenario.obstacles[index].center - t.to_world(o),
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
                t.center = view_center(view, target);
            }
            (Some(Drag::Move { index, grab_offset }), Some(p)) => {
                let to = t.to_world(p) + grab_offset;
                if index < input.scenario.obstacles.len()
                    && to != input.scenario.obstacles[index].center
                {
                    cmds.push(Command::MoveObstacle { index, to });
                }
            }
            (Some(Drag::Resize { index }), Some(p)) => {
                if let Some(o) = input.scenario.obstacles.get(index) {
                    let radius = (t.to_world(p) - o.center).length();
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
    if response.double_clicked() {
        if let Some(p) = response.interact_pointer_pos() {
            match body_hit(input.scenario, &t, p) {
                Some(i) => cmds.push(Command::Select(Some(i))),
                None => cmds.push(Command::AddObstacle { at: t.to_world(p) }),
            }
        }
    } else if response.clicked() {
        let hit = response.interact_pointer_pos().and_then(|p| {
            body_hit(input.scenario, &t, p).or_else(|| rim_hit(input.scenario, &t, p))
        });
        cmds.push(Command::Select(hit));
    }
    if response.secondary_clicked()
        && let Some(p) = response.interact_pointer_pos()
        && let Some(i) = body_hit(input.scenario, &t, p).or_else(|| rim_hit(input.scenario, &t, p))
    {
        cmds.push(Command::Select(Some(i)));
    }
    let menu_at = response.interact_pointer_pos().map(|p| t.to_world(p));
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
        cmds.push(Command::AddObstacle { at: t.to_world(p) });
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

    state.transform = Some(t);
    draw(ui, view, state, input, &t, response.hover_pos());
}

/// The renderer's view of the same rectangle.
pub fn render_view(t: &ViewTransform) -> WorldView {
    let (lo, hi) = t.world_bounds();
    WorldView::from_extent(lo.x, hi.x, lo.y, hi.y)
}

/// A trail as a contiguous list, dropping points closer than about a screen
/// point to the last kept one (what is drawn cannot tell them apart).
fn decimated(points: &std::collections::VecDeque<DVec2>, t: &ViewTransform) -> Vec<DVec2> {
    let min = 1.0 / t.points_per_unit;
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
    t: &ViewTransform,
    hover: Option<Pos2>,
) {
    let painter = ui.painter_at(t.rect);
    painter.rect_filled(t.rect, 0.0, background());
    let flying = input.flying;
    let world = &flying.world;
    let s = input.scenario;
    let rview = render_view(t);

    let n = view.grid_density.clamp(2, 512);
    state.quiver.compute(flying, view, n, &rview);
    let target_trail = decimated(flying.target_trail.points(), t);
    let trails: Vec<Vec<DVec2>> = flying
        .trails
        .iter()
        .map(|tr| decimated(tr.points(), t))
        .collect();
    let c = world.target().position;
    let r = s.path_scale();

    state.gpu_quiver = input.gpu;
    if input.gpu {
        let mut scene = Scene::default();
        scene.grid(&rview, palette::GRID);
        let eps = s.epsilon();
        scene.standoff(c, r);
        if r - eps > 0.0 {
            scene.circle(c, r - eps, [0.0, 0.0, 0.0, 0.25], 1.0);
        }
        scene.circle(c, r + eps, [0.0, 0.0, 0.0, 0.25], 1.0);
        let skip = &state.leave_out;
        for (i, o) in s.obstacles.iter().enumerate() {
            if !skip.obstacles.contains(&i) {
                scene.obstacle(o);
            }
        }
        // A marker left out is cut from what its helper added (the helper's
        // lines are the trail, its markers the marker).
        let markers = scene.markers.len();
        scene.target(c, &target_trail);
        if skip.target {
            scene.markers.truncate(markers);
        }
        for (i, ((f, trail), law)) in world.flights().iter().zip(&trails).zip(&s.laws).enumerate() {
            let markers = scene.markers.len();
            let trail: &[DVec2] = if skip.trails.contains(&i) { &[] } else { trail };
            scene.vehicle(
                f.vehicle.position,
                f.vehicle.heading,
                trail,
                palette::law_color(*law),
            );
            if skip.vehicles.contains(&i) {
                scene.markers.truncate(markers);
            }
        }
        let frame = WorldFrame {
            view: rview,
            quiver: state.quiver.quiver.clone(),
            scene,
        };
        painter.add(WorldCallback::new(t.rect, frame).into_shape());
    } else {
        if let Some(q) = &state.quiver.quiver {
            painter.add(quiver_mesh(q, t));
        }
        painter_scene(
            &painter,
            s,
            flying,
            t,
            &target_trail,
            &trails,
            &state.leave_out,
        );
    }

    // The editing overlay: selection, handles, names.
    for (i, o) in s.obstacles.iter().enumerate() {
        let center = t.to_screen(o.center);
        let radius = (o.radius * t.points_per_unit) as f32;
        if input.selected == Some(i) {
            painter.circle_stroke(
                center,
                radius,
                Stroke::new(3.0, Color32::from_rgb(255, 170, 0)),
            );
            painter.circle_filled(
                center + vec2(radius, 0.0),
                4.0,
                Color32::from_rgb(255, 170, 0),
            );
        }
        painter.text(
            center + vec2(0.0, -radius - 3.0),
            egui::Align2::CENTER_BOTTOM,
            format!("obstacle {i}"),
            egui::FontId::proportional(11.0),
            palette::to_color32(palette::OBSTACLE),
        );
    }

    if let Some(q) = &state.quiver.quiver {
        let legend = crate::render::overlay::ColorLegend::of(q);
        let lr = Rect::from_min_size(
            pos2(t.rect.right() - 78.0, t.rect.top() + 32.0),
            vec2(16.0, (t.rect.height() * 0.4).clamp(60.0, 240.0)),
        );
        crate::render::overlay::color_legend(&painter, lr, &legend);
    }
    legend(&painter, t.rect, s);
    if let Some(h) = hover {
        readout(&painter, t, world, view, h);
    }
    if let Some(end) = input.end_mark {
        let text = format!("End of scenario at t = {end:.1} s: Continue or Reset");
        let galley = painter.layout_no_wrap(
            text,
            egui::FontId::proportional(18.0),
            Color32::from_rgb(255, 230, 80),
        );
        let pos = pos2(
            t.rect.center().x - galley.size().x / 2.0,
            t.rect.top() + 40.0,
        );
        painter.rect_filled(
            Rect::from_min_size(pos, galley.size()).expand(6.0),
            4.0,
            Color32::from_black_alpha(210),
        );
        painter.galley(pos, galley, Color32::WHITE);
    }
}

/// The scene with egui's painter (when there is no GPU renderer).
fn painter_scene(
    painter: &egui::Painter,
    s: &Scenario,
    flying: &Flying,
    t: &ViewTransform,
    target_trail: &[DVec2],
    trails: &[Vec<DVec2>],
    skip: &LeaveOut,
) {
    let world = &flying.world;
    let c = world.target().position;
    let r = s.path_scale();
    let dark = palette::to_color32(palette::STANDOFF);
    painter.circle_stroke(
        t.to_screen(c),
        (r * t.points_per_unit) as f32,
        Stroke::new(2.0, dark),
    );
    for (_, o) in s
        .obstacles
        .iter()
        .enumerate()
        .filter(|(i, _)| !skip.obstacles.contains(i))
    {
        let center = t.to_screen(o.center);
        let radius = (o.radius * t.points_per_unit) as f32;
        painter.circle_filled(center, radius, palette::to_color32(palette::OBSTACLE_FILL));
        painter.circle_stroke(
            center,
            radius,
            Stroke::new(2.0, palette::to_color32(palette::OBSTACLE)),
        );
        let half = (o.radius * o.activation.half_radius_fraction() * t.points_per_unit) as f32;
        painter.circle_stroke(
            center,
            half,
            Stroke::new(1.0, palette::to_color32(palette::OBSTACLE_HALF)),
        );
    }
    let line = |pts: &[DVec2], col: Color32| {
        if pts.len() >= 2 {
            painter.add(Shape::line(
                pts.iter().map(|p| t.to_screen(*p)).collect(),
                Stroke::new(2.0, col),
            ));
        }
    };
    line(target_trail, palette::to_color32(palette::TARGET_TRAIL));
    for (i, ((f, trail), law)) in world.flights().iter().zip(trails).zip(&s.laws).enumerate() {
        let col = law_color(*law);
        if !skip.trails.contains(&i) {
            line(trail, col);
        }
        if !skip.vehicles.contains(&i) {
            vehicle_shape(
                painter,
                t.to_screen(f.vehicle.position),
                f.vehicle.heading,
                col,
            );
        }
    }
    if skip.target {
        return;
    }
    let tc = t.to_screen(c);
    painter.add(Shape::convex_polygon(
        vec![
            tc + vec2(0.0, -7.0),
            tc + vec2(7.0, 0.0),
            tc + vec2(0.0, 7.0),
            tc + vec2(-7.0, 0.0),
        ],
        target_color(),
        Stroke::NONE,
    ));
}

/// Arrows as one mesh (shaft quad + head triangle each): the painter-side
/// quiver, used when the GPU renderer is not available.
fn quiver_mesh(q: &Quiver, t: &ViewTransform) -> Shape {
    let mut mesh = egui::Mesh::default();
    let full = f64::from(q.arrow_length()) * t.points_per_unit;
    let full = full as f32;
    let width = (full * 0.09).clamp(0.6, 2.5);
    let scaled = q.style.arrows == ArrowMode::Scaled;
    for a in &q.arrows {
        let m = a.magnitude;
        if !(m > 0.0 && m.is_finite()) {
            continue;
        }
        let dir = vec2(a.vector[0] / m, -a.vector[1] / m);
        let len = if scaled {
            full * (m / q.scale_ref.max(1e-30)).clamp(q.style.min_length_fraction, 1.0)
        } else {
            full
        };
        let col = palette::to_color32({
            let [r, g, b] =
                crate::render::colormap::viridis(q.style.color_scale.normalize(m, q.color_range));
            [r, g, b, 1.0]
        });
        let c = t.to_screen(DVec2::new(
            f64::from(a.position[0]),
            f64::from(a.position[1]),
        ));
        let tail = c - dir * (len * 0.5);
        let tip = c + dir * (len * 0.5);
        let head = len * 0.35;
        let neck = tip - dir * head;
        let nrm = vec2(-dir.y, dir.x);
        let base = mesh.vertices.len() as u32;
        for p in [
            tail + nrm * (width * 0.5),
            tail - nrm * (width * 0.5),
            neck - nrm * (width * 0.5),
            neck + nrm * (width * 0.5),
            neck + nrm * (head * 0.45),
            neck - nrm * (head * 0.45),
            tip,
        ] {
            mesh.colored_vertex(p, col);
        }
        mesh.add_triangle(base, base + 1, base + 2);
        mesh.add_triangle(base, base + 2, base + 3);
        mesh.add_triangle(base + 4, base + 5, base + 6);
    }
    Shape::mesh(mesh)
}

fn vehicle_shape(painter: &egui::Painter, at: Pos2, heading: f64, color: Color32) {
    let d = vec2(heading.cos() as f32, -(heading.sin() as f32));
    let n = vec2(-d.y, d.x);
    let size = 10.0;
    let pts = vec![
        at + d * size,
        at - d * (size * 0.6) + n * (size * 0.6),
        at - d * (size * 0.6) - n * (size * 0.6),
    ];
    painter.add(Shape::convex_polygon(
        pts,
        color,
        Stroke::new(1.0, Color32::BLACK),
    ));
}

fn legend(painter: &egui::Painter, rect: Rect, s: &Scenario) {
    let x = rect.left() + 12.0;
    let mut y = rect.top() + 10.0;
    let font = egui::FontId::proportional(13.0);
    let mut entries: Vec<(String, Color32)> = s
        .laws
        .iter()
        .map(|l| (l.name().to_owned(), law_color(*l)))
        .collect();
    entries.push(("target".to_owned(), target_color()));
    let h = 18.0 * entries.len() as f32 + 6.0;
    painter.rect(
        Rect::from_min_size(pos2(x - 6.0, y - 4.0), vec2(140.0, h)),
        4.0,
        Color32::from_white_alpha(225),
        Stroke::new(1.0, Color32::from_gray(170)),
        egui::StrokeKind::Inside,
    );
    for (name, col) in entries {
        painter.rect_filled(
            Rect::from_min_size(pos2(x, y + 4.0), vec2(18.0, 6.0)),
            2.0,
            col,
        );
        painter.text(
            pos2(x + 26.0, y),
            egui::Align2::LEFT_TOP,
            name,
            font.clone(),
            Color32::BLACK,
        );
        y += 18.0;
    }
}

fn readout(
    painter: &egui::Painter,
    t: &ViewTransform,
    world: &crate::sim::World,
    view: &ViewSettings,
    at: Pos2,
) {
    let p = t.to_world(at);
    let part = if view.quiver_part.applies_to(view.quiver_law) {
        view.quiver_part
    } else {
        Part::Total
    };
    let v = world
        .field_config()
        .part(view.quiver_law.law(), part, &world.target(), p);
    let field = match v {
        Some(v) => format!(
            "{} {}: ({:.3}, {:.3})  |v| {:.3}  angle {:.1}°",
            view.quiver_law,
            part.name(),
            v.x,
            v.y,
            v.length(),
            v.y.atan2(v.x).to_degrees()
        ),
        None => "field: —".to_owned(),
    };
    let text = format!("x {:.2}  y {:.2}    {field}", p.x, p.y);
    let galley = painter.layout_no_wrap(text, egui::FontId::monospace(12.0), Color32::BLACK);
    let pos = pos2(
        t.rect.left() + 10.0,
        t.rect.bottom() - galley.size().y - 10.0,
    );
    painter.rect_filled(
        Rect::from_min_size(pos, galley.size()).expand(4.0),
        3.0,
        Color32::from_white_alpha(230),
    );
    painter.galley(pos, galley, Color32::BLACK);
}
