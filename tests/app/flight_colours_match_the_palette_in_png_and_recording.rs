//! One palette, a colour per law: a flight has its law's colour in a PNG
//! and in a recording, whatever the law's place in the scenario's list
//! (gvf-normalized is orange in both, on `seed-obstacles`, where it is the
//! second law, and on `figure8`, where it is the first; it was blue in
//! recordings once, and red on `figure8` while colours followed the
//! place). The PNG is read back pixel by pixel at each vehicle's marker;
//! the recording is read back with the official reader
//! (`rerun.experimental.RrdReader`, see `tests/rerun_common`): each
//! flight's vehicle, heading, plot lines and metric series, the target and
//! the path.

use crate::render_support;
use crate::rerun_common;
use circumnav::choice::Choice as _;

use circumnav::field::LawKind;
use circumnav::picture::Figure;
use circumnav::picture::palette::{self, Rgba};
use circumnav::sim::World;

/// The palette's colour of `law`'s first vehicle, 8-bit.
fn law_u8(law: LawKind) -> [u8; 4] {
    palette::to_u8(palette::law_color(law))
}

/// The law a flight flies (every flight here flies a built-in one).
fn kind(f: &circumnav::sim::Flight) -> LawKind {
    f.law().builtin().expect("a built-in law")
}

fn close(a: [u8; 4], b: [u8; 4], tol: u8) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= tol)
}

#[test]
fn the_palette_tells_the_flights_apart() {
    let mut c: Vec<[u8; 4]> = LawKind::ALL.iter().copied().map(law_u8).collect();
    c.push(palette::to_u8(palette::LawHue::Custom(0).color()));
    for (i, a) in c.iter().enumerate() {
        for b in &c[i + 1..] {
            assert!(!close(*a, *b, 48), "two laws look alike: {c:?}");
        }
    }
    assert_eq!(law_u8(LawKind::GvfNormalized), [230, 115, 0, 255], "orange");
}

/// Where each vehicle of `args`'s picture stands, in pixels of the PNG,
/// and the picture itself.
fn vehicles_in_png(
    args: &circumnav::cli::field::command::FieldArgs,
    size: [u32; 2],
) -> (World, Vec<[f32; 2]>, image::RgbaImage) {
    let summary = circumnav::cli::field::command::run(args).expect("field command");
    let png = args.png.as_ref().expect("a PNG");
    let img = image::open(png).expect("the PNG").to_rgba8();
    let _ = std::fs::remove_file(png);
    let scenario = circumnav::presets::load_scenario(&args.scenario)
        .expect("preset")
        .scenario;
    let mut world = World::new(&scenario);
    for _ in 0..(args.time / scenario.dt_s).round() as u64 {
        world.step();
    }
    let [left, top, ..] = Figure::plot_area(size, true, true);
    let plot = Figure::plot_size(size, true, true);
    let at = world
        .flights()
        .iter()
        .map(|f| {
            let [x, y] = summary.view.to_pixels(plot, f.vehicle.position);
            [left + x, top + y]
        })
        .collect();
    (world, at, img)
}

fn apart(at: &[[f32; 2]], px: f32) -> bool {
    at.iter().enumerate().all(|(i, a)| {
        at[i + 1..]
            .iter()
            .all(|b| (a[0] - b[0]).hypot(a[1] - b[1]) > px)
    })
}

#[test]
fn png_vehicles_are_drawn_in_their_palette_colour() {
    let png = std::env::temp_dir().join(format!("circumnav-colours-{}.png", std::process::id()));
    let mut args = render_support::golden_args(png);
    let size = [480, 480];
    assert_eq!(args.size, [480, 480]);
    // A time at which no marker covers another's anchor (a marker's rim
    // reaches 11 px from its anchor; two of the golden scene's vehicles
    // stand 7 px apart at 60 s, 19 px at 270 s).
    args.time = 270.0;
    let (world, at, img) = vehicles_in_png(&args, size);
    assert_eq!(at.len(), 3);
    assert!(
        apart(&at, 14.0),
        "the vehicles overlap in the picture: {at:?}"
    );
    check_vehicle_pixels(&world, &at, &img);
}

/// Each vehicle's marker is filled with its law's colour.
fn check_vehicle_pixels(world: &World, at: &[[f32; 2]], img: &image::RgbaImage) {
    for (f, [x, y]) in world.flights().iter().zip(at) {
        let want = law_u8(kind(f));
        // The marker's anchor and its 8 neighbours lie inside the heading
        // triangle, filled in the flight's colour.
        for (dx, dy) in (-1..=1).flat_map(|dx| (-1..=1).map(move |dy| (dx, dy))) {
            let p = render_support::pixel(img, x + dx as f32, y + dy as f32);
            if !close(p, want, 3) {
                render_support::dump(img, "colours.png");
                panic!(
                    "{} (law {}): pixel {p:?} at ({x:.1}{dx:+}, {y:.1}{dy:+}), the palette says {want:?}",
                    f.name(),
                    f.id.law
                );
            }
        }
    }
}

/// On `figure8` gvf-normalized is the first law, gvf-parametric the second:
/// each still wears its own colour (orange, as on `seed-obstacles`, where
/// gvf-normalized is second), not the first and second places' colours.
#[test]
fn png_colours_follow_the_law_not_its_place() {
    let png = std::env::temp_dir().join(format!("circumnav-colours8-{}.png", std::process::id()));
    let mut args = render_support::golden_args(png);
    args.scenario = "figure8".to_owned();
    args.law = None;
    let size = args.size;
    let mut found = None;
    // A time at which the two vehicles stand apart in the picture.
    for time in [20.0, 35.0, 50.0, 65.0, 80.0] {
        args.time = time;
        let (world, at, img) = vehicles_in_png(&args, size);
        if apart(&at, 24.0) {
            found = Some((world, at, img));
            break;
        }
    }
    let (world, at, img) = found.expect("a time when figure8's vehicles stand apart");
    let laws: Vec<LawKind> = world.flights().iter().map(kind).collect();
    assert_eq!(laws, [LawKind::GvfNormalized, LawKind::GvfParametric]);
    check_vehicle_pixels(&world, &at, &img);
}

/// The vehicle, heading, plot and metric colours of every law of a
/// recording of `scenario` are the law's.
fn check_recorded_law_colours(scenario: &str, laws: &[&str]) {
    let dir = rerun_common::Scratch::new(&format!("colours-{scenario}"));
    let rrd = dir.path("c.rrd");
    let out = rerun_common::circumnav(
        &[
            "run",
            scenario,
            "--duration",
            "5",
            "--field-every",
            "0",
            "--rrd",
            rrd.to_str().expect("utf-8 path"),
        ],
        &[],
    );
    assert!(out.status.success(), "{}", rerun_common::stderr(&out));
    let colours = rerun_common::static_colours(&rrd);
    let only = |path: &str, column: &str| -> Vec<[u8; 4]> {
        colours
            .get(path)
            .and_then(|c| c.get(column))
            .cloned()
            .unwrap_or_else(|| {
                panic!(
                    "no {column} at {path}; found {:?}",
                    colours.keys().collect::<Vec<_>>()
                )
            })
    };
    for law in laws {
        let kind = circumnav::field::LawKind::ALL
            .iter()
            .copied()
            .find(|k| k.name() == *law)
            .expect("a built-in law");
        let want = vec![law_u8(kind)];
        let vehicle = format!("/world/vehicles/{law}");
        assert_eq!(
            only(&vehicle, "Points2D:colors"),
            want,
            "{scenario}: {vehicle}"
        );
        let heading = format!("{vehicle}/heading");
        assert_eq!(
            only(&heading, "Arrows2D:colors"),
            want,
            "{scenario}: {heading}"
        );
        for plot in ["radial_error", "turn_rate", "heading_error"] {
            let p = format!("/plots/{plot}/{law}");
            assert_eq!(only(&p, "SeriesLines:colors"), want, "{scenario}: {p}");
        }
    }
}

#[test]
fn recorded_colours_follow_the_law_not_its_place() {
    check_recorded_law_colours("figure8", &["gvf-normalized", "gvf-parametric"]);
}

#[test]
fn recorded_colours_are_the_palette() {
    let dir = rerun_common::Scratch::new("colours");
    let rrd = dir.path("c.rrd");
    let out = rerun_common::circumnav(
        &[
            "run",
            "seed-obstacles",
            "--duration",
            "5",
            "--field-every",
            "0",
            "--rrd",
            rrd.to_str().expect("utf-8 path"),
        ],
        &[],
    );
    assert!(out.status.success(), "{}", rerun_common::stderr(&out));
    let colours = rerun_common::static_colours(&rrd);
    let only = |path: &str, column: &str| -> Vec<[u8; 4]> {
        colours
            .get(path)
            .and_then(|c| c.get(column))
            .cloned()
            .unwrap_or_else(|| {
                panic!(
                    "no {column} at {path}; found {:?}",
                    colours.keys().collect::<Vec<_>>()
                )
            })
    };
    let u8s = |c: &[Rgba]| c.iter().map(|c| palette::to_u8(*c)).collect::<Vec<_>>();
    for law in rerun_common::LAWS {
        let kind = LawKind::ALL
            .iter()
            .copied()
            .find(|k| k.name() == law)
            .expect("a built-in law");
        let want = vec![law_u8(kind)];
        let vehicle = format!("/world/vehicles/{law}");
        assert_eq!(only(&vehicle, "Points2D:colors"), want, "{vehicle}");
        let heading = format!("{vehicle}/heading");
        assert_eq!(only(&heading, "Arrows2D:colors"), want, "{heading}");
        for plot in ["radial_error", "turn_rate", "heading_error"] {
            let p = format!("/plots/{plot}/{law}");
            assert_eq!(only(&p, "SeriesLines:colors"), want, "{p}");
        }
        let metrics: Vec<&String> = colours
            .keys()
            .filter(|p| p.starts_with("/metrics/") && p.ends_with(&format!("/{law}")))
            .collect();
        assert!(metrics.len() > 5, "{law}: metric series {metrics:?}");
        for p in metrics {
            assert_eq!(only(p, "SeriesLines:colors"), want, "{p}");
        }
    }
    assert_eq!(
        only("/world/target", "Points2D:colors"),
        u8s(&[palette::TARGET])
    );
    // The path, then the band's inner and outer edges.
    assert_eq!(
        only("/world/path", "LineStrips2D:colors"),
        u8s(&[palette::PATH, palette::BAND, palette::BAND])
    );
}
