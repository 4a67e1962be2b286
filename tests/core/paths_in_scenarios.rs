//! Paths of any shape as a scenario sees them (maths §10): the `[path]`
//! table, which laws fly which shapes, the default laws, the warnings, the
//! presets' flyability by the curvature rule, the direction of travel, and
//! coverage on a settled orbit.

use crate::common;
use circumnav::choice::Choice as _;

use circumnav::field::LawKind;
use circumnav::sim::{Scenario, WarningKind, World, feasibility_warnings};
use glam::DVec2;

/// A still target, seed-pulse's vehicle from (−60, 0), the given
/// `[guidance]` extras, `laws` line and `[path]` body.
fn with_path(laws: &str, guidance: &str, path: &str) -> String {
    format!(
        r#"name = "t"
dt_s = 0.1
duration_s = 400.0
{laws}

[guidance]
g = 1.0
h = 1.0
l = 1.0
plane_offset = 1.0
orbit = "ccw"
{guidance}

[path]
{path}

[vehicle]
speed = 1.0
turn_rate_max_deg_s = 20.05352282957881
start = [-60.0, 0.0]
heading_deg = 0.0
heading_mode = "bang-bang"

[target]
start = [0.0, 0.0]

[[target.legs]]
speed = 0.0
duration_s = 1.0
"#
    )
}

fn parse(text: &str) -> Result<Scenario, String> {
    Scenario::from_toml_str(text, "t.toml", "t").map_err(|e| e.to_string())
}

#[test]
fn every_pairing_the_spec_refuses_is_an_error_naming_law_and_shape() {
    for (law, shape) in [
        ("lyapunov", "shape = \"ellipse\"\na = 30.0\nb = 20.0"),
        ("lyapunov", "shape = \"gerono\"\na = 20.0"),
        (
            "gvf-parametric",
            "shape = \"superellipse\"\na = 30.0\nb = 20.0\nn = 4.0",
        ),
        ("gvf-parametric", "shape = \"cassini\"\na = 10.0\nb = 20.0"),
        (
            "gvf-sum",
            "shape = \"trefoil\"\nbig_r = 12.0\nsmall_r = 6.0",
        ),
        (
            "gvf-normalized",
            "shape = \"lissajous\"\nax = 20.0\nay = 10.0\nfx = 1.0\nfy = 2.0",
        ),
    ] {
        let text = with_path(&format!("laws = [\"{law}\"]"), "", shape);
        let err = parse(&text).expect_err(&format!("{law} on {shape}"));
        let name = shape.split('"').nth(1).expect("the test's own set-up");
        assert!(
            err.contains(law) && err.contains(name) && err.contains("laws[0]"),
            "{law} on {name}: {err}"
        );
    }
    // And the pairings it allows parse.
    for (law, shape) in [
        ("gvf-sum", "shape = \"cassini\"\na = 10.0\nb = 20.0"),
        (
            "gvf-normalized",
            "shape = \"expression\"\nphi = \"x^2 + 2*y^2 - 400\"",
        ),
        ("gvf-parametric", "shape = \"gerono\"\na = 20.0"),
        (
            "gvf-parametric",
            "shape = \"trefoil\"\nbig_r = 12.0\nsmall_r = 6.0",
        ),
    ] {
        parse(&with_path(&format!("laws = [\"{law}\"]"), "", shape))
            .unwrap_or_else(|e| panic!("{law} on {shape}: {e}"));
    }
}

#[test]
fn without_laws_a_circle_flies_the_seed_laws_and_other_shapes_every_law_that_applies() {
    let laws = |guidance: &str, path: &str| {
        parse(&with_path("", guidance, path))
            .expect("the test's own set-up")
            .laws
    };
    assert_eq!(
        laws("standoff_radius = 20.0", "shape = \"circle\""),
        LawKind::SEED.to_vec()
    );
    assert_eq!(
        laws("", "shape = \"ellipse\"\na = 30.0\nb = 20.0"),
        vec![
            LawKind::GvfSum,
            LawKind::GvfNormalized,
            LawKind::GvfParametric
        ]
    );
    assert_eq!(
        laws("", "shape = \"superellipse\"\na = 30.0\nb = 20.0\nn = 4.0"),
        vec![LawKind::GvfSum, LawKind::GvfNormalized]
    );
    assert_eq!(
        laws("", "shape = \"trefoil\"\nbig_r = 12.0\nsmall_r = 6.0"),
        vec![LawKind::GvfParametric]
    );
}

#[test]
fn a_standoff_radius_on_another_shape_is_ignored_with_a_warning() {
    let s = parse(&with_path(
        "",
        "standoff_radius = 20.0",
        "shape = \"ellipse\"\na = 30.0\nb = 20.0",
    ))
    .expect("the test's own set-up");
    let w = feasibility_warnings(&s);
    assert!(
        w.iter()
            .any(|w| w.code == WarningKind::StandoffRadiusIgnored),
        "{w:?}"
    );
    // A circle without one is an error naming it.
    let err = parse(&with_path("", "", "shape = \"circle\"")).expect_err("an error");
    assert!(err.contains("guidance.standoff_radius"), "{err}");
}

#[test]
fn shape_parameters_out_of_range_name_their_key() {
    for (path, key) in [
        ("shape = \"ellipse\"\na = 0.0\nb = 20.0", "path.a"),
        ("shape = \"ellipse\"\na = 30.0\nb = -1.0", "path.b"),
        (
            "shape = \"superellipse\"\na = 30.0\nb = 20.0\nn = 1.5",
            "path.n",
        ),
        ("shape = \"cassini\"\na = -1.0\nb = 20.0", "path.a"),
        ("shape = \"cassini\"\na = 10.0\nb = 0.0", "path.b"),
        ("shape = \"gerono\"\na = 0.0", "path.a"),
        ("shape = \"expression\"\nphi = \"x^2 + y^2 - \"", "path.phi"),
        ("shape = \"expression\"\nphi = \"x^2 + q - 1\"", "path.phi"),
        ("shape = \"expression\"\nphi = \"3\"", "path.phi"),
        // A key that belongs to another shape.
        ("shape = \"ellipse\"\na = 30.0\nb = 20.0\nn = 4.0", "path.n"),
    ] {
        let err = parse(&with_path("", "", path)).expect_err(path);
        assert!(err.contains(key) && err.contains("t.toml"), "{path}: {err}");
    }
    // The parse errors say the column.
    let err = parse(&with_path(
        "",
        "",
        "shape = \"expression\"\nphi = \"x^2 + q - 1\"",
    ))
    .expect_err("an error");
    assert!(err.contains("column"), "{err}");
}

/// The presets of maths §10 each fly without a feasibility warning: the
/// path's tightest bend is no tighter than R_min (the target still, or
/// slow enough for (v + |c|)²/(v ω_max)).
#[test]
fn the_path_presets_are_flyable_by_the_curvature_rule() {
    for name in ["figure8", "ellipse-convoy", "trefoil", "racetrack"] {
        let s = common::preset(name);
        let w = feasibility_warnings(&s);
        assert!(w.is_empty(), "{name}: {w:?}");
        let r_min = s.vehicle.speed / s.vehicle.turn_rate_max_rad_s;
        let bend = s
            .geometry()
            .min_radius_of_curvature()
            .expect("the test's own set-up");
        assert!(bend >= r_min, "{name}: {bend} < {r_min}");
        if name == "figure8" {
            // The issue: Gerono a = 20's tightest bend is about 1.46 R_min.
            // Independently, numpy's finite differences over 400 000
            // points of (a cos t, a sin t cos t) give 4.17511 against
            // R_min = 1/0.35: 1.46129.
            common::assert_close(bend / r_min, 1.4613, 5e-4, "figure8 bend / R_min");
        }
    }
    // One bend too tight: the same Gerono at a = 10 (bend 2.09 < 2.857).
    let s =
        parse(&with_path("", "", "shape = \"gerono\"\na = 10.0")).expect("the test's own set-up");
    let w = feasibility_warnings(&s);
    assert!(
        w.iter()
            .any(|w| w.code == WarningKind::OrbitBelowMinTurnRadius
                && w.message.contains("smallest radius of curvature")),
        "{w:?}"
    );
}

/// The sense of travel around the target, from the last quarter of a
/// flight: the mean of `d × ḋ` (positive: counter-clockwise).
fn sense(world: &World, law: usize) -> f64 {
    let s = world.flights()[law].series();
    let q = &s[3 * s.len() / 4..];
    q.windows(2)
        .map(|w| {
            let d0 = w[0].position - w[0].target;
            let d1 = w[1].position - w[1].target;
            d0.perp_dot(d1 - d0)
        })
        .sum::<f64>()
        / q.len() as f64
}

#[test]
fn orbit_sets_the_direction_of_travel_for_every_law() {
    for orbit in ["cw", "ccw"] {
        let text = with_path(
            "",
            "k1 = 1.0\nk2 = 1.0\nbeta = 0.03",
            "shape = \"ellipse\"\na = 30.0\nb = 20.0",
        )
        .replace("orbit = \"ccw\"", &format!("orbit = \"{orbit}\""));
        let s = parse(&text).expect("the test's own set-up");
        let mut w = World::new(&s);
        w.record_series();
        w.run_to_end();
        for (i, law) in s.laws.iter().enumerate() {
            let m = sense(&w, i);
            assert!(
                if orbit == "ccw" { m > 0.0 } else { m < 0.0 },
                "{law} {orbit}: d × ḋ = {m}"
            );
        }
    }
}

/// A settled orbit covers the whole path (maths §10: coverage is 1 once
/// the steady window spans a traversal): ellipse-convoy's 1200 s leave a
/// 300 s window, longer than the ellipse (about 211) at relative speeds
/// near 1.
#[test]
fn a_settled_orbit_covers_the_whole_path() {
    let s = common::preset("ellipse-convoy");
    let length = s.geometry().length().expect("the test's own set-up");
    assert!(300.0 * 0.8 > length, "{length}");
    let mut w = World::new(&s);
    w.run_to_end();
    for m in w.metrics() {
        assert!(m.convergence_time_s.is_some(), "{} never settles", m.law);
        assert_eq!(m.coverage, Some(1.0), "{}", m.law);
    }
    // And e_k is signed by φ: outside the ellipse positive, inside negative.
    let g = s.geometry();
    assert!(
        g.distance(DVec2::new(50.0, 0.0))
            .expect("the test's own set-up")
            > 0.0
    );
    assert!(
        g.distance(DVec2::new(40.0, 0.0))
            .expect("the test's own set-up")
            < 0.0
    );
    common::assert_close(
        g.distance(DVec2::new(50.0, 0.0))
            .expect("the test's own set-up"),
        5.0,
        1e-9,
        "e at (50, 0)",
    );
}

/// The singularity-free field flies through the crossings the implicit
/// fields cannot: gvf-parametric settles on the figure-8 and the trefoil.
#[test]
fn the_parametric_field_settles_on_self_intersecting_paths() {
    for name in ["figure8", "trefoil"] {
        let s = common::preset(name);
        let mut w = World::new(&s);
        w.run_to_end();
        let m = w
            .metrics()
            .into_iter()
            .find(|m| m.law == "gvf-parametric")
            .expect("the test's own set-up");
        assert!(m.convergence_time_s.is_some(), "{name}: {m:?}");
        println!(
            "{name}: gvf-parametric settles at {:?} s, steady rms {:?}, coverage {:?}",
            m.convergence_time_s, m.steady_rms_error, m.coverage
        );
    }
}

/// The example scenarios behind docs/figures.md (one per shape no preset
/// uses) load, build their path and fly without a feasibility warning, so
/// the commands there keep working.
#[test]
fn the_docs_example_scenarios_load_and_fly() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/scenarios");
    let mut shapes = Vec::new();
    for name in ["cassini", "line", "lissajous", "expression"] {
        let path = dir.join(format!("{name}.toml"));
        let s = Scenario::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
        assert!(feasibility_warnings(&s).is_empty(), "{name}");
        shapes.push(s.path.kind().name());
        let mut w = World::new(&s);
        w.run_to_end();
        let eps = s.epsilon();
        for (f, m) in w.flights().iter().zip(w.metrics()) {
            // Every law is in the band over the steady window (a whole
            // orbit of the Lissajous curve, 300 m, does not fit in the
            // flight, so settled convergence is not asked for).
            assert!(
                m.steady_max_error.is_some_and(|e| e <= eps),
                "{name} {}: steady max error {:?} > ε = {eps}",
                m.law,
                m.steady_max_error
            );
            // And ends on the curve, by each shape's own formula (the
            // target stays at the origin).
            let p = f.vehicle.position;
            let off = docs_example_distance(name, p);
            assert!(
                off <= 2.0 * eps,
                "{name} {}: ends {off} from the curve at {p} (ε = {eps})",
                m.law
            );
        }
    }
    assert_eq!(shapes, ["cassini", "line", "lissajous", "expression"]);
}

/// How far `p` is from the docs example `name`'s curve, from the curve's
/// closed form (first order, |φ|/|∇φ|, for the implicit ones).
fn docs_example_distance(name: &str, p: glam::DVec2) -> f64 {
    let (x, y) = (p.x, p.y);
    match name {
        // a = 15, b = 17: φ = (PQ − b⁴)/b², P = (x−a)² + y², Q = (x+a)² + y².
        "cassini" => {
            let (a, b2) = (15.0, 289.0);
            let (pp, q) = ((x - a).powi(2) + y * y, (x + a).powi(2) + y * y);
            let phi = (pp * q - b2 * b2) / b2;
            let g = glam::DVec2::new(2.0 * ((x - a) * q + (x + a) * pp), 2.0 * y * (pp + q)) / b2;
            phi.abs() / g.length()
        }
        // offset 5 at 30°: y' = −x sin 30° + y cos 30°, the distance |y' − 5|.
        "line" => (-0.5 * x + 0.75f64.sqrt() * y - 5.0).abs(),
        // (60 sin 3w, 42 sin 2w), period 2π: the nearest of 200 000 samples.
        "lissajous" => (0..200_000)
            .map(|k| {
                let w = std::f64::consts::TAU * f64::from(k) / 200_000.0;
                glam::DVec2::new(60.0 * (3.0 * w).sin(), 42.0 * (2.0 * w).sin()).distance(p)
            })
            .fold(f64::INFINITY, f64::min),
        // φ = x²/2 + y² + 20 sin(x/4) − 300.
        _ => {
            let phi = x * x / 2.0 + y * y + 20.0 * (x / 4.0).sin() - 300.0;
            let g = glam::DVec2::new(x + 5.0 * (x / 4.0).cos(), 2.0 * y);
            phi.abs() / g.length()
        }
    }
}
