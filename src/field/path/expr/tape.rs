//! The compiled form of a typed expression (maths §10.4): a flat list of
//! instructions in single-assignment form, each reading earlier results,
//! evaluated with forward-mode automatic differentiation — every value
//! carries its exact gradient `(∂x, ∂y)` (and, for the geometry, its
//! Hessian), propagated by the chain rule instruction by instruction.
//!
//! Two evaluators share the per-instruction formulas ([`ValueGrad`]'s methods):
//! one point at a time, and a block of up to [`LANES`] points at a time,
//! where each instruction is one loop over the block (structure of arrays,
//! which the compiler vectorises). They do the same arithmetic in the same
//! order, so they agree to the bit.
//!
//! Compiling folds constants, shares repeated sub-expressions, drops what
//! the result does not use, and picks cheaper instructions where the value
//! is the same: `a·c`, `a + c`, `a/c` with a constant `c`, integer powers by
//! repeated squaring (the same product sequence in both evaluators).

use std::collections::HashMap;
use std::rc::Rc;

use super::sym::{Fn1, Fn2, Node, Sym};
use crate::field::path::float::PathFloat;

/// Points per block of the block evaluator.
pub(crate) const LANES: usize = 64;

/// An instruction; operands are indices of earlier instructions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Instr {
    X,
    Y,
    Const(f64),
    Add(u32, u32),
    Sub(u32, u32),
    Mul(u32, u32),
    Div(u32, u32),
    Neg(u32),
    AddC(u32, f64),
    MulC(u32, f64),
    DivC(u32, f64),
    /// `c − a`.
    RSubC(f64, u32),
    /// `c / a`.
    RDivC(f64, u32),
    Square(u32),
    /// `aⁿ` for an integer `n` (|n| ≤ 64, n ∉ {0, 1, 2}).
    PowI(u32, i32),
    /// `aᶜ` for a constant real `c`.
    PowC(u32, f64),
    Pow(u32, u32),
    Un(Fn1, u32),
    Atan2(u32, u32),
    Min(u32, u32),
    Max(u32, u32),
}

/// A compiled expression; the last instruction is the result.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Tape {
    pub instrs: Vec<Instr>,
}

/// Why compiling failed.
#[derive(Debug, PartialEq)]
pub(crate) enum CompileError {
    /// The result does not depend on x or y.
    Constant,
}

#[derive(Clone, Copy, Debug, PartialEq)]
enum Operand {
    Const(f64),
    Reg(u32),
}

#[derive(Hash, PartialEq, Eq)]
struct Key {
    tag: u8,
    f: Option<Fn1>,
    a: u32,
    b: u32,
    bits: u64,
}

struct Builder {
    instrs: Vec<Instr>,
    cse: HashMap<Key, u32>,
    memo: HashMap<*const Node, Operand>,
}

fn key(i: &Instr) -> Key {
    let k = |tag, a, b, bits| Key {
        tag,
        f: None,
        a,
        b,
        bits,
    };
    match *i {
        Instr::X => k(0, 0, 0, 0),
        Instr::Y => k(1, 0, 0, 0),
        Instr::Const(c) => k(2, 0, 0, c.to_bits()),
        Instr::Add(a, b) => k(3, a, b, 0),
        Instr::Sub(a, b) => k(4, a, b, 0),
        Instr::Mul(a, b) => k(5, a, b, 0),
        Instr::Div(a, b) => k(6, a, b, 0),
        Instr::Neg(a) => k(7, a, 0, 0),
        Instr::AddC(a, c) => k(8, a, 0, c.to_bits()),
        Instr::MulC(a, c) => k(9, a, 0, c.to_bits()),
        Instr::DivC(a, c) => k(10, a, 0, c.to_bits()),
        Instr::RSubC(c, a) => k(11, a, 0, c.to_bits()),
        Instr::RDivC(c, a) => k(12, a, 0, c.to_bits()),
        Instr::Square(a) => k(13, a, 0, 0),
        Instr::PowI(a, n) => k(14, a, 0, n as u64),
        Instr::PowC(a, c) => k(15, a, 0, c.to_bits()),
        Instr::Pow(a, b) => k(16, a, b, 0),
        Instr::Un(f, a) => Key {
            tag: 17,
            f: Some(f),
            a,
            b: 0,
            bits: 0,
        },
        Instr::Atan2(a, b) => k(18, a, b, 0),
        Instr::Min(a, b) => k(19, a, b, 0),
        Instr::Max(a, b) => k(20, a, b, 0),
    }
}

fn fold1(f: Fn1, a: f64) -> f64 {
    d1::<f64>(f, a).0
}

fn fold2(f: Fn2, a: f64, b: f64) -> f64 {
    match f {
        Fn2::Add => a + b,
        Fn2::Sub => a - b,
        Fn2::Mul => a * b,
        Fn2::Div => a / b,
        Fn2::Pow => a.powf(b),
        Fn2::Atan2 => a.atan2(b),
        Fn2::Min => {
            if b < a {
                b
            } else {
                a
            }
        }
        Fn2::Max => {
            if b > a {
                b
            } else {
                a
            }
        }
    }
}

impl Builder {
    fn push(&mut self, i: Instr) -> Operand {
        let k = key(&i);
        if let Some(&r) = self.cse.get(&k) {
            return Operand::Reg(r);
        }
        let r = self.instrs.len() as u32;
        self.instrs.push(i);
        self.cse.insert(k, r);
        Operand::Reg(r)
    }

    fn reg(&mut self, o: Operand) -> u32 {
        match o {
            Operand::Reg(r) => r,
            Operand::Const(c) => match self.push(Instr::Const(c)) {
                Operand::Reg(r) => r,
                Operand::Const(_) => unreachable!("push always returns a register"),
            },
        }
    }

    fn emit(&mut self, s: &Sym) -> Operand {
        let ptr = Rc::as_ptr(&s.0);
        if let Some(&o) = self.memo.get(&ptr) {
            return o;
        }
        let o = match s.node() {
            Node::Const(c) => Operand::Const(*c),
            Node::Placeholder => Operand::Const(0.0),
            Node::X => self.push(Instr::X),
            Node::Y => self.push(Instr::Y),
            Node::Neg(a) => match self.emit(a) {
                Operand::Const(c) => Operand::Const(-c),
                Operand::Reg(r) => self.push(Instr::Neg(r)),
            },
            Node::Un(f, a) => match self.emit(a) {
                Operand::Const(c) => Operand::Const(fold1(*f, c)),
                Operand::Reg(r) => self.push(Instr::Un(*f, r)),
            },
            Node::Bin(f, a, b) => {
                let (a, b) = (self.emit(a), self.emit(b));
                self.bin(*f, a, b)
            }
        };
        self.memo.insert(ptr, o);
        o
    }

    /// The cheaper instruction where one side is a constant; every rewrite
    /// gives the same value as the plain operation.
    fn bin(&mut self, f: Fn2, a: Operand, b: Operand) -> Operand {
        use Operand::{Const as C, Reg as R};
        match (f, a, b) {
            (_, C(x), C(y)) => C(fold2(f, x, y)),
            (Fn2::Add, R(r), C(c)) | (Fn2::Add, C(c), R(r)) => {
                if c == 0.0 {
                    R(r)
                } else {
                    self.push(Instr::AddC(r, c))
                }
            }
            // a − c = a + (−c) exactly.
            (Fn2::Sub, R(r), C(c)) => {
                if c == 0.0 {
                    R(r)
                } else {
                    self.push(Instr::AddC(r, -c))
                }
            }
            (Fn2::Sub, C(c), R(r)) => self.push(Instr::RSubC(c, r)),
            (Fn2::Mul, R(r), C(c)) | (Fn2::Mul, C(c), R(r)) => {
                if c == 1.0 {
                    R(r)
                } else if c == -1.0 {
                    self.push(Instr::Neg(r))
                } else {
                    self.push(Instr::MulC(r, c))
                }
            }
            (Fn2::Div, R(r), C(c)) => {
                if c == 1.0 {
                    R(r)
                } else {
                    self.push(Instr::DivC(r, c))
                }
            }
            (Fn2::Div, C(c), R(r)) => self.push(Instr::RDivC(c, r)),
            (Fn2::Pow, R(r), C(c)) => {
                if c == 0.0 {
                    // powf(a, 0) = 1 for every a, NaN included.
                    C(1.0)
                } else if c == 1.0 {
                    R(r)
                } else if c == 2.0 {
                    self.push(Instr::Square(r))
                } else if c == c.trunc() && c.abs() <= 64.0 && c != 0.0 {
                    self.push(Instr::PowI(r, c as i32))
                } else {
                    self.push(Instr::PowC(r, c))
                }
            }
            _ => {
                let (ra, rb) = (self.reg(a), self.reg(b));
                self.push(match f {
                    Fn2::Add => Instr::Add(ra, rb),
                    Fn2::Sub => Instr::Sub(ra, rb),
                    Fn2::Mul => Instr::Mul(ra, rb),
                    Fn2::Div => Instr::Div(ra, rb),
                    Fn2::Pow => Instr::Pow(ra, rb),
                    Fn2::Atan2 => Instr::Atan2(ra, rb),
                    Fn2::Min => Instr::Min(ra, rb),
                    Fn2::Max => Instr::Max(ra, rb),
                })
            }
        }
    }
}

fn operands(i: &Instr) -> [Option<u32>; 2] {
    match *i {
        Instr::X | Instr::Y | Instr::Const(_) => [None, None],
        Instr::Neg(a)
        | Instr::AddC(a, _)
        | Instr::MulC(a, _)
        | Instr::DivC(a, _)
        | Instr::RSubC(_, a)
        | Instr::RDivC(_, a)
        | Instr::Square(a)
        | Instr::PowI(a, _)
        | Instr::PowC(a, _)
        | Instr::Un(_, a) => [Some(a), None],
        Instr::Add(a, b)
        | Instr::Sub(a, b)
        | Instr::Mul(a, b)
        | Instr::Div(a, b)
        | Instr::Pow(a, b)
        | Instr::Atan2(a, b)
        | Instr::Min(a, b)
        | Instr::Max(a, b) => [Some(a), Some(b)],
    }
}

fn renumber(i: &Instr, map: &[u32]) -> Instr {
    let m = |r: u32| map[r as usize];
    match *i {
        Instr::X => Instr::X,
        Instr::Y => Instr::Y,
        Instr::Const(c) => Instr::Const(c),
        Instr::Add(a, b) => Instr::Add(m(a), m(b)),
        Instr::Sub(a, b) => Instr::Sub(m(a), m(b)),
        Instr::Mul(a, b) => Instr::Mul(m(a), m(b)),
        Instr::Div(a, b) => Instr::Div(m(a), m(b)),
        Instr::Neg(a) => Instr::Neg(m(a)),
        Instr::AddC(a, c) => Instr::AddC(m(a), c),
        Instr::MulC(a, c) => Instr::MulC(m(a), c),
        Instr::DivC(a, c) => Instr::DivC(m(a), c),
        Instr::RSubC(c, a) => Instr::RSubC(c, m(a)),
        Instr::RDivC(c, a) => Instr::RDivC(c, m(a)),
        Instr::Square(a) => Instr::Square(m(a)),
        Instr::PowI(a, n) => Instr::PowI(m(a), n),
        Instr::PowC(a, c) => Instr::PowC(m(a), c),
        Instr::Pow(a, b) => Instr::Pow(m(a), m(b)),
        Instr::Un(f, a) => Instr::Un(f, m(a)),
        Instr::Atan2(a, b) => Instr::Atan2(m(a), m(b)),
        Instr::Min(a, b) => Instr::Min(m(a), m(b)),
        Instr::Max(a, b) => Instr::Max(m(a), m(b)),
    }
}

impl Tape {
    /// Compiles the tree exmex built.
    pub fn compile(root: &Sym) -> Result<Tape, CompileError> {
        let mut b = Builder {
            instrs: Vec::new(),
            cse: HashMap::new(),
            memo: HashMap::new(),
        };
        let out = match b.emit(root) {
            Operand::Const(_) => return Err(CompileError::Constant),
            Operand::Reg(r) => r,
        };
        // Keep what the result uses, in order.
        let mut live = vec![false; b.instrs.len()];
        live[out as usize] = true;
        for i in (0..=out as usize).rev() {
            if live[i] {
                for r in operands(&b.instrs[i]).into_iter().flatten() {
                    live[r as usize] = true;
                }
            }
        }
        let mut map = vec![u32::MAX; b.instrs.len()];
        let mut instrs = Vec::new();
        for (i, ins) in b.instrs.iter().enumerate().take(out as usize + 1) {
            if live[i] {
                map[i] = instrs.len() as u32;
                instrs.push(renumber(ins, &map));
            }
        }
        if !instrs.iter().any(|i| matches!(i, Instr::X | Instr::Y)) {
            return Err(CompileError::Constant);
        }
        Ok(Tape { instrs })
    }

    /// The same expression, negated.
    pub fn negated(&self) -> Tape {
        let mut instrs = self.instrs.clone();
        let last = instrs.len() as u32 - 1;
        instrs.push(Instr::Neg(last));
        Tape { instrs }
    }

    /// φ and its gradient at one point.
    pub fn eval<T: PathFloat>(&self, x: T, y: T) -> ValueGrad<T> {
        let mut small = [ValueGrad::constant(T::ZERO); 32];
        let mut big;
        let regs: &mut [ValueGrad<T>] = if self.instrs.len() <= small.len() {
            &mut small[..self.instrs.len()]
        } else {
            big = vec![ValueGrad::constant(T::ZERO); self.instrs.len()];
            &mut big
        };
        for (i, ins) in self.instrs.iter().enumerate() {
            let (done, rest) = regs.split_at_mut(i);
            let r = |k: u32| done[k as usize];
            rest[0] = match *ins {
                Instr::X => ValueGrad::var_x(x),
                Instr::Y => ValueGrad::var_y(y),
                Instr::Const(c) => ValueGrad::constant(T::from_f64(c)),
                Instr::Add(a, b) => r(a).add(r(b)),
                Instr::Sub(a, b) => r(a).sub(r(b)),
                Instr::Mul(a, b) => r(a).mul(r(b)),
                Instr::Div(a, b) => r(a).div(r(b)),
                Instr::Neg(a) => r(a).neg(),
                Instr::AddC(a, c) => r(a).add_c(T::from_f64(c)),
                Instr::MulC(a, c) => r(a).mul_c(T::from_f64(c)),
                Instr::DivC(a, c) => r(a).div_c(T::from_f64(c)),
                Instr::RSubC(c, a) => r(a).rsub_c(T::from_f64(c)),
                Instr::RDivC(c, a) => r(a).rdiv_c(T::from_f64(c)),
                Instr::Square(a) => r(a).square(),
                Instr::PowI(a, n) => r(a).powi(n),
                Instr::PowC(a, c) => r(a).powc(T::from_f64(c)),
                Instr::Pow(a, b) => r(a).pow(r(b)),
                Instr::Un(f, a) => r(a).un(f),
                Instr::Atan2(a, b) => r(a).atan2(r(b)),
                Instr::Min(a, b) => r(a).min(r(b)),
                Instr::Max(a, b) => r(a).max(r(b)),
            };
        }
        regs[regs.len() - 1]
    }

    /// φ, its gradient and its Hessian at one point (f64; for the geometry).
    pub fn eval_hessian(&self, x: f64, y: f64) -> ValueGradHess {
        let mut regs: Vec<ValueGradHess> = Vec::with_capacity(self.instrs.len());
        for ins in &self.instrs {
            let r = |k: u32| regs[k as usize];
            let v = match *ins {
                Instr::X => ValueGradHess::var(x, 1.0, 0.0),
                Instr::Y => ValueGradHess::var(y, 0.0, 1.0),
                Instr::Const(c) => ValueGradHess::constant(c),
                Instr::Add(a, b) => r(a).lin2(r(b), 1.0, 1.0, r(a).v + r(b).v),
                Instr::Sub(a, b) => r(a).lin2(r(b), 1.0, -1.0, r(a).v - r(b).v),
                Instr::Mul(a, b) => {
                    let (p, q) = (r(a), r(b));
                    p.chain2(q, p.v * q.v, q.v, p.v, 0.0, 1.0, 0.0)
                }
                Instr::Div(a, b) => {
                    let (p, q) = (r(a), r(b));
                    let inv = 1.0 / q.v;
                    let val = p.v * inv;
                    p.chain2(
                        q,
                        val,
                        inv,
                        -val * inv,
                        0.0,
                        -inv * inv,
                        2.0 * val * inv * inv,
                    )
                }
                Instr::Neg(a) => r(a).chain1(-r(a).v, -1.0, 0.0),
                Instr::AddC(a, c) => r(a).chain1(r(a).v + c, 1.0, 0.0),
                Instr::MulC(a, c) => r(a).chain1(r(a).v * c, c, 0.0),
                Instr::DivC(a, c) => r(a).chain1(r(a).v / c, 1.0 / c, 0.0),
                Instr::RSubC(c, a) => r(a).chain1(c - r(a).v, -1.0, 0.0),
                Instr::RDivC(c, a) => {
                    let u = r(a).v;
                    r(a).chain1(c / u, -c / (u * u), 2.0 * c / (u * u * u))
                }
                Instr::Square(a) => {
                    let u = r(a).v;
                    r(a).chain1(u * u, 2.0 * u, 2.0)
                }
                Instr::PowI(a, n) => {
                    let u = r(a).v;
                    let nf = n as f64;
                    r(a).chain1(
                        u.powi(n),
                        nf * u.powi(n - 1),
                        nf * (nf - 1.0) * u.powi(n - 2),
                    )
                }
                Instr::PowC(a, c) => {
                    let u = r(a).v;
                    r(a).chain1(
                        u.powf(c),
                        c * u.powf(c - 1.0),
                        c * (c - 1.0) * u.powf(c - 2.0),
                    )
                }
                Instr::Pow(a, b) => {
                    let (p, q) = (r(a), r(b));
                    let (u, w) = (p.v, q.v);
                    let val = u.powf(w);
                    let l = u.ln();
                    let um1 = u.powf(w - 1.0);
                    p.chain2(
                        q,
                        val,
                        w * um1,
                        val * l,
                        w * (w - 1.0) * u.powf(w - 2.0),
                        um1 * (1.0 + w * l),
                        val * l * l,
                    )
                }
                Instr::Un(f, a) => {
                    let u = r(a).v;
                    let (v0, d1, d2) = derivs1(f, u);
                    r(a).chain1(v0, d1, d2)
                }
                Instr::Atan2(a, b) => {
                    let (p, q) = (r(a), r(b));
                    let r2 = p.v * p.v + q.v * q.v;
                    let r4 = r2 * r2;
                    p.chain2(
                        q,
                        p.v.atan2(q.v),
                        q.v / r2,
                        -p.v / r2,
                        -2.0 * p.v * q.v / r4,
                        (p.v * p.v - q.v * q.v) / r4,
                        2.0 * p.v * q.v / r4,
                    )
                }
                Instr::Min(a, b) => {
                    if r(b).v < r(a).v {
                        r(b)
                    } else {
                        r(a)
                    }
                }
                Instr::Max(a, b) => {
                    if r(b).v > r(a).v {
                        r(b)
                    } else {
                        r(a)
                    }
                }
            };
            regs.push(v);
        }
        regs[regs.len() - 1]
    }
}

/// A value with its gradient: forward-mode automatic differentiation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ValueGrad<T> {
    pub v: T,
    pub x: T,
    pub y: T,
}

/// `(f(a), f′(a))`, written once for both evaluators.
#[inline(always)]
fn d1<T: PathFloat>(f: Fn1, a: T) -> (T, T) {
    let one = T::ONE;
    let half = T::from_f64(0.5);
    match f {
        Fn1::Abs => {
            let s = if a > T::ZERO {
                one
            } else if a < T::ZERO {
                -one
            } else {
                T::ZERO
            };
            (a.abs(), s)
        }
        Fn1::Sqrt => {
            let v = a.sqrt();
            (v, half / v)
        }
        Fn1::Cbrt => {
            let v = a.cbrt();
            (v, one / (T::from_f64(3.0) * v * v))
        }
        Fn1::Exp => {
            let v = a.exp();
            (v, v)
        }
        Fn1::Ln => (a.ln(), one / a),
        Fn1::Log2 => (a.log2(), one / (a * T::from_f64(std::f64::consts::LN_2))),
        Fn1::Log10 => (a.log10(), one / (a * T::from_f64(std::f64::consts::LN_10))),
        Fn1::Sin => (a.sin(), a.cos()),
        Fn1::Cos => (a.cos(), -a.sin()),
        Fn1::Tan => {
            let v = a.tan();
            (v, one + v * v)
        }
        Fn1::Asin => (a.asin(), one / (one - a * a).sqrt()),
        Fn1::Acos => (a.acos(), -(one / (one - a * a).sqrt())),
        Fn1::Atan => (a.atan(), one / (one + a * a)),
        Fn1::Sinh => (a.sinh(), a.cosh()),
        Fn1::Cosh => (a.cosh(), a.sinh()),
        Fn1::Tanh => {
            let v = a.tanh();
            (v, one - v * v)
        }
        Fn1::Asinh => (a.asinh(), one / (a * a + one).sqrt()),
        Fn1::Acosh => (a.acosh(), one / (a * a - one).sqrt()),
        Fn1::Atanh => (a.atanh(), one / (one - a * a)),
    }
}

/// `a^m` by repeated squaring (`m` may be negative or zero); the same
/// products in the same order for every caller.
#[inline(always)]
fn pow_int<T: PathFloat>(a: T, m: i32) -> T {
    let mut e = m.unsigned_abs();
    let mut base = a;
    let mut acc = T::ONE;
    while e > 0 {
        if e & 1 == 1 {
            acc = acc * base;
        }
        e >>= 1;
        if e > 0 {
            base = base * base;
        }
    }
    if m < 0 { T::ONE / acc } else { acc }
}

impl<T: PathFloat> ValueGrad<T> {
    #[inline(always)]
    pub fn constant(v: T) -> Self {
        Self {
            v,
            x: T::ZERO,
            y: T::ZERO,
        }
    }
    #[inline(always)]
    pub fn var_x(v: T) -> Self {
        Self {
            v,
            x: T::ONE,
            y: T::ZERO,
        }
    }
    #[inline(always)]
    pub fn var_y(v: T) -> Self {
        Self {
            v,
            x: T::ZERO,
            y: T::ONE,
        }
    }
    /// `f(self)` with `k = f′(self)`.
    #[inline(always)]
    fn chain(self, v: T, k: T) -> Self {
        Self {
            v,
            x: k * self.x,
            y: k * self.y,
        }
    }
    #[inline(always)]
    pub fn add(self, b: Self) -> Self {
        Self {
            v: self.v + b.v,
            x: self.x + b.x,
            y: self.y + b.y,
        }
    }
    #[inline(always)]
    pub fn sub(self, b: Self) -> Self {
        Self {
            v: self.v - b.v,
            x: self.x - b.x,
            y: self.y - b.y,
        }
    }
    #[inline(always)]
    pub fn mul(self, b: Self) -> Self {
        Self {
            v: self.v * b.v,
            x: self.v * b.x + b.v * self.x,
            y: self.v * b.y + b.v * self.y,
        }
    }
    #[inline(always)]
    pub fn div(self, b: Self) -> Self {
        let q = self.v / b.v;
        Self {
            v: q,
            x: (self.x - q * b.x) / b.v,
            y: (self.y - q * b.y) / b.v,
        }
    }
    #[inline(always)]
    pub fn neg(self) -> Self {
        Self {
            v: -self.v,
            x: -self.x,
            y: -self.y,
        }
    }
    #[inline(always)]
    pub fn add_c(self, c: T) -> Self {
        Self {
            v: self.v + c,
            x: self.x,
            y: self.y,
        }
    }
    #[inline(always)]
    pub fn mul_c(self, c: T) -> Self {
        Self {
            v: self.v * c,
            x: self.x * c,
            y: self.y * c,
        }
    }
    #[inline(always)]
    pub fn div_c(self, c: T) -> Self {
        Self {
            v: self.v / c,
            x: self.x / c,
            y: self.y / c,
        }
    }
    #[inline(always)]
    pub fn rsub_c(self, c: T) -> Self {
        Self {
            v: c - self.v,
            x: -self.x,
            y: -self.y,
        }
    }
    #[inline(always)]
    pub fn rdiv_c(self, c: T) -> Self {
        let q = c / self.v;
        self.chain(q, -(q / self.v))
    }
    #[inline(always)]
    pub fn square(self) -> Self {
        let two_a = T::TWO * self.v;
        self.chain(self.v * self.v, two_a)
    }
    #[inline(always)]
    pub fn powi(self, n: i32) -> Self {
        let pm = pow_int(self.v, n - 1);
        self.chain(pm * self.v, T::from_f64(n as f64) * pm)
    }
    #[inline(always)]
    pub fn powc(self, c: T) -> Self {
        self.chain(self.v.powf(c), c * self.v.powf(c - T::ONE))
    }
    #[inline(always)]
    pub fn pow(self, b: Self) -> Self {
        let v = self.v.powf(b.v);
        let ka = b.v * self.v.powf(b.v - T::ONE);
        let kb = v * self.v.ln();
        Self {
            v,
            x: ka * self.x + kb * b.x,
            y: ka * self.y + kb * b.y,
        }
    }
    #[inline(always)]
    pub fn un(self, f: Fn1) -> Self {
        let (v, k) = d1(f, self.v);
        self.chain(v, k)
    }
    #[inline(always)]
    pub fn atan2(self, b: Self) -> Self {
        let r2 = self.v * self.v + b.v * b.v;
        let ka = b.v / r2;
        let kb = -(self.v / r2);
        Self {
            v: self.v.atan2(b.v),
            x: ka * self.x + kb * b.x,
            y: ka * self.y + kb * b.y,
        }
    }
    #[inline(always)]
    pub fn min(self, b: Self) -> Self {
        if b.v < self.v { b } else { self }
    }
    #[inline(always)]
    pub fn max(self, b: Self) -> Self {
        if b.v > self.v { b } else { self }
    }
}

/// A value with its gradient and Hessian (f64), for the geometry.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ValueGradHess {
    pub v: f64,
    pub gx: f64,
    pub gy: f64,
    pub hxx: f64,
    pub hxy: f64,
    pub hyy: f64,
}

/// `(f(a), f′(a), f″(a))`.
fn derivs1(f: Fn1, a: f64) -> (f64, f64, f64) {
    {
        let (v, d) = d1::<f64>(f, a);
        let dd = match f {
            Fn1::Abs => 0.0,
            Fn1::Sqrt => -0.25 / (v * v * v),
            Fn1::Cbrt => -2.0 / (9.0 * v.powi(5)),
            Fn1::Exp => v,
            Fn1::Ln => -1.0 / (a * a),
            Fn1::Log2 => -1.0 / (a * a * std::f64::consts::LN_2),
            Fn1::Log10 => -1.0 / (a * a * std::f64::consts::LN_10),
            Fn1::Sin => -v,
            Fn1::Cos => -v,
            Fn1::Tan => 2.0 * v * (1.0 + v * v),
            Fn1::Asin => a * (1.0 - a * a).powf(-1.5),
            Fn1::Acos => -a * (1.0 - a * a).powf(-1.5),
            Fn1::Atan => -2.0 * a / ((1.0 + a * a) * (1.0 + a * a)),
            Fn1::Sinh => v,
            Fn1::Cosh => v,
            Fn1::Tanh => -2.0 * v * (1.0 - v * v),
            Fn1::Asinh => -a * (a * a + 1.0).powf(-1.5),
            Fn1::Acosh => -a * (a * a - 1.0).powf(-1.5),
            Fn1::Atanh => 2.0 * a / ((1.0 - a * a) * (1.0 - a * a)),
        };
        (v, d, dd)
    }
}

impl ValueGradHess {
    fn constant(v: f64) -> Self {
        Self {
            v,
            gx: 0.0,
            gy: 0.0,
            hxx: 0.0,
            hxy: 0.0,
            hyy: 0.0,
        }
    }

    fn var(v: f64, gx: f64, gy: f64) -> Self {
        Self {
            v,
            gx,
            gy,
            ..Self::constant(v)
        }
    }

    /// `f(self)` with `f′ = d1`, `f″ = d2`.
    fn chain1(self, v: f64, d1: f64, d2: f64) -> Self {
        Self {
            v,
            gx: d1 * self.gx,
            gy: d1 * self.gy,
            hxx: d1 * self.hxx + d2 * self.gx * self.gx,
            hxy: d1 * self.hxy + d2 * self.gx * self.gy,
            hyy: d1 * self.hyy + d2 * self.gy * self.gy,
        }
    }

    fn lin2(self, b: Self, ka: f64, kb: f64, v: f64) -> Self {
        self.chain2(b, v, ka, kb, 0.0, 0.0, 0.0)
    }

    /// `f(self, b)` with first partials `fa, fb` and second `faa, fab, fbb`.
    #[expect(clippy::too_many_arguments)]
    fn chain2(self, b: Self, v: f64, fa: f64, fb: f64, faa: f64, fab: f64, fbb: f64) -> Self {
        let a = self;
        Self {
            v,
            gx: fa * a.gx + fb * b.gx,
            gy: fa * a.gy + fb * b.gy,
            hxx: fa * a.hxx
                + fb * b.hxx
                + faa * a.gx * a.gx
                + 2.0 * fab * a.gx * b.gx
                + fbb * b.gx * b.gx,
            hxy: fa * a.hxy
                + fb * b.hxy
                + faa * a.gx * a.gy
                + fab * (a.gx * b.gy + a.gy * b.gx)
                + fbb * b.gx * b.gy,
            hyy: fa * a.hyy
                + fb * b.hyy
                + faa * a.gy * a.gy
                + 2.0 * fab * a.gy * b.gy
                + fbb * b.gy * b.gy,
        }
    }
}

/// Scratch space of the block evaluator: three rows (value, ∂x, ∂y) of
/// [`LANES`] numbers per instruction.
pub(crate) struct Block<T> {
    rows: Vec<[T; LANES]>,
}

impl<T: PathFloat> Block<T> {
    /// Scratch for `tape`.
    pub fn new(tape: &Tape) -> Self {
        Self {
            rows: vec![[T::ZERO; LANES]; 3 * tape.instrs.len()],
        }
    }

    /// φ and its gradient at `xs.len() ≤ LANES` points: written to the
    /// first `xs.len()` entries of `phi`, `gx`, `gy`.
    #[inline(always)]
    pub fn eval(
        &mut self,
        tape: &Tape,
        xs: &[T],
        ys: &[T],
        phi: &mut [T; LANES],
        gx: &mut [T; LANES],
        gy: &mut [T; LANES],
    ) {
        let n = xs.len().min(ys.len()).min(LANES);
        for (i, ins) in tape.instrs.iter().enumerate() {
            let (done, rest) = self.rows.split_at_mut(3 * i);
            let [dv, dx, dy] = match rest {
                [a, b, c, ..] => [a, b, c],
                _ => return,
            };
            let (dv, dx, dy) = (&mut dv[..n], &mut dx[..n], &mut dy[..n]);
            let row = |k: u32| {
                let k = 3 * k as usize;
                (&done[k][..n], &done[k + 1][..n], &done[k + 2][..n])
            };
            macro_rules! lanes {
                (|$l:ident| $e:expr) => {
                    for $l in 0..n {
                        let r: ValueGrad<T> = $e;
                        dv[$l] = r.v;
                        dx[$l] = r.x;
                        dy[$l] = r.y;
                    }
                };
            }
            macro_rules! one {
                ($a:expr, |$p:ident| $e:expr) => {{
                    let (av, ax, ay) = row($a);
                    lanes!(|l| {
                        let $p = ValueGrad {
                            v: av[l],
                            x: ax[l],
                            y: ay[l],
                        };
                        $e
                    });
                }};
            }
            macro_rules! two {
                ($a:expr, $b:expr, |$p:ident, $q:ident| $e:expr) => {{
                    let (av, ax, ay) = row($a);
                    let (bv, bx, by) = row($b);
                    lanes!(|l| {
                        let $p = ValueGrad {
                            v: av[l],
                            x: ax[l],
                            y: ay[l],
                        };
                        let $q = ValueGrad {
                            v: bv[l],
                            x: bx[l],
                            y: by[l],
                        };
                        $e
                    });
                }};
            }
            match *ins {
                Instr::X => lanes!(|l| ValueGrad::var_x(xs[l])),
                Instr::Y => lanes!(|l| ValueGrad::var_y(ys[l])),
                Instr::Const(c) => {
                    let c = T::from_f64(c);
                    lanes!(|_l| ValueGrad::constant(c))
                }
                Instr::Add(a, b) => two!(a, b, |p, q| p.add(q)),
                Instr::Sub(a, b) => two!(a, b, |p, q| p.sub(q)),
                Instr::Mul(a, b) => two!(a, b, |p, q| p.mul(q)),
                Instr::Div(a, b) => two!(a, b, |p, q| p.div(q)),
                Instr::Neg(a) => one!(a, |p| p.neg()),
                Instr::AddC(a, c) => {
                    let c = T::from_f64(c);
                    one!(a, |p| p.add_c(c))
                }
                Instr::MulC(a, c) => {
                    let c = T::from_f64(c);
                    one!(a, |p| p.mul_c(c))
                }
                Instr::DivC(a, c) => {
                    let c = T::from_f64(c);
                    one!(a, |p| p.div_c(c))
                }
                Instr::RSubC(c, a) => {
                    let c = T::from_f64(c);
                    one!(a, |p| p.rsub_c(c))
                }
                Instr::RDivC(c, a) => {
                    let c = T::from_f64(c);
                    one!(a, |p| p.rdiv_c(c))
                }
                Instr::Square(a) => one!(a, |p| p.square()),
                Instr::PowI(a, m) => one!(a, |p| p.powi(m)),
                Instr::PowC(a, c) => {
                    let c = T::from_f64(c);
                    one!(a, |p| p.powc(c))
                }
                Instr::Pow(a, b) => two!(a, b, |p, q| p.pow(q)),
                Instr::Un(f, a) => one!(a, |p| p.un(f)),
                Instr::Atan2(a, b) => two!(a, b, |p, q| p.atan2(q)),
                Instr::Min(a, b) => two!(a, b, |p, q| p.min(q)),
                Instr::Max(a, b) => two!(a, b, |p, q| p.max(q)),
            }
        }
        let last = 3 * (tape.instrs.len() - 1);
        phi[..n].copy_from_slice(&self.rows[last][..n]);
        gx[..n].copy_from_slice(&self.rows[last + 1][..n]);
        gy[..n].copy_from_slice(&self.rows[last + 2][..n]);
    }
}
