//! The oracle's fields as jets of order 3 (value and partial derivatives up to the third, from
//! hyper-hyper-dual numbers), and the bracket of two jets by the Leibniz rule, so that a bracket
//! of degree `k` is a jet of order `4 - k` and one of degree 4 is known at the point.

use liestab::FrameColumn;
use num_dual::HyperHyperDual64;

use crate::oracle::Oracle;

/// A vector field at one point with its partial derivatives up to `order` (at most 3):
/// `d1[r][k] = d_k v_r`, `d2[r][k][l] = d_k d_l v_r`, `d3[r][k][l][m] = d_k d_l d_m v_r`
/// (symmetric in the derivative indices; the orders above `order` are zero).
#[derive(Clone, Debug)]
pub struct Jet<const N: usize> {
    /// How many orders of derivatives are known.
    pub order: usize,
    /// The entries.
    pub v: [f64; N],
    /// First derivatives.
    pub d1: [[f64; N]; N],
    /// Second derivatives.
    pub d2: [[[f64; N]; N]; N],
    /// Third derivatives.
    pub d3: [[[[f64; N]; N]; N]; N],
}

impl<const N: usize> Jet<N> {
    fn zero(order: usize) -> Self {
        Jet {
            order,
            v: [0.0; N],
            d1: [[0.0; N]; N],
            d2: [[[0.0; N]; N]; N],
            d3: [[[[0.0; N]; N]; N]; N],
        }
    }

    /// `[u, w] = Dw u - Du w` (the crate's convention `[f, g] = Dg f - Df g`), one order lower
    /// than the lower of the two: every derivative of `(Dw u)_r = sum_k d_k w_r u_k` by the
    /// Leibniz rule.
    pub fn bracket(u: &Jet<N>, w: &Jet<N>) -> Jet<N> {
        let order = u.order.min(w.order);
        assert!(order >= 1, "a bracket needs first derivatives");
        let mut out = Jet::zero(order - 1);
        // One half, `Dq p`, with the sign `s`.
        let mut half = |p: &Jet<N>, q: &Jet<N>, s: f64| {
            for r in 0..N {
                for k in 0..N {
                    out.v[r] += s * q.d1[r][k] * p.v[k];
                    if order < 2 {
                        continue;
                    }
                    for l in 0..N {
                        out.d1[r][l] += s * (q.d2[r][k][l] * p.v[k] + q.d1[r][k] * p.d1[k][l]);
                        if order < 3 {
                            continue;
                        }
                        for m in 0..N {
                            out.d2[r][l][m] += s
                                * (q.d3[r][k][l][m] * p.v[k]
                                    + q.d2[r][k][l] * p.d1[k][m]
                                    + q.d2[r][k][m] * p.d1[k][l]
                                    + q.d1[r][k] * p.d2[k][l][m]);
                        }
                    }
                }
            }
        };
        half(u, w, 1.0);
        half(w, u, -1.0);
        out
    }
}

/// The oracle's fields as jets of order 3 at `x`, by evaluating it once per triple of
/// directions `k <= l <= m` on hyper-hyper-dual numbers (`x_i + eps1 [i = k] + eps2 [i = l] +
/// eps3 [i = m]`).
pub fn jets<O: Oracle<N, M>, const N: usize, const M: usize>(o: &O, x: &[f64; N]) -> [Jet<N>; M] {
    let mut out: [Jet<N>; M] = std::array::from_fn(|_| Jet::zero(3));
    for k in 0..N {
        for l in k..N {
            for m in l..N {
                let along = |i: usize, j: usize| if i == j { 1.0 } else { 0.0 };
                let lifted: [HyperHyperDual64; N] = std::array::from_fn(|i| {
                    HyperHyperDual64::new(
                        x[i],
                        along(i, k),
                        along(i, l),
                        along(i, m),
                        0.0,
                        0.0,
                        0.0,
                        0.0,
                    )
                });
                let v = o.oracle_fields(&lifted);
                for (jet, vi) in out.iter_mut().zip(&v) {
                    for (r, y) in vi.iter().enumerate() {
                        jet.v[r] = y.re;
                        jet.d1[r][k] = y.eps1;
                        jet.d1[r][l] = y.eps2;
                        jet.d1[r][m] = y.eps3;
                        for (a, b, d) in
                            [(k, l, y.eps1eps2), (k, m, y.eps1eps3), (l, m, y.eps2eps3)]
                        {
                            jet.d2[r][a][b] = d;
                            jet.d2[r][b][a] = d;
                        }
                        for [a, b, c] in
                            [[k, l, m], [k, m, l], [l, k, m], [l, m, k], [m, k, l], [m, l, k]]
                        {
                            jet.d3[r][a][b][c] = y.eps1eps2eps3;
                        }
                    }
                }
            }
        }
    }
    out
}

/// The column `c` at the jets' point: its first field bracketed with each further one, left to
/// right.
pub fn column<const N: usize>(fields: &[Jet<N>], c: FrameColumn) -> [f64; N] {
    let letters = c.letters();
    let mut jet = fields[letters[0]].clone();
    for &i in &letters[1..] {
        jet = Jet::bracket(&jet, &fields[i]);
    }
    jet.v
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::derivatives;
    use crate::oracle::Scalar;

    /// Fields with products and trigonometry in every entry, so that every derivative matters.
    struct Mixed;

    impl Oracle<5, 2> for Mixed {
        const COLUMNS: [FrameColumn; 5] = [FrameColumn::field(0); 5];
        const SOURCE: &'static str = "";
        fn oracle_fields<D: Scalar>(&self, x: &[D; 5]) -> [[D; 5]; 2] {
            let one = D::from(1.0);
            [
                [x[2].cos(), x[2].sin() * x[0], x[4] * x[4], (x[2] - x[3]).sin(), x[0] * x[1]],
                [x[3] * x[4], x[4], one, x[0] * x[0] + x[2], (x[1] * x[3]).sin()],
            ]
        }
    }

    /// The chained form of order 5: `[[[f1, f2], f1], f1] = -e5`.
    struct Chained5;

    impl Oracle<5, 2> for Chained5 {
        const COLUMNS: [FrameColumn; 5] = [FrameColumn::field(0); 5];
        const SOURCE: &'static str = "";
        fn oracle_fields<D: Scalar>(&self, x: &[D; 5]) -> [[D; 5]; 2] {
            let (z, one) = (D::from(0.0), D::from(1.0));
            [[one, z, x[1], x[2], x[3]], [z, one, z, z, z]]
        }
    }

    fn close(a: &[f64; 5], b: &[f64; 5]) -> bool {
        a.iter().zip(b).all(|(p, q)| (p - q).abs() <= 1e-12 * (1.0 + q.abs()))
    }

    #[test]
    fn jets_agree_with_the_second_order_oracle_and_the_jacobi_identity() {
        let x = [0.3, -0.7, 0.45, 0.1, -0.25];
        let j = jets(&Mixed, &x);
        let d = derivatives(&Mixed, &x);
        for c in [[0, 1], [1, 0]] {
            let c = FrameColumn::word(c);
            assert!(close(&column(&j, c), &d.frame(&[c; 5])[0]), "{c:?}");
        }
        for c in [[0, 1, 0], [0, 1, 1], [1, 0, 1]] {
            let c = FrameColumn::word(c);
            assert!(close(&column(&j, c), &d.frame(&[c; 5])[0]), "{c:?}");
        }
        // [[[a, b], a], b] = [[[a, b], b], a], and [[[b, a], ..]] is its negative.
        let (abab, abba) = (FrameColumn::word([0, 1, 0, 1]), FrameColumn::word([0, 1, 1, 0]));
        let (u, v) = (column(&j, abab), column(&j, abba));
        assert!(close(&u, &v), "{u:?} vs {v:?}");
        let w = column(&j, FrameColumn::word([1, 0, 0, 1])).map(|a| -a);
        assert!(close(&u, &w), "{u:?} vs {w:?}");
        assert!(u.iter().any(|a| a.abs() > 1e-3));
        // A word whose fourth bracket needs third derivatives: not the Jacobi partner.
        let aaab = column(&j, FrameColumn::word([0, 1, 0, 0]));
        assert!(!close(&aaab, &u));
    }

    #[test]
    fn the_chained_form_has_its_closed_form_brackets() {
        let j = jets(&Chained5, &[0.2, -0.4, 0.6, 0.8, -1.0]);
        let e = |k: usize, s: f64| std::array::from_fn(|i| if i == k { s } else { 0.0 });
        assert_eq!(column(&j, FrameColumn::bracket(0, 1)), e(2, -1.0));
        assert_eq!(column(&j, FrameColumn::word([0, 1, 0])), e(3, -1.0));
        assert_eq!(column(&j, FrameColumn::word([0, 1, 0, 0])), e(4, -1.0));
        assert_eq!(column(&j, FrameColumn::word([0, 1, 0, 1])), [0.0; 5]);
    }
}
