//! The golden scene's comparison notices a missing part: the figure of
//! `circumnav field` rendered again with one vehicle marker, the target's
//! marker, one trail or one obstacle (with its label) left out of its
//! scene fails the same comparison `render_golden_scene` makes, while the
//! figure unchanged passes it. The scene is rebuilt here from the flown
//! world by `Scene::world`, and the rebuilt whole scene must equal the
//! command's, so each variant is that picture minus one part (its role).

use crate::picture_support;
use crate::render_support;

use circumnav::picture::scene::{Role, Scene, Trails};
use circumnav::picture::{Figure, WorldFrame, WorldView};
use circumnav::sim::{FlightId, World};
use picture_support::{LIMITS, compare};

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

/// The scene of `world` with trails and the grid of `view` (what the
/// command draws), without the parts of `missing`.
fn scene_without(world: &World, view: &WorldView, missing: Option<Role>) -> Scene {
    let mut s = Scene::world(world, Trails::Series, true);
    s.grid(view);
    if let Some(role) = missing {
        s.retain(|r| r != role);
    }
    s
}

fn flight(law: usize) -> FlightId {
    FlightId { law, vehicle: 0 }
}

/// The command's figure, the flown world and the golden image.
fn setup() -> (Figure, World, image::RgbaImage) {
    let png = std::env::temp_dir().join("circumnav-unused.png");
    let (figure, arrows) =
        circumnav::cli::field::command::figure(&render_support::golden_args(png)).expect("figure");
    assert_eq!(arrows, 24 * 24);
    let world = flown_world();
    assert_eq!(
        scene_without(&world, &figure.frame.view, None),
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
fn each_fails(parts: &[Role]) {
    let (figure, world, golden) = setup();
    let mut passed = Vec::new();
    for &p in parts {
        let img = render(&figure, scene_without(&world, &figure.frame.view, Some(p)));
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
    let img = render(&figure, scene_without(&world, &figure.frame.view, None));
    let d = compare(&img, &golden, &LIMITS).unwrap_or_else(|why| {
        render_support::dump(&img, "golden-unchanged.png");
        panic!("the unchanged figure fails: {why}")
    });
    println!("unchanged: {d}");
}

#[test]
fn without_a_vehicle_marker_fails() {
    each_fails(&[
        Role::Vehicle(flight(0)),
        Role::Vehicle(flight(1)),
        Role::Vehicle(flight(2)),
    ]);
}

#[test]
fn without_the_target_fails() {
    each_fails(&[Role::Target]);
}

#[test]
fn without_a_trail_fails() {
    each_fails(&[
        Role::Trail(flight(0)),
        Role::Trail(flight(1)),
        Role::Trail(flight(2)),
        Role::TargetTrail,
    ]);
}

#[test]
fn without_an_obstacle_fails() {
    each_fails(&[Role::Obstacle(0), Role::Obstacle(1)]);
}
