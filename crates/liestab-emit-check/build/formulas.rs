//! Random formulas with rough bounds on their values, so that every function of the DSL is
//! applied inside its domain.

use crate::expr::{add, bin, mul, num, sq, var, Ex, FUNCTIONS};
use crate::rng::Rng;

/// Random formulas with rough bounds on `|value|` for states in `[-1, 1]` and parameters in
/// `[0.5, 2]`, used to keep every function inside its domain.
pub(crate) struct Gen<'a> {
    pub(crate) rng: &'a mut Rng,
    pub(crate) n: usize,
    pub(crate) params: usize,
    pub(crate) next_function: usize,
}

pub(crate) const COEFFICIENTS: [f64; 10] = [0.1, 0.2, 0.25, 0.3, 0.4, 0.5, 0.75, 1.0, 1.25, 1.5];

impl Gen<'_> {
    pub(crate) fn var(&mut self) -> Ex {
        var(self.rng.below(self.n))
    }

    pub(crate) fn coefficient(&mut self) -> f64 {
        self.rng.pick(&COEFFICIENTS)
    }

    pub(crate) fn call(&mut self, f: &'static str, args: Vec<Ex>) -> Ex {
        let method = self.rng.chance(0.3);
        Ex::Call(f, args, method)
    }

    /// `c * e` with `c` chosen so that `|c * e| <= target`.
    pub(crate) fn scaled(&mut self, (e, bound): (Ex, f64), target: f64) -> (Ex, f64) {
        if bound <= target {
            return (e, bound);
        }
        let c = ((target / bound * 100.0).floor() / 100.0).max(0.01);
        (mul(num(c), e), bound * c)
    }

    /// A positive expression `k + u*u`, `k + sin(u)` or `k + cos(u)`, at least `lo`.
    pub(crate) fn positive(&mut self, depth: usize) -> (Ex, f64, f64) {
        let (u, b) = self.small(depth);
        match self.rng.below(3) {
            0 => {
                let k = self.rng.pick(&[0.5, 1.0, 1.5, 2.0, 3.0]);
                (add(num(k), sq(&u)), k, k + b * b)
            }
            1 => {
                let k = self.rng.pick(&[2.0, 2.5, 3.0]);
                let s = self.call("sin", vec![u]);
                (add(num(k), s), k - 1.0, k + 1.0)
            }
            _ => {
                let k = self.rng.pick(&[2.0, 3.0]);
                let c = self.call("cos", vec![u]);
                (add(num(k), c), k - 1.0, k + 1.0)
            }
        }
    }

    /// A function argument.
    pub(crate) fn small(&mut self, depth: usize) -> (Ex, f64) {
        let choices = if depth > 0 { 8 } else { 6 };
        match self.rng.below(choices) {
            0 => (self.var(), 1.0),
            1 => {
                let (c0, c1) = (self.coefficient(), self.coefficient());
                let t = mul(num(c1), self.var());
                let e = if self.rng.chance(0.5) { add(num(c0), t) } else { bin('-', t, num(c0)) };
                (e, c0 + c1)
            }
            2 => (mul(self.var(), self.var()), 1.0),
            3 => {
                let (c1, c2) = (self.coefficient(), self.coefficient());
                let e =
                    bin('-', add(self.var(), mul(num(c1), self.var())), mul(num(c2), self.var()));
                (e, 1.0 + c1 + c2)
            }
            4 if self.params > 0 => {
                let p = Ex::Param(self.rng.below(self.params));
                (mul(p, self.var()), 2.0)
            }
            4 | 5 => {
                let c = self.rng.pick(&[0.25, 0.3, 0.5]);
                (mul(mul(num(c), Ex::Pi), self.var()), std::f64::consts::PI * c)
            }
            _ => self.factor(depth - 1),
        }
    }

    /// One function of the DSL applied inside its domain.
    pub(crate) fn function(&mut self, depth: usize) -> (Ex, f64) {
        let f = if self.rng.chance(0.6) {
            self.next_function = (self.next_function + 1) % FUNCTIONS.len();
            FUNCTIONS[self.next_function]
        } else {
            self.rng.pick(&FUNCTIONS)
        };
        let u = self.small(depth);
        let one = |g: &mut Self, f, e| g.call(f, vec![e]);
        match f {
            "sin" | "cos" => (one(self, f, u.0), 1.0),
            "tanh" => (one(self, f, u.0), 1.0),
            "atan" => (one(self, f, u.0), 1.6),
            "signum" => (one(self, f, u.0), 1.0),
            "abs" => (one(self, f, u.0.clone()), u.1),
            "tan" => {
                let (a, b) = self.scaled(u, 1.2);
                (one(self, f, a), b.tan())
            }
            "sec" => {
                let (a, b) = self.scaled(u, 1.0);
                (one(self, f, a), 1.0 / b.cos())
            }
            "csc" | "cot" => {
                let (a, _) = self.scaled(u, 1.0);
                (one(self, f, add(num(1.5), a)), 2.1)
            }
            "asin" | "acos" => {
                let (a, _) = self.scaled(u, 0.8);
                (one(self, f, a), 2.5)
            }
            "sinh" | "cosh" | "exp" => {
                let (a, b) = self.scaled(u, 1.5);
                (one(self, f, a), b.exp())
            }
            "ln" => {
                let (p, lo, hi) = self.positive(depth);
                (one(self, f, p), lo.ln().abs().max(hi.ln().abs()))
            }
            "sqrt" => {
                let (p, _, hi) = self.positive(depth);
                (one(self, f, p), hi.sqrt())
            }
            "atan2" => {
                let (p, _, _) = self.positive(depth);
                (self.call(f, vec![u.0, p]), 1.6)
            }
            "powi" => {
                if self.rng.chance(0.7) {
                    let (a, b) = self.scaled(u, 1.3);
                    let k = self.rng.range(2, 5);
                    (self.call(f, vec![a, num(k as f64)]), b.powi(k as i32))
                } else {
                    let (p, lo, _) = self.positive(depth);
                    let k = self.rng.range(1, 3) as f64;
                    (self.call(f, vec![p, num(-k)]), lo.powf(-k))
                }
            }
            "powf" => {
                if self.rng.chance(0.25) {
                    // An integer-valued exponent: the macro turns it into `powi`.
                    let (a, b) = self.scaled(u, 1.3);
                    let k = self.rng.pick(&["2.0", "3.0", "2"]);
                    (self.call(f, vec![a, Ex::Num(k.into())]), b.powi(3).max(b * b))
                } else {
                    let (p, lo, hi) = self.positive(depth);
                    let e = self.rng.pick(&[0.5, 1.5, -0.5, -1.25, 2.5, 0.75, 0.3]);
                    (self.call(f, vec![p, num(e)]), lo.powf(e).max(hi.powf(e)))
                }
            }
            _ => {
                // pow: a positive base to a varying exponent.
                let (p, lo, hi) = self.positive(depth);
                let (e, b) = self.scaled(u, 1.2);
                (self.call(f, vec![p, e]), lo.powf(-b).max(hi.powf(b)))
            }
        }
    }

    /// A factor of a term.
    pub(crate) fn factor(&mut self, depth: usize) -> (Ex, f64) {
        let roll = self.rng.below(20);
        match roll {
            0..=10 => self.function(depth),
            11 | 12 => (self.var(), 1.0),
            13 | 14 => {
                let (u, b) = self.small(depth);
                let (d, lo, _) = self.positive(0);
                (bin('/', u, d), b / lo)
            }
            15 if self.params > 0 => {
                let p = Ex::Param(self.rng.below(self.params));
                (mul(p, self.var()), 2.0)
            }
            15 | 16 => {
                let c = self.coefficient();
                (mul(mul(num(c), Ex::Pi), self.var()), std::f64::consts::PI * c)
            }
            17 if depth > 0 => {
                // A sum inside a product.
                let k = self.rng.range(3, 4);
                self.sum(k, depth - 1)
            }
            _ => {
                let u = self.small(depth);
                let (a, b) = self.scaled(u, 1.2);
                let k = self.rng.range(2, 3);
                (self.call("powi", vec![a, num(k as f64)]), b.powi(k as i32))
            }
        }
    }

    /// `c * f1 [* f2]`.
    pub(crate) fn term(&mut self, depth: usize) -> (Ex, f64) {
        let (mut e, mut b) = self.factor(depth);
        if self.rng.chance(0.3) {
            let (f, fb) = self.factor(depth.saturating_sub(1));
            e = mul(e, f);
            b *= fb;
        }
        if self.params > 0 && self.rng.chance(0.15) {
            let p = Ex::Param(self.rng.below(self.params));
            (mul(p, e), 2.0 * b)
        } else if self.rng.chance(0.8) {
            let c = self.coefficient();
            (mul(num(c), e), c * b)
        } else {
            (e, b)
        }
    }

    /// A sum of `k` terms with random signs.
    pub(crate) fn sum(&mut self, k: usize, depth: usize) -> (Ex, f64) {
        let terms: Vec<(Ex, f64)> = (0..k).map(|_| self.term(depth)).collect();
        let signs: Vec<bool> = (0..k).map(|_| self.rng.chance(0.35)).collect();
        join(terms.into_iter().zip(signs).collect())
    }
}

/// Adds or subtracts the terms, left to right.
pub(crate) fn join(terms: Vec<((Ex, f64), bool)>) -> (Ex, f64) {
    let mut it = terms.into_iter();
    let ((first, mut bound), neg) = it.next().expect("a term");
    let mut e = if neg { Ex::Neg(Box::new(first)) } else { first };
    for ((t, b), neg) in it {
        e = bin(if neg { '-' } else { '+' }, e, t);
        bound += b;
    }
    (e, bound)
}
