//! A researcher's own `GuidanceLaw` (as `examples/custom_law.rs` writes
//! one) works everywhere a built-in one does, not only in `World`: the
//! batch evaluator and the quiver show its field (and refuse the parts it
//! has not), the app's quiver picker offers it, the scene draws its flight
//! in the first custom law's colour (its own: no built-in law's, whatever
//! its place), and a recording logs its flight and its quiver (read back
//! with the official reader).

use crate::render_support;
use crate::rerun_common;
use circumnav::choice::Choice as _;

use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use circumnav::field::bulk::{BulkError, BulkSpec};
use circumnav::field::{
    BuiltinLaw, FieldConfig, GuidanceLaw, LawKind, LawSample, Orbit, Part, TargetState,
};
use circumnav::picture::palette::{self, LawHue};
use circumnav::picture::scene::{Geometry, Role, Scene, Trails};
use circumnav::picture::{Quiver, QuiverGrid, QuiverStyle, WorldFrame, WorldView};
use circumnav::record::{FieldOptions, RecordOptions, Recorder, Sink};
use circumnav::sim::{FlightId, Scenario, World};
use glam::DVec2;

/// Flies along the standoff circle at the vehicle's speed, turning in by
/// `tanh(e / r)` of it where the radial error is `e`, plus the target's
/// velocity: no built-in law's field.
struct SpiralIn;

const NAME: &str = "spiral-in";

impl GuidanceLaw for SpiralIn {
    fn name(&self) -> &str {
        NAME
    }

    fn law_vector(&self, config: &FieldConfig, target: &TargetState, p: DVec2) -> LawSample {
        let g = &config.guidance;
        let d = p - target.position;
        let radial = d.normalize_or_zero();
        let sign = if g.orbit == Orbit::Ccw { 1.0 } else { -1.0 };
        let along = sign * radial.perp();
        // A circle-only law: no vector on another path.
        let Some(r) = config.circle_radius() else {
            return LawSample {
                vector: DVec2::ZERO,
                exact_fallback: false,
            };
        };
        let e = d.length() - r;
        let turn_in = (e / r).tanh();
        LawSample {
            vector: config.vehicle_speed * (along - turn_in * radial) + target.velocity,
            exact_fallback: false,
        }
    }
}

/// The scenario's built-in laws, then the custom one (law index 3).
fn world(s: &Scenario) -> World {
    let mut laws: Vec<Box<dyn GuidanceLaw>> = s
        .laws
        .iter()
        .map(|&k| Box::new(BuiltinLaw(k)) as Box<dyn GuidanceLaw>)
        .collect();
    laws.push(Box::new(SpiralIn));
    World::with_laws(s, laws)
}

fn preset(name: &str) -> Scenario {
    circumnav::presets::load_scenario(name)
        .expect("preset")
        .scenario
}

fn angle(v: DVec2) -> f64 {
    v.y.atan2(v.x)
}

fn angle_between(a: DVec2, b: DVec2) -> f64 {
    circumnav::field::wrap_angle(angle(a) - angle(b)).abs()
}

#[test]
fn batch_and_quiver_show_a_custom_laws_field() {
    let s = preset("seed-obstacles");
    let mut w = world(&s);
    w.record_series();
    for _ in 0..300 {
        w.step();
    }
    let (config, target) = (w.field_config(), w.target());
    let c = target.position;
    let view = WorldView::from_extent(c.x - 16.0, c.x + 16.0, c.y - 16.0, c.y + 16.0);
    let grid = QuiverGrid::covering(&view, 12);
    let spec = |law: &'static dyn GuidanceLaw, part| BulkSpec {
        config,
        target,
        law,
        part,
    };
    static SPIRAL: SpiralIn = SpiralIn;

    // The parts a custom law has, and not the GVF-only ones.
    let (xs, ys) = grid.points_f32();
    let (mut ux, mut uy) = (vec![0.0f32; xs.len()], vec![0.0f32; xs.len()]);
    for part in [Part::Convergence, Part::Circulation, Part::TimeVarying] {
        let r = spec(&SPIRAL, part).eval(&xs, &ys, &mut ux, &mut uy);
        assert!(
            matches!(r, Err(BulkError::PartNotForLaw { .. })),
            "{part:?}: {r:?}"
        );
        let q = Quiver::compute(&spec(&SPIRAL, part), &grid, &QuiverStyle::default());
        assert!(q.is_err(), "{part:?}: a quiver of a part the law has not");
    }

    // The quiver's arrows are the law's total field (Eq. 22) at the grid
    // points, not a built-in law's.
    let quiver = Quiver::compute(&spec(&SPIRAL, Part::Total), &grid, &QuiverStyle::default())
        .expect("quiver of a custom law");
    let builtin = Quiver::compute(
        &spec(LawKind::GvfNormalized.law(), Part::Total),
        &grid,
        &QuiverStyle::default(),
    )
    .expect("quiver");
    assert_eq!(quiver.arrows.len(), 144);
    let mut differ = 0;
    for (a, b) in quiver.arrows.iter().zip(&builtin.arrows) {
        let p = DVec2::new(f64::from(a.position[0]), f64::from(a.position[1]));
        let (want, _) = config.total(&SpiralIn, &target, p);
        let got = DVec2::new(f64::from(a.vector[0]), f64::from(a.vector[1]));
        assert!(
            (got - want).length() <= 1e-6 * want.length().max(1.0),
            "at {p}: arrow {got}, the law's total field {want}"
        );
        let other = DVec2::new(f64::from(b.vector[0]), f64::from(b.vector[1]));
        if angle_between(got, other) > 0.2 {
            differ += 1;
        }
    }
    assert!(
        differ > 20,
        "only {differ} of 144 arrows differ from gvf-normalized's"
    );

    // Drawn: each full arrow's middle (on its shaft) shows the arrow's
    // colour.
    let arrows = quiver.arrows.clone();
    let frame = WorldFrame {
        view,
        quiver: Some(quiver.clone()),
        scene: Scene::default(),
    };
    let size = [480, 480];
    let mut r = render_support::offscreen(size[0], size[1]);
    let img = r.render(&render_support::plain(frame)).expect("render");
    let mut shown = 0;
    for a in &arrows {
        let p = DVec2::new(f64::from(a.position[0]), f64::from(a.position[1]));
        let (x, y) = render_support::to_px(&view, size, p);
        let want = quiver.color(a.magnitude);
        if render_support::color_diff(
            render_support::pixel(&img, x, y),
            [want[0], want[1], want[2]],
        ) <= 24
        {
            shown += 1;
        }
    }
    if shown < 140 {
        render_support::dump(&img, "custom-law-quiver.png");
    }
    assert!(shown >= 140, "{shown} of 144 arrows drawn in their colour");

    // Its flight, in the first custom law's colour, in the legend.
    let scene = Scene::world(&w, Trails::Series, true);
    let id = FlightId { law: 3, vehicle: 0 };
    assert_eq!(w.flights()[3].id, id);
    let want = LawHue::Custom(0).color();
    assert_eq!(palette::flight_color(&w, id), want);
    let vehicle: Vec<_> = scene.items_of(Role::Vehicle(id)).collect();
    assert_eq!(vehicle.len(), 1);
    assert_eq!(vehicle[0].color, want);
    assert!(matches!(vehicle[0].shape, Geometry::Marker { .. }));
    assert_eq!(scene.items_of(Role::Trail(id)).count(), 1);
    assert!(scene.legend.contains(&(NAME.to_owned(), want)));
    let others: Vec<_> = LawKind::ALL
        .iter()
        .copied()
        .map(|law| palette::to_u8(palette::law_color(law)))
        .collect();
    assert!(!others.contains(&palette::to_u8(want)), "{others:?}");
}

#[test]
fn the_apps_quiver_picker_offers_a_flown_custom_law() {
    use circumnav::ui::state::{quiver_law, quiver_law_names, quiver_part};
    let w = world(&preset("seed-pulse"));
    let names = quiver_law_names(&w);
    assert!(names.iter().any(|n| n == NAME), "{names:?}");
    let law = quiver_law(&w, NAME);
    assert_eq!(law.name(), NAME);
    assert!(law.builtin().is_none(), "the flown custom law itself");
    assert_eq!(quiver_part(law, Part::Circulation), Part::Total);
    assert_eq!(quiver_part(law, Part::Repulsion), Part::Repulsion);
}

#[test]
fn a_recording_logs_a_custom_laws_flight_and_quiver() {
    let dir = rerun_common::Scratch::new("custom-law");
    let rrd = dir.path("custom.rrd");
    let mut s = preset("seed-pulse");
    s.duration_s = 20.0;
    let steps = (s.duration_s / s.dt_s).round() as u64;
    let options = RecordOptions {
        sink: Sink::File(rrd.clone()),
        field: FieldOptions {
            grid: 8,
            every_s: 5.0,
            ..FieldOptions::default()
        },
    };
    let interrupt = Arc::new(AtomicBool::new(false));

    // A part the law has not is refused before anything is flown.
    let convergence = RecordOptions {
        sink: Sink::File(dir.path("refused.rrd")),
        field: FieldOptions {
            law: Some(LawKind::GvfSum),
            part: Part::Convergence,
            ..options.field
        },
    };
    let refused = Recorder::open(convergence, &s, Arc::clone(&interrupt))
        .expect("open")
        .with_field_law(Box::new(SpiralIn));
    assert!(refused.is_err(), "a custom law's convergence part");

    let mut w = world(&s);
    w.record_series();
    let summary = Recorder::open(options, &s, interrupt)
        .expect("open")
        .with_field_law(Box::new(SpiralIn))
        .expect("a custom law's total field")
        .fly(&mut w)
        .expect("record");
    assert_eq!(summary.steps, steps);
    rerun_common::assert_verified(&rrd);

    // The custom flight has its entities, one row per step, and its
    // radial error is the world's to the bit.
    let rec = rerun_common::read(&rrd);
    for path in rerun_common::per_step_entities(&[NAME]) {
        rec.assert_one_row_per_step(&path, steps);
    }
    let bits: Vec<(i64, u64)> = w.flights()[3]
        .series()
        .iter()
        .enumerate()
        .map(|(k, x)| (k as i64 + 1, x.radial_error.to_bits()))
        .collect();
    assert_eq!(rec.radial_error_bits.get(NAME), Some(&bits));

    // In the first custom law's colour.
    let colours = rerun_common::static_colours(&rrd);
    let want = palette::to_u8(LawHue::Custom(0).color());
    let vehicle = format!("/world/vehicles/{NAME}");
    assert_eq!(colours[&vehicle]["Points2D:colors"], vec![want]);
    assert_eq!(
        colours[&format!("/plots/radial_error/{NAME}")]["SeriesLines:colors"],
        vec![want]
    );

    // The quiver is the custom law's field: at t = 0 each arrow, centred
    // on its grid point, points along the law's total field there.
    let rows = rerun_common::arrows(&rrd, "/world/field");
    let logged: Vec<i64> = rows.iter().map(|r| r.0).collect();
    assert_eq!(logged, vec![0, 50, 100, 150, 200]);
    let (_, origins, vectors) = &rows[0];
    assert_eq!(vectors.len(), 64);
    let start = world(&s);
    let (config, target) = (start.field_config(), start.target());
    for (o, v) in origins.iter().zip(vectors) {
        let v = DVec2::new(f64::from(v[0]), f64::from(v[1]));
        let mid = DVec2::new(f64::from(o[0]), f64::from(o[1])) + 0.5 * v;
        let (want, _) = config.total(&SpiralIn, &target, mid);
        assert!(
            angle_between(v, want) < 1e-3,
            "at {mid}: logged {v}, the law's field {want}"
        );
    }
}
