//! Input limits: the peak of each input over a period as a closed form of the coefficients,
//! and the scaling of `a(x)` that keeps every peak within its limit.
//!
//! Each column's terms oscillate with amplitudes that are closed forms of its coefficient
//! `|a_j|`: `|a_j|` (a field), `2 sqrt(c_j |a_j|)` on both fields of a degree-2 column,
//! `2 cbrt(c_j |a_j|)` on each of the three of a degree-3 column, and
//! `(c_j |a_j|)^(1/4)` times 2 and 6 (a field thrice) or 1 and 2 (both fields twice) on the
//! two of a degree-4 column, each times its amplitude weight. The sum of an input's amplitudes
//! bounds `|u_i(t)|` at every instant. Scaling `a` by `s` scales a degree-`d` column's amplitudes by `s^(1/d)`, so with
//! `sigma = s^(1/12)` each bound is a polynomial in `sigma` with non-negative coefficients
//! (powers 12, 6, 4, 3), and the largest feasible `s` is found by bisection on it.

use nalgebra::SVector;

use super::controller::Controller;
use crate::error::BuildError;
use crate::real::Real;
use crate::system::ControlAffine;

/// The amplitude bounds of one input, split by the power of `sigma` they scale with:
/// `[degree 1 (sigma^12), degree 2 (sigma^6), degree 3 (sigma^4), degree 4 (sigma^3)]`.
type Split<T> = [T; 4];

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// The input limits `u_max_i` the controller respects, if any.
    pub fn input_limits(&self) -> Option<&[T; M]> {
        self.limits.as_ref()
    }

    /// An upper bound of `|u_i(t)|` over every `t` for frozen coefficients `a`: the sum of
    /// the amplitudes of input `i`'s terms (exact when at most one term oscillates on it, and
    /// reached by the field columns' constants).
    pub fn input_peaks(&self, a: &SVector<T, N>) -> SVector<T, M> {
        let split = self.split_peaks(a);
        SVector::from_fn(|i, _| split[i].iter().fold(T::zero(), |s, v| s + *v))
    }

    fn split_peaks(&self, a: &SVector<T, N>) -> [Split<T>; M] {
        let mut out = [[T::zero(); 4]; M];
        for (j, column) in S::FRAME.iter().enumerate() {
            let degree = column.degree().clamp(1, 4);
            for term in self.column_terms(j, self.column_amplitude(j, a[j]).0) {
                out[term.input][degree - 1] += term.size;
            }
        }
        out
    }

    /// `a` scaled by the largest `s` in `(0, 1]` that keeps every input's peak bound within
    /// its limit (`a` itself when it is within already, so that the law near the target is
    /// the unlimited one).
    #[inline]
    pub(crate) fn limit_coefficients(&self, a: SVector<T, N>) -> SVector<T, N> {
        let Some(limits) = &self.limits else { return a };
        let split = self.split_peaks(&a);
        // A margin of a few roundings: the law computes the amplitudes by other operations.
        let margin = T::one() - T::default_epsilon() * nalgebra::convert::<f64, T>(16.0);
        let bound = |i: usize, sigma: T| {
            let (s3, s4) = (sigma * sigma * sigma, sigma * sigma * sigma * sigma);
            let s6 = s3 * s3;
            split[i][0] * s6 * s6 + split[i][1] * s6 + split[i][2] * s4 + split[i][3] * s3
        };
        let feasible = |sigma: T| (0..M).all(|i| bound(i, sigma) <= limits[i] * margin);
        if feasible(T::one()) {
            return a;
        }
        let (mut lo, mut hi) = (T::zero(), T::one());
        let half: T = nalgebra::convert(0.5);
        // Halving 64 times reaches the resolution of f64 (and f32) from [0, 1].
        for _ in 0..64 {
            let mid = (lo + hi) * half;
            if mid <= lo || mid >= hi {
                break;
            }
            if feasible(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let s3 = lo * lo * lo;
        let s6 = s3 * s3;
        a * (s6 * s6)
    }
}

/// The limits in the controller's float type, refusing a non-positive or NaN limit and one
/// that is zero in `T` (an `f32` limit above its range is no limit, not an error).
pub(crate) fn checked_limits<T: Real, const M: usize>(
    limits: Option<[f64; M]>,
) -> Result<Option<[T; M]>, BuildError> {
    let Some(l) = limits else { return Ok(None) };
    if let Some(&v) = l.iter().find(|v| v.is_nan() || **v <= 0.0) {
        return Err(BuildError::InvalidSetting {
            name: "input_limits",
            value: v,
            reason: "each limit must be positive (f64::INFINITY for none)",
        });
    }
    let mut out = [T::zero(); M];
    for (o, v) in out.iter_mut().zip(l) {
        *o = nalgebra::convert(v);
        if *o == T::zero() {
            return Err(BuildError::InvalidSetting {
                name: "input_limits",
                value: v,
                reason: "it is zero in the controller's float type",
            });
        }
    }
    Ok(Some(out))
}
