//! The golden scene's comparison notices a missing part: the figure of
//! `circumnav field` rendered again with one vehicle marker, the target's
//! marker, one trail or one obstacle left out of its scene fails the same
//! comparison `render_golden_scene` makes, while the figure unchanged
//! passes it. The scene is rebuilt here from the flown world with the
//! scene's own helpers, and the rebuilt whole scene must equal the
//! command's, so each variant is that picture minus one part.

mod picture_support;
mod render_support;

use circumnav::render::Scene;
use circumnav::render::offscreen::Figure;
use circumnav::render::{WorldFrame, palette};
use circumnav::sim::World;
use glam::DVec2;
use picture_support::{LIMITS, compare};

/// One part of the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Part {
    /// Flight `i`'s vehicle marker.
    Vehicle(usize),
    /// Flight `i`'s trail.
    Trail(usize),
    /// The target's marker.
    Target,
    /// The target's trail.
    TargetTrail,
    /// Obstacle `i`.
    Obstacle(usize),
}

/// The world `circumnav field --time 60 --trajectory` draws.
fn flown_world() -> World {
    let scenario = circumnav::presets::load_scenario("seed-obstacles")
        .expect("preset")
        .scenario;
    let mut world = World::new(&scenario);
    world.record_series();
    for _ in 0..(render_support::GOLDEN_TIME_S / scenario.dt_s).round() as u64 {
        world.step();
    }
    world
}

/// The scene of `world` with trails, built part by part (in the order of
/// `Scene::from_world`), without `missing`.
fn scene_without(world: &World, missing: Option<Part>) -> Scene {
    let mut s = Scene::default();
    let scenario = world.scenario();
    let target = world.target();
    for (i, o) in scenario.obstacles.iter().enumerate() {
        if missing != Some(Part::Obstacle(i)) {
            s.obstacle(o);
        }
    }
    s.standoff(target.position, scenario.path_scale());
    let target_trail: Vec<DVec2> = if missing == Some(Part::TargetTrail) {
        Vec::new()
    } else {
        std::iter::once(scenario.target.start)
            .chain(world.flights()[0].series().iter().map(|x| x.target))
            .collect()
    };
    // A marker is cut from what its helper added: the helper's lines are
    // the trail, its markers the marker.
    let markers = s.markers.len();
    s.target(target.position, &target_trail);
    if missing == Some(Part::Target) {
        s.markers.truncate(markers);
    }
    for (i, f) in world.flights().iter().enumerate() {
        let trail: Vec<DVec2> = if missing == Some(Part::Trail(i)) {
            Vec::new()
        } else {
            std::iter::once(scenario.vehicle.start)
                .chain(f.series().iter().map(|x| x.position))
                .collect()
        };
        let markers = s.markers.len();
        s.vehicle(
            f.vehicle.position,
            f.vehicle.heading,
            &trail,
            palette::law_color_by_name(f.name(), i),
        );
        if missing == Some(Part::Vehicle(i)) {
            s.markers.truncate(markers);
        }
    }
    s
}

/// The command's figure, the flown world and the golden image.
fn setup() -> (Figure, World, image::RgbaImage) {
    let png = std::env::temp_dir().join("circumnav-unused.png");
    let (figure, arrows) =
        circumnav::render::cli::figure(&render_support::golden_args(png)).expect("figure");
    assert_eq!(arrows, 24 * 24);
    let world = flown_world();
    assert_eq!(
        scene_without(&world, None),
        figure.frame.scene,
        "the scene rebuilt here is not the command's: the variants would not be the same \
         picture minus one part"
    );
    let golden = image::open(render_support::golden_path())
        .expect("golden image")
        .to_rgba8();
    (figure, world, golden)
}

/// The figure with its scene replaced by `scene`, rendered.
fn render(figure: &Figure, scene: Scene) -> image::RgbaImage {
    let mut f = figure.clone();
    f.frame = std::sync::Arc::new(WorldFrame {
        view: figure.frame.view,
        quiver: figure.frame.quiver.clone(),
        scene,
    });
    let (w, h) = (480, 480);
    let mut r = render_support::offscreen(w, h);
    r.render(&f).expect("render")
}

/// Renders the figure without each of `parts`: every one must fail the
/// comparison; the measured differences are printed.
fn each_fails(parts: &[Part]) {
    let (figure, world, golden) = setup();
    let mut passed = Vec::new();
    for &p in parts {
        let img = render(&figure, scene_without(&world, Some(p)));
        match compare(&img, &golden, &LIMITS) {
            Ok(d) => {
                render_support::dump(&img, &format!("golden-without-{p:?}.png"));
                passed.push(format!("{p:?}: {d}"));
            }
            Err(why) => println!("without {p:?}: fails as it should: {why}"),
        }
    }
    assert!(
        passed.is_empty(),
        "the golden comparison does not notice a missing part:\n{}",
        passed.join("\n")
    );
}

#[test]
fn the_figure_unchanged_passes() {
    let (figure, world, golden) = setup();
    let img = render(&figure, scene_without(&world, None));
    let d = compare(&img, &golden, &LIMITS).unwrap_or_else(|why| {
        render_support::dump(&img, "golden-unchanged.png");
        panic!("the unchanged figure fails: {why}")
    });
    println!("unchanged: {d}");
}

#[test]
fn without_a_vehicle_marker_fails() {
    each_fails(&[Part::Vehicle(0), Part::Vehicle(1), Part::Vehicle(2)]);
}

#[test]
fn without_the_target_fails() {
    each_fails(&[Part::Target]);
}

#[test]
fn without_a_trail_fails() {
    each_fails(&[
        Part::Trail(0),
        Part::Trail(1),
        Part::Trail(2),
        Part::TargetTrail,
    ]);
}

#[test]
fn without_an_obstacle_fails() {
    each_fails(&[Part::Obstacle(0), Part::Obstacle(1)]);
}
