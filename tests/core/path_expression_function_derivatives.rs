//! The typed expression's derivative of each elementary function, against
//! its closed form worked by hand at a point where the numbers are exact or
//! nearly so (a sign flip or a wrong factor in the tape fails). Each test
//! puts one function in `x` and one in `y`, so both partials are checked,
//! and the value through the public `Expression::phi_grad`.

use circumnav::field::path::Expression;

#[track_caller]
fn check(text: &str, at: (f64, f64), phi: f64, gx: f64, gy: f64) {
    let e = Expression::parse(text).unwrap_or_else(|e| panic!("{text}: {e}"));
    let (v, g) = e.phi_grad(at.0, at.1);
    let tol = |w: f64| 1e-12 * (1.0 + w.abs());
    assert!(
        (v - phi).abs() <= tol(phi),
        "{text} at {at:?}: φ = {v}, want {phi}"
    );
    assert!(
        (g.x - gx).abs() <= tol(gx),
        "{text} at {at:?}: ∂x = {}, want {gx}",
        g.x
    );
    assert!(
        (g.y - gy).abs() <= tol(gy),
        "{text} at {at:?}: ∂y = {}, want {gy}",
        g.y
    );
}

#[test]
fn tan_and_asin() {
    // d/dx tan x = 1/cos²x (written as sec², not as the tape's 1 + tan²);
    // d/dy asin y = 1/√(1 − y²) = 1/√(1 − 0.36) = 1/0.8 = 1.25 at y = 0.6.
    let x = 0.5f64;
    check(
        "tan(x) + asin(y)",
        (x, 0.6),
        x.tan() + 0.6f64.asin(),
        1.0 / (x.cos() * x.cos()),
        1.25,
    );
}

#[test]
fn acos_and_atan() {
    // d/dx acos x = −1/√(1 − x²) = −1.25 at x = 0.6;
    // d/dy atan y = 1/(1 + y²) = 1/5 at y = 2. (`− 3` keeps φ < 0 at the
    // target, so the expression is not negated.)
    check(
        "acos(x) + atan(y) - 3",
        (0.6, 2.0),
        0.6f64.acos() + 2f64.atan() - 3.0,
        -1.25,
        0.2,
    );
}

#[test]
fn sinh_and_asinh() {
    // d/dx sinh x = cosh x = (eˣ + e⁻ˣ)/2 = (2 + ½)/2 = 1.25 at x = ln 2
    // (sinh ln 2 = (2 − ½)/2 = ¾);
    // d/dy asinh y = 1/√(y² + 1) = 1/√(1.5625) = 0.8 at y = 0.75.
    check(
        "sinh(x) + asinh(y)",
        (std::f64::consts::LN_2, 0.75),
        0.75 + 0.75f64.asinh(),
        1.25,
        0.8,
    );
}

#[test]
fn acosh_and_atanh() {
    // d/dx acosh x = 1/√(x² − 1) = 1/√(0.5625) = 4/3 at x = 1.25
    // (acosh 1.25 = ln(1.25 + 0.75) = ln 2);
    // d/dy atanh y = 1/(1 − y²) = 4/3 at y = ½ (atanh ½ = ½ ln 3).
    check(
        "acosh(x) + atanh(y)",
        (1.25, 0.5),
        std::f64::consts::LN_2 + 0.5 * 3f64.ln(),
        4.0 / 3.0,
        4.0 / 3.0,
    );
}

#[test]
fn cbrt_of_positive_and_negative() {
    // d/dx ∛x = 1/(3 x^⅔) = 1/12 at x = 8 (∛8 = 2), and the same at x = −8
    // (∛−8 = −2, x^⅔ = 4: the derivative is even).
    check(
        "cbrt(x) + cbrt(y)",
        (8.0, -8.0),
        0.0,
        1.0 / 12.0,
        1.0 / 12.0,
    );
}

#[test]
fn log2_and_log10() {
    // d/dx log₂x = 1/(x ln 2) at x = 4 (log₂4 = 2);
    // d/dy log₁₀y = 1/(y ln 10) at y = 100 (log₁₀100 = 2).
    check(
        "log2(x) + log10(y)",
        (4.0, 100.0),
        4.0,
        1.0 / (4.0 * 2f64.ln()),
        1.0 / (100.0 * 10f64.ln()),
    );
}

#[test]
fn chain_rule_through_each_function() {
    // f(2x) has derivative 2f′(2x): tan at 2·0.25 = 0.5 → 2/cos²(0.5);
    // atanh(−y/2) at y = 1: −½ · 1/(1 − ¼) = −⅔ (the sign of an odd inner
    // function reaches the result).
    let x = 0.25f64;
    check(
        "tan(2*x) + atanh(-y/2)",
        (x, 1.0),
        0.5f64.tan() + (-0.5f64).atanh(),
        2.0 / (0.5f64.cos() * 0.5f64.cos()),
        -2.0 / 3.0,
    );
}
