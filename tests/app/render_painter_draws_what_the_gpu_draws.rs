//! egui's painter (the app's fallback where there is no GPU renderer)
//! draws the same picture as the GPU renderer: one world frame — the
//! obstacle preset flown to t = 60 s with trails, its scene and grid, the
//! quiver at each level of detail (full arrows a few tens of pixels long,
//! needles, pixel fills) — rendered offscreen both ways is the same image
//! within the picture tests' limits (whole image and every 16×16 window).
//! With large arrows every arrow's head and shaft are compared, so the two
//! outputs must share the arrows' proportions.

use crate::picture_support;
use crate::render_support;

use circumnav::field::Part;
use circumnav::field::bulk::BulkSpec;
use circumnav::picture::scene::{Scene, Trails};
use circumnav::picture::{ArrowMode, Quiver, QuiverGrid, QuiverStyle, WorldFrame, WorldView};
use circumnav::render::offscreen::Draw;
use circumnav::sim::World;

/// The flown world of the golden scene.
fn world() -> World {
    let scenario = circumnav::presets::load_scenario("seed-obstacles")
        .expect("preset")
        .scenario;
    let mut world = World::new(&scenario);
    world.record_series();
    for _ in 0..600 {
        world.step();
    }
    world
}

/// The frame with an `n × n` quiver of gvf-normalized's total field.
fn frame(world: &World, n: u32, arrows: ArrowMode) -> WorldFrame {
    let c = world.target().position;
    let view = WorldView::from_extent(c.x - 16.0, c.x + 16.0, c.y - 16.0, c.y + 16.0);
    let spec = BulkSpec {
        config: world.field_config(),
        target: world.target(),
        law: circumnav::field::LawKind::GvfNormalized.law(),
        part: Part::Total,
    };
    let style = QuiverStyle {
        arrows,
        ..QuiverStyle::default()
    };
    let quiver = Quiver::compute(&spec, &QuiverGrid::covering(&view, n), &style).expect("quiver");
    let mut scene = Scene::world(world, Trails::Series, true);
    scene.grid(&view);
    WorldFrame {
        view,
        quiver: Some(quiver),
        scene,
    }
}

fn both_ways(name: &str, frame: WorldFrame) {
    let mut r = render_support::offscreen(480, 480);
    let figure = render_support::plain(frame);
    let gpu = r.render_by(&figure, Draw::Gpu).expect("GPU render");
    let painter = r.render_by(&figure, Draw::Painter).expect("painter render");
    match picture_support::compare(&painter, &gpu, &picture_support::LIMITS) {
        Ok(d) => println!("{name}: {d}"),
        Err(why) => {
            render_support::dump(&gpu, &format!("{name}-gpu.png"));
            render_support::dump(&painter, &format!("{name}-painter.png"));
            panic!("{name}: the painter's picture differs from the GPU's: {why}");
        }
    }
}

#[test]
fn large_arrows_and_the_scene() {
    let w = world();
    // 12 arrows a side in 480 px: 34 px long at full length.
    both_ways("full-unit", frame(&w, 12, ArrowMode::Unit));
    both_ways("full-scaled", frame(&w, 12, ArrowMode::Scaled));
}

#[test]
fn needles_and_pixel_fills() {
    let w = world();
    // 4.7 px arrows: needles; 1.6 px: one colour per grid cell.
    both_ways("needles", frame(&w, 87, ArrowMode::Unit));
    both_ways("fills", frame(&w, 256, ArrowMode::Unit));
}
