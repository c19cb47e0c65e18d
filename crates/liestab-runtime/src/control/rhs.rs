//! The closed-loop right-hand side in one call (the lean RK4 loop over it is in `lean.rs`).
//!
//! When the macro specialised the frame (`S::FUSED`), [`Controller::control_rhs`] calls the
//! emitted [`ControlAffine::fused_rhs`]: fields, frame, the solve of `F(x) a = x* - x` block by
//! block (symbolic inverses, or the unrolled LU on the emitted entries), this controller's law
//! through [`ColumnLaw`] and `f(x) u`, as straight-line code without intermediate matrices. Otherwise it takes the general path
//! (`fields_and_frame`, the block LU, [`Controller::inputs_from_coefficients`]). Both use the
//! same law: the gains and the singular-frame check of `Controller::scale_solution`, the
//! oscillator terms of `Controller::degree2_terms`, `Controller::degree3_terms` and
//! `Controller::degree4_terms`.

use nalgebra::SVector;

use super::checks::{sum_is_finite, Checked};
use super::controller::Controller;
use crate::error::ControlError;
use crate::real::Real;
use crate::system::{ColumnLaw, ControlAffine};

/// The controller's law at one time and state, as the emitted code applies it. `DEFERRED`:
/// the finiteness of the coefficients and their amplitudes is left to the caller, which tests
/// the result ([`Controller::deferred_coefficients`]); otherwise the law checks everything
/// ([`Controller::scale_pivoted`]).
struct Law<'a, S, const N: usize, const M: usize, T, const DEFERRED: bool> {
    controller: &'a Controller<S, N, M, T>,
    t: T,
    x: &'a SVector<T, N>,
    base: (T, T),
    /// Control errors added to the inputs.
    offset: SVector<T, M>,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real, const DEFERRED: bool>
    ColumnLaw<T, N> for Law<'_, S, N, M, T, DEFERRED>
{
    type Error = ControlError<N>;

    #[inline(always)]
    fn coefficients(
        &self,
        solved: &SVector<T, N>,
        pivot_max: T,
        pivot_min: T,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let c = self.controller;
        if DEFERRED {
            c.deferred_coefficients(self.t, self.x, solved, pivot_max, pivot_min)
        } else {
            c.scale_pivoted(self.t, self.x, Some((*solved, pivot_max, pivot_min)))
        }
    }

    #[inline(always)]
    fn degree1(&self, _j: usize, a: T) -> T {
        a
    }

    #[inline(always)]
    fn degree2(&self, j: usize, a: T) -> (T, T) {
        self.controller.degree2_terms(j, a, self.base)
    }

    #[inline(always)]
    fn degree3(&self, j: usize, a: T) -> (T, T, T) {
        self.controller.degree3_terms(j, a, self.base)
    }

    #[inline(always)]
    fn degree4(&self, j: usize, a: T) -> (T, T) {
        self.controller.degree4_terms(j, a, self.base)
    }

    #[inline(always)]
    fn input_offset(&self, i: usize) -> T {
        self.offset[i]
    }
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// The control part `f(x) u(t, x)` of the closed-loop right-hand side (continuous
    /// feedback), in one fused evaluation when the macro specialised the frame.
    ///
    /// # Errors
    /// A non-finite state or a singular frame, as [`Controller::coefficients`].
    #[inline]
    pub fn control_rhs(&self, t: T, x: &SVector<T, N>) -> Result<SVector<T, N>, ControlError<N>> {
        self.control_rhs_with_input_errors(t, x, &SVector::zeros())
    }

    /// `f(x) (u(t, x) + n)`: the control part with control errors `n` on the inputs (such as
    /// Fig. 2's `n1 = 2 cos(10 pi t)`, `n2 = sin(20 pi t)`), which then share the fields with
    /// the control law instead of evaluating them again in a drift `g = f(x) n`.
    ///
    /// # Errors
    /// As [`Controller::control_rhs`].
    #[inline]
    pub fn control_rhs_with_input_errors(
        &self,
        t: T,
        x: &SVector<T, N>,
        n: &SVector<T, M>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let rhs = self.control_rhs_at(t, self.base_angle(t), x, n, Checked::Nothing)?;
        self.finite_output(t, x, rhs)
    }

    /// [`Controller::control_rhs_with_input_errors`] with the base angle's `(sin, cos)` at
    /// `t` already computed (the integrator's middle stages share it), checking of `(t, x)`
    /// only what the caller has not (`checked`), and not checking the result (the
    /// integrators check the states).
    #[inline(always)]
    pub(crate) fn control_rhs_at(
        &self,
        t: T,
        base: (T, T),
        x: &SVector<T, N>,
        n: &SVector<T, M>,
        checked: Checked,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        if S::FUSED {
            // The emitted solve's checks refuse a non-finite state (`scale_pivoted`), the general
            // path's in `coefficients_with_frame`.
            self.check_unchecked(t, checked)?;
            // One test of the result stands for the finiteness of every coefficient and
            // amplitude: where it fails, the evaluation is redone with every check, which
            // refuses such a state with its exact error or, where the checks pass (a control
            // error or a field that is not finite), returns the same result.
            return match self.fused_deferred(t, base, x, n) {
                Some(Ok(r)) if sum_is_finite(&r) => Ok(r),
                Some(Err(e)) => Err(e),
                _ => self.fused_rhs_checked(t, base, x, n),
            };
        }
        self.general_rhs(t, x, n)
    }

    /// The fused right-hand side with the finiteness of the coefficients and amplitudes left
    /// to the caller ([`Controller::deferred_coefficients`]): a result that is not finite
    /// needs [`Controller::fused_rhs_checked`] (or the whole step it is part of: `lean.rs`).
    /// For a system with `S::FUSED`.
    #[inline(always)]
    pub(crate) fn fused_deferred(
        &self,
        t: T,
        base: (T, T),
        x: &SVector<T, N>,
        n: &SVector<T, M>,
    ) -> Option<Result<SVector<T, N>, ControlError<N>>> {
        let law = Law::<S, N, M, T, true> { controller: self, t, x, base, offset: *n };
        let b = self.descent(t, x);
        self.system().fused_rhs(x, &b, &law)
    }

    /// The fused right-hand side with every check in the law: where the deferred test of
    /// [`Controller::control_rhs_at`] fails. Out of line, so that the common path keeps
    /// none of its code.
    #[cold]
    #[inline(never)]
    pub(crate) fn fused_rhs_checked(
        &self,
        t: T,
        base: (T, T),
        x: &SVector<T, N>,
        n: &SVector<T, M>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let law = Law::<S, N, M, T, false> { controller: self, t, x, base, offset: *n };
        let b = self.descent(t, x);
        // `FUSED` promises `Some`; an implementation that breaks it reads as singular.
        match self.system().fused_rhs(x, &b, &law) {
            Some(r) => r,
            None => self.scale_solution(t, x, None),
        }
    }

    /// [`Controller::control_rhs_with_input_errors`] through the general path whatever the
    /// frame: fields and frame as matrices, the block LU, the oscillators, `f(x) (u + n)`.
    ///
    /// For tests (the reference of the emitted path), not part of the API.
    ///
    /// # Errors
    /// As [`Controller::control_rhs`].
    #[doc(hidden)]
    pub fn control_rhs_general(
        &self,
        t: T,
        x: &SVector<T, N>,
        n: &SVector<T, M>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let rhs = self.general_rhs(t, x, n)?;
        self.finite_output(t, x, rhs)
    }

    /// The general path without the check of its result (the integrators check the states).
    #[inline]
    fn general_rhs(
        &self,
        t: T,
        x: &SVector<T, N>,
        n: &SVector<T, M>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let (fields, frame) = self.system().fields_and_frame(x);
        let a = self.coefficients_with_frame(t, x, &frame)?;
        Ok(fields * (n + self.inputs_from_coefficients(t, &a)))
    }
}
