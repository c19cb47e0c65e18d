//! Common-subexpression elimination over a set of outputs: which nodes are computed, in
//! which order, which are bound to a `let`, and what the straight-line code costs.
//!
//! Hash-consing already makes every shared subexpression one node; this pass decides how
//! the emitted code computes each node once. `sin` and `cos` of one argument become one
//! `sin_cos` step.

use std::collections::{BTreeMap, HashMap, HashSet};

use crate::expr::{Func, Graph, Id, Node};

/// One statement of the emitted code.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Step {
    /// Read state variable `i` from the input vector.
    Var(u32),
    /// Convert parameter `i` from the struct.
    Param(u32),
    /// Bind a node to a temporary.
    Let(Id),
    /// Bind `sin(u)` and `cos(u)` with one `sin_cos(u)`: (sin node, cos node).
    SinCos(Id, Id),
    /// Bind `1 / base^e`, a denominator that several products share: (base, e > 0).
    Recip(Id, i32),
}

/// Operation counts of the emitted straight-line code.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Divisions.
    pub div: usize,
    /// Integer powers (`powi`).
    pub powi: usize,
    /// Calls of elementary functions by name (`sin_cos` counts once for both).
    pub calls: BTreeMap<String, usize>,
}

impl OpCounts {
    /// All operations together.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.powi + self.calls.values().sum::<usize>()
    }
}

impl std::fmt::Display for OpCounts {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} ops ({} add, {} mul, {} div, {} powi",
            self.total(),
            self.add,
            self.mul,
            self.div,
            self.powi
        )?;
        for (name, k) in &self.calls {
            write!(f, ", {k} {name}")?;
        }
        write!(f, ")")
    }
}

/// The plan for computing a set of outputs.
#[derive(Clone, Debug)]
pub struct Schedule {
    /// Statements in dependency order.
    pub steps: Vec<Step>,
    /// For every node id: true if the emitted code refers to it by a temporary's name.
    pub bound: Vec<bool>,
    /// Denominators `(base, e)` computed once as a reciprocal and multiplied by.
    pub recips: HashSet<(Id, i32)>,
    /// Cost of the code.
    pub ops: OpCounts,
}

/// Plans the code that computes `outputs` together.
pub fn schedule(g: &Graph, outputs: &[Id]) -> Schedule {
    let len = g.len();
    let mut reachable = vec![false; len];
    let mut stack: Vec<Id> = outputs.to_vec();
    while let Some(id) = stack.pop() {
        if std::mem::replace(&mut reachable[id.index()], true) {
            continue;
        }
        stack.extend(g.children(id));
    }
    let mut uses = vec![0u32; len];
    for (i, r) in reachable.iter().enumerate() {
        if *r {
            for c in g.children(Id(i as u32)) {
                uses[c.index()] += 1;
            }
        }
    }
    for o in outputs {
        uses[o.index()] += 1;
    }

    // Denominators shared by several products: one division, then multiplications.
    let mut den_uses: HashMap<(Id, i32), u32> = HashMap::new();
    for (i, r) in reachable.iter().enumerate() {
        if let (true, Node::Product(fs)) = (*r, g.node(Id(i as u32))) {
            for &(b, e) in fs.iter().filter(|f| f.1 < 0) {
                *den_uses.entry((b, -e)).or_default() += 1;
            }
        }
    }
    let recips: HashSet<(Id, i32)> =
        den_uses.into_iter().filter(|&(_, k)| k >= 2).map(|(d, _)| d).collect();
    let mut recip_done: HashSet<(Id, i32)> = HashSet::new();

    let mut steps = Vec::new();
    let mut bound = vec![false; len];
    let mut ops = OpCounts::default();
    for i in 0..len {
        if !reachable[i] || bound[i] {
            continue;
        }
        let id = Id(i as u32);
        if let Node::Product(fs) = g.node(id) {
            for &(b, e) in fs.iter().filter(|f| f.1 < 0) {
                if recips.contains(&(b, -e)) && recip_done.insert((b, -e)) {
                    steps.push(Step::Recip(b, -e));
                    ops.div += 1;
                    ops.powi += usize::from(-e >= 2);
                }
            }
        }
        match g.node(id) {
            Node::Const(_) | Node::Pi => {}
            Node::Var(k) => {
                steps.push(Step::Var(*k));
                bound[i] = true;
            }
            Node::Param(k) => {
                steps.push(Step::Param(*k));
                bound[i] = true;
            }
            &Node::Func(f @ (Func::Sin | Func::Cos), u) => {
                let other = if f == Func::Sin { Func::Cos } else { Func::Sin };
                let partner = g.lookup(&Node::Func(other, u)).filter(|p| reachable[p.index()]);
                match partner {
                    Some(p) => {
                        let (s, c) = if f == Func::Sin { (id, p) } else { (p, id) };
                        steps.push(Step::SinCos(s, c));
                        bound[s.index()] = true;
                        bound[c.index()] = true;
                        *ops.calls.entry("sin_cos".into()).or_default() += 1;
                    }
                    None => {
                        steps.push(Step::Let(id));
                        bound[i] = true;
                        *ops.calls.entry(f.name().into()).or_default() += 1;
                    }
                }
            }
            node => {
                count(node, &recips, &mut ops);
                let transcendental =
                    matches!(node, Node::Func(..) | Node::Powf(..) | Node::Atan2(..));
                if transcendental || uses[i] >= 2 {
                    steps.push(Step::Let(id));
                    bound[i] = true;
                }
            }
        }
    }
    Schedule { steps, bound, recips, ops }
}

fn count(node: &Node, recips: &HashSet<(Id, i32)>, ops: &mut OpCounts) {
    match node {
        Node::Sum(k, ts) => {
            ops.add += ts.len() + usize::from(k.get() != 0.0) - 1;
            ops.mul += ts.iter().filter(|(_, c)| c.get().abs() != 1.0).count();
        }
        Node::Product(fs) => {
            let shared = fs.iter().filter(|&&(b, e)| e < 0 && recips.contains(&(b, -e))).count();
            let num = fs.iter().filter(|f| f.1 > 0).count() + shared;
            let den = fs.len() - num;
            ops.powi += fs
                .iter()
                .filter(|&&(b, e)| e >= 2 || (e <= -2 && !recips.contains(&(b, -e))))
                .count();
            ops.mul += num.saturating_sub(1) + den.saturating_sub(1);
            ops.div += usize::from(den > 0);
        }
        Node::Func(f, _) => *ops.calls.entry(f.name().into()).or_default() += 1,
        Node::Powf(..) => *ops.calls.entry("powf".into()).or_default() += 1,
        Node::Atan2(..) => *ops.calls.entry("atan2".into()).or_default() += 1,
        Node::Const(_) | Node::Pi | Node::Var(_) | Node::Param(_) => {}
    }
}
