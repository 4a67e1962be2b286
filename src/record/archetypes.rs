//! The one scene ([`crate::picture::scene`]) and the quiver as rerun
//! archetypes: the same items, colours, widths and marker sizes the app and
//! the PNG draw, put on the recording's entities ([`super::paths`]).
//!
//! What a recording cannot draw the way a picture does is left to the
//! viewer: trails are its visible time ranges (the blueprint), not
//! polylines; fills (an obstacle's keep-out disk) are not logged, as rerun
//! draws a point of a scene radius opaque; the arrows' heads are rerun's
//! own, their length, width and colour ours.

use glam::DVec2;
use rerun::RecordingStream;

use crate::picture::Quiver;
use crate::picture::palette::{self, Rgba};
use crate::picture::quiver::ARROW;
use crate::picture::scene::{Geometry, Item, Role, Scene};

use super::{RecordError, entities};

/// A palette colour as rerun's.
pub fn color(c: Rgba) -> rerun::Color {
    let [r, g, b, a] = palette::to_u8(c);
    rerun::Color::from_unmultiplied_rgba(r, g, b, a)
}

fn f2(p: DVec2) -> [f32; 2] {
    [p.x as f32, p.y as f32]
}

/// A stroke's points, moved by `-offset` (none for a fill).
fn strip(item: &Item, offset: DVec2) -> Option<Vec<[f32; 2]>> {
    match &item.shape {
        Geometry::Polyline { points, .. } => Some(points.iter().map(|p| f2(*p - offset)).collect()),
        _ => None,
    }
}

/// The strokes among `items` as one archetype (their colours and widths),
/// or `None` when there are none.
fn strips<'a>(items: impl Iterator<Item = &'a Item>, offset: DVec2) -> Option<rerun::LineStrips2D> {
    let (mut lines, mut colors, mut radii) = (Vec::new(), Vec::new(), Vec::new());
    for item in items {
        if let Some(s) = strip(item, offset) {
            lines.push(s);
            colors.push(color(item.color));
            radii.push(rerun::Radius::new_ui_points(0.5 * item.width_px()));
        }
    }
    (!lines.is_empty()).then(|| {
        rerun::LineStrips2D::new(lines)
            .with_colors(colors)
            .with_radii(radii)
    })
}

/// A marker's point, colour and size (ui points), if `item` is a marker.
fn marker(item: &Item) -> Option<(DVec2, rerun::Color, rerun::Radius)> {
    match item.shape {
        Geometry::Marker { at, size_px, .. } => {
            Some((at, color(item.color), rerun::Radius::new_ui_points(size_px)))
        }
        _ => None,
    }
}

/// The style of a moving marker (`role`'s in `scene`) as the static part of
/// its entity: colour, size and `label`; the positions are logged per step.
pub fn log_marker_style(
    rec: &RecordingStream,
    entity: &str,
    scene: &Scene,
    role: Role,
    label: &str,
) -> Result<(), RecordError> {
    if let Some((_, c, r)) = scene.items_of(role).find_map(marker) {
        rec.log_static(
            entity,
            &rerun::Points2D::update_fields()
                .with_colors([c])
                .with_radii([r])
                .with_labels([label]),
        )?;
    }
    Ok(())
}

/// Law `law`'s radio links in `scene` ([`Role::Links`]) as line strips,
/// each in its news age's colour; `None` when there are none.
pub fn links(scene: &Scene, law: usize) -> Option<rerun::LineStrips2D> {
    strips(scene.items_of(Role::Links(law)), DVec2::ZERO)
}

/// The scene's parts that stand still or move with the target, as static
/// entities: the obstacles (outlines and rings; centres named by their
/// labels) and the path with its band, around the origin (the recorder
/// moves `entities::PATH` to the target each step). `target` is where the
/// scene's target stands.
pub fn log_static(rec: &RecordingStream, scene: &Scene, target: DVec2) -> Result<(), RecordError> {
    let obstacle = |i: &&Item| matches!(i.role, Role::Obstacle(_));
    if let Some(s) = strips(scene.items.iter().filter(obstacle), DVec2::ZERO) {
        rec.log_static(entities::OBSTACLES, &s)?;
        let (mut points, mut colors, mut radii, mut labels) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        for item in scene.items.iter().filter(obstacle) {
            if let Some((at, c, r)) = marker(item) {
                points.push(f2(at));
                colors.push(c);
                radii.push(r);
                let label = scene.labels.iter().find(|l| l.role == item.role);
                labels.push(label.map_or_else(String::new, |l| l.text.clone()));
            }
        }
        rec.log_static(
            entities::OBSTACLE_CENTERS,
            &rerun::Points2D::new(points)
                .with_colors(colors)
                .with_radii(radii)
                .with_labels(labels),
        )?;
    }
    let around_target = |i: &&Item| matches!(i.role, Role::Path | Role::Band);
    if let Some(s) = strips(scene.items.iter().filter(around_target), target) {
        rec.log_static(entities::PATH, &s)?;
    }
    Ok(())
}

/// The quiver as arrows: each from its tail to its tip (centred on its grid
/// point, as drawn everywhere), of the drawn length and the viridis colour
/// of its magnitude, the shaft as wide as [`ARROW`] makes it; a zero
/// vector is an arrow of zero length.
pub fn arrows(q: &Quiver) -> rerun::Arrows2D {
    let full = q.arrow_length();
    let n = q.arrows.len();
    let (mut origins, mut vectors) = (Vec::with_capacity(n), Vec::with_capacity(n));
    let (mut colors, mut radii) = (Vec::with_capacity(n), Vec::with_capacity(n));
    for a in &q.arrows {
        let (m, v) = (a.magnitude, a.vector);
        let len = if m > 0.0 && m.is_finite() {
            full * q.drawn_fraction(m)
        } else {
            0.0
        };
        let d = if len > 0.0 {
            [v[0] / m * len, v[1] / m * len]
        } else {
            [0.0, 0.0]
        };
        origins.push([a.position[0] - 0.5 * d[0], a.position[1] - 0.5 * d[1]]);
        vectors.push(d);
        colors.push(color(q.color(m)));
        radii.push(rerun::Radius::new_scene_units(ARROW.shaft_half_width * len));
    }
    rerun::Arrows2D::from_vectors(vectors)
        .with_origins(origins)
        .with_colors(colors)
        .with_radii(radii)
}
