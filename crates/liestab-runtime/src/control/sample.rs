//! The sampled feedback as a control task runs it: [`Controller::sample`] at each `t_j`, then
//! only the oscillators until the next sample.

use nalgebra::SVector;

use super::controller::Controller;
use crate::error::ControlError;
use crate::real::Real;
use crate::system::ControlAffine;

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// Samples the state at `t` (a sampling time `t_j`) for the pi_eps feedback: computes and
    /// holds `a(x)` for the period (see [`Sample`]).
    ///
    /// # Errors
    /// As [`Controller::coefficients`]: a non-finite state or a singular frame.
    pub fn sample(
        &self,
        t: T,
        x: &SVector<T, N>,
    ) -> Result<Sample<'_, S, N, M, T>, ControlError<N>> {
        Ok(Sample { controller: self, t, x: *x, a: self.coefficients(t, x)? })
    }
}

/// The coefficients `a(x(t_j))` of one sampling period: the theorem's pi_eps feedback as a
/// control task runs it. At `t_j` the task measures `x` and calls [`Controller::sample`] (the
/// frame and the solve, the expensive part); until `t_j + eps` it only calls
/// [`Sample::inputs`] at the actuator rate (one `sin_cos` and the harmonics), each cheaper
/// than a whole `Controller::inputs(t, x)` (`cargo bench --bench float`; BENCHMARKS.md).
///
/// The inputs depend on `t` only modulo `eps`, so a task that counts periods can call
/// `sample(0, &x)` at each `t_j = j eps` and `inputs(tau)` with the time `tau` since `t_j`. In
/// `f32` that is how long runs stay exact: an absolute `f32` time loses the oscillators' phase
/// after about `2^12` periods (`t = 410 s` at `eps = 0.1`; 0.5% of `u` at `t = 1000 s`).
#[derive(Clone, Copy, Debug)]
pub struct Sample<'c, S, const N: usize, const M: usize, T = f64> {
    controller: &'c Controller<S, N, M, T>,
    t: T,
    /// The sampled state (named by [`Sample::try_inputs`]'s errors).
    x: SVector<T, N>,
    a: SVector<T, N>,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Sample<'_, S, N, M, T> {
    /// The inputs `u(t)` of equations (3)-(5) with the held coefficients; meant for
    /// `t` in `[t_j, t_j + eps)`, or the time `tau` since `t_j`.
    ///
    /// Unchecked, for the actuator loop: the time is not reduced exactly, so where the phase
    /// `t / eps` modulo 1 is lost (`|t / eps| >= 1 / epsilon` of `T`: `4.5e14 s` in `f64`,
    /// `8.4e5 s` in `f32` at `eps = 0.1`) the inputs are finite but meaningless, and where
    /// `t / eps` overflows or `t` is not finite (`t = 1e308` at `eps = 0.1`) they are NaN.
    /// [`Sample::try_inputs`] refuses those times instead.
    #[inline]
    pub fn inputs(&self, t: T) -> SVector<T, M> {
        self.controller.inputs_from_coefficients(t, &self.a)
    }

    /// [`Sample::inputs`], checked: the same inputs where the phase is kept, never NaN.
    ///
    /// # Errors
    /// [`ControlError::InvalidTime`] for a time whose phase is lost (as
    /// [`Controller::inputs`] refuses it: pass the time since `t_j`), and
    /// [`ControlError::Overflow`] (naming the sampled time and state) if an input is not
    /// finite.
    #[inline]
    pub fn try_inputs(&self, t: T) -> Result<SVector<T, M>, ControlError<N>> {
        self.controller.check_time(t)?;
        self.controller.finite_output(self.t, &self.x, self.inputs(t))
    }

    /// The held coefficients `a(x(t_j))`.
    pub fn coefficients(&self) -> &SVector<T, N> {
        &self.a
    }

    /// The sampling time `t_j`.
    pub fn time(&self) -> T {
        self.t
    }

    /// When the next sample is due: `t_j + eps`.
    pub fn next_time(&self) -> T {
        self.t + self.controller.eps
    }
}
