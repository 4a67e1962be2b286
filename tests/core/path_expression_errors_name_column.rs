//! maths §10.4: an expression that does not parse, names an unknown
//! variable or function, or is constant is refused with the column
//! (1-based, in characters) of the problem.

use circumnav::field::path::{ExprErrorKind as K, Expression};

#[track_caller]
fn refused(text: &str, column: usize, kind: fn(&K) -> bool) {
    let e = Expression::parse(text).expect_err(text);
    assert_eq!(e.column, column, "{text}: {e}");
    assert!(kind(&e.kind), "{text}: {e}");
    assert!(
        e.to_string().starts_with(&format!("column {column}: ")),
        "{e}"
    );
}

#[test]
fn does_not_parse() {
    refused("x + * y", 5, |k| matches!(k, K::ExpectedOperand));
    refused("x^2 + ", 7, |k| matches!(k, K::ExpectedOperand));
    refused("(x + y", 1, |k| matches!(k, K::UnclosedParen));
    refused("sin(x + (y)", 4, |k| matches!(k, K::UnclosedParen));
    refused("x + y)", 6, |k| matches!(k, K::UnmatchedParen));
    refused("2x", 2, |k| matches!(k, K::ExpectedOperator));
    refused("x y", 3, |k| matches!(k, K::ExpectedOperator));
    refused("x + 3 # 4", 7, |k| {
        matches!(k, K::UnexpectedChar { ch: '#' })
    });
    refused("", 1, |k| matches!(k, K::Empty));
    refused("x, y", 2, |k| matches!(k, K::StrayComma));
    refused("atan2(y)", 8, |k| {
        matches!(
            k,
            K::WrongArgumentCount {
                expected: 2,
                got: 1,
                ..
            }
        )
    });
    refused("sin x", 1, |k| matches!(k, K::FunctionNeedsParens { .. }));
    // Read two ways by different tools: refused, with a fix in the message.
    refused("x^2 + -y^2", 7, |k| {
        matches!(k, K::SignBeforePower { sign: '-' })
    });
    refused("x^2^3 - y", 4, |k| matches!(k, K::ChainedPower));
}

#[test]
fn unknown_names() {
    refused(
        "x^2 + z^2 - 1",
        7,
        |k| matches!(k, K::UnknownVariable { name } if name == "z"),
    );
    refused(
        "x + foo(y)",
        5,
        |k| matches!(k, K::UnknownFunction { name } if name == "foo"),
    );
    refused("floor(x) - y", 1, |k| {
        matches!(k, K::NotDifferentiable { .. })
    });
    // Columns are characters: π is one.
    refused(
        "π*x + q",
        7,
        |k| matches!(k, K::UnknownVariable { name } if name == "q"),
    );
}

#[test]
fn constant() {
    refused("3 + 4*pi", 1, |k| matches!(k, K::Constant));
    refused("x - x + 2", 1, |k| matches!(k, K::Constant));
    refused("0*y + 1", 1, |k| matches!(k, K::Constant));
}

#[test]
fn accepted_forms() {
    for t in [
        "x^2 + y^2 - 16",
        "-(x^2) + 3",
        "(-x)^2 - y",
        "2^-x - y",
        "x^(2^3) - y",
        "max(x, min(y, 1)) - 0.5",
        "atan2(y, x) + sqrt(x^2 + y^2) - 3",
        "1.5e1*x - .5*y",
        "\tx*y\n - 2",
    ] {
        Expression::parse(t).unwrap_or_else(|e| panic!("{t}: {e}"));
    }
    // The usual precedence: 2 − 3 − x = −1 − x; 8/2/y = 4/y; x^(2^3) = x⁸.
    // (Infinite at the target, so kept as typed.)
    let e = Expression::parse("2 - 3 - x + 8/2/y + x^(2^3)").expect("parses");
    assert_eq!(
        e.target_sign(),
        circumnav::field::path::TargetSign::NotFinite
    );
    let (x, y) = (1.5f64, 0.5f64);
    let want = 2.0 - 3.0 - x + 8.0 / 2.0 / y + x.powi(8);
    let got = e.phi(x, y);
    assert!((got - want).abs() <= 1e-12 * want.abs(), "{got} vs {want}");
}
