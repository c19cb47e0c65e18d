//! The builders of the graph and the rewrites they apply, so that every node is in a canonical
//! sum-of-products form. The form makes the identities which keep Lie brackets small hold by
//! construction:
//!
//! * sums are flat, map each non-constant term to a coefficient and carry one constant, so
//!   `e - e`, `0 * e`, `1 * e` and `-(-e)` vanish as the terms are collected;
//! * products are flat, map each base to an integer exponent and carry no coefficient (a scaled
//!   product is a one-term sum), so `e / e` and `e * e^-1` cancel;
//! * commutative operands are sorted by [`Id`], so `a + b` and `b + a` are one node;
//! * `sin(u)^2 + cos(u)^2` (under a common factor) folds into one term;
//! * `tan`, `sec`, `csc` and `cot` are rewritten into `sin` and `cos`, so that the emitted code
//!   needs one `sin_cos` per argument;
//! * functions and powers of constants are folded.

use std::collections::BTreeMap;

use super::graph::{Func, Graph, Id, Node, Real};

/// The canonical builders.
impl Graph {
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
        if let Some((a, b, reduced, c)) = pythagorean(self, &acc) {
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
}

/// Finds two terms `c * P * sin(u)^k` and `c * P * sin(u)^(k-2) * cos(u)^2` among the terms of
/// a sum and returns the ids of both and their replacement `c * P * sin(u)^(k-2)`.
///
/// Brackets of rotation-like fields produce such terms; folding them keeps brackets as short as
/// the closed forms a user compares them with (the car's `[[drive, steer], drive]` becomes
/// `(sin theta, -cos theta, 0, 0)`).
fn pythagorean(g: &mut Graph, terms: &BTreeMap<Id, f64>) -> Option<(Id, Id, Id, f64)> {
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
