//! The step loops of a run: fixed-step RK4 on a [`TimeGrid`] and adaptive Dormand-Prince,
//! each sampling the coefficients at `t_j = j eps` in sampled mode.

use nalgebra::SVector;

use super::domain::Domain;
use super::drift::Drift;
use super::error::SimError;
use super::integrator::{rk4_steps, Integrator};
use super::runner::Runner;
use crate::control::feedback::Feedback;
use crate::error::ControlError;
use crate::integrate::{rk4_step, DormandPrince, Stages, Step, TimeGrid, Tolerances};
use crate::system::ControlAffine;

impl<S, G, D, const N: usize, const M: usize> Runner<'_, '_, S, G, D, N, M>
where
    S: ControlAffine<N, M>,
    G: Drift<N>,
    D: Domain<N>,
{
    pub(super) fn run_loop(&mut self) -> Result<(), SimError<N>> {
        let c = self.sim.controller;
        let eps = c.eps();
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
        let sampled = self.sim.settings.feedback == Feedback::Sampled;
        let periods = (self.sim.t_end / eps).ceil() as usize;
        let (mut t, mut x) = (0.0, x0);
        // A failure of the control law, at (t, x) or inside a stage, with the last accepted
        // time and state.
        let at = |t: f64, x: SVector<f64, N>| move |e| SimError::Control { error: e, t, x };
        match self.integrator {
            Integrator::Rk4 { steps_per_period } => {
                let per = rk4_steps(steps_per_period, c.max_kappa());
                // Whole steps, the last one shortened so that the run ends exactly at t_end.
                let grid = TimeGrid::with_step(0.0, self.sim.t_end, eps / per as f64);
                let every = ((self.record_dt / grid.step_size()).round() as usize).max(1);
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
                            held = c.amplitudes(&c.coefficients(tk, &x).map_err(at(tk, x))?);
                        }
                    }
                    to_period -= 1;
                    let hold = sampled.then_some(&held);
                    if to_record == 0 {
                        to_record = every;
                        self.record(tk, &x, hold).map_err(at(tk, x))?;
                    }
                    to_record -= 1;
                    let mut f = |s: f64, y: &SVector<f64, N>| self.rhs(s, y, hold);
                    let x1 = rk4_step(&mut f, tk, &x, hk).map_err(at(tk, x))?;
                    self.accept(tk, &x, &x1)?;
                    x = x1;
                    t = tk + hk;
                    self.traj.steps += 1;
                    self.check_steps(self.traj.steps, t, &x)?;
                }
                // The final state is always recorded, on the grid or not.
                let hold = sampled.then_some(&held);
                self.record(t, &x, hold).map_err(at(t, x))?;
            }
            Integrator::DormandPrince { rtol, atol, max_step } => {
                let max_step = max_step.unwrap_or(eps / (4.0 * c.max_kappa() as f64));
                let mut dp =
                    DormandPrince::new(Tolerances { rtol, atol, max_step }, max_step / 10.0);
                // The coefficients held over the current period (sampled mode).
                let mut held = None;
                for j in 0..periods {
                    let t_seg = ((j + 1) as f64 * eps).min(self.sim.t_end);
                    self.progress(t);
                    if sampled {
                        held = Some(c.amplitudes(&c.coefficients(t, &x).map_err(at(t, x))?));
                    }
                    if sampled {
                        dp.reset_stage();
                    }
                    while t < t_seg {
                        let step = {
                            // Dense output only for a step that a recording time falls inside.
                            let tr = self.record_time();
                            let dense = |t1: f64, s: &Stages<N>| (tr < t1).then(|| s.dense());
                            let mut f = |s: f64, y: &SVector<f64, N>| self.rhs(s, y, held.as_ref());
                            dp.step_with(&mut f, t, &x, t_seg, dense)
                        };
                        // By reference: moving the dense output out is a 250-byte copy a step.
                        match step {
                            Step::Accepted(t1, x1, ref dense) => {
                                self.accept(t, &x, &x1)?;
                                self.check_steps(dp.accepted + dp.rejected, t, &x)?;
                                while self.record_time() <= t1 + 1e-12 * t1.abs().max(1.0)
                                    && self.record_time() <= self.sim.t_end + 1e-12
                                {
                                    let tr = self.record_time().min(t1);
                                    // Built for every step with a recording time inside it.
                                    debug_assert!(dense.is_some() || tr >= t1);
                                    let xr = match dense {
                                        Some(d) if tr < t1 => d.at(tr),
                                        _ => x1,
                                    };
                                    self.record(tr, &xr, held.as_ref()).map_err(at(t, x))?;
                                }
                                t = t1;
                                x = x1;
                                // Kept up to date for a run that stops early.
                                self.traj.steps = dp.accepted;
                                self.traj.rejected_steps = dp.rejected;
                            }
                            Step::Failed(e) => return Err(SimError::control(e, t, &x)),
                            Step::Underflow(h) => {
                                return Err(SimError::StepSizeUnderflow { h, t, x })
                            }
                        }
                    }
                }
                if self.traj.times.last().is_none_or(|&tl| tl < t) {
                    // The final state, when t_end is not on the recording grid, with the
                    // coefficients of the period it ends (as RK4 does).
                    self.record(t, &x, held.as_ref()).map_err(at(t, x))?;
                }
                self.traj.steps = dp.accepted;
                self.traj.rejected_steps = dp.rejected;
            }
        }
        Ok(())
    }
}
