//! Arrows too small to show a head change their level of detail (full
//! arrows → needles → per-pixel splats) but keep showing the field: at
//! 1024² in 512 pixels every pixel of the plot has the colour of the
//! circulation magnitude there.

use crate::render_support;

use circumnav::field::bulk::BulkSpec;
use circumnav::field::{FieldConfig, LawKind, Part, TargetState};
use circumnav::picture::colormap::viridis;
use circumnav::picture::quiver::Lod;
use circumnav::picture::{
    ArrowMode, ColorScale, Quiver, QuiverGrid, QuiverStyle, Scene, WorldFrame, WorldView,
};
use glam::DVec2;
use render_support::*;

#[test]
fn lod_levels_and_splat_colours() {
    let config = FieldConfig {
        vehicle_speed: 1.0,
        ..FieldConfig::default()
    };
    let view = WorldView::from_extent(-10.0, 10.0, -10.0, 10.0);
    let size = [512u32, 512u32];
    let mut r = offscreen(size[0], size[1]);
    let style = QuiverStyle {
        arrows: ArrowMode::Unit,
        color_scale: ColorScale::Linear,
        color_range: Some([0.0, 30.0]),
        ..QuiverStyle::default()
    };
    let spec = BulkSpec {
        config: &config,
        target: TargetState::default(),
        law: LawKind::GvfSum.law(),
        part: Part::Circulation,
    };
    for (n, lod) in [(64u32, Lod::Full), (128, Lod::Needle), (1024, Lod::Fill)] {
        let quiver =
            Quiver::compute(&spec, &QuiverGrid::covering(&view, n), &style).expect("quiver");
        let range = quiver.color_range;
        let img = r
            .render(&plain(WorldFrame {
                view,
                quiver: Some(quiver),
                scene: Scene::default(),
            }))
            .expect("render");
        let wr = r.world_renderer().expect("installed");
        assert_eq!(wr.arrow_lod(), lod, "grid {n}");
        assert_eq!(wr.arrow_count(), n * n);
        if lod != Lod::Fill {
            continue;
        }
        let mut bad = Vec::new();
        for j in (3..509).step_by(7) {
            for i in (3..509).step_by(7) {
                let (x, y) = (i as f32 + 0.5, j as f32 + 0.5);
                let w = DVec2::new(
                    -10.0 + 20.0 * f64::from(x) / 512.0,
                    10.0 - 20.0 * f64::from(y) / 512.0,
                );
                let m = 2.0 * w.length() as f32; // |V_circ| = 2ρ
                let want = viridis(ColorScale::Linear.normalize(m, range));
                let got = pixel(&img, x, y);
                if color_diff(got, want) > 6 {
                    bad.push(format!("pixel ({i},{j}) at {w}: {got:?} vs {want:?}"));
                }
            }
        }
        if !bad.is_empty() {
            dump(&img, "lod_splat.png");
            panic!(
                "{} of 5184 pixels off:\n{}",
                bad.len(),
                bad[..bad.len().min(20)].join("\n")
            );
        }
    }
}
