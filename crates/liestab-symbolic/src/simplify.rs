//! Rewrites applied while sums are built, beyond the collection of like terms.

use std::collections::BTreeMap;

use crate::expr::{Func, Graph, Id, Node};

/// Finds one pair `c * P * sin(u)^k` and `c * P * sin(u)^(k-2) * cos(u)^2` among the terms of a
/// sum and returns the ids of both and their replacement `c * P * sin(u)^(k-2)`.
///
/// Brackets of rotation-like fields produce such pairs; folding them keeps brackets as short as
/// the closed forms a user compares them with (the car's `[[drive, steer], drive]` becomes
/// `(sin theta, -cos theta, 0, 0)`).
pub(crate) fn pythagorean(g: &mut Graph, terms: &BTreeMap<Id, f64>) -> Option<(Id, Id, Id, f64)> {
    for (&t, &c) in terms {
        let factors: Vec<(Id, i32)> = match g.node(t) {
            Node::Product(fs) => fs.clone(),
            _ => continue,
        };
        for (pos, &(s, e)) in factors.iter().enumerate() {
            let Node::Func(Func::Sin, u) = *g.node(s) else {
                continue;
            };
            if e < 2 {
                continue;
            }
            let cos = Node::Func(Func::Cos, u);
            let Some(cos) = g.lookup(&cos) else { continue };
            let mut partner: BTreeMap<Id, i32> = factors.iter().copied().collect();
            partner.insert(s, e - 2);
            *partner.entry(cos).or_insert(0) += 2;
            partner.retain(|_, e| *e != 0);
            let partner = Node::Product(partner.into_iter().collect());
            let Some(partner) = g.lookup(&partner) else {
                continue;
            };
            if terms.get(&partner) != Some(&c) {
                continue;
            }
            let mut reduced = factors.clone();
            reduced[pos].1 = e - 2;
            let reduced = g.product(reduced);
            return Some((t, partner, reduced, c));
        }
    }
    None
}
