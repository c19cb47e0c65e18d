//! Exact derivatives: [`Graph::diff`], memoised in the graph, and the rules, one per node kind.

use super::graph::{Func, Graph, Id, Node};

impl Graph {
    /// The derivative of `id` with respect to state variable `var`, memoised.
    pub fn diff(&mut self, id: Id, var: u32) -> Id {
        if let Some(&d) = self.derivatives.get(&(id, var)) {
            return d;
        }
        let d = derivative(self, id, var);
        self.derivatives.insert((id, var), d);
        d
    }
}

/// The derivative of `id` with respect to state variable `var` (not memoised; use
/// [`Graph::diff`]).
fn derivative(g: &mut Graph, id: Id, var: u32) -> Id {
    match g.node(id).clone() {
        Node::Const(_) | Node::Pi | Node::Param(_) => g.constant(0.0),
        Node::Var(i) => g.constant(if i == var { 1.0 } else { 0.0 }),
        Node::Sum(_, ts) => {
            let parts: Vec<(Id, f64)> =
                ts.iter().map(|&(t, c)| (g.diff(t, var), c.get())).collect();
            g.sum(0.0, parts)
        }
        Node::Product(fs) => {
            // d(prod b_i^e_i) = sum_i e_i * P * b_i^-1 * db_i; the builder merges exponents.
            let mut parts = Vec::with_capacity(fs.len());
            for &(b, e) in &fs {
                let db = g.diff(b, var);
                if g.is_zero(db) {
                    continue;
                }
                let p = g.product([(id, 1), (b, -1), (db, 1)]);
                parts.push((p, e as f64));
            }
            g.sum(0.0, parts)
        }
        Node::Powf(b, e) => {
            // d(b^e) = b^e * (e' ln b + e b' / b)
            let (db, de) = (g.diff(b, var), g.diff(e, var));
            let mut parts = Vec::new();
            if !g.is_zero(de) {
                let ln = g.func(Func::Ln, b);
                parts.push(g.product([(id, 1), (de, 1), (ln, 1)]));
            }
            if !g.is_zero(db) {
                parts.push(g.product([(id, 1), (e, 1), (db, 1), (b, -1)]));
            }
            g.sum(0.0, parts.into_iter().map(|p| (p, 1.0)))
        }
        Node::Atan2(y, x) => {
            // d atan2(y, x) = (x dy - y dx) / (x^2 + y^2)
            let (dy, dx) = (g.diff(y, var), g.diff(x, var));
            if g.is_zero(dy) && g.is_zero(dx) {
                return g.constant(0.0);
            }
            let x2 = g.powi(x, 2);
            let y2 = g.powi(y, 2);
            let den = g.add(x2, y2);
            let a = g.product([(x, 1), (dy, 1), (den, -1)]);
            let b = g.product([(y, 1), (dx, 1), (den, -1)]);
            g.sub(a, b)
        }
        Node::Func(f, a) => {
            let da = g.diff(a, var);
            if g.is_zero(da) {
                return da;
            }
            let outer = outer_derivative(g, f, a, id);
            g.mul(outer, da)
        }
    }
}

/// `f'(a)` for `node = f(a)`.
fn outer_derivative(g: &mut Graph, f: Func, a: Id, node: Id) -> Id {
    match f {
        Func::Sin => g.func(Func::Cos, a),
        Func::Cos => {
            let s = g.func(Func::Sin, a);
            g.neg(s)
        }
        Func::Asin | Func::Acos => {
            // +-(1 - a^2)^(-1/2)
            let a2 = g.powi(a, 2);
            let one_minus = g.sum(1.0, [(a2, -1.0)]);
            let root = g.func(Func::Sqrt, one_minus);
            let inv = g.powi(root, -1);
            if f == Func::Asin {
                inv
            } else {
                g.neg(inv)
            }
        }
        Func::Atan => {
            let a2 = g.powi(a, 2);
            let den = g.sum(1.0, [(a2, 1.0)]);
            g.powi(den, -1)
        }
        Func::Sinh => g.func(Func::Cosh, a),
        Func::Cosh => g.func(Func::Sinh, a),
        Func::Tanh => {
            let t2 = g.powi(node, 2);
            g.sum(1.0, [(t2, -1.0)])
        }
        Func::Exp => node,
        Func::Ln => g.powi(a, -1),
        Func::Sqrt => {
            let inv = g.powi(node, -1);
            g.scale(inv, 0.5)
        }
        Func::Abs => g.func(Func::Signum, a),
        Func::Signum => g.constant(0.0),
    }
}
