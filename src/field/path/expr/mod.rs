//! Typed path expressions `φ(x, y)` in the target frame (maths §10.4).
//!
//! Pipeline: a column-aware check of the text ([`check`]), parsing by
//! exmex, compilation of exmex's expression tree to a flat tape of
//! instructions ([`tape`]), evaluated with forward-mode automatic
//! differentiation: the gradient is exact (the chain rule applied to each
//! elementary operation), never a finite difference.

mod check;
pub(crate) use check::check_over;
mod sym;
pub(crate) mod tape;

use std::fmt;
use std::sync::Arc;

use exmex::{Express, FlatEx};
use glam::DVec2;

use sym::{Sym, SymLiteral, SymOps};
use tape::{CompileError, Tape};

/// Why a typed expression was refused; [`ExprError::column`] says where.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("column {column}: {kind}")]
pub struct ExprError {
    /// 1-based column (in characters) of the problem in the typed text;
    /// one past the end when something is missing at the end.
    pub column: usize,
    /// What is wrong.
    pub kind: ExprErrorKind,
}

/// What is wrong with a typed expression.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ExprErrorKind {
    /// Nothing but white space.
    #[error("the expression is empty")]
    Empty,
    /// Longer than the limit.
    #[error("the expression is longer than {max} characters")]
    TooLong {
        /// The limit, in characters.
        max: usize,
    },
    /// Nested deeper than the limit.
    #[error("the expression is nested deeper than {max} levels")]
    TooDeep {
        /// The limit.
        max: usize,
    },
    /// A character that is no part of an expression.
    #[error("unexpected character `{ch}`")]
    UnexpectedChar {
        /// The character.
        ch: char,
    },
    /// A number that is not finite in f64.
    #[error("`{text}` is not a finite number")]
    BadNumber {
        /// The number as typed.
        text: String,
    },
    /// An operand is missing here.
    #[error("expected a number, x, y, a function or `(`")]
    ExpectedOperand,
    /// Two operands in a row.
    #[error("expected an operator (+ - * / ^) or the end")]
    ExpectedOperator,
    /// A `(` without its `)`.
    #[error("this `(` is never closed")]
    UnclosedParen,
    /// A `)` without its `(`.
    #[error("this `)` has no matching `(`")]
    UnmatchedParen,
    /// A comma outside `atan2`, `min`, `max`.
    #[error("a comma outside a two-argument function (atan2, min, max)")]
    StrayComma,
    /// A name that is neither `x`, `y`, a constant nor a function.
    #[error("unknown variable `{name}`: φ is a function of x and y (constants: pi, tau, e)")]
    UnknownVariable {
        /// The name.
        name: String,
    },
    /// A call of a function that does not exist.
    #[error(
        "unknown function `{name}` (known: abs sqrt cbrt exp ln log log2 log10 sin cos tan asin acos atan sinh cosh tanh asinh acosh atanh atan2 min max)"
    )]
    UnknownFunction {
        /// The name.
        name: String,
    },
    /// A step function: φ needs a gradient.
    #[error("`{name}` has no gradient, and the field needs one")]
    NotDifferentiable {
        /// The name.
        name: String,
    },
    /// A function name not followed by `(`.
    #[error("write `{name}(...)`: function arguments go in parentheses")]
    FunctionNeedsParens {
        /// The name.
        name: String,
    },
    /// A function given the wrong number of arguments.
    #[error("`{name}` takes {expected} argument(s), not {got}")]
    WrongArgumentCount {
        /// The function.
        name: String,
        /// How many it takes.
        expected: usize,
        /// How many it was given.
        got: usize,
    },
    /// `-a^b`: exmex would read `(-a)^b`; the usual reading is `-(a^b)`.
    #[error("a sign before a power is read two ways: write `{sign}(a^b)` or `({sign}a)^b`")]
    SignBeforePower {
        /// `-` or `+`.
        sign: char,
    },
    /// `a^b^c`: exmex would read `(a^b)^c`; the usual reading is `a^(b^c)`.
    #[error("a chain of powers is read two ways: write `a^(b^c)` or `(a^b)^c`")]
    ChainedPower,
    /// φ does not depend on x or y.
    #[error("the expression is constant: φ must depend on x or y")]
    Constant,
    /// φ is NaN or infinite at every point sampled.
    #[error("φ is not finite at any point sampled (|d| from 1e-3 to 1e6)")]
    NowhereFinite,
    /// exmex refused a text the check accepted (not expected to happen).
    #[error("{message}")]
    Parser {
        /// exmex's message.
        message: String,
    },
}

/// The sign of a typed φ at the target (`d = 0`), where a closed path's
/// inside must be negative (maths §10.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TargetSign {
    /// Negative there, as typed.
    Negative,
    /// Positive there: the expression was negated (warn the user).
    Negated,
    /// Zero there (the path passes through the target): kept as typed.
    Zero,
    /// NaN or infinite there: kept as typed.
    NotFinite,
}

/// A typed `φ(x, y)`, checked, parsed and compiled. Cheap to clone.
#[derive(Clone, Debug)]
pub struct Expression {
    text: String,
    tape: Arc<Tape>,
    sign: TargetSign,
}

impl PartialEq for Expression {
    fn eq(&self, other: &Self) -> bool {
        self.text == other.text
    }
}

/// Sample points for the constancy check: `(0, 0)` and a spiral from
/// `|d| = 1e-3` to `1e6`.
fn probe_points() -> impl Iterator<Item = (f64, f64)> {
    let golden = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    std::iter::once((0.0, 0.0)).chain((0..=72).map(move |k| {
        let r = 10f64.powf(k as f64 / 8.0 - 3.0);
        let a = golden * k as f64;
        (r * a.cos(), r * a.sin())
    }))
}

impl Expression {
    /// Checks, parses and compiles `text`, a function of `x` and `y` (the
    /// target frame, rotated by the path's orientation); negates it when it
    /// is positive at the target ([`Self::target_sign`]).
    pub fn parse(text: &str) -> Result<Self, ExprError> {
        let checked = check::check(text)?;
        let flat =
            FlatEx::<Sym, SymOps, SymLiteral>::parse(&checked.text).map_err(|e| ExprError {
                column: 1,
                kind: ExprErrorKind::Parser {
                    message: e.msg().to_string(),
                },
            })?;
        let vars: Vec<Sym> = flat
            .var_names()
            .iter()
            .map(|n| if n == "x" { Sym::x() } else { Sym::y() })
            .collect();
        let root = flat.eval(&vars).map_err(|e| ExprError {
            column: 1,
            kind: ExprErrorKind::Parser {
                message: e.msg().to_string(),
            },
        })?;
        let constant = ExprError {
            column: 1,
            kind: ExprErrorKind::Constant,
        };
        let tape = Tape::compile(&root).map_err(|CompileError::Constant| constant.clone())?;
        // Constant in value (`x - x`, `0*x`): no gradient anywhere sampled.
        let mut any_finite = false;
        let mut varies = false;
        let mut first = None;
        for (x, y) in probe_points() {
            let d = tape.eval::<f64>(x, y);
            if d.v.is_finite() {
                any_finite = true;
                let f = *first.get_or_insert(d.v);
                let grad = d.x.is_finite() && d.y.is_finite() && (d.x != 0.0 || d.y != 0.0);
                varies |= grad || d.v != f;
            }
        }
        if !any_finite {
            return Err(ExprError {
                column: 1,
                kind: ExprErrorKind::NowhereFinite,
            });
        }
        if !varies {
            return Err(constant);
        }
        let at0 = tape.eval::<f64>(0.0, 0.0).v;
        let (tape, sign) = if !at0.is_finite() {
            (tape, TargetSign::NotFinite)
        } else if at0 > 0.0 {
            (tape.negated(), TargetSign::Negated)
        } else if at0 < 0.0 {
            (tape, TargetSign::Negative)
        } else {
            (tape, TargetSign::Zero)
        };
        Ok(Self {
            text: text.to_string(),
            tape: Arc::new(tape),
            sign,
        })
    }

    /// The text as typed.
    pub fn text(&self) -> &str {
        &self.text
    }

    /// φ's sign at the target, and whether it was negated.
    pub fn target_sign(&self) -> TargetSign {
        self.sign
    }

    /// The number of instructions of the compiled tape.
    pub fn tape_len(&self) -> usize {
        self.tape.instrs.len()
    }

    /// `φ(x, y)` (after the negation, if any).
    pub fn phi(&self, x: f64, y: f64) -> f64 {
        self.tape.eval::<f64>(x, y).v
    }

    /// `φ(x, y)` and its exact gradient.
    pub fn phi_grad(&self, x: f64, y: f64) -> (f64, DVec2) {
        let d = self.tape.eval::<f64>(x, y);
        (d.v, DVec2::new(d.x, d.y))
    }

    pub(crate) fn tape(&self) -> &Tape {
        &self.tape
    }
}

impl fmt::Display for Expression {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.text)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, what: &str) {
        let tol = 1e-12 * (1.0 + a.abs().max(b.abs()));
        assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
    }

    /// Each expression beside the same function written in Rust, with its
    /// gradient and Hessian worked out by hand.
    #[expect(clippy::type_complexity)]
    fn cases() -> Vec<(&'static str, Box<dyn Fn(f64, f64) -> [f64; 6]>)> {
        vec![
            // x² + 3xy − y: ∇ = (2x + 3y, 3x − 1), H = [[2, 3], [3, 0]].
            (
                "x^2 + 3*x*y - y",
                Box::new(|x, y| {
                    [
                        x * x + 3.0 * x * y - y,
                        2.0 * x + 3.0 * y,
                        3.0 * x - 1.0,
                        2.0,
                        3.0,
                        0.0,
                    ]
                }),
            ),
            // sin(x)·e^y: ∇ = (cos x e^y, sin x e^y), H = [[−sin x e^y, cos x e^y], [.., sin x e^y]].
            (
                "sin(x)*exp(y)",
                Box::new(|x, y| {
                    let (s, c, e) = (x.sin(), x.cos(), y.exp());
                    [s * e, c * e, s * e, -s * e, c * e, s * e]
                }),
            ),
            // x/y: ∇ = (1/y, −x/y²), H = [[0, −1/y²], [.., 2x/y³]].
            (
                "x / y",
                Box::new(|x, y| {
                    [
                        x / y,
                        1.0 / y,
                        -x / (y * y),
                        0.0,
                        -1.0 / (y * y),
                        2.0 * x / (y * y * y),
                    ]
                }),
            ),
            // √(x² + y²) = ρ: ∇ = d/ρ, H = (I − d̂d̂ᵀ)/ρ.
            (
                "sqrt(x^2 + y^2)",
                Box::new(|x, y| {
                    let r = (x * x + y * y).sqrt();
                    [
                        r,
                        x / r,
                        y / r,
                        y * y / (r * r * r),
                        -x * y / (r * r * r),
                        x * x / (r * r * r),
                    ]
                }),
            ),
            // atan2(y, x) = θ: ∇ = (−y, x)/ρ², H = [[2xy, y² − x²], [.., −2xy]]/ρ⁴.
            (
                "atan2(y, x)",
                Box::new(|x, y| {
                    let r2 = x * x + y * y;
                    let r4 = r2 * r2;
                    [
                        y.atan2(x),
                        -y / r2,
                        x / r2,
                        2.0 * x * y / r4,
                        (y * y - x * x) / r4,
                        -2.0 * x * y / r4,
                    ]
                }),
            ),
            // x³y⁻²: integer powers by squaring.
            (
                "x^3 * y^-2",
                Box::new(|x, y| {
                    let v = x.powi(3) / (y * y);
                    [
                        v,
                        3.0 * x * x / (y * y),
                        -2.0 * v / y,
                        6.0 * x / (y * y),
                        -6.0 * x * x / (y * y * y),
                        6.0 * v / (y * y),
                    ]
                }),
            ),
            // |x|^2.5 + ln(y): real power and logarithm.
            (
                "abs(x)^2.5 + ln(y)",
                Box::new(|x, y| {
                    let a = x.abs();
                    [
                        a.powf(2.5) + y.ln(),
                        2.5 * a.powf(1.5) * x.signum(),
                        1.0 / y,
                        3.75 * a.powf(0.5),
                        0.0,
                        -1.0 / (y * y),
                    ]
                }),
            ),
            // x^y: ∇ = (y x^(y−1), x^y ln x).
            (
                "x^y",
                Box::new(|x, y| {
                    let v = x.powf(y);
                    let l = x.ln();
                    [
                        v,
                        y * x.powf(y - 1.0),
                        v * l,
                        y * (y - 1.0) * x.powf(y - 2.0),
                        x.powf(y - 1.0) * (1.0 + y * l),
                        v * l * l,
                    ]
                }),
            ),
            // Precedence: 2 − 3 − x = −1 − x; 8/2/x = 4/x; −(x²) written -(x^2).
            (
                "2 - 3 - x + 8/2/y - (x^2)",
                Box::new(|x, y| {
                    [
                        -1.0 - x + 4.0 / y - x * x,
                        -1.0 - 2.0 * x,
                        -4.0 / (y * y),
                        -2.0,
                        0.0,
                        8.0 / (y * y * y),
                    ]
                }),
            ),
            // 2^x·cosh(y)·tanh(x): unary functions and a constant base.
            (
                "2^x*cosh(y) + tanh(x)",
                Box::new(|x, y| {
                    let p = 2f64.powf(x);
                    let l = std::f64::consts::LN_2;
                    let t = x.tanh();
                    [
                        p * y.cosh() + t,
                        l * p * y.cosh() + (1.0 - t * t),
                        p * y.sinh(),
                        l * l * p * y.cosh() - 2.0 * t * (1.0 - t * t),
                        l * p * y.sinh(),
                        p * y.cosh(),
                    ]
                }),
            ),
            // max/min select a branch with its gradient.
            (
                "max(x, min(y, 0.5)) - 1",
                Box::new(|x, y| {
                    let m = y.min(0.5);
                    if m > x {
                        [m - 1.0, 0.0, if y < 0.5 { 1.0 } else { 0.0 }, 0.0, 0.0, 0.0]
                    } else {
                        [x - 1.0, 1.0, 0.0, 0.0, 0.0, 0.0]
                    }
                }),
            ),
        ]
    }

    #[test]
    fn values_gradients_hessians_match_hand_derivatives() {
        let points = [(0.7, 1.3), (2.1, 0.4), (1.5, 2.5), (0.3, 0.9)];
        for (text, f) in cases() {
            let e = Expression::parse(text).unwrap_or_else(|e| panic!("{text}: {e}"));
            // φ(0, 0) may have flipped the sign; compare |·| consistently.
            let s = if e.target_sign() == TargetSign::Negated {
                -1.0
            } else {
                1.0
            };
            for &(x, y) in &points {
                let want = f(x, y);
                let d = e.tape().eval::<f64>(x, y);
                let h = e.tape().eval_hessian(x, y);
                close(d.v, s * want[0], &format!("{text} φ at ({x},{y})"));
                close(d.x, s * want[1], &format!("{text} ∂x"));
                close(d.y, s * want[2], &format!("{text} ∂y"));
                close(h.v, d.v, &format!("{text} hessian φ"));
                close(h.gx, d.x, &format!("{text} hessian ∂x"));
                close(h.gy, d.y, &format!("{text} hessian ∂y"));
                close(h.hxx, s * want[3], &format!("{text} ∂xx"));
                close(h.hxy, s * want[4], &format!("{text} ∂xy"));
                close(h.hyy, s * want[5], &format!("{text} ∂yy"));
            }
        }
    }

    #[test]
    fn block_equals_scalar_bitwise() {
        use tape::{Block, LANES};
        for (text, _) in cases() {
            let e = Expression::parse(text).expect("parses");
            let mut blk = Block::<f64>::new(e.tape());
            let xs: Vec<f64> = (0..LANES).map(|i| 0.1 + 0.037 * i as f64).collect();
            let ys: Vec<f64> = (0..LANES).map(|i| 2.3 - 0.029 * i as f64).collect();
            let (mut p, mut gx, mut gy) = ([0.0; LANES], [0.0; LANES], [0.0; LANES]);
            blk.eval(e.tape(), &xs, &ys, &mut p, &mut gx, &mut gy);
            for i in 0..LANES {
                let d = e.tape().eval::<f64>(xs[i], ys[i]);
                assert_eq!(
                    (d.v.to_bits(), d.x.to_bits(), d.y.to_bits()),
                    (p[i].to_bits(), gx[i].to_bits(), gy[i].to_bits()),
                    "{text} lane {i}"
                );
            }
        }
    }

    #[test]
    fn sharing_and_folding_shorten_the_tape() {
        // (x^2+y^2) twice is computed once; 2*3 is folded.
        let e = Expression::parse("(x^2 + y^2) * (x^2 + y^2) - 2*3").expect("parses");
        // X, Square, Y, Square, Add, Mul, AddC.
        assert_eq!(e.tape_len(), 7, "{:?}", e.tape());
    }

    #[test]
    fn constant_expressions_are_refused() {
        for t in ["3 + 4", "x - x", "0*y", "x^0", "abs(x) - abs(x) + 2"] {
            let e = Expression::parse(t).expect_err(t);
            assert_eq!(e.kind, ExprErrorKind::Constant, "{t}");
            assert_eq!(e.column, 1);
        }
        let e = Expression::parse("sqrt(-1) + x").expect_err("nan");
        assert_eq!(e.kind, ExprErrorKind::NowhereFinite);
    }

    #[test]
    fn positive_at_target_is_negated() {
        let e = Expression::parse("16 - x^2 - y^2").expect("parses");
        assert_eq!(e.target_sign(), TargetSign::Negated);
        assert_eq!(e.phi(0.0, 0.0), -16.0);
        assert_eq!(e.phi(4.0, 0.0), 0.0);
        let e = Expression::parse("x^2 + y^2 - 16").expect("parses");
        assert_eq!(e.target_sign(), TargetSign::Negative);
        let e = Expression::parse("x^2 - y^2").expect("parses");
        assert_eq!(e.target_sign(), TargetSign::Zero);
        let e = Expression::parse("ln(x) + y").expect("parses");
        assert_eq!(e.target_sign(), TargetSign::NotFinite);
    }
}
