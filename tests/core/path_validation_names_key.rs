//! maths §10.2: a shape parameter out of range is refused naming its key
//! (so the scenario layer can say `path.<key>`): `a ≤ 0`, `n < 2`, a Cassini
//! `a < 0` or `b ≤ 0`, a frequency ratio that does not close the curve, a
//! non-finite orientation; and the parametric gains.

use circumnav::choice::Choice as _;
use circumnav::field::path::{ParametricGains, Path, Shape, ShapeKind};

#[track_caller]
fn refused(shape: Shape, key: &str) {
    let e = Path::new(shape.clone(), 0.0).expect_err("out of range");
    assert_eq!(e.key, key, "{shape:?}: {e}");
    assert!(e.to_string().starts_with(&format!("`{key}` = ")), "{e}");
    assert!(ShapeKind::ALL.iter().any(|k| k.keys().contains(&key)) || key == "r");
}

#[test]
fn out_of_range_names_the_key() {
    refused(Shape::Circle { r: 0.0 }, "r");
    refused(Shape::Ellipse { a: -1.0, b: 1.0 }, "a");
    refused(Shape::Ellipse { a: 1.0, b: 0.0 }, "b");
    refused(
        Shape::Superellipse {
            a: 0.0,
            b: 1.0,
            n: 4.0,
        },
        "a",
    );
    refused(
        Shape::Superellipse {
            a: 1.0,
            b: 1.0,
            n: 1.99,
        },
        "n",
    );
    refused(
        Shape::Superellipse {
            a: 1.0,
            b: 1.0,
            n: f64::NAN,
        },
        "n",
    );
    refused(Shape::Cassini { a: -0.5, b: 1.0 }, "a");
    refused(Shape::Cassini { a: 1.0, b: 0.0 }, "b");
    refused(Shape::Gerono { a: 0.0 }, "a");
    refused(Shape::Line { offset: f64::NAN }, "offset");
    let liss = |ax: f64, ay: f64, fx: f64, fy: f64, ph: f64| Shape::Lissajous {
        ax,
        ay,
        fx,
        fy,
        phase_rad: ph,
    };
    refused(liss(0.0, 1.0, 1.0, 2.0, 0.0), "ax");
    refused(liss(1.0, -1.0, 1.0, 2.0, 0.0), "ay");
    refused(liss(1.0, 1.0, 0.0, 2.0, 0.0), "fx");
    refused(liss(1.0, 1.0, 1.0, 0.0, 0.0), "fy");
    refused(liss(1.0, 1.0, 1.0, 2.0, f64::INFINITY), "phase_deg");
    // fx/fy = π: never closes.
    refused(liss(1.0, 1.0, std::f64::consts::PI, 1.0, 0.0), "fx");
    let tre = |big_r: f64, small_r: f64, w1: f64, w2: f64| Shape::Trefoil {
        big_r,
        small_r,
        w1,
        w2,
    };
    refused(tre(0.0, 1.0, 1.0, 1.5), "big_r");
    refused(tre(1.0, 0.0, 1.0, 1.5), "small_r");
    refused(tre(1.0, 1.0, 0.0, 1.5), "w1");
    refused(tre(1.0, 1.0, 1.0, 2f64.sqrt()), "w2");
    let e = Path::new(Shape::Gerono { a: 1.0 }, f64::NAN).expect_err("orientation");
    assert_eq!(e.key, "orientation_deg");
}

#[test]
fn in_range_is_accepted() {
    for s in [
        Shape::Cassini { a: 0.0, b: 1.0 },
        Shape::Superellipse {
            a: 1.0,
            b: 2.0,
            n: 2.0,
        },
        Shape::Line { offset: -4.0 },
        Shape::Lissajous {
            ax: 1.0,
            ay: 1.0,
            fx: 0.3,
            fy: 0.2,
            phase_rad: -7.0,
        },
        Shape::Trefoil {
            big_r: 160.0,
            small_r: 80.0,
            w1: 0.02,
            w2: 0.03,
        },
    ] {
        Path::new(s.clone(), 0.3).unwrap_or_else(|e| panic!("{s:?}: {e}"));
    }
}

#[test]
fn parametric_gains() {
    assert!(ParametricGains::default().validate().is_ok());
    for (g, key) in [
        (
            ParametricGains {
                k1: 0.0,
                ..Default::default()
            },
            "k1",
        ),
        (
            ParametricGains {
                k2: -1.0,
                ..Default::default()
            },
            "k2",
        ),
        (
            ParametricGains {
                beta: f64::NAN,
                ..Default::default()
            },
            "beta",
        ),
    ] {
        assert_eq!(g.validate().expect_err("out of range").key, key);
    }
}

#[test]
fn which_laws_fly_which_shapes() {
    use ShapeKind as K;
    let implicit = [
        K::Circle,
        K::Ellipse,
        K::Superellipse,
        K::Cassini,
        K::Gerono,
        K::Line,
        K::Expression,
    ];
    let parametric = [K::Circle, K::Ellipse, K::Gerono, K::Lissajous, K::Trefoil];
    for &k in K::ALL {
        assert_eq!(k.has_implicit(), implicit.contains(&k), "{k}");
        assert_eq!(k.has_parametric(), parametric.contains(&k), "{k}");
        assert_eq!(K::from_name(k.name()), Some(k));
    }
}
