//! Polynomials over the graph's monomials: products of sums multiplied out, for the
//! determinants and cofactors of the block inverses.

use std::collections::BTreeMap;

use crate::expr::{Graph, Id, Node};

/// Most terms that an expanded determinant or cofactor may have.
pub const MAX_TERMS: usize = 400;

/// A polynomial over monomials (graph nodes that are neither constants nor sums): constant
/// plus coefficient per monomial.
#[derive(Clone, Debug, Default)]
pub(super) struct Poly {
    pub(super) constant: f64,
    pub(super) terms: BTreeMap<Id, f64>,
}

impl Poly {
    /// `id` with every product of sums (to a positive power) multiplied out.
    pub(super) fn of(g: &mut Graph, id: Id) -> Option<Poly> {
        let node = g.node(id).clone();
        match node {
            Node::Const(c) => Some(Poly { constant: c.get(), terms: BTreeMap::new() }),
            Node::Sum(k, ts) => {
                let mut p = Poly { constant: k.get(), terms: BTreeMap::new() };
                for (t, c) in ts {
                    let mut q = Poly::of(g, t)?;
                    q.scale(c.get());
                    p.add(&q);
                }
                (p.terms.len() <= MAX_TERMS).then_some(p)
            }
            Node::Product(fs) => {
                let mut p = Poly { constant: 1.0, terms: BTreeMap::new() };
                let mut atoms = Vec::new();
                for (b, e) in fs {
                    if e > 0 && e <= 4 && matches!(g.node(b), Node::Sum(..)) {
                        let q = Poly::of(g, b)?;
                        for _ in 0..e {
                            p = Poly::mul(g, &p, &q)?;
                        }
                    } else {
                        atoms.push((b, e));
                    }
                }
                if atoms.is_empty() {
                    return Some(p);
                }
                let atom = g.product(atoms);
                let q = Poly::monomial(g, atom, 1.0);
                Poly::mul(g, &p, &q)
            }
            _ => Some(Poly::monomial(g, id, 1.0)),
        }
    }

    /// `c * id`, decomposed if `id` is a constant or a scaled monomial.
    fn monomial(g: &Graph, id: Id, c: f64) -> Poly {
        let mut p = Poly::default();
        p.add_term(g, id, c);
        p
    }

    fn add_term(&mut self, g: &Graph, id: Id, c: f64) {
        match g.node(id) {
            Node::Const(v) => self.constant += c * v.get(),
            Node::Sum(k, ts) => {
                self.constant += c * k.get();
                for &(t, ct) in ts {
                    *self.terms.entry(t).or_insert(0.0) += c * ct.get();
                }
            }
            _ => *self.terms.entry(id).or_insert(0.0) += c,
        }
    }

    pub(super) fn scale(&mut self, c: f64) {
        self.constant *= c;
        for v in self.terms.values_mut() {
            *v *= c;
        }
    }

    pub(super) fn add(&mut self, q: &Poly) {
        self.constant += q.constant;
        for (&t, &c) in &q.terms {
            *self.terms.entry(t).or_insert(0.0) += c;
        }
        self.terms.retain(|_, c| *c != 0.0);
    }

    pub(super) fn mul(g: &mut Graph, p: &Poly, q: &Poly) -> Option<Poly> {
        if (p.terms.len() + 1) * (q.terms.len() + 1) > 4 * MAX_TERMS {
            return None;
        }
        let mut out = Poly { constant: p.constant * q.constant, terms: BTreeMap::new() };
        for (&t, &c) in &p.terms {
            if q.constant != 0.0 {
                *out.terms.entry(t).or_insert(0.0) += c * q.constant;
            }
        }
        for (&t, &c) in &q.terms {
            if p.constant != 0.0 {
                *out.terms.entry(t).or_insert(0.0) += c * p.constant;
            }
        }
        for (&a, &ca) in &p.terms {
            for (&b, &cb) in &q.terms {
                let m = g.product([(a, 1), (b, 1)]);
                out.add_term(g, m, ca * cb);
            }
        }
        out.terms.retain(|_, c| *c != 0.0);
        (out.terms.len() <= MAX_TERMS).then_some(out)
    }
}

/// The polynomial as one canonical sum (which folds `sin^2 + cos^2` pairs).
pub(super) fn poly_to_id(g: &mut Graph, p: &Poly) -> Id {
    let terms: Vec<(Id, f64)> = p.terms.iter().map(|(&t, &c)| (t, c)).collect();
    g.sum(p.constant, terms)
}
