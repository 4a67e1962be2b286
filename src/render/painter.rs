//! The world frame drawn with egui's painter, for when there is no GPU
//! renderer: the very triangles the shaders make (`quiver.wgsl`,
//! `scene.wgsl`), built on the CPU from the same description
//! ([`super::scene`], [`super::quiver`]) in the same pixel space, in one
//! mesh. Also the screen side of the view transform: world points to egui
//! points and back, zoom and pan.

use eframe::egui::{self, Color32, Pos2, Rect, Shape, pos2};
use glam::DVec2;

use crate::picture::figure::WorldFrame;
use crate::picture::palette::Rgba;
use crate::picture::quiver::{ARROW, Lod, Quiver};
use crate::picture::view::WorldView;

/// A palette colour as egui's `Color32`.
pub fn to_color32(c: Rgba) -> Color32 {
    let [r, g, b, a] = crate::picture::palette::to_u8(c);
    Color32::from_rgba_unmultiplied(r, g, b, a)
}

/// The view transform on screen: `rect` (egui points, y down) is the
/// rectangle the view fills.
impl WorldView {
    /// A world point to a screen point in `rect`.
    pub fn to_screen(&self, rect: Rect, p: DVec2) -> Pos2 {
        let [x, y] = self.to_pixels([rect.width(), rect.height()], p);
        rect.min + egui::vec2(x, y)
    }

    /// A screen point in `rect` to world coordinates.
    pub fn to_world(&self, rect: Rect, pos: Pos2) -> DVec2 {
        let s = self.size();
        let f = f64::from;
        let u = (f(pos.x) - f(rect.left())) / f(rect.width());
        let v = (f(rect.bottom()) - f(pos.y)) / f(rect.height());
        DVec2::new(self.x[0] + u * s.x, self.y[0] + v * s.y)
    }

    /// World units per screen point along x (for zooming, hit radii).
    pub fn world_per_point(&self, rect: Rect) -> f64 {
        self.size().x / f64::from(rect.width().max(1e-6))
    }
}

/// The shaders' pixel space for a frame drawn into `rect`: physical pixels
/// from the rectangle's bottom-left corner, y up.
struct Pixels {
    view: WorldView,
    rect: Rect,
    viewport: [f32; 2],
    ppp: f32,
}

impl Pixels {
    fn of(p: DVec2, view: &WorldView, viewport: [f32; 2]) -> [f32; 2] {
        let [x, y] = view.to_pixels(viewport, p);
        [x, viewport[1] - y]
    }

    fn world(&self, p: DVec2) -> [f32; 2] {
        Self::of(p, &self.view, self.viewport)
    }

    /// Back to egui points.
    fn point(&self, px: [f32; 2]) -> Pos2 {
        pos2(
            self.rect.left() + px[0] / self.ppp,
            self.rect.bottom() - px[1] / self.ppp,
        )
    }

    fn per_unit(&self) -> f32 {
        self.viewport[0] / self.view.size().x as f32
    }
}

/// One mesh of coloured triangles.
struct Triangles<'a> {
    mesh: egui::Mesh,
    px: &'a Pixels,
}

impl Triangles<'_> {
    fn add(&mut self, t: [[f32; 2]; 3], color: Color32) {
        let base = self.mesh.vertices.len() as u32;
        for p in t {
            self.mesh.colored_vertex(self.px.point(p), color);
        }
        self.mesh.add_triangle(base, base + 1, base + 2);
    }
}

fn add(a: [f32; 2], b: [f32; 2]) -> [f32; 2] {
    [a[0] + b[0], a[1] + b[1]]
}

fn scale(a: [f32; 2], s: f32) -> [f32; 2] {
    [a[0] * s, a[1] * s]
}

/// The arrows, as `quiver.wgsl` draws them at their level of detail.
fn quiver_triangles(q: &Quiver, out: &mut Triangles<'_>) {
    let px = out.px;
    let size = px.view.size();
    let full = q.arrow_length() * px.per_unit();
    let lod = q.lod(f64::from(px.per_unit()));
    if lod == Lod::Fill {
        let [dx, dy] = q.grid.spacing();
        for (k, a) in q.arrows.iter().enumerate() {
            if a.magnitude.is_nan() || a.magnitude <= 0.0 {
                continue;
            }
            let (i, j) = (k as u32 % q.grid.nx, k as u32 / q.grid.nx);
            let lo = DVec2::new(
                q.grid.x[0] + f64::from(i) * dx,
                q.grid.y[0] + f64::from(j) * dy,
            );
            let (a0, a1) = (px.world(lo), px.world(lo + DVec2::new(dx, dy)));
            let c = to_color32(q.color(a.magnitude));
            out.add([a0, [a1[0], a0[1]], a1], c);
            out.add([a0, a1, [a0[0], a1[1]]], c);
        }
        return;
    }
    for a in &q.arrows {
        let v_px = [
            a.vector[0] / size.x as f32 * px.viewport[0],
            a.vector[1] / size.y as f32 * px.viewport[1],
        ];
        let len_v = v_px[0].hypot(v_px[1]);
        if !(a.magnitude > 0.0 && len_v > 0.0) {
            continue;
        }
        let dir = scale(v_px, 1.0 / len_v);
        let nrm = [-dir[1], dir[0]];
        let mid = px.world(DVec2::new(
            f64::from(a.position[0]),
            f64::from(a.position[1]),
        ));
        let len = full * q.drawn_fraction(a.magnitude);
        let place = |l: [f32; 2]| add(mid, add(scale(dir, l[0] - 0.5 * len), scale(nrm, l[1])));
        let c = to_color32(q.color(a.magnitude));
        if lod == Lod::Needle {
            out.add(ARROW.needle(len).map(place), c);
        } else {
            for t in ARROW.full(len) {
                out.add(t.map(place), c);
            }
        }
    }
}

/// The scene, as `scene.wgsl` draws it: every stroke's segments as quads
/// with square caps, then every fill's triangles.
fn scene_triangles(frame: &WorldFrame, out: &mut Triangles<'_>) {
    let px = out.px;
    for item in frame.scene.items.iter().filter(|i| i.is_stroke()) {
        let c = to_color32(item.color);
        let h = 0.5 * item.width_px();
        item.for_each_segment(|a, b| {
            let (pa, pb) = (px.world(a), px.world(b));
            let d = [pb[0] - pa[0], pb[1] - pa[1]];
            let len = d[0].hypot(d[1]);
            let dir = if len > 0.0 {
                scale(d, 1.0 / len)
            } else {
                [1.0, 0.0]
            };
            let nrm = [-dir[1], dir[0]];
            let at = |along: f32, across: f32| add(pa, add(scale(dir, along), scale(nrm, across)));
            let (p0, p1, p2, p3) = (at(-h, -h), at(len + h, -h), at(len + h, h), at(-h, h));
            out.add([p0, p1, p2], c);
            out.add([p0, p2, p3], c);
        });
    }
    for item in frame.scene.items.iter().filter(|i| !i.is_stroke()) {
        item.for_each_triangle(|t, color| {
            let c = to_color32(color);
            out.add(t.map(|v| add(px.world(v.at), v.offset_px)), c);
        });
    }
}

/// Draws `frame` (the quiver, then the scene) into `rect` with egui's
/// painter; the labels and legend are [`super::overlay`]'s.
pub fn paint_frame(painter: &egui::Painter, rect: Rect, frame: &WorldFrame) {
    let ppp = painter.pixels_per_point();
    let px = Pixels {
        view: frame.view,
        rect,
        viewport: [
            (rect.width() * ppp).round().max(1.0),
            (rect.height() * ppp).round().max(1.0),
        ],
        ppp,
    };
    let mut out = Triangles {
        mesh: egui::Mesh::default(),
        px: &px,
    };
    if let Some(q) = &frame.quiver {
        quiver_triangles(q, &mut out);
    }
    scene_triangles(frame, &mut out);
    painter.add(Shape::mesh(out.mesh));
}
