//! Paths and configurations shared by the path tests (`#[path]`-included
//! beside `common`).
#![allow(dead_code)]

use circumnav::field::path::{Expression, Path, Shape};
use circumnav::field::{FieldConfig, GuidanceParams, Orbit};

/// A validated path.
pub fn path(shape: Shape, orientation_rad: f64) -> Path {
    Path::new(shape, orientation_rad).unwrap_or_else(|e| panic!("{e}"))
}

/// A typed path.
pub fn typed(text: &str, orientation_rad: f64) -> Path {
    let e = Expression::parse(text).unwrap_or_else(|e| panic!("{text}: {e}"));
    path(Shape::Expression(e), orientation_rad)
}

/// One of every implicit shape (several Cassini regimes), some rotated,
/// and typed expressions.
pub fn implicit_paths() -> Vec<(&'static str, Path)> {
    vec![
        ("circle", path(Shape::Circle { r: 4.0 }, 0.0)),
        ("ellipse", path(Shape::Ellipse { a: 45.0, b: 15.0 }, 0.3)),
        (
            "superellipse",
            path(
                Shape::Superellipse {
                    a: 30.0,
                    b: 10.0,
                    n: 4.0,
                },
                -0.7,
            ),
        ),
        (
            "superellipse-3.5",
            path(
                Shape::Superellipse {
                    a: 12.0,
                    b: 20.0,
                    n: 3.5,
                },
                1.1,
            ),
        ),
        (
            "cassini-one-loop",
            path(Shape::Cassini { a: 10.0, b: 12.0 }, 0.2),
        ),
        (
            "cassini-two-loops",
            path(Shape::Cassini { a: 10.0, b: 8.0 }, 0.0),
        ),
        (
            "cassini-figure-8",
            path(Shape::Cassini { a: 10.0, b: 10.0 }, 2.0),
        ),
        ("gerono", path(Shape::Gerono { a: 20.0 }, 0.5)),
        ("line", path(Shape::Line { offset: 3.0 }, 0.9)),
        (
            "typed-flower",
            typed("sqrt(x^2 + y^2) - 10 - 3*cos(5*atan2(y, x))", 0.0),
        ),
        (
            "typed-ellipse",
            typed("45*15*((x/45)^2 + (y/15)^2 - 1)", -0.4),
        ),
    ]
}

/// Gains in a plausible range, the given orbit.
pub fn config(g: f64, h: f64, l: f64, dz: f64, orbit: Orbit) -> FieldConfig {
    FieldConfig {
        guidance: GuidanceParams {
            standoff_radius: Some(4.0),
            g,
            h,
            l,
            plane_offset: dz,
            orbit,
            ..Default::default()
        },
        vehicle_speed: 1.0,
        ..Default::default()
    }
}
