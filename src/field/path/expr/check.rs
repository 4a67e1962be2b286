//! The column-aware front of the expression pipeline (maths §10.4).
//!
//! exmex parses the expression, but its errors carry no position, and a few
//! of its readings differ from the usual one (`-x^2` is `(-x)^2` there,
//! `2^3^2` is `(2^3)^2`, a two-argument function nested in the second
//! argument of another does not parse). This pass walks the tokens once
//! with the usual grammar, so that every error names the column where it
//! is, refuses the constructs that exmex would read differently (asking for
//! parentheses instead), and writes the text exmex is given: the same
//! tokens, constants as numbers, and `f(A, B)` as the infix `((A) f (B))`
//! that exmex reads without trouble. It builds no tree: the tree is
//! exmex's.

use super::{ExprError, ExprErrorKind};

/// The longest expression accepted, in characters.
pub(super) const MAX_CHARS: usize = 4096;
/// The deepest nesting of parentheses and unary signs accepted.
const MAX_DEPTH: usize = 128;

/// One-argument functions, by the name typed.
pub(super) const FUNCTIONS_1: [&str; 20] = [
    "abs", "sqrt", "cbrt", "exp", "ln", "log", "log2", "log10", "sin", "cos", "tan", "asin",
    "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh", "atanh",
];
/// Two-argument functions, written `f(a, b)`.
pub(super) const FUNCTIONS_2: [&str; 3] = ["atan2", "min", "max"];
/// Functions exmex knows that have no useful gradient.
const NOT_DIFFERENTIABLE: [&str; 6] = ["floor", "ceil", "round", "trunc", "fract", "signum"];

fn constant(name: &str) -> Option<f64> {
    use std::f64::consts::{E, PI, TAU};
    match name {
        "pi" | "PI" | "π" => Some(PI),
        "tau" | "TAU" | "τ" => Some(TAU),
        "e" | "E" => Some(E),
        _ => None,
    }
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(f64),
    Ident(String),
    Op(char),
    Open,
    Close,
    Comma,
}

#[derive(Clone, Debug)]
struct Token {
    tok: Tok,
    /// 1-based column of its first character.
    col: usize,
}

/// What the check found, for the next stage.
#[derive(Debug)]
pub(crate) struct Checked {
    /// The text for exmex.
    pub text: String,
}

fn err(col: usize, kind: ExprErrorKind) -> ExprError {
    ExprError { column: col, kind }
}

fn is_ident_start(c: char) -> bool {
    c.is_ascii_alphabetic() || c == '_' || ('α'..='ω').contains(&c) || ('Α'..='Ω').contains(&c)
}

fn is_ident_continue(c: char) -> bool {
    is_ident_start(c) || c.is_ascii_digit()
}

fn lex(text: &str) -> Result<(Vec<Token>, usize), ExprError> {
    let chars: Vec<char> = text.chars().collect();
    if chars.len() > MAX_CHARS {
        return Err(err(
            MAX_CHARS + 1,
            ExprErrorKind::TooLong { max: MAX_CHARS },
        ));
    }
    let mut toks = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        let c = chars[i];
        let col = i + 1;
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        let starts_number =
            c.is_ascii_digit() || (c == '.' && chars.get(i + 1).is_some_and(char::is_ascii_digit));
        if starts_number {
            let start = i;
            while i < chars.len() && chars[i].is_ascii_digit() {
                i += 1;
            }
            if i < chars.len() && chars[i] == '.' {
                i += 1;
                while i < chars.len() && chars[i].is_ascii_digit() {
                    i += 1;
                }
            }
            // An exponent only when digits follow (`2e` is 2 followed by `e`).
            if i < chars.len() && (chars[i] == 'e' || chars[i] == 'E') {
                let mut j = i + 1;
                if j < chars.len() && (chars[j] == '+' || chars[j] == '-') {
                    j += 1;
                }
                if j < chars.len() && chars[j].is_ascii_digit() {
                    while j < chars.len() && chars[j].is_ascii_digit() {
                        j += 1;
                    }
                    i = j;
                }
            }
            let s: String = chars[start..i].iter().collect();
            let v: f64 = s
                .parse()
                .map_err(|_| err(col, ExprErrorKind::BadNumber { text: s.clone() }))?;
            if !v.is_finite() {
                return Err(err(col, ExprErrorKind::BadNumber { text: s }));
            }
            toks.push(Token {
                tok: Tok::Num(v),
                col,
            });
        } else if is_ident_start(c) {
            let start = i;
            while i < chars.len() && is_ident_continue(chars[i]) {
                i += 1;
            }
            toks.push(Token {
                tok: Tok::Ident(chars[start..i].iter().collect()),
                col,
            });
        } else {
            let tok = match c {
                '+' | '-' | '*' | '/' | '^' => Tok::Op(c),
                '(' => Tok::Open,
                ')' => Tok::Close,
                ',' => Tok::Comma,
                _ => return Err(err(col, ExprErrorKind::UnexpectedChar { ch: c })),
            };
            toks.push(Token { tok, col });
            i += 1;
        }
    }
    Ok((toks, chars.len() + 1))
}

struct Parser<'v> {
    toks: Vec<Token>,
    /// Whether a name is a variable (`x`, `y` for a path's φ; metric names
    /// for a tuner's objective).
    is_var: &'v dyn Fn(&str) -> bool,
    i: usize,
    /// The column just past the text (where a missing operand is).
    end_col: usize,
    out: String,
    depth: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Token> {
        self.toks.get(self.i)
    }

    fn peek_op(&self) -> Option<char> {
        match self.peek() {
            Some(Token {
                tok: Tok::Op(c), ..
            }) => Some(*c),
            _ => None,
        }
    }

    fn col(&self) -> usize {
        self.peek().map_or(self.end_col, |t| t.col)
    }

    fn emit(&mut self, s: &str) {
        if !self.out.is_empty() {
            self.out.push(' ');
        }
        self.out.push_str(s);
    }

    fn enter(&mut self) -> Result<(), ExprError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(err(self.col(), ExprErrorKind::TooDeep { max: MAX_DEPTH }));
        }
        Ok(())
    }

    /// `expr := term (('+' | '-') term)*`
    fn expr(&mut self) -> Result<(), ExprError> {
        self.term()?;
        while let Some(op @ ('+' | '-')) = self.peek_op() {
            self.emit(&op.to_string());
            self.i += 1;
            self.term()?;
        }
        Ok(())
    }

    /// `term := unary (('*' | '/') unary)*`
    fn term(&mut self) -> Result<(), ExprError> {
        self.unary()?;
        while let Some(op @ ('*' | '/')) = self.peek_op() {
            self.emit(&op.to_string());
            self.i += 1;
            self.unary()?;
        }
        Ok(())
    }

    /// `unary := ('+' | '-') unary | power`; returns whether it is a power.
    fn unary(&mut self) -> Result<bool, ExprError> {
        if let Some(op @ ('+' | '-')) = self.peek_op() {
            let col = self.col();
            self.enter()?;
            self.emit(&op.to_string());
            self.i += 1;
            if self.unary()? {
                // exmex applies the sign to the base: `-x^2` would be x².
                return Err(err(col, ExprErrorKind::SignBeforePower { sign: op }));
            }
            self.depth -= 1;
            return Ok(false);
        }
        self.power()
    }

    /// `power := atom ('^' exponent)?`, with no second `^` after it.
    fn power(&mut self) -> Result<bool, ExprError> {
        self.atom()?;
        if self.peek_op() == Some('^') {
            self.emit("^");
            self.i += 1;
            // `exponent := ('+' | '-')* atom`
            let mut signs = 0;
            while let Some(op @ ('+' | '-')) = self.peek_op() {
                self.enter()?;
                signs += 1;
                self.emit(&op.to_string());
                self.i += 1;
            }
            self.atom()?;
            self.depth -= signs;
            if self.peek_op() == Some('^') {
                // exmex reads `a^b^c` as `(a^b)^c`, the usual reading is `a^(b^c)`.
                return Err(err(self.col(), ExprErrorKind::ChainedPower));
            }
            return Ok(true);
        }
        Ok(false)
    }

    fn expect_operand_error(&self) -> ExprError {
        err(self.col(), ExprErrorKind::ExpectedOperand)
    }

    /// After an argument: `)` closes it; anything else is reported where it is.
    fn close(
        &mut self,
        open_col: usize,
        name: Option<&str>,
        want_comma: bool,
    ) -> Result<(), ExprError> {
        let want = |got_args: usize, name: &str| ExprErrorKind::WrongArgumentCount {
            name: name.to_string(),
            expected: if FUNCTIONS_2.contains(&name) { 2 } else { 1 },
            got: got_args,
        };
        match self.peek().map(|t| &t.tok) {
            Some(Tok::Close) if !want_comma => {
                self.i += 1;
                Ok(())
            }
            Some(Tok::Close) => Err(err(self.col(), want(1, name.unwrap_or("")))),
            Some(Tok::Comma) if want_comma => {
                self.i += 1;
                Ok(())
            }
            Some(Tok::Comma) => match name {
                Some(n) => Err(err(self.col(), want(2, n))),
                None => Err(err(self.col(), ExprErrorKind::StrayComma)),
            },
            None => Err(err(open_col, ExprErrorKind::UnclosedParen)),
            Some(_) => Err(err(self.col(), ExprErrorKind::ExpectedOperator)),
        }
    }

    fn atom(&mut self) -> Result<(), ExprError> {
        let Some(t) = self.peek().cloned() else {
            return Err(self.expect_operand_error());
        };
        match t.tok {
            Tok::Num(v) => {
                self.emit(&format!("{v:?}"));
                self.i += 1;
                Ok(())
            }
            Tok::Open => {
                self.enter()?;
                self.i += 1;
                self.emit("(");
                self.expr()?;
                self.close(t.col, None, false)?;
                self.emit(")");
                self.depth -= 1;
                Ok(())
            }
            Tok::Ident(name) => self.ident(&name, t.col),
            Tok::Close | Tok::Op(_) | Tok::Comma => Err(self.expect_operand_error()),
        }
    }

    fn ident(&mut self, name: &str, col: usize) -> Result<(), ExprError> {
        self.i += 1;
        let call = matches!(self.peek(), Some(Token { tok: Tok::Open, .. }));
        if (self.is_var)(name) {
            self.emit(name);
            return Ok(());
        }
        if let Some(v) = constant(name) {
            self.emit(&format!("{v:?}"));
            return Ok(());
        }
        let one = FUNCTIONS_1.contains(&name);
        let two = FUNCTIONS_2.contains(&name);
        if one || two {
            if !call {
                return Err(err(
                    col,
                    ExprErrorKind::FunctionNeedsParens {
                        name: name.to_string(),
                    },
                ));
            }
            let open_col = self.col();
            self.enter()?;
            self.i += 1;
            if one {
                self.emit(name);
                self.emit("(");
                self.expr()?;
                self.close(open_col, Some(name), false)?;
                self.emit(")");
            } else {
                self.emit("( (");
                self.expr()?;
                self.close(open_col, Some(name), true)?;
                self.emit(")");
                self.emit(name);
                self.emit("(");
                self.expr()?;
                self.close(open_col, Some(name), false)?;
                self.emit(") )");
            }
            self.depth -= 1;
            return Ok(());
        }
        let kind = if NOT_DIFFERENTIABLE.contains(&name) {
            ExprErrorKind::NotDifferentiable {
                name: name.to_string(),
            }
        } else if call {
            ExprErrorKind::UnknownFunction {
                name: name.to_string(),
            }
        } else {
            ExprErrorKind::UnknownVariable {
                name: name.to_string(),
            }
        };
        Err(err(col, kind))
    }
}

/// Checks `text`, a function of `x` and `y`, and writes the text exmex is
/// given.
pub(super) fn check(text: &str) -> Result<Checked, ExprError> {
    check_over(text, &|n| n == "x" || n == "y")
}

/// Checks `text`, a function of the variables `is_var` accepts, and writes
/// the text exmex is given (the same grammar and columns as a path's φ).
pub(crate) fn check_over(text: &str, is_var: &dyn Fn(&str) -> bool) -> Result<Checked, ExprError> {
    let (toks, end_col) = lex(text)?;
    if toks.is_empty() {
        return Err(err(1, ExprErrorKind::Empty));
    }
    let mut p = Parser {
        toks,
        is_var,
        i: 0,
        end_col,
        out: String::new(),
        depth: 0,
    };
    p.expr()?;
    if let Some(t) = p.peek() {
        let kind = match t.tok {
            Tok::Close => ExprErrorKind::UnmatchedParen,
            Tok::Comma => ExprErrorKind::StrayComma,
            _ => ExprErrorKind::ExpectedOperator,
        };
        return Err(err(t.col, kind));
    }
    Ok(Checked { text: p.out })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn col(text: &str) -> (usize, ExprErrorKind) {
        let e = check(text).expect_err(text);
        (e.column, e.kind)
    }

    #[test]
    fn canonical_text() {
        let c = check("x^2 +\ty^2 - 1e1").expect("parses");
        assert_eq!(c.text, "x ^ 2.0 + y ^ 2.0 - 10.0");
        let c = check("max(x, atan2(y, 2))").expect("parses");
        assert_eq!(c.text, "( ( x ) max ( ( ( y ) atan2 ( 2.0 ) ) ) )");
        let c = check("pi*x").expect("parses");
        assert_eq!(c.text, format!("{:?} * x", std::f64::consts::PI));
    }

    #[test]
    fn columns() {
        assert_eq!(col("x + * y").0, 5);
        assert_eq!(col("x +").0, 4);
        assert_eq!(col("(x + y").0, 1);
        assert_eq!(col("x + y)").0, 6);
        assert_eq!(col("2x").0, 2);
        assert_eq!(col("x + z").0, 5);
        assert!(matches!(
            col("x + foo(y)"),
            (5, ExprErrorKind::UnknownFunction { .. })
        ));
        assert!(matches!(
            col("x + $"),
            (5, ExprErrorKind::UnexpectedChar { ch: '$' })
        ));
        assert!(matches!(
            col("-x^2"),
            (1, ExprErrorKind::SignBeforePower { .. })
        ));
        assert!(matches!(
            col("x*-sin(y)^2"),
            (3, ExprErrorKind::SignBeforePower { .. })
        ));
        assert!(matches!(col("2^3^x"), (4, ExprErrorKind::ChainedPower)));
        assert!(matches!(
            col("sin x"),
            (1, ExprErrorKind::FunctionNeedsParens { .. })
        ));
        assert!(matches!(
            col("atan2(x)"),
            (8, ExprErrorKind::WrongArgumentCount { .. })
        ));
        assert!(matches!(
            col("sin(x, y)"),
            (6, ExprErrorKind::WrongArgumentCount { .. })
        ));
        assert!(matches!(
            col("floor(x)"),
            (1, ExprErrorKind::NotDifferentiable { .. })
        ));
        assert!(matches!(col("   "), (1, ExprErrorKind::Empty)));
        assert!(matches!(col("x, y"), (2, ExprErrorKind::StrayComma)));
        assert!(matches!(
            col("1e999*x"),
            (1, ExprErrorKind::BadNumber { .. })
        ));
        // Columns count characters, not bytes.
        assert_eq!(col("π*x + q").0, 7);
    }

    #[test]
    fn depth_is_bounded() {
        let deep = format!("{}x{}", "(".repeat(500), ")".repeat(500));
        assert!(matches!(col(&deep).1, ExprErrorKind::TooDeep { .. }));
        let long = "x+".repeat(3000) + "x";
        assert!(matches!(col(&long).1, ExprErrorKind::TooLong { .. }));
    }
}
