//! exmex's value type for compiling: evaluating the parsed expression on
//! [`Sym`] values records the expression tree that exmex built, operator by
//! operator, which [`super::tape`] then compiles.

use std::rc::Rc;
use std::str::FromStr;

use exmex::{BinOp, MakeOperators, MatchLiteral, Operator};

/// A one-argument function of the tape.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Fn1 {
    Abs,
    Sqrt,
    Cbrt,
    Exp,
    Ln,
    Log2,
    Log10,
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sinh,
    Cosh,
    Tanh,
    Asinh,
    Acosh,
    Atanh,
}

/// A two-argument operation as exmex applies it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub(crate) enum Fn2 {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Atan2,
    Min,
    Max,
}

/// A node of the recorded tree.
#[derive(Debug, Default)]
pub(crate) enum Node {
    /// A number (exmex's default value is 0).
    Const(f64),
    /// The first coordinate.
    X,
    /// The second coordinate.
    Y,
    /// `-a`.
    Neg(Sym),
    /// `f(a)`.
    Un(Fn1, Sym),
    /// `a op b`.
    Bin(Fn2, Sym, Sym),
    /// Never built: [`Default`] needs a value, exmex's placeholder.
    #[default]
    Placeholder,
}

/// A shared node: exmex clones values freely, the tree is shared.
#[derive(Clone, Debug, Default)]
pub(crate) struct Sym(pub Rc<Node>);

impl Sym {
    pub fn node(&self) -> &Node {
        &self.0
    }

    fn un(f: Fn1, a: Sym) -> Sym {
        Sym(Rc::new(Node::Un(f, a)))
    }

    fn bin(f: Fn2, a: Sym, b: Sym) -> Sym {
        Sym(Rc::new(Node::Bin(f, a, b)))
    }

    pub fn x() -> Sym {
        Sym(Rc::new(Node::X))
    }

    pub fn y() -> Sym {
        Sym(Rc::new(Node::Y))
    }
}

impl FromStr for Sym {
    type Err = std::num::ParseFloatError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Ok(Sym(Rc::new(Node::Const(s.parse()?))))
    }
}

/// The operators of typed expressions: exmex's float operators (same
/// representations and priorities), recording instead of computing.
#[derive(Clone, Debug)]
pub(crate) struct SymOps;

macro_rules! un {
    ($repr:expr, $f:ident) => {
        Operator::make_unary($repr, |a| Sym::un(Fn1::$f, a))
    };
}

macro_rules! bin {
    ($repr:expr, $f:ident, $prio:expr, $comm:expr) => {
        Operator::make_bin(
            $repr,
            BinOp {
                apply: |a, b| Sym::bin(Fn2::$f, a, b),
                prio: $prio,
                is_commutative: $comm,
            },
        )
    };
}

impl MakeOperators<Sym> for SymOps {
    fn make<'a>() -> Vec<Operator<'a, Sym>> {
        vec![
            bin!("^", Pow, 4, false),
            bin!("*", Mul, 2, true),
            bin!("/", Div, 3, false),
            Operator::make_bin_unary(
                "+",
                BinOp {
                    apply: |a, b| Sym::bin(Fn2::Add, a, b),
                    prio: 0,
                    is_commutative: true,
                },
                |a| a,
            ),
            Operator::make_bin_unary(
                "-",
                BinOp {
                    apply: |a, b| Sym::bin(Fn2::Sub, a, b),
                    prio: 1,
                    is_commutative: false,
                },
                |a| Sym(Rc::new(Node::Neg(a))),
            ),
            bin!("atan2", Atan2, 0, false),
            bin!("min", Min, 0, false),
            bin!("max", Max, 0, false),
            un!("abs", Abs),
            un!("sqrt", Sqrt),
            un!("cbrt", Cbrt),
            un!("exp", Exp),
            un!("ln", Ln),
            un!("log", Ln),
            un!("log2", Log2),
            un!("log10", Log10),
            un!("sin", Sin),
            un!("cos", Cos),
            un!("tan", Tan),
            un!("asin", Asin),
            un!("acos", Acos),
            un!("atan", Atan),
            un!("sinh", Sinh),
            un!("cosh", Cosh),
            un!("tanh", Tanh),
            un!("asinh", Asinh),
            un!("acosh", Acosh),
            un!("atanh", Atanh),
        ]
    }
}

/// Numbers as the checker writes them (Rust's shortest round-trip form).
#[derive(Clone, Debug)]
pub(crate) struct SymLiteral;

impl MatchLiteral for SymLiteral {
    fn is_literal(text: &str) -> Option<&str> {
        // `d+(.d*)?(e[+-]?d+)?`, by hand (the checker wrote it, so no regex
        // needs compiling here).
        let b = text.as_bytes();
        let digits = |mut i: usize| {
            while i < b.len() && b[i].is_ascii_digit() {
                i += 1;
            }
            i
        };
        let mut i = digits(0);
        if i == 0 {
            return None;
        }
        if i < b.len() && b[i] == b'.' {
            i = digits(i + 1);
        }
        if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
            let mut j = i + 1;
            if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                j += 1;
            }
            let k = digits(j);
            if k > j {
                i = k;
            }
        }
        Some(&text[..i])
    }
}
