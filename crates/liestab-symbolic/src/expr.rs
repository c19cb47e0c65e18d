//! Hash-consed expression DAG in a canonical sum-of-products form.
//!
//! Every node is interned once ([`Graph::intern`]), so structurally identical subexpressions
//! share one [`Id`]. The builders keep a canonical form that makes the identities which keep
//! Lie brackets small hold by construction:
//!
//! * sums are flat, map each non-constant term to a coefficient and carry one constant, so
//!   `e - e`, `0 * e`, `1 * e` and `-(-e)` vanish as the terms are collected;
//! * products are flat, map each base to an integer exponent and carry no coefficient (a scaled
//!   product is a one-term sum), so `e / e` and `e * e^-1` cancel;
//! * commutative operands are sorted by [`Id`], so `a + b` and `b + a` are one node;
//! * `tan`, `sec`, `csc` and `cot` are rewritten into `sin` and `cos`, so that the emitted code
//!   needs one `sin_cos` per argument.

use std::collections::{BTreeMap, HashMap};

/// Index of a node in a [`Graph`].
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Id(pub(crate) u32);

impl Id {
    /// Position of the node in [`Graph::nodes`].
    pub fn index(self) -> usize {
        self.0 as usize
    }
}

/// An `f64` compared and hashed by its bits (with `-0.0` folded into `0.0`).
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Real(u64);

impl Real {
    /// Wraps a value; `-0.0` becomes `0.0` so that both hash alike.
    pub fn new(v: f64) -> Self {
        Real(if v == 0.0 { 0.0f64.to_bits() } else { v.to_bits() })
    }
    /// The wrapped value.
    pub fn get(self) -> f64 {
        f64::from_bits(self.0)
    }
}

/// Elementary functions of one argument kept as nodes (the others are rewritten).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Func {
    /// Sine.
    Sin,
    /// Cosine.
    Cos,
    /// Arcsine.
    Asin,
    /// Arccosine.
    Acos,
    /// Arctangent.
    Atan,
    /// Hyperbolic sine.
    Sinh,
    /// Hyperbolic cosine.
    Cosh,
    /// Hyperbolic tangent.
    Tanh,
    /// Natural exponential.
    Exp,
    /// Natural logarithm.
    Ln,
    /// Square root.
    Sqrt,
    /// Absolute value (derivative `signum`, undefined at 0).
    Abs,
    /// Sign as in Rust's `f64::signum` (`signum(0.0) = 1`); derivative 0.
    Signum,
}

impl Func {
    /// The name used in the DSL and in printed formulas.
    pub fn name(self) -> &'static str {
        match self {
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan => "atan",
            Func::Sinh => "sinh",
            Func::Cosh => "cosh",
            Func::Tanh => "tanh",
            Func::Exp => "exp",
            Func::Ln => "ln",
            Func::Sqrt => "sqrt",
            Func::Abs => "abs",
            Func::Signum => "signum",
        }
    }

    /// Numeric value, used for constant folding and compile-time evaluation.
    pub fn eval(self, v: f64) -> f64 {
        match self {
            Func::Sin => v.sin(),
            Func::Cos => v.cos(),
            Func::Asin => v.asin(),
            Func::Acos => v.acos(),
            Func::Atan => v.atan(),
            Func::Sinh => v.sinh(),
            Func::Cosh => v.cosh(),
            Func::Tanh => v.tanh(),
            Func::Exp => v.exp(),
            Func::Ln => v.ln(),
            Func::Sqrt => v.sqrt(),
            Func::Abs => v.abs(),
            // As in Rust (and nalgebra): `signum(0.0) = 1`, `signum(-0.0) = -1`.
            Func::Signum => v.signum(),
        }
    }
}

/// One node of the DAG.
#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub enum Node {
    /// A finite or non-finite numeric constant.
    Const(Real),
    /// The constant pi, kept symbolic so formulas print as `pi`.
    Pi,
    /// State variable by index.
    Var(u32),
    /// Parameter (a named `f64` field of the user's struct) by index.
    Param(u32),
    /// `constant + sum coef_i * term_i`, terms sorted by id, none constant, none a sum.
    Sum(Real, Vec<(Id, Real)>),
    /// `prod base_i ^ exp_i`, bases sorted by id, at least two factors or one with exponent != 1.
    Product(Vec<(Id, i32)>),
    /// `base ^ exponent` for a non-integer or symbolic exponent.
    Powf(Id, Id),
    /// An elementary function of one argument.
    Func(Func, Id),
    /// `atan2(y, x)`.
    Atan2(Id, Id),
}

/// The hash-consed DAG with memoised derivatives.
#[derive(Default, Debug, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, Id>,
    diff_memo: HashMap<(Id, u32), Id>,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Self::default()
    }

    /// All nodes; an operand's id is always smaller than its user's.
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The node behind an id.
    pub fn node(&self, id: Id) -> &Node {
        &self.nodes[id.index()]
    }

    /// Number of distinct nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// True when no node has been created.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Returns the id of `node`, creating it if it is new.
    pub fn intern(&mut self, node: Node) -> Id {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = Id(self.nodes.len() as u32);
        self.nodes.push(node.clone());
        self.index.insert(node, id);
        id
    }

    /// The id of `node` if it exists, without creating it.
    pub fn lookup(&self, node: &Node) -> Option<Id> {
        self.index.get(node).copied()
    }

    /// A numeric constant.
    pub fn constant(&mut self, v: f64) -> Id {
        self.intern(Node::Const(Real::new(v)))
    }

    /// The constant pi.
    pub fn pi(&mut self) -> Id {
        self.intern(Node::Pi)
    }

    /// State variable `i`.
    pub fn var(&mut self, i: u32) -> Id {
        self.intern(Node::Var(i))
    }

    /// Parameter `i`.
    pub fn param(&mut self, i: u32) -> Id {
        self.intern(Node::Param(i))
    }

    /// The value of a numeric constant node, if `id` is one.
    pub fn as_const(&self, id: Id) -> Option<f64> {
        match self.node(id) {
            Node::Const(c) => Some(c.get()),
            _ => None,
        }
    }

    /// True if `id` is the constant zero.
    pub fn is_zero(&self, id: Id) -> bool {
        self.as_const(id) == Some(0.0)
    }

    /// `a + b`.
    pub fn add(&mut self, a: Id, b: Id) -> Id {
        self.sum(0.0, [(a, 1.0), (b, 1.0)])
    }

    /// `a - b`.
    pub fn sub(&mut self, a: Id, b: Id) -> Id {
        self.sum(0.0, [(a, 1.0), (b, -1.0)])
    }

    /// `-a`.
    pub fn neg(&mut self, a: Id) -> Id {
        self.scale(a, -1.0)
    }

    /// `c * a`.
    pub fn scale(&mut self, a: Id, c: f64) -> Id {
        self.sum(0.0, [(a, c)])
    }

    /// `a * b`.
    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        self.product([(a, 1), (b, 1)])
    }

    /// `a / b`.
    pub fn div(&mut self, a: Id, b: Id) -> Id {
        self.product([(a, 1), (b, -1)])
    }

    /// `a ^ n` for an integer `n`.
    pub fn powi(&mut self, a: Id, n: i32) -> Id {
        self.product([(a, n)])
    }

    /// `constant + sum coef * term`, in canonical form.
    pub fn sum(&mut self, constant: f64, terms: impl IntoIterator<Item = (Id, f64)>) -> Id {
        let mut constant = constant;
        let mut acc: BTreeMap<Id, f64> = BTreeMap::new();
        for (id, c) in terms {
            if c == 0.0 {
                continue;
            }
            match self.node(id) {
                Node::Const(v) => constant += c * v.get(),
                Node::Sum(k, ts) => {
                    constant += c * k.get();
                    for &(t, ct) in ts {
                        *acc.entry(t).or_insert(0.0) += c * ct.get();
                    }
                }
                _ => *acc.entry(id).or_insert(0.0) += c,
            }
        }
        acc.retain(|_, c| *c != 0.0);
        if let Some((a, b, reduced, c)) = crate::simplify::pythagorean(self, &acc) {
            acc.remove(&a);
            acc.remove(&b);
            let rest: Vec<(Id, f64)> = acc.into_iter().chain([(reduced, c)]).collect();
            return self.sum(constant, rest);
        }
        if acc.is_empty() {
            return self.constant(constant);
        }
        if let (0.0, 1, Some((&t, &1.0))) = (constant, acc.len(), acc.iter().next()) {
            return t;
        }
        let terms = acc.into_iter().map(|(t, c)| (t, Real::new(c))).collect();
        self.intern(Node::Sum(Real::new(constant), terms))
    }

    /// `prod base ^ exp`, in canonical form (coefficients move into a one-term sum).
    pub fn product(&mut self, factors: impl IntoIterator<Item = (Id, i32)>) -> Id {
        let mut coef = 1.0f64;
        let mut acc: BTreeMap<Id, i64> = BTreeMap::new();
        for (id, e) in factors {
            if e == 0 {
                continue;
            }
            match self.node(id) {
                Node::Const(v) => coef *= v.get().powi(e),
                Node::Sum(k, ts) if k.get() == 0.0 && ts.len() == 1 => {
                    let (t, c) = ts[0];
                    coef *= c.get().powi(e);
                    self.push_factor(&mut acc, t, e);
                }
                _ => self.push_factor(&mut acc, id, e),
            }
        }
        acc.retain(|_, e| *e != 0);
        if coef == 0.0 || acc.is_empty() {
            return self.constant(coef);
        }
        let single = acc.iter().next().filter(|&(_, &e)| acc.len() == 1 && e == 1).map(|(&b, _)| b);
        let base = if let Some(b) = single {
            b
        } else {
            let fs = acc
                .into_iter()
                .map(|(b, e)| (b, e.clamp(i32::MIN as i64, i32::MAX as i64) as i32))
                .collect();
            self.intern(Node::Product(fs))
        };
        if coef == 1.0 {
            base
        } else {
            self.scale(base, coef)
        }
    }

    fn push_factor(&self, acc: &mut BTreeMap<Id, i64>, id: Id, e: i32) {
        if let Node::Product(fs) = self.node(id) {
            for &(b, be) in fs {
                *acc.entry(b).or_insert(0) += be as i64 * e as i64;
            }
        } else {
            *acc.entry(id).or_insert(0) += e as i64;
        }
    }

    /// `base ^ exponent` for an arbitrary exponent.
    pub fn powf(&mut self, base: Id, exponent: Id) -> Id {
        if let Some(e) = self.as_const(exponent) {
            if e.fract() == 0.0 && e.abs() <= 64.0 {
                return self.powi(base, e as i32);
            }
            if e == 0.5 {
                return self.func(Func::Sqrt, base);
            }
            if let Some(b) = self.as_const(base) {
                return self.constant(b.powf(e));
            }
        }
        if self.as_const(base) == Some(1.0) {
            return base;
        }
        self.intern(Node::Powf(base, exponent))
    }

    /// An elementary function, folded when its argument is a numeric constant.
    pub fn func(&mut self, f: Func, a: Id) -> Id {
        if let Some(v) = self.as_const(a) {
            return self.constant(f.eval(v));
        }
        match (f, self.node(a).clone()) {
            (Func::Exp, Node::Func(Func::Ln, inner)) => return inner,
            (Func::Abs, Node::Func(Func::Abs, _)) => return a,
            (Func::Signum, Node::Func(Func::Signum, _)) => return a,
            _ => {}
        }
        self.intern(Node::Func(f, a))
    }

    /// `tan a = sin a / cos a`.
    pub fn tan(&mut self, a: Id) -> Id {
        let (s, c) = (self.func(Func::Sin, a), self.func(Func::Cos, a));
        self.product([(s, 1), (c, -1)])
    }

    /// `sec a = 1 / cos a`.
    pub fn sec(&mut self, a: Id) -> Id {
        let c = self.func(Func::Cos, a);
        self.powi(c, -1)
    }

    /// `csc a = 1 / sin a`.
    pub fn csc(&mut self, a: Id) -> Id {
        let s = self.func(Func::Sin, a);
        self.powi(s, -1)
    }

    /// `cot a = cos a / sin a`.
    pub fn cot(&mut self, a: Id) -> Id {
        let (s, c) = (self.func(Func::Sin, a), self.func(Func::Cos, a));
        self.product([(c, 1), (s, -1)])
    }

    /// `atan2(y, x)`, folded for constant operands.
    pub fn atan2(&mut self, y: Id, x: Id) -> Id {
        if let (Some(a), Some(b)) = (self.as_const(y), self.as_const(x)) {
            return self.constant(a.atan2(b));
        }
        self.intern(Node::Atan2(y, x))
    }

    /// The derivative of `id` with respect to state variable `var`, memoised.
    pub fn diff(&mut self, id: Id, var: u32) -> Id {
        if let Some(&d) = self.diff_memo.get(&(id, var)) {
            return d;
        }
        let d = crate::diff::derivative(self, id, var);
        self.diff_memo.insert((id, var), d);
        d
    }

    /// True if `id` depends on no state variable (it may depend on parameters).
    pub fn is_state_free(&self, id: Id) -> bool {
        let mut memo = vec![None; id.index() + 1];
        self.state_free_rec(id, &mut memo)
    }

    fn state_free_rec(&self, id: Id, memo: &mut [Option<bool>]) -> bool {
        if let Some(v) = memo[id.index()] {
            return v;
        }
        let v = match self.node(id) {
            Node::Var(_) => false,
            Node::Const(_) | Node::Pi | Node::Param(_) => true,
            Node::Sum(_, ts) => ts.iter().all(|&(t, _)| self.state_free_rec(t, memo)),
            Node::Product(fs) => fs.iter().all(|&(b, _)| self.state_free_rec(b, memo)),
            Node::Powf(a, b) | Node::Atan2(a, b) => {
                self.state_free_rec(*a, memo) && self.state_free_rec(*b, memo)
            }
            Node::Func(_, a) => self.state_free_rec(*a, memo),
        };
        memo[id.index()] = Some(v);
        v
    }

    /// Operands of a node, in order.
    pub fn children(&self, id: Id) -> Vec<Id> {
        match self.node(id) {
            Node::Const(_) | Node::Pi | Node::Var(_) | Node::Param(_) => Vec::new(),
            Node::Sum(_, ts) => ts.iter().map(|&(t, _)| t).collect(),
            Node::Product(fs) => fs.iter().map(|&(b, _)| b).collect(),
            Node::Powf(a, b) | Node::Atan2(a, b) => vec![*a, *b],
            Node::Func(_, a) => vec![*a],
        }
    }
}
