//! The number of arrows drawn equals the grid: one instance per grid point,
//! and as many separate arrow shapes in the read-back picture (even grids:
//! an odd one puts a point on the target, where the field is zero and no
//! arrow is drawn).

use crate::render_support;

use circumnav::field::bulk::BulkSpec;
use circumnav::field::{FieldConfig, GuidanceParams, LawKind, Part, TargetState};
use circumnav::picture::{
    ArrowMode, Quiver, QuiverGrid, QuiverStyle, Scene, WorldFrame, WorldView,
};
use render_support::*;

/// Connected components (4-neighbour) of non-background pixels.
fn blobs(img: &image::RgbaImage) -> usize {
    let (w, h) = (img.width() as usize, img.height() as usize);
    let ink: Vec<bool> = img.pixels().map(|p| !is_background(p.0, 8)).collect();
    let mut seen = vec![false; w * h];
    let mut count = 0;
    for start in 0..w * h {
        if !ink[start] || seen[start] {
            continue;
        }
        count += 1;
        let mut stack = vec![start];
        seen[start] = true;
        while let Some(k) = stack.pop() {
            let (x, y) = (k % w, k / w);
            let mut push = |n: usize| {
                if ink[n] && !seen[n] {
                    seen[n] = true;
                    stack.push(n);
                }
            };
            if x > 0 {
                push(k - 1);
            }
            if x + 1 < w {
                push(k + 1);
            }
            if y > 0 {
                push(k - w);
            }
            if y + 1 < h {
                push(k + w);
            }
        }
    }
    count
}

#[test]
fn arrows_drawn_equal_grid_points() {
    let config = FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(3.0),
            ..GuidanceParams::default()
        },
        vehicle_speed: 1.0,
        ..FieldConfig::default()
    };
    let mut r = offscreen(600, 600);
    let view = WorldView::from_extent(-10.0, 10.0, -10.0, 10.0);
    for (n, law, part) in [
        (6, LawKind::GvfNormalized, Part::Total),
        (12, LawKind::Lyapunov, Part::Law),
        (16, LawKind::GvfSum, Part::Circulation),
    ] {
        let spec = BulkSpec {
            config: &config,
            target: TargetState::default(),
            law: law.law(),
            part,
        };
        let style = QuiverStyle {
            arrows: ArrowMode::Unit,
            length_fraction: 0.7,
            ..QuiverStyle::default()
        };
        let quiver =
            Quiver::compute(&spec, &QuiverGrid::covering(&view, n), &style).expect("quiver");
        assert_eq!(quiver.arrows.len(), (n * n) as usize);
        let img = r
            .render(&plain(WorldFrame {
                view,
                quiver: Some(quiver),
                scene: Scene::default(),
            }))
            .expect("render");
        let drawn = r.world_renderer().expect("installed").arrow_count();
        assert_eq!(drawn, n * n, "instances drawn for grid {n}");
        let found = blobs(&img);
        if found != (n * n) as usize {
            dump(&img, &format!("count_{n}.png"));
        }
        assert_eq!(
            found,
            (n * n) as usize,
            "separate arrows in the picture, grid {n}"
        );
    }
}
