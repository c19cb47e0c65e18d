//! Input limits: the peak of each input over a period as a closed form of the coefficients,
//! and the scaling of `a(x)` that keeps every peak within its limit.
//!
//! Each column's terms oscillate with amplitudes that are closed forms of its coefficient
//! `|a_j|`: `|a_j|` (a field), `2 sqrt(c_j |a_j|)` on both fields of a degree-2 column,
//! `2 cbrt(c_j |a_j|)` on each of the three of a degree-3 column, and
//! `(c_j |a_j|)^(1/4)` times 2 and 6 (a field thrice) or 1 and 2 (both fields twice) on the
//! two of a degree-4 column, each times its amplitude weight. The sum of an input's amplitudes
//! bounds `|u_i(t)|` at every instant. Scaling `a` by `s` scales a degree-`d` column's
//! amplitudes by `s^(1/d)`, so with `sigma = s^(1/12)` each bound is a polynomial in `sigma`
//! with non-negative coefficients (powers 12, 6, 4, 3), and the largest feasible `s` is found
//! by bisection on it: on `[0, 1]` in the common case, and where that finds `sigma < 1/1024`
//! (extreme gains or tiny limits) on a bracket from the polynomial's terms, whose ratio is
//! below 1.6 at every magnitude. The scaled coefficients are then checked by the law's own
//! arithmetic, against limits lowered by a margin for the roundings of the oscillations and
//! of the sum, so that `|u_i(t)| <= u_max_i` holds exactly.

use nalgebra::SVector;

use super::controller::Controller;
use super::convert::{state_f64, to_f64};
use crate::error::{BuildError, ControlError, SettingsError};
use crate::math::{cbrt, min_normal, sqrt};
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

    /// True when the peak bounds of `a`, computed as the law computes its amplitudes, are
    /// within `limits` (already margined).
    fn within(&self, a: &SVector<T, N>, limits: &[T; M]) -> bool {
        let split = self.split_peaks(a);
        (0..M).all(|i| split[i].iter().fold(T::zero(), |s, v| s + *v) <= limits[i])
    }

    /// `a` scaled by the largest `s` in `(0, 1]` that keeps every input's peak bound within
    /// its limit (`a` itself when it is within already, so that the law near the target is
    /// the unlimited one).
    ///
    /// # Errors
    /// [`ControlError::LimitsUnreachable`] when no positive scale is representable: every
    /// scaled coefficient would underflow to zero in `T`.
    #[inline]
    pub(crate) fn limit_coefficients(
        &self,
        t: T,
        x: &SVector<T, N>,
        a: SVector<T, N>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        if self.limits.is_none() {
            return Ok(a);
        }
        let limits = self.margined_limits;
        let split = self.split_peaks(&a);
        if feasible(&split, &limits, T::one()) {
            return Ok(a);
        }
        let sigma = bisect(&split, &limits, T::zero(), T::one());
        let tiny: T = nalgebra::convert(1.0 / 1024.0);
        if sigma >= tiny {
            if let Some(scaled) = self.checked_scale(&a, sigma, &limits) {
                return Ok(scaled);
            }
        }
        self.limit_extreme(t, x, a, &limits)
    }

    /// `a` scaled by `sigma^12` as `(a sigma^6) sigma^6` (in range where `sigma^12` alone
    /// underflows), lowered by a few roundings until the law's own amplitudes fit; `None`
    /// when they do not or the result is zero.
    fn checked_scale(&self, a: &SVector<T, N>, sigma: T, limits: &[T; M]) -> Option<SVector<T, N>> {
        let mut sigma = sigma;
        let mut step = T::default_epsilon() * nalgebra::convert::<f64, T>(4.0);
        for _ in 0..12 {
            let s3 = sigma * sigma * sigma;
            let s6 = s3 * s3;
            let scaled = (a * s6) * s6;
            if scaled.iter().all(|v| *v == T::zero()) {
                return None;
            }
            if self.within(&scaled, limits) {
                return Some(scaled);
            }
            sigma *= T::one() - step;
            step *= nalgebra::convert::<f64, T>(4.0);
        }
        None
    }

    /// The rare path of [`Controller::limit_coefficients`]: the scale for any finite `a`,
    /// by bisection on a bracket from the bound's terms (`sigma` between `0.62` and `1` times
    /// the smallest `(u_max_i / c_id)^(1/p_d)`), after scaling `a` down by powers of
    /// `epsilon` where its amplitudes overflow.
    #[cold]
    #[inline(never)]
    fn limit_extreme(
        &self,
        t: T,
        x: &SVector<T, N>,
        a: SVector<T, N>,
        limits: &[T; M],
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let unreachable = || ControlError::LimitsUnreachable { t: to_f64(t), x: state_f64(x) };
        let mut base = a;
        let mut split = self.split_peaks(&base);
        for _ in 0..64 {
            if split.iter().flatten().all(|v| v.is_finite()) {
                break;
            }
            base *= T::default_epsilon();
            split = self.split_peaks(&base);
        }
        if !split.iter().flatten().all(|v| v.is_finite()) {
            return Err(unreachable());
        }
        let mut hi = T::one();
        for (c, l) in split.iter().zip(limits) {
            if l.is_finite() {
                for (d, &cd) in c.iter().enumerate() {
                    if cd > T::zero() {
                        hi = hi.min(root(d, *l) / root(d, cd));
                    }
                }
            }
        }
        let half: T = nalgebra::convert(0.5);
        let mut lo = hi * nalgebra::convert::<f64, T>(0.62);
        for _ in 0..64 {
            if lo <= T::zero() || feasible(&split, limits, lo) {
                break;
            }
            lo *= half;
        }
        if !(lo > T::zero() && feasible(&split, limits, lo)) {
            return Err(unreachable());
        }
        let sigma = bisect(&split, limits, lo, hi);
        self.checked_scale(&base, sigma, limits).ok_or_else(unreachable)
    }
}

/// The limits lowered by the roundings between the peak bound and the law's inputs: a harmonic
/// by binary powers (below `3 epsilon` in magnitude per complex product, two per bit of
/// `kappa`), two of them and a few products in a term, and the two sums, the law's and the
/// bound's, of at most `3 N` terms on one input. Computed once, when the controller is built.
pub(crate) fn margined_limits<T: Real, const N: usize, const M: usize>(
    limits: &[T; M],
    kappa: &[[u32; 3]; N],
) -> [T; M] {
    let k = kappa.iter().flatten().fold(1u32, |m, &k| m.max(k));
    let bits = (u32::BITS - k.leading_zeros()) as f64;
    let roundings = 8.0 + 12.0 * bits + 6.0 * N as f64;
    let margin = T::one() - T::default_epsilon() * nalgebra::convert::<f64, T>(roundings);
    limits.map(|l| l * margin)
}

/// `x^(1/p)` for the power `p = 12, 6, 4, 3` of `sigma` in the bound's term `d` (0 to 3).
fn root<T: Real>(d: usize, x: T) -> T {
    match d {
        0 => cbrt(sqrt(sqrt(x))),
        1 => cbrt(sqrt(x)),
        2 => sqrt(sqrt(x)),
        _ => cbrt(x),
    }
}

/// Every input's bound at `sigma`, `c0 sigma^12 + c1 sigma^6 + c2 sigma^4 + c3 sigma^3`
/// (the high powers applied one factor at a time, so that they stay in range), within its
/// limit.
fn feasible<T: Real, const M: usize>(split: &[Split<T>; M], limits: &[T; M], sigma: T) -> bool {
    let (s3, s4) = (sigma * sigma * sigma, sigma * sigma * sigma * sigma);
    let s6 = s3 * s3;
    (0..M).all(|i| {
        let c = &split[i];
        (c[0] * s6) * s6 + c[1] * s6 + c[2] * s4 + c[3] * s3 <= limits[i]
    })
}

/// The largest `sigma` in `[lo, hi)` found feasible by bisection, to the resolution of `T`
/// (`lo` is feasible or zero).
fn bisect<T: Real, const M: usize>(split: &[Split<T>; M], limits: &[T; M], lo: T, hi: T) -> T {
    let (mut lo, mut hi) = (lo, hi);
    let half: T = nalgebra::convert(0.5);
    // Halving 64 times reaches the resolution of f64 (and f32) from [0, 1].
    for _ in 0..64 {
        let mid = (lo + hi) * half;
        if mid <= lo || mid >= hi {
            break;
        }
        if feasible(split, limits, mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// A limit-like setting in float type `T`: each value positive, finite (or infinite where
/// `infinite_ok`, meaning none: a finite value that overflows `T` is then none too) and at
/// least the smallest normal number of `T`. `positive` is the reason given for a NaN, a
/// non-positive value and a refused infinity.
pub(crate) fn checked_positive<T: Real, const M: usize>(
    name: &'static str,
    values: [f64; M],
    positive: &'static str,
    infinite_ok: bool,
) -> Result<[T; M], SettingsError> {
    let bad = |value, reason| Err(SettingsError { name, value, reason });
    let mut out = [T::zero(); M];
    for (o, &v) in out.iter_mut().zip(&values) {
        if v.is_nan() || v <= 0.0 || (v.is_infinite() && !infinite_ok) {
            return bad(v, positive);
        }
        *o = nalgebra::convert(v);
        if !o.is_finite() && !infinite_ok {
            return bad(v, "it overflows the controller's float type");
        }
        if *o < min_normal::<T>() {
            return bad(
                v,
                "it is subnormal or zero in the controller's float type (below 2.2e-308 in \
                 f64, 1.2e-38 in f32)",
            );
        }
    }
    Ok(out)
}

/// The input limits in the controller's float type ([`checked_positive`]).
pub(crate) fn checked_limits<T: Real, const M: usize>(
    limits: Option<[f64; M]>,
) -> Result<Option<[T; M]>, BuildError> {
    limits
        .map(|l| {
            checked_positive(
                "input_limits",
                l,
                "each limit must be positive (f64::INFINITY for none)",
                true,
            )
        })
        .transpose()
        .map_err(BuildError::from)
}
