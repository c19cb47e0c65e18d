//! Numeric evaluation of graph nodes in `f64`, for compile-time checks and tests.

use super::graph::{Graph, Id, Node};

/// Evaluates every node up to the largest id in `outputs` at one point and returns the values
/// of `outputs`.
pub fn eval(g: &Graph, outputs: &[Id], state: &[f64], params: &[f64]) -> Vec<f64> {
    let Some(last) = outputs.iter().map(|id| id.index()).max() else {
        return Vec::new();
    };
    let mut vals = vec![0.0f64; last + 1];
    for (i, node) in g.nodes()[..=last].iter().enumerate() {
        vals[i] = match node {
            Node::Const(c) => c.get(),
            Node::Pi => std::f64::consts::PI,
            Node::Var(k) => state.get(*k as usize).copied().unwrap_or(f64::NAN),
            Node::Param(k) => params.get(*k as usize).copied().unwrap_or(f64::NAN),
            Node::Sum(k, ts) => {
                ts.iter().fold(k.get(), |acc, &(t, c)| acc + c.get() * vals[t.index()])
            }
            Node::Product(fs) => fs.iter().fold(1.0, |acc, &(b, e)| acc * vals[b.index()].powi(e)),
            Node::Powf(b, e) => vals[b.index()].powf(vals[e.index()]),
            Node::Func(f, a) => f.eval(vals[a.index()]),
            Node::Atan2(y, x) => vals[y.index()].atan2(vals[x.index()]),
        };
    }
    outputs.iter().map(|id| vals[id.index()]).collect()
}
