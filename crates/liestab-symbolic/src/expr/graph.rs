//! The term store: nodes, their interning and what can be read off a node.
//!
//! Every node is interned once ([`Graph::intern`]), so structurally identical subexpressions
//! share one [`Id`]. The builders that keep nodes in canonical form are in
//! `expr/rewrite.rs`; the derivative is in `expr/diff.rs`.

use std::collections::HashMap;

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
    /// Derivatives already taken, `(node, state variable) -> derivative`: read and written
    /// by [`Graph::diff`] only.
    pub(super) derivatives: HashMap<(Id, u32), Id>,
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

    /// True if a node that `outputs` reach holds a number that is not finite (a constant, or
    /// a sum's constant or coefficient): code for it could not be emitted faithfully.
    pub fn has_non_finite(&self, outputs: &[Id]) -> bool {
        let mut seen = vec![false; self.len()];
        let mut stack: Vec<Id> = outputs.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            let bad = match self.node(id) {
                Node::Const(c) => !c.get().is_finite(),
                Node::Sum(k, ts) => {
                    !k.get().is_finite() || ts.iter().any(|(_, c)| !c.get().is_finite())
                }
                _ => false,
            };
            if bad {
                return true;
            }
            stack.extend(self.children(id));
        }
        false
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
