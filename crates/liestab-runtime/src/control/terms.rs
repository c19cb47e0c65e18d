//! Each column's oscillating terms as data: which input each term drives, its size and how it
//! oscillates. The closed forms that read the terms without the time (the inputs' peaks in
//! `limits.rs`, the excursions in `excursion.rs`) share this one list; `law.rs` evaluates the
//! same terms in time, written out for speed.

use super::controller::Controller;
use crate::real::Real;
use crate::system::ControlAffine;

/// How a term oscillates, with harmonics of the base frequency `2 pi / eps`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Wave {
    /// A constant (a field's coefficient).
    Constant,
    /// `cos(k w t)`.
    Cos(u32),
    /// `sin(k w t)`.
    Sin(u32),
    /// `cos(k1 w t) sin(k2 w t)`.
    CosSin(u32, u32),
}

/// One term of a column: `size * wave` (up to sign) added to `input`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Term<T> {
    /// The input it drives.
    pub(crate) input: usize,
    /// Its amplitude, non-negative: the column's factor times the term's constant and weight.
    pub(crate) size: T,
    /// How it oscillates.
    pub(crate) wave: Wave,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// The terms of column `j` whose factor (the [`Controller::column_amplitude`] of its
    /// coefficient) is `c`, signs dropped: a field's constant; degree 2, `c cos` and `c sin`;
    /// degree 3, `c cos(kappa1)`, `c sin(kappa2)`, `c cos(kappa1) sin(kappa2)`; degree 4, a field
    /// thrice `2 c cos(kappa)` on it and `6 c sin(3 kappa)` on the other, both twice
    /// `c cos(kappa1)` and `c cos(kappa2) + c sin(kappa')`; each times its amplitude weight.
    pub(crate) fn column_terms(&self, j: usize, c: T) -> heapless::Vec<Term<T>, 4> {
        let c = c.abs();
        let two = T::one() + T::one();
        let [w0, w1, w2] = self.term_weights[j];
        let [k1, k2, k3] = self.kappa[j];
        let term = |input, size, wave| Term { input, size, wave };
        let terms: &[Term<T>] = match *S::FRAME[j].letters() {
            [i] => &[term(i, c, Wave::Constant)],
            [l0, l1] => &[term(l0, w0 * c, Wave::Cos(k1)), term(l1, w1 * c, Wave::Sin(k1))],
            [l0, l1, l2] => &[
                term(l0, w0 * c, Wave::Cos(k1)),
                term(l1, w1 * c, Wave::Sin(k2)),
                term(l2, w2 * c, Wave::CosSin(k1, k2)),
            ],
            [l0, l1, l2, l3] if l2 == l3 => {
                let (thrice, other) = if l2 == l0 { (l0, l1) } else { (l1, l0) };
                let (w_thrice, w_other) = if l2 == l0 { (w0, w1) } else { (w1, w0) };
                &[
                    term(thrice, w_thrice * two * c, Wave::Cos(k1)),
                    term(other, w_other * (two + two + two) * c, Wave::Sin(k2)),
                ]
            }
            [l0, l1, _, _] => &[
                term(l0, w0 * c, Wave::Cos(k1)),
                term(l1, w1 * c, Wave::Cos(k2)),
                term(l1, w1 * c, Wave::Sin(k3)),
            ],
            // `build` refuses other degrees.
            _ => &[],
        };
        terms.iter().copied().collect()
    }
}
