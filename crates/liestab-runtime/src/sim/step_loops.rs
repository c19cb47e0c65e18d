//! The step loops of one integration: fixed-step RK4 on a [`TimeGrid`] and adaptive
//! Dormand-Prince, each sampling the coefficients at `t_j = j eps` in sampled mode.

use nalgebra::SVector;

use super::domain::Domain;
use super::drift::Drift;
use super::error::SimError;
use super::integration::Integration;
use super::integrator::{rk4_steps, Integrator};
use crate::control::feedback::Feedback;
use crate::control::law::Amplitudes;
use crate::error::ControlError;
use crate::integrate::{
    rk4_step, rk4_step_with, DenseStep, DormandPrince, Stages, StepWith, TimeGrid, Tolerances,
};
use crate::system::ControlAffine;

/// A failure of the control law, at `(t, x)` or inside a stage, with the last accepted time
/// and state.
fn at<const N: usize>(t: f64, x: SVector<f64, N>) -> impl Fn(ControlError<N>) -> SimError<N> {
    move |error| SimError::Control { error, t, x }
}

impl<S, G, D, const N: usize, const M: usize> Integration<'_, '_, S, G, D, N, M>
where
    S: ControlAffine<N, M>,
    G: Drift<N>,
    D: Domain<N>,
{
    /// Checks the initial state and runs the integrator's loop from it to `t_end`.
    pub(super) fn run_loop(&mut self) -> Result<(), SimError<N>> {
        let x0 = self.sim.x0;
        if x0.iter().any(|v| !v.is_finite()) {
            return Err(SimError::control(
                ControlError::NonFiniteState { t: 0.0, x: x0 },
                0.0,
                &x0,
            ));
        }
        if !self.sim.domain.contains(&x0) {
            return Err(SimError::StartOutsideDomain { x: x0 });
        }
        match self.integrator {
            // Sampled mode's stage is small: a loop of its own, with the stage inlined into
            // each of RK4's four (the loop of the other modes keeps one stage out of line).
            Integrator::Rk4 { steps_per_period } if self.held_stage() => {
                self.rk4_loop(x0, steps_per_period, Self::held_rk4_step)
            }
            Integrator::Rk4 { steps_per_period } => {
                self.rk4_loop(x0, steps_per_period, Self::plain_rk4_step)
            }
            Integrator::DormandPrince { rtol, atol, max_step } => {
                let max_step =
                    max_step.unwrap_or(self.sim.controller.eps() / (4.0 * self.max_kappa()));
                let tolerances = Tolerances { rtol, atol, max_step };
                self.dormand_prince_loop(x0, DormandPrince::new(tolerances, max_step / 10.0))
            }
        }
    }

    /// The largest `kappa`, as a float.
    fn max_kappa(&self) -> f64 {
        self.sim.controller.max_kappa() as f64
    }

    fn sampled(&self) -> bool {
        self.sim.settings.feedback == Feedback::Sampled
    }

    /// Whether the stage is [`Integration::held_rhs`]: sampled mode without saturation.
    fn held_stage(&self) -> bool {
        self.sampled() && self.sim.saturation.is_none()
    }

    /// One RK4 step over [`Integration::rhs`].
    fn plain_rk4_step(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        h: f64,
        held: Option<&Amplitudes<f64, N>>,
    ) -> Result<SVector<f64, N>, ControlError<N>> {
        rk4_step(&mut |s, y| self.rhs(s, y, held), t, x, h)
    }

    /// One RK4 step over [`Integration::held_rhs`], inlined into each stage (where
    /// [`Integration::held_stage`]; `held` is then always there).
    fn held_rk4_step(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        h: f64,
        held: Option<&Amplitudes<f64, N>>,
    ) -> Result<SVector<f64, N>, ControlError<N>> {
        match held {
            Some(a) => Ok(rk4_step_with!(f64; |s, y| self.held_rhs(s, y, a); t, x, h)),
            None => self.plain_rk4_step(t, x, h, held),
        }
    }

    /// Fixed-step RK4 with `steps_per_period` steps per period (by default from the largest
    /// `kappa`), recording on a whole multiple of the step.
    fn rk4_loop(
        &mut self,
        x0: SVector<f64, N>,
        steps_per_period: Option<usize>,
        step: impl Fn(
            &mut Self,
            f64,
            &SVector<f64, N>,
            f64,
            Option<&Amplitudes<f64, N>>,
        ) -> Result<SVector<f64, N>, ControlError<N>>,
    ) -> Result<(), SimError<N>> {
        let c = self.sim.controller;
        let sampled = self.sampled();
        let per = rk4_steps(steps_per_period, c.max_kappa());
        // Whole steps, the last one shortened so that the run ends exactly at t_end.
        let grid = TimeGrid::with_step(0.0, self.sim.t_end, c.eps() / per as f64);
        let every = ((self.record_dt / grid.step_size()).round() as usize).max(1);
        let (mut t, mut x) = (0.0, x0);
        // What the coefficients held over the current period contribute to the inputs
        // (sampled mode): their roots are taken once per period.
        let mut held = [(0.0, 0.0); N];
        // Countdowns instead of `k % per` and `k % every`: two integer divisions per
        // step cost about as much as the control law's checks.
        let (mut to_period, mut to_record) = (0, 0);
        for k in 0..grid.steps() {
            let (tk, hk) = grid.step(k);
            if to_period == 0 {
                to_period = per;
                self.progress(tk);
                if sampled {
                    held = self.hold(tk, &x)?;
                }
            }
            to_period -= 1;
            let hold = sampled.then_some(&held);
            if to_record == 0 {
                to_record = every;
                self.record(tk, &x, hold).map_err(at(tk, x))?;
            }
            to_record -= 1;
            let x1 = step(self, tk, &x, hk, hold).map_err(at(tk, x))?;
            self.accept(tk, &x, &x1)?;
            x = x1;
            t = tk + hk;
            self.traj.steps += 1;
            self.check_steps(self.traj.steps, t, &x)?;
        }
        // The final state is always recorded, on the grid or not.
        let hold = sampled.then_some(&held);
        self.record(t, &x, hold).map_err(at(t, x))
    }

    /// Adaptive Dormand-Prince, one period after another (the sampled coefficients change at
    /// each period's start, where the step restarts).
    fn dormand_prince_loop(
        &mut self,
        x0: SVector<f64, N>,
        mut dp: DormandPrince<N>,
    ) -> Result<(), SimError<N>> {
        let c = self.sim.controller;
        let eps = c.eps();
        let periods = (self.sim.t_end / eps).ceil() as usize;
        let (mut t, mut x) = (0.0, x0);
        // The coefficients held over the current period (sampled mode).
        let mut held = None;
        for j in 0..periods {
            let t_seg = ((j + 1) as f64 * eps).min(self.sim.t_end);
            self.progress(t);
            if self.sampled() {
                held = Some(self.hold(t, &x)?);
                dp.reset_stage();
            }
            (t, x) = self.dormand_prince_period(&mut dp, t, x, t_seg, held.as_ref())?;
        }
        if self.traj.times.last().is_none_or(|&tl| tl < t) {
            // The final state, when t_end is not on the recording grid, with the
            // coefficients of the period it ends (as RK4 does).
            self.record(t, &x, held.as_ref()).map_err(at(t, x))?;
        }
        self.traj.steps = dp.accepted;
        self.traj.rejected_steps = dp.rejected;
        Ok(())
    }

    /// The steps from `(t, x)` to the period's end `t_seg`; the state reached.
    fn dormand_prince_period(
        &mut self,
        dp: &mut DormandPrince<N>,
        mut t: f64,
        mut x: SVector<f64, N>,
        t_seg: f64,
        held: Option<&Amplitudes<f64, N>>,
    ) -> Result<(f64, SVector<f64, N>), SimError<N>> {
        while t < t_seg {
            let step = {
                // Dense output only for a step that a recording time falls inside.
                let tr = self.record_time();
                let dense = |t1: f64, s: &Stages<N>| (tr < t1).then(|| s.dense());
                let mut f = |s: f64, y: &SVector<f64, N>| self.rhs(s, y, held);
                dp.step_with(&mut f, t, &x, t_seg, dense)
            };
            // By reference: moving the dense output out is a 250-byte copy a step.
            match step {
                StepWith::Accepted(t1, x1, ref dense) => {
                    self.accept(t, &x, &x1)?;
                    self.check_steps(dp.accepted + dp.rejected, t, &x)?;
                    self.record_within(t, &x, t1, &x1, dense.as_ref(), held)?;
                    t = t1;
                    x = x1;
                    // Kept up to date for a run that stops early.
                    self.traj.steps = dp.accepted;
                    self.traj.rejected_steps = dp.rejected;
                }
                StepWith::Failed(e) => return Err(SimError::control(e, t, &x)),
                StepWith::Underflow(h) => return Err(SimError::StepSizeUnderflow { h, t, x }),
            }
        }
        Ok((t, x))
    }

    /// Records every recording time within the accepted step from `(t, x)` to `(t1, x1)`,
    /// from its dense output.
    fn record_within(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        t1: f64,
        x1: &SVector<f64, N>,
        dense: Option<&DenseStep<N>>,
        held: Option<&Amplitudes<f64, N>>,
    ) -> Result<(), SimError<N>> {
        while self.record_time() <= t1 + 1e-12 * t1.abs().max(1.0)
            && self.record_time() <= self.sim.t_end + 1e-12
        {
            let tr = self.record_time().min(t1);
            // Built for every step with a recording time inside it.
            debug_assert!(dense.is_some() || tr >= t1);
            let xr = match dense {
                Some(d) if tr < t1 => d.at(tr),
                _ => *x1,
            };
            self.record(tr, &xr, held).map_err(at(t, *x))?;
        }
        Ok(())
    }
}
