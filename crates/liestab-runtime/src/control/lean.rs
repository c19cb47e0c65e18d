//! The lean closed loop: continuous feedback under classical RK4, only the final state.

use nalgebra::SVector;

use super::checks::Checked;
use super::controller::Controller;
use super::convert::{state_f64, to_f64};
use crate::error::ControlError;
use crate::integrate::{rk4_over, TimeGrid, MAX_STEPS};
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
        mut drift: impl FnMut(T, &SVector<T, N>) -> SVector<T, N>,
        mut input_errors: impl FnMut(T) -> SVector<T, M>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let grid =
            TimeGrid::with_steps(T::zero(), t_end, steps).filter(|_| steps as f64 <= MAX_STEPS);
        let Some(grid) = grid else {
            return Err(ControlError::InvalidSteps { steps, max: MAX_STEPS });
        };
        // Every stage time lies in [0, t_end] (up to rounding): checked once for the run
        // where it can be, in every evaluation otherwise.
        let checked = if self.keeps_phase_until(t_end) { Checked::Time } else { Checked::Nothing };
        // The oscillators' angle at the last stage time: the two middle stages share it.
        let mut memo: Option<(T, (T, T))> = None;
        let rhs = |t: T, y: &SVector<T, N>| -> Result<SVector<T, N>, ControlError<N>> {
            let base = match memo {
                Some((tm, base)) if tm == t => base,
                _ => {
                    let base = self.base_angle(t);
                    memo = Some((t, base));
                    base
                }
            };
            let n = input_errors(t);
            Ok(drift(t, y) + self.control_rhs_at(t, base, y, &n, checked)?)
        };
        let x = rk4_over(&grid, x0, rhs)?;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ControlError::NonFiniteState { t: to_f64(t_end), x: state_f64(&x) });
        }
        Ok(x)
    }
}
