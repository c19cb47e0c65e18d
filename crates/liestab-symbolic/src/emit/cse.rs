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
    let reachable = reachable(g, outputs);
    let uses = uses(g, &reachable, outputs);
    let recips = shared_denominators(g, &reachable);
    let mut planner = Planner {
        g,
        reachable,
        uses,
        recip_done: HashSet::new(),
        schedule: Schedule {
            steps: Vec::new(),
            bound: vec![false; g.len()],
            recips,
            ops: OpCounts::default(),
        },
    };
    for i in 0..g.len() {
        planner.visit(Id(i as u32));
    }
    planner.schedule
}

/// For every node: whether an output depends on it.
fn reachable(g: &Graph, outputs: &[Id]) -> Vec<bool> {
    let mut reachable = vec![false; g.len()];
    let mut stack: Vec<Id> = outputs.to_vec();
    while let Some(id) = stack.pop() {
        if std::mem::replace(&mut reachable[id.index()], true) {
            continue;
        }
        stack.extend(g.children(id));
    }
    reachable
}

/// For every node: how many reachable nodes and outputs refer to it.
fn uses(g: &Graph, reachable: &[bool], outputs: &[Id]) -> Vec<u32> {
    let mut uses = vec![0u32; g.len()];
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
    uses
}

/// Denominators `(base, e)` that several reachable products share: one division, then
/// multiplications.
fn shared_denominators(g: &Graph, reachable: &[bool]) -> HashSet<(Id, i32)> {
    let mut den_uses: HashMap<(Id, i32), u32> = HashMap::new();
    for (i, r) in reachable.iter().enumerate() {
        if let (true, Node::Product(fs)) = (*r, g.node(Id(i as u32))) {
            for &(b, e) in fs.iter().filter(|f| f.1 < 0) {
                *den_uses.entry((b, -e)).or_default() += 1;
            }
        }
    }
    den_uses.into_iter().filter(|&(_, k)| k >= 2).map(|(d, _)| d).collect()
}

/// The schedule under construction, visited node by node in id order (children first).
struct Planner<'g> {
    g: &'g Graph,
    reachable: Vec<bool>,
    uses: Vec<u32>,
    /// The shared denominators already computed.
    recip_done: HashSet<(Id, i32)>,
    schedule: Schedule,
}

impl Planner<'_> {
    /// The steps for node `id`, if it is reachable and not bound yet.
    fn visit(&mut self, id: Id) {
        let i = id.index();
        if !self.reachable[i] || self.schedule.bound[i] {
            return;
        }
        if let Node::Product(fs) = self.g.node(id) {
            self.reciprocals(fs);
        }
        match self.g.node(id) {
            Node::Const(_) | Node::Pi => {}
            Node::Var(k) => self.bind(Step::Var(*k), &[id]),
            Node::Param(k) => self.bind(Step::Param(*k), &[id]),
            &Node::Func(f @ (Func::Sin | Func::Cos), u) => self.sine_or_cosine(id, f, u),
            node => {
                count(node, &self.schedule.recips, &mut self.schedule.ops);
                let transcendental =
                    matches!(node, Node::Func(..) | Node::Powf(..) | Node::Atan2(..));
                if transcendental || self.uses[i] >= 2 {
                    self.bind(Step::Let(id), &[id]);
                }
            }
        }
    }

    /// The shared denominators of a product's factors `fs` that are not computed yet.
    fn reciprocals(&mut self, fs: &[(Id, i32)]) {
        for &(b, e) in fs.iter().filter(|f| f.1 < 0) {
            if self.schedule.recips.contains(&(b, -e)) && self.recip_done.insert((b, -e)) {
                self.schedule.steps.push(Step::Recip(b, -e));
                self.schedule.ops.div += 1;
                self.schedule.ops.powi += usize::from(-e >= 2);
            }
        }
    }

    /// `sin(u)` or `cos(u)` (`f`, node `id`): one `sin_cos` step with its partner if the
    /// partner is reachable, else a call of its own.
    fn sine_or_cosine(&mut self, id: Id, f: Func, u: Id) {
        let other = if f == Func::Sin { Func::Cos } else { Func::Sin };
        let partner = self.g.lookup(&Node::Func(other, u)).filter(|p| self.reachable[p.index()]);
        let calls = &mut self.schedule.ops.calls;
        match partner {
            Some(p) => {
                let (s, c) = if f == Func::Sin { (id, p) } else { (p, id) };
                *calls.entry("sin_cos".into()).or_default() += 1;
                self.bind(Step::SinCos(s, c), &[s, c]);
            }
            None => {
                *calls.entry(f.name().into()).or_default() += 1;
                self.bind(Step::Let(id), &[id]);
            }
        }
    }

    /// Appends `step`, which binds `nodes`.
    fn bind(&mut self, step: Step, nodes: &[Id]) {
        self.schedule.steps.push(step);
        for n in nodes {
            self.schedule.bound[n.index()] = true;
        }
    }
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
