//! The lean closed loop: continuous feedback under classical RK4, only the final state.

use nalgebra::SVector;

use super::checks::{sum_is_finite, Checked};
use super::controller::Controller;
use super::convert::{state_f64, to_f64};
use crate::error::ControlError;
use crate::integrate::{rk4_over, rk4_step, TimeGrid, MAX_STEPS};
use crate::real::Real;
use crate::system::ControlAffine;

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// The closed loop `xdot = g(t, x) + f(x) (u(t, x) + n(t))` (continuous feedback, control
    /// errors `n`; pass `|_| SVector::zeros()` for none) from `x0` at `t = 0` to `t_end` with
    /// `steps` classical RK4 steps, returning only the final state: the lean path for sweeps
    /// and embedded targets (no recording, no allocation, any float type). The steps are those
    /// of [`crate::Integrator::Rk4`] in a simulation: the same [`TimeGrid`] (`t_k = k h`, the
    /// last step ending exactly at `t_end`) and the same [`crate::integrate::rk4_step`].
    ///
    /// # Errors
    /// [`ControlError::InvalidSteps`] for no step or more than [`crate::MAX_STEPS`] (as a
    /// simulation refuses them); the first failure of the control law (non-finite state,
    /// singular frame, invalid time) in any stage; [`ControlError::NonFiniteState`] for a
    /// final state that is not finite.
    pub fn rk4_final_state(
        &self,
        x0: SVector<T, N>,
        t_end: T,
        steps: usize,
        drift: impl FnMut(T, &SVector<T, N>) -> SVector<T, N>,
        input_errors: impl FnMut(T) -> SVector<T, M>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let grid =
            TimeGrid::with_steps(T::zero(), t_end, steps).filter(|_| steps as f64 <= MAX_STEPS);
        let Some(grid) = grid else {
            return Err(ControlError::InvalidSteps { steps, max: MAX_STEPS });
        };
        // Every stage time lies in [0, t_end] (up to rounding): checked once for the run
        // where it can be, in every evaluation otherwise.
        let checked = if self.keeps_phase_until(t_end) { Checked::Time } else { Checked::Nothing };
        let mut stage = Stage { controller: self, checked, memo: None, drift, input_errors };
        let x = if S::FUSED {
            let mut x = x0;
            for k in 0..grid.steps() {
                let (tk, hk) = grid.step(k);
                // The finiteness of the stages' coefficients and amplitudes is tested once,
                // on the step's result (which a non-finite stage makes non-finite); where it
                // or a stage fails, the step is redone with every check in every stage,
                // which refuses it at the same stage with the same error.
                x = match rk4_step(&mut |t, y| stage.deferred(t, y), tk, &x, hk) {
                    Ok(next) if sum_is_finite(&next) => next,
                    _ => redo_step(&mut stage, tk, &x, hk)?,
                };
            }
            x
        } else {
            rk4_over(&grid, x0, |t, y| stage.checked(t, y))?
        };
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ControlError::NonFiniteState { t: to_f64(t_end), x: state_f64(&x) });
        }
        Ok(x)
    }
}

/// One stage of the lean loop: the drift, the control errors and the law at `(t, y)`.
struct Stage<'c, S, const N: usize, const M: usize, T, D, E> {
    controller: &'c Controller<S, N, M, T>,
    checked: Checked,
    /// The oscillators' angle at the last stage time: the two middle stages share it.
    memo: Option<(T, (T, T))>,
    drift: D,
    input_errors: E,
}

/// A stage whose result the deferred test did not clear ([`Stage::deferred`]).
struct Redo;

impl<S, const N: usize, const M: usize, T, D, E> Stage<'_, S, N, M, T, D, E>
where
    S: ControlAffine<N, M>,
    T: Real,
    D: FnMut(T, &SVector<T, N>) -> SVector<T, N>,
    E: FnMut(T) -> SVector<T, M>,
{
    /// `(sin, cos)` of the oscillators' angle at `t`, and the control errors there.
    #[inline(always)]
    fn angle_and_errors(&mut self, t: T) -> ((T, T), SVector<T, M>) {
        let base = match self.memo {
            Some((tm, base)) if tm == t => base,
            _ => {
                let base = self.controller.base_angle(t);
                self.memo = Some((t, base));
                base
            }
        };
        (base, (self.input_errors)(t))
    }

    /// The stage with every check of the law (`control_rhs_at`).
    #[inline(always)]
    fn checked(&mut self, t: T, y: &SVector<T, N>) -> Result<SVector<T, N>, ControlError<N>> {
        let (base, n) = self.angle_and_errors(t);
        // The drift first, as before the law: its sine does not end the stage's chain.
        let g = (self.drift)(t, y);
        Ok(g + self.controller.control_rhs_at(t, base, y, &n, self.checked)?)
    }

    /// The stage with the finiteness of the law's result left to the step
    /// (`fused_deferred`); `Redo` wherever the law would look further.
    #[inline(always)]
    fn deferred(&mut self, t: T, y: &SVector<T, N>) -> Result<SVector<T, N>, Redo> {
        let (base, n) = self.angle_and_errors(t);
        let g = (self.drift)(t, y);
        let c = self.controller;
        c.check_unchecked(t, self.checked).map_err(|_| Redo)?;
        match c.fused_deferred(t, base, y, &n) {
            Some(Ok(u)) => Ok(g + u),
            _ => Err(Redo),
        }
    }
}

/// The step from `(t, x)` again with every check in every stage: where the deferred one did
/// not clear it. Out of line, so that the loop keeps none of its code.
#[cold]
#[inline(never)]
fn redo_step<S, const N: usize, const M: usize, T, D, E>(
    stage: &mut Stage<'_, S, N, M, T, D, E>,
    t: T,
    x: &SVector<T, N>,
    h: T,
) -> Result<SVector<T, N>, ControlError<N>>
where
    S: ControlAffine<N, M>,
    T: Real,
    D: FnMut(T, &SVector<T, N>) -> SVector<T, N>,
    E: FnMut(T) -> SVector<T, M>,
{
    rk4_step(&mut |t, y| stage.checked(t, y), t, x, h)
}
