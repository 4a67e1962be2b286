//! The renderer's GPU buffers grow by capacity: drawing the same or a
//! smaller frame again allocates nothing; only a larger one grows them.

use crate::render_support;

use circumnav::field::bulk::BulkSpec;
use circumnav::field::{FieldConfig, LawKind, Part, TargetState};
use circumnav::picture::{Quiver, QuiverGrid, QuiverStyle, Scene, WorldFrame, WorldView};
use render_support::*;

fn frame(n: u32) -> WorldFrame {
    let config = FieldConfig {
        vehicle_speed: 1.0,
        ..FieldConfig::default()
    };
    let view = WorldView::from_extent(-5.0, 5.0, -5.0, 5.0);
    let spec = BulkSpec {
        config: &config,
        target: TargetState::default(),
        law: LawKind::Lyapunov.law(),
        part: Part::Law,
    };
    let quiver = Quiver::compute(
        &spec,
        &QuiverGrid::covering(&view, n),
        &QuiverStyle::default(),
    )
    .expect("quiver");
    let mut scene = Scene::default();
    scene.standoff(glam::DVec2::ZERO, 1.0);
    WorldFrame {
        view,
        quiver: Some(quiver),
        scene,
    }
}

#[test]
fn buffers_grow_only_for_larger_frames() {
    let mut r = offscreen(200, 200);
    let growths = |r: &circumnav::render::offscreen::OffscreenRenderer| {
        r.world_renderer().expect("installed").buffer_growths()
    };
    r.render(&plain(frame(200))).expect("render");
    let after_big = growths(&r);
    for n in [200, 50, 10, 200] {
        r.render(&plain(frame(n))).expect("render");
        assert_eq!(growths(&r), after_big, "grid {n} reallocated a buffer");
        assert_eq!(r.world_renderer().expect("installed").arrow_count(), n * n);
    }
    r.render(&plain(frame(400))).expect("render");
    assert!(
        growths(&r) > after_big,
        "a 4× larger quiver must grow the buffer"
    );
}
