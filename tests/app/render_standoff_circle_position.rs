//! The standoff circle is drawn where it should be: along 24 rays from the
//! target, the dark ring crosses at the radius (±1.5 px), and nowhere else.

use crate::render_support;

use circumnav::picture::{Scene, WorldFrame, WorldView};
use glam::DVec2;
use render_support::*;

#[test]
fn standoff_circle_at_its_radius() {
    let size = [800u32, 800u32];
    let view = WorldView::from_extent(-10.0, 10.0, -10.0, 10.0);
    let center = DVec2::new(2.0, -1.5);
    let r = 6.0;
    let mut scene = Scene::default();
    scene.standoff(center, r);
    let mut renderer = offscreen(size[0], size[1]);
    let img = renderer
        .render(&plain(WorldFrame {
            view,
            quiver: None,
            scene,
        }))
        .expect("render");
    let px_per_world = 800.0 / 20.0;
    let (cx, cy) = to_px(&view, size, center);
    let mut failures = Vec::new();
    for k in 0..24 {
        let a = k as f32 / 24.0 * std::f32::consts::TAU;
        let (dx, dy) = (a.cos(), -a.sin());
        // Walk out from the centre in quarter pixels; record dark samples.
        let dark: Vec<f32> = (0..(10.0 * px_per_world * 4.0) as i32)
            .map(|s| s as f32 / 4.0)
            .filter(|&d| {
                let (x, y) = (cx + dx * d, cy + dy * d);
                x >= 0.0 && y >= 0.0 && x < 800.0 && y < 800.0 && {
                    let p = pixel(&img, x, y);
                    p[0] < 100 && p[1] < 100 && p[2] < 100
                }
            })
            .collect();
        let expect = (r as f32) * px_per_world;
        match (dark.first(), dark.last()) {
            (Some(&lo), Some(&hi)) => {
                let mid = 0.5 * (lo + hi);
                if (mid - expect).abs() > 1.5 || hi - lo > 4.0 {
                    failures.push(format!(
                        "ray {k}: ring spans {lo}..{hi} px, expected around {expect} px"
                    ));
                }
            }
            _ => failures.push(format!("ray {k}: no ring found")),
        }
    }
    if !failures.is_empty() {
        dump(&img, "standoff.png");
        panic!("{}", failures.join("\n"));
    }
}
