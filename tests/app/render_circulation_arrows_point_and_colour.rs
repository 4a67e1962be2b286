//! For the circulation part (directions known in closed form), every arrow
//! of an 8×8 quiver, read back from the GPU, points the way src/field says
//! (its head on the forward side) and has the colormap's colour for its
//! magnitude.

use crate::render_support;

use circumnav::field::bulk::BulkSpec;
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Orbit, Part, TargetState};
use circumnav::picture::colormap::viridis;
use circumnav::picture::{
    ArrowMode, ColorScale, Quiver, QuiverGrid, QuiverStyle, Scene, WorldFrame, WorldView,
};
use glam::DVec2;
use render_support::*;

fn check(orbit: Orbit, scale: ColorScale) {
    let config = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(4.0),
            orbit,
            ..GuidanceParams::default()
        },
        vehicle_speed: 1.0,
        ..FieldConfig::default()
    };
    let target = TargetState::default();
    let size = [800u32, 800u32];
    let view = WorldView::from_extent(-10.0, 10.0, -10.0, 10.0);
    let grid = QuiverGrid::covering(&view, 8);
    let style = QuiverStyle {
        arrows: ArrowMode::Unit,
        color_scale: scale,
        ..QuiverStyle::default()
    };
    let spec = BulkSpec {
        config: &config,
        target,
        law: LawKind::GvfSum.law(),
        part: Part::Circulation,
    };
    let quiver = Quiver::compute(&spec, &grid, &style).expect("quiver");
    let range = quiver.color_range;
    let len_px = quiver.arrow_length() / 20.0 * 800.0;
    let mut r = offscreen(size[0], size[1]);
    let img = r
        .render(&plain(WorldFrame {
            view,
            quiver: Some(quiver),
            scene: Scene::default(),
        }))
        .expect("render");
    let mut failures = Vec::new();
    for j in 0..8 {
        for i in 0..8 {
            let p = grid.point(i, j);
            // The f64 field, straight from src/field.
            let v = config
                .part(LawKind::GvfSum.law(), Part::Circulation, &target, p)
                .expect("circulation exists for gvf-sum");
            // Circulation: (2 d_y, −2 d_x) clockwise, its negative ccw.
            let sign = if orbit == Orbit::Cw { 1.0 } else { -1.0 };
            let closed = sign * DVec2::new(2.0 * p.y, -2.0 * p.x);
            assert!(
                (v - closed).length() < 1e-9,
                "field {v} vs closed form {closed}"
            );
            let dir = v.normalize_or_zero();
            // Screen direction: y flips.
            let (dx, dy) = (dir.x as f32, -dir.y as f32);
            let (nx, ny) = (-dy, dx);
            let (cx, cy) = to_px(&view, size, p);
            let at = |along: f32, across: f32| {
                pixel(
                    &img,
                    cx + dx * along * len_px + nx * across * len_px,
                    cy + dy * along * len_px + ny * across * len_px,
                )
            };
            let expected = viridis(scale.normalize(v.length() as f32, range));
            // Shaft centre, both halves: the magnitude's colour.
            for along in [-0.3, -0.1, 0.1] {
                let px = at(along, 0.0);
                if color_diff(px, expected) > 3 {
                    failures.push(format!(
                        "arrow ({i},{j}) at {p}: shaft pixel {px:?} is not {expected:?}"
                    ));
                }
            }
            // Head (forward side, off the shaft's axis): coloured; the
            // mirrored point behind the middle: background.
            for across in [-0.085, 0.085] {
                let head = at(0.22, across);
                if color_diff(head, expected) > 3 {
                    failures.push(format!(
                        "arrow ({i},{j}) at {p}: no head forward (pixel {head:?})"
                    ));
                }
                let tail = at(-0.22, across);
                if !is_background(tail, 2) {
                    failures.push(format!(
                        "arrow ({i},{j}) at {p}: head drawn backward (pixel {tail:?})"
                    ));
                }
            }
        }
    }
    if !failures.is_empty() {
        dump(&img, &format!("circulation_{orbit:?}_{scale:?}.png"));
        panic!("{} failures:\n{}", failures.len(), failures.join("\n"));
    }
}

#[test]
fn clockwise_log_scale() {
    check(Orbit::Cw, ColorScale::Log);
}

#[test]
fn counter_clockwise_linear_scale() {
    check(Orbit::Ccw, ColorScale::Linear);
}
