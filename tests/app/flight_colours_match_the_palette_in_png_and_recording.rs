//! One palette: a flight has the same colour in a PNG and in a recording,
//! the palette's colour for its `FlightId` (gvf-normalized is orange in
//! both; it was blue in recordings). The PNG is read back pixel by pixel
//! at each vehicle's marker; the recording is read back with the official
//! reader (`rerun.experimental.RrdReader`, see `tests/rerun_common`): each
//! flight's vehicle, heading, plot lines and metric series, the target and
//! the path.

use crate::render_support;
use crate::rerun_common;

use circumnav::render::Figure;
use circumnav::render::palette::{self, Rgba};
use circumnav::sim::{FlightId, World};

/// The palette's colour of the `law`-th flown law's first vehicle, 8-bit.
fn flight_u8(law: usize) -> [u8; 4] {
    palette::to_u8(palette::flight_color(FlightId { law, vehicle: 0 }))
}

fn close(a: [u8; 4], b: [u8; 4], tol: u8) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= tol)
}

#[test]
fn the_palette_tells_the_flights_apart() {
    let c: Vec<[u8; 4]> = (0..3).map(flight_u8).collect();
    for (i, a) in c.iter().enumerate() {
        for b in &c[i + 1..] {
            assert!(!close(*a, *b, 48), "two flights look alike: {c:?}");
        }
    }
    // gvf-normalized, the scenarios' second law, is orange.
    assert_eq!(c[1], [230, 115, 0, 255]);
}

/// Where each vehicle of `args`'s picture stands, in pixels of the PNG,
/// and the picture itself.
fn vehicles_in_png(
    args: &circumnav::render::cli::FieldArgs,
    size: [u32; 2],
) -> (World, Vec<[f32; 2]>, image::RgbaImage) {
    let summary = circumnav::render::cli::run(args).expect("field command");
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
    for (f, [x, y]) in world.flights().iter().zip(&at) {
        let want = flight_u8(f.id.law);
        // The marker's anchor and its 8 neighbours lie inside the heading
        // triangle, filled in the flight's colour.
        for (dx, dy) in (-1..=1).flat_map(|dx| (-1..=1).map(move |dy| (dx, dy))) {
            let p = render_support::pixel(&img, x + dx as f32, y + dy as f32);
            if !close(p, want, 3) {
                render_support::dump(&img, "colours.png");
                panic!(
                    "{} (law {}): pixel {p:?} at ({x:.1}{dx:+}, {y:.1}{dy:+}), the palette says {want:?}",
                    f.name(),
                    f.id.law
                );
            }
        }
    }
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
    for (i, law) in rerun_common::LAWS.iter().enumerate() {
        let want = vec![flight_u8(i)];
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
