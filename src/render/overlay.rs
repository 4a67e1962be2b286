//! Text and decorations drawn with egui's painter around and over the world
//! view: axes with world-coordinate ticks, the colour legend, a title, the
//! scene's legend and labels. The same functions serve the app and the
//! offscreen figure.

use eframe::egui::{self, Align2, Color32, FontId, Pos2, Rect, Stroke, pos2, vec2};

use super::painter::to_color32;
use crate::picture::colormap;
use crate::picture::figure::{ColorLegend, world_axis_labels};
use crate::picture::palette::{self, Rgba};
use crate::picture::scene::Label;
use crate::picture::view::{WorldView, nice_ticks, tick_label};

/// How the axes look.
#[derive(Clone, Debug)]
pub struct AxesStyle {
    /// Lines and text.
    pub color: Color32,
    /// Tick label size, points.
    pub font_size: f32,
    /// Axis names.
    pub labels: [String; 2],
}

impl Default for AxesStyle {
    fn default() -> Self {
        Self {
            color: to_color32(palette::TEXT),
            font_size: 13.0,
            labels: world_axis_labels(),
        }
    }
}

/// A frame around `rect` with tick marks and world-coordinate labels below
/// and left of it (leave ~50 points of margin there).
pub fn axes(painter: &egui::Painter, rect: Rect, view: &WorldView, style: &AxesStyle) {
    let stroke = Stroke::new(1.0, style.color);
    painter.rect_stroke(rect, 0.0, stroke, egui::StrokeKind::Outside);
    let font = FontId::proportional(style.font_size);
    let xt = nice_ticks(view.x[0], view.x[1], 8);
    let xstep = xt.get(1).zip(xt.first()).map_or(1.0, |(b, a)| b - a);
    for x in &xt {
        let p = view.to_screen(rect, glam::DVec2::new(*x, view.y[0]));
        painter.line_segment(
            [pos2(p.x, rect.bottom()), pos2(p.x, rect.bottom() + 5.0)],
            stroke,
        );
        painter.text(
            pos2(p.x, rect.bottom() + 7.0),
            Align2::CENTER_TOP,
            tick_label(*x, xstep),
            font.clone(),
            style.color,
        );
    }
    let yt = nice_ticks(view.y[0], view.y[1], 8);
    let ystep = yt.get(1).zip(yt.first()).map_or(1.0, |(b, a)| b - a);
    for y in &yt {
        let p = view.to_screen(rect, glam::DVec2::new(view.x[0], *y));
        painter.line_segment(
            [pos2(rect.left() - 5.0, p.y), pos2(rect.left(), p.y)],
            stroke,
        );
        painter.text(
            pos2(rect.left() - 8.0, p.y),
            Align2::RIGHT_CENTER,
            tick_label(*y, ystep),
            font.clone(),
            style.color,
        );
    }
    painter.text(
        pos2(rect.center().x, rect.bottom() + 26.0),
        Align2::CENTER_TOP,
        &style.labels[0],
        font.clone(),
        style.color,
    );
    // egui has no rotated text in the painter API we rely on here; the y
    // label sits above the axis instead.
    painter.text(
        pos2(rect.left(), rect.top() - 4.0),
        Align2::CENTER_BOTTOM,
        &style.labels[1],
        font,
        style.color,
    );
}

fn format_value(v: f32) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-2..1e4).contains(&a) {
        format!("{v:.0e}")
    } else if a >= 100.0 {
        format!("{v:.0}")
    } else if a >= 1.0 {
        format!("{v:.3}")
            .trim_end_matches('0')
            .trim_end_matches('.')
            .to_owned()
    } else {
        format!("{v:.3}")
    }
}

/// A vertical colour bar in `rect` (low at the bottom) with tick labels to
/// its right and the caption above.
pub fn color_legend(painter: &egui::Painter, rect: Rect, legend: &ColorLegend) {
    let steps = 64;
    let mut mesh = egui::Mesh::default();
    for k in 0..=steps {
        let t = k as f32 / steps as f32;
        let y = rect.bottom() - t * rect.height();
        let [r, g, b] = colormap::viridis(t);
        let c = to_color32([r, g, b, 1.0]);
        mesh.colored_vertex(pos2(rect.left(), y), c);
        mesh.colored_vertex(pos2(rect.right(), y), c);
        if k > 0 {
            let i = 2 * k as u32;
            mesh.add_triangle(i - 2, i - 1, i);
            mesh.add_triangle(i - 1, i + 1, i);
        }
    }
    painter.add(egui::Shape::mesh(mesh));
    let text = to_color32(palette::TEXT);
    painter.rect_stroke(rect, 0.0, Stroke::new(1.0, text), egui::StrokeKind::Outside);
    let font = FontId::proportional(12.0);
    for v in legend.ticks() {
        let t = legend.scale.normalize(v, legend.range);
        let y = rect.bottom() - t * rect.height();
        painter.line_segment(
            [pos2(rect.right(), y), pos2(rect.right() + 4.0, y)],
            Stroke::new(1.0, text),
        );
        painter.text(
            pos2(rect.right() + 6.0, y),
            Align2::LEFT_CENTER,
            format_value(v),
            font.clone(),
            text,
        );
    }
    painter.text(
        pos2(rect.center().x, rect.top() - 6.0),
        Align2::CENTER_BOTTOM,
        &legend.label,
        font,
        text,
    );
}

/// A title centred above `rect`.
pub fn title(painter: &egui::Painter, rect: Rect, text: &str) {
    painter.text(
        pos2(rect.center().x, rect.top() - 22.0),
        Align2::CENTER_BOTTOM,
        text,
        FontId::proportional(16.0),
        to_color32(palette::TEXT),
    );
}

/// A legend of coloured lines and names, from `top_left` downwards, on a
/// translucent white box.
pub fn line_legend(painter: &egui::Painter, top_left: Pos2, entries: &[(String, Rgba)]) {
    if entries.is_empty() {
        return;
    }
    let font = FontId::proportional(12.0);
    let row = 16.0;
    let width = 16.0
        + entries
            .iter()
            .map(|(n, _)| n.chars().count() as f32 * 7.0)
            .fold(0.0, f32::max)
        + 30.0;
    let bg = Rect::from_min_size(top_left, vec2(width, row * entries.len() as f32 + 6.0));
    painter.rect_filled(bg, 3.0, Color32::from_white_alpha(220));
    for (i, (name, color)) in entries.iter().enumerate() {
        let y = top_left.y + 3.0 + row * (i as f32 + 0.5);
        let c = to_color32(*color);
        painter.line_segment(
            [pos2(top_left.x + 5.0, y), pos2(top_left.x + 25.0, y)],
            Stroke::new(3.0, c),
        );
        painter.text(
            pos2(top_left.x + 30.0, y),
            Align2::LEFT_CENTER,
            name,
            font.clone(),
            to_color32(palette::TEXT),
        );
    }
}

/// The scene's labels over the view in `rect`, each centred just above its
/// world point.
pub fn labels(painter: &egui::Painter, rect: Rect, view: &WorldView, labels: &[Label]) {
    for l in labels {
        painter.text(
            view.to_screen(rect, l.at) + vec2(0.0, -3.0),
            Align2::CENTER_BOTTOM,
            &l.text,
            FontId::proportional(11.0),
            to_color32(l.color),
        );
    }
}
