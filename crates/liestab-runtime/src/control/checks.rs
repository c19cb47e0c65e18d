//! What the control law refuses, checked where it can fail and no more often: a time that
//! loses the oscillators' phase ([`ControlError::InvalidTime`]), a non-finite state
//! ([`ControlError::NonFiniteState`]), a singular frame ([`ControlError::SingularFrame`]) and
//! coefficients whose amplitudes or inputs overflow ([`ControlError::Overflow`]).
//!
//! The checks of a solve run in every evaluation of a closed loop, so they come in two
//! stages: a cheap test that is true only where every check passes (the common case), and the
//! exact checks, in order, only where it is false. The errors are those of the exact checks
//! alone. A non-finite state always fails the test (it makes the right-hand side `x* - x` of
//! the solve, and so the coefficients, non-finite), so the emitted path checks the state among
//! the exact checks, not before the solve.
//!
//! The fused right-hand side of continuous feedback splits the test in two
//! ([`Controller::deferred_coefficients`]): the pivots before the oscillators, the finiteness
//! of the coefficients and of their amplitudes on the result, one sum of its entries (NaN and
//! infinities propagate through the roots, the oscillators and `f(x) u`); where that sum is
//! not finite, the evaluation is redone with every check (`rhs.rs`). The lean RK4 loop takes
//! that sum once per step, on the step's result, which a non-finite stage makes non-finite,
//! and redoes a step that fails it with every check in every stage (`lean.rs`). Either way the
//! run is refused at the same stage with the same error as with every check everywhere.

use core::cmp::Ordering::{Equal, Less};

use nalgebra::SVector;

use super::controller::Controller;
use super::convert::{state_f64, to_f64};
use super::shaping::Shaping;
use super::solve::solved_with_condition;
use crate::error::ControlError;
use crate::real::Real;
use crate::system::ControlAffine;

/// What the caller of the law has checked about `t` itself, so that the law does not check
/// it again in every evaluation.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Checked {
    /// Nothing: the law checks the time.
    Nothing,
    /// Every time of the run keeps the phase ([`Controller::keeps_phase_until`]).
    Time,
}

/// True when every entry is finite. With early exits: in the car's simulation stage they cost
/// less than a branch-free fold, which LLVM does not turn into vector compares here.
#[inline]
pub(crate) fn all_finite<T: Real, const K: usize>(v: &SVector<T, K>) -> bool {
    v.as_slice().iter().all(|e| e.is_finite())
}

/// [`all_finite`] by one sum first ([`sum_is_finite`]): the exact test runs only where the sum
/// is not finite (a non-finite entry, or finite ones that overflow it), so a finite state costs
/// a few additions and one branch instead of a test and branch per entry.
#[cfg(feature = "std")]
#[inline(always)]
pub(crate) fn all_finite_by_sum<T: Real, const K: usize>(v: &SVector<T, K>) -> bool {
    sum_is_finite(v) || all_finite(v)
}

/// True when the sum of the entries is finite, which every entry then is (an infinite or NaN
/// one makes the sum infinite or NaN); false also where finite entries overflow the sum. One
/// test for a whole vector where a false result only costs a second look.
#[inline(always)]
pub(crate) fn sum_is_finite<T: Real, const K: usize>(v: &SVector<T, K>) -> bool {
    // -0 is the sum's exact identity: no addition of the first entry to +0.
    let mut sum = -T::zero();
    for e in v.as_slice() {
        sum += *e;
    }
    sum.is_finite()
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// Refuses a time that loses the oscillators' phase and a non-finite state.
    #[inline]
    pub(crate) fn check_state(&self, t: T, x: &SVector<T, N>) -> Result<(), ControlError<N>> {
        self.check_time(t)?;
        self.check_finite(t, x)
    }

    /// The check of the time, unless the caller has done it ([`Checked`]).
    #[inline(always)]
    pub(crate) fn check_unchecked(&self, t: T, checked: Checked) -> Result<(), ControlError<N>> {
        match checked {
            Checked::Nothing => self.check_time(t),
            Checked::Time => Ok(()),
        }
    }

    /// Refuses a time whose phase `t / eps` modulo 1 is lost: entirely once the period count
    /// reaches `1 / epsilon` (every float is an integer there), undefined for a non-finite `t`.
    #[inline]
    pub(crate) fn check_time(&self, t: T) -> Result<(), ControlError<N>> {
        let periods = (t * self.inv_eps).abs();
        // NaN compares as neither less nor greater: refused too.
        if periods < T::one() / T::default_epsilon() {
            Ok(())
        } else {
            Err(ControlError::InvalidTime { t: to_f64(t), eps: to_f64(self.eps) })
        }
    }

    /// True when every time between `0` and `t_end` (and a few roundings beyond, as the
    /// stages of a fixed-step grid reach) passes [`Controller::check_time`]: a loop over such
    /// a run checks the time once, not in every evaluation. Half the limit leaves room for
    /// the roundings; a run beyond it checks every evaluation.
    pub(crate) fn keeps_phase_until(&self, t_end: T) -> bool {
        let half: T = nalgebra::convert(0.5);
        (t_end * self.inv_eps).abs() < half / T::default_epsilon()
    }

    /// Refuses a non-finite state.
    #[inline]
    pub(crate) fn check_finite(&self, t: T, x: &SVector<T, N>) -> Result<(), ControlError<N>> {
        if all_finite(x) {
            Ok(())
        } else {
            Err(ControlError::NonFiniteState { t: to_f64(t), x: state_f64(x) })
        }
    }

    /// `v` if every entry is finite, else [`ControlError::Overflow`]: what the control law
    /// returns is checked, not only what goes in.
    #[inline]
    pub(crate) fn finite_output<const K: usize>(
        &self,
        t: T,
        x: &SVector<T, N>,
        v: SVector<T, K>,
    ) -> Result<SVector<T, K>, ControlError<N>> {
        if all_finite(&v) {
            Ok(v)
        } else {
            Err(ControlError::Overflow { t: to_f64(t), x: state_f64(x) })
        }
    }

    /// [`Controller::scale_pivoted`] without the finiteness half of its cheap test, for a
    /// caller that tests the finiteness of what it computes from the coefficients instead
    /// (the fused right-hand side, `rhs.rs`): `Gamma a` where the pivots pass
    /// [`PivotTest::passes`](super::solve::PivotTest::passes) and there are no input limits,
    /// else every check. A non-finite coefficient, or one whose amplitude overflows, makes
    /// the inputs and `f(x) u` non-finite (an infinite or NaN factor of each of its terms, a
    /// NaN sign; every field of a valid frame has an entry that is not symbolically zero),
    /// and such a caller then redoes the evaluation through [`Controller::scale_pivoted`].
    /// With limits the limiter would scale such coefficients down, so they take every check.
    #[inline(always)]
    pub(crate) fn deferred_coefficients(
        &self,
        t: T,
        x: &SVector<T, N>,
        solved: &SVector<T, N>,
        hi: T,
        lo: T,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        if self.limits.is_none() && self.pivot_test.passes(hi, lo) {
            return Ok(self.scaled(x, *solved));
        }
        self.scale_pivoted(t, x, Some((*solved, hi, lo)))
    }

    /// [`Controller::scale_solution`] for a solve that reports its largest and smallest
    /// pivot magnitude (the emitted `solve_frame` and `fused_rhs`), whose ratio is the
    /// condition estimate: `None` is a failed solve. A non-finite `x` is refused as such
    /// (the caller need not check it). Always inlined: what is left in the closed loop's
    /// stage is the branch-free test and one call out for the rest.
    #[inline(always)]
    pub(crate) fn scale_pivoted(
        &self,
        t: T,
        x: &SVector<T, N>,
        solved: Option<(SVector<T, N>, T, T)>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        if let Some((a, hi, lo)) = solved {
            let a = self.scaled(x, a);
            if self.clearly_regular(&a, hi, lo) {
                return self.limited(t, x, a);
            }
        }
        let solved = solved.and_then(|(a, hi, lo)| solved_with_condition(a, hi, lo));
        self.checked_solution(t, x, solved)
    }

    /// The control law's half of the coefficients, shared by the general and the emitted
    /// solve: `a = Gamma F^{-1} b` (`b = x* - x` or `-grad P`) from the solution and its condition estimate (the
    /// ratio of the largest to the smallest LU pivot), refusing a failed solve, an estimate
    /// above `max_condition` (or NaN) and non-finite coefficients, then scaled down to the
    /// input limits if there are any.
    #[inline]
    pub(crate) fn scale_solution(
        &self,
        t: T,
        x: &SVector<T, N>,
        solved: Option<(SVector<T, N>, T)>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        if let Some((a, condition)) = solved {
            let a = self.scaled(x, a);
            if self.clearly_regular(&a, condition, T::one()) {
                return self.limited(t, x, a);
            }
        }
        self.checked_solution(t, x, solved)
    }

    /// `a` scaled down to the input limits ([`Controller::limit_coefficients`]); the call,
    /// which is not inlined, only where there are limits.
    #[inline(always)]
    fn limited(
        &self,
        t: T,
        x: &SVector<T, N>,
        a: SVector<T, N>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        if self.limits.is_some() {
            self.limit_coefficients(t, x, a)
        } else {
            Ok(a)
        }
    }

    /// The limiter's scale at `(t, x)`: `|a| / |a without limits|`, 1 where the law is within
    /// the limits; `None` without limits or where the law fails.
    // Read by the simulation's diagnostics, which only the `std` build has.
    #[cfg(feature = "std")]
    pub(crate) fn limiter_scale(&self, t: T, x: &SVector<T, N>) -> Option<T> {
        self.limits.as_ref()?;
        let (a, _) = self.plan.solve(&self.system.frame(x), &self.descent(t, x))?;
        let free = self.scaled(x, a);
        let limited = self.limit_coefficients(t, x, free).ok()?;
        let norm = free.norm();
        (norm > T::zero() && norm.is_finite()).then(|| limited.norm() / norm)
    }

    /// `Gamma h(x) a` (`h` the gain shaping's factor, 1 unless shaped).
    #[inline(always)]
    fn scaled(&self, x: &SVector<T, N>, mut a: SVector<T, N>) -> SVector<T, N> {
        if let Shaping::Constant = self.shaping {
            for (aj, g) in a.as_mut_slice().iter_mut().zip(&self.gains) {
                *aj *= *g;
            }
            a
        } else {
            self.shaped(x, a)
        }
    }

    /// `Gamma h(x) a` for a shaped law, out of line: inlined, its code costs the unshaped
    /// stage a tenth of its time.
    #[inline(never)]
    fn shaped(&self, x: &SVector<T, N>, mut a: SVector<T, N>) -> SVector<T, N> {
        // h = h1 h2; h2 is 1 except for a rational shaping far from the target, where h alone
        // would underflow (see `Shaping::factor`).
        let (h1, h2) = self.shaping.factor(&(x - self.target));
        for (aj, g) in a.as_mut_slice().iter_mut().zip(&self.gains) {
            *aj *= *g * h1;
        }
        if h2 != T::one() {
            for aj in a.as_mut_slice() {
                *aj *= h2;
            }
        }
        a
    }

    /// A sufficient condition, without branches, for every check of
    /// [`Controller::checked_solution`] to pass on `Gamma a` (`scaled`) with the pivot range
    /// `[lo, hi]`: [`PivotTest::passes`](super::solve::PivotTest::passes) and a finite sum of the products `a_j amplitude_j`
    /// (each is then finite; `a_j` too, as every amplitude is finite and a zero one makes an
    /// infinite `a_j` NaN). False where any check might fail; the exact checks decide then.
    #[inline(always)]
    fn clearly_regular(&self, scaled: &SVector<T, N>, hi: T, lo: T) -> bool {
        // -0 is the sum's exact identity: no addition of the first product to +0.
        let mut sum = -T::zero();
        for (aj, amplitude) in scaled.as_slice().iter().zip(&self.amplitude) {
            sum += *aj * *amplitude;
        }
        self.pivot_test.passes(hi, lo) & sum.is_finite()
    }

    /// The exact checks of a solve, in order: a non-finite state, a non-finite gradient of the
    /// potential (if there is one), a failed solve, an estimate above
    /// `max_condition` (or NaN) or non-finite coefficients are a singular frame; a product
    /// `a_j amplitude_j` that is not finite an overflow (the oscillators' amplitudes grow with
    /// `|a|`, as the square or cube root of that product: an overflow would make infinite or
    /// NaN inputs from a finite `a`), unless every input has a finite limit. Then `Gamma a`,
    /// scaled down to the input limits if there are any.
    #[cold]
    #[inline(never)]
    fn checked_solution(
        &self,
        t: T,
        x: &SVector<T, N>,
        solved: Option<(SVector<T, N>, T)>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        self.check_finite(t, x)?;
        if S::POTENTIAL_STATE_NAMES.is_some()
            && !all_finite(&self.system.descent(t, x, &self.target))
        {
            return Err(ControlError::NonFiniteGradient { t: to_f64(t), x: state_f64(x) });
        }
        let singular = |condition: f64| ControlError::SingularFrame {
            t: to_f64(t),
            x: state_f64(x),
            condition,
            max_condition: to_f64(self.max_condition),
        };
        let Some((a, condition)) = solved else {
            return Err(singular(f64::INFINITY));
        };
        let a = self.scaled(x, a);
        // A NaN estimate is refused too (it compares as neither less nor equal).
        let within = matches!(condition.partial_cmp(&self.max_condition), Some(Less | Equal));
        if !within || a.iter().any(|v| !v.is_finite()) {
            return Err(singular(to_f64(condition)));
        }
        // Finite limits on every input scale such a product down to where the law is finite.
        let bounded = self.limits.is_some_and(|l| l.iter().all(|v| v.is_finite()));
        if !bounded && a.iter().zip(&self.amplitude).any(|(aj, c)| !(*aj * *c).is_finite()) {
            return Err(ControlError::Overflow { t: to_f64(t), x: state_f64(x) });
        }
        self.limited(t, x, a)
    }
}
