//! One integration of the closed loop (the run, or the finer reference it is compared with):
//! its state and what every step does with it: the closed-loop right-hand side, recording, the
//! checks of each new state and the step limit. The loops themselves are in `step_loops.rs`.

use nalgebra::SVector;

use super::domain::Domain;
use super::drift::Drift;
use super::error::{RunError, SimError};
use super::integrator::Integrator;
use super::norm::norm;
use super::simulation::Simulation;
use super::trajectory::Trajectory;
use crate::control::checks::{all_finite_by_sum, Checked};
use crate::control::feedback::Feedback;
use crate::control::law::Amplitudes;
use crate::error::ControlError;
use crate::system::ControlAffine;

/// The largest preallocation of the recording buffers; longer runs grow them.
const MAX_PREALLOCATED_RECORDS: usize = 1 << 20;

/// The state of one integration: everything the step loops touch, preallocated.
pub(super) struct Integration<'s, 'c, S, G, D, const N: usize, const M: usize> {
    pub(super) sim: &'s Simulation<'c, S, G, D, N, M>,
    pub(super) integrator: Integrator,
    /// Reports progress (the main run, not the finer reference).
    pub(super) report: bool,
    pub(super) traj: Trajectory<N, M>,
    pub(super) record_dt: f64,
    pub(super) next_record: usize,
    pub(super) rhs_evals: usize,
    /// The last stage time with what depends on it only (the oscillators' angle, the input
    /// errors): RK4's middle stages share their time.
    pub(super) memo: (f64, (f64, f64), SVector<f64, M>),
    /// Sampled mode's inputs plus control errors at the last stage time, which depend on the
    /// time alone while the held amplitudes stay ([`Integration::hold`] forgets them).
    held_memo: (f64, SVector<f64, M>),
    /// Whether the time is checked once for the whole run (the settings bound `t_end / eps`,
    /// so this is the case) rather than by the law in every evaluation.
    checked: Checked,
}

impl<'s, 'c, S, G, D, const N: usize, const M: usize> Integration<'s, 'c, S, G, D, N, M>
where
    S: ControlAffine<N, M>,
    G: Drift<N>,
    D: Domain<N>,
{
    pub(super) fn new(
        sim: &'s Simulation<'c, S, G, D, N, M>,
        integrator: Integrator,
        record_dt: f64,
        report: bool,
    ) -> Self {
        let c = sim.controller;
        // Bounded by MAX_RECORDS (checked with the settings).
        let capacity = ((sim.t_end / record_dt).ceil() as usize)
            .saturating_add(2)
            .min(MAX_PREALLOCATED_RECORDS);
        let traj = Trajectory {
            times: Vec::with_capacity(capacity),
            states: Vec::with_capacity(capacity),
            inputs: Vec::with_capacity(if sim.settings.record_inputs { capacity } else { 0 }),
            target: *c.target(),
            eps: c.eps(),
            state_names: S::STATE_NAMES,
            input_names: S::FIELD_NAMES,
            steps: 0,
            rejected_steps: 0,
            rhs_evals: 0,
            integrator,
            error_estimate: None,
            // Unknown (NaN) where no input is seen: continuous feedback through the fused path
            // without recorded inputs (computing them would cost an evaluation per record).
            peak_inputs: if sim.settings.feedback == Feedback::Continuous
                && !sim.settings.record_inputs
                && sim.saturation.is_none()
            {
                SVector::repeat(f64::NAN)
            } else {
                SVector::zeros()
            },
            diagnostics: sim.diagnostics(),
        };
        let memo = (f64::NAN, (0.0, 1.0), SVector::zeros());
        let checked = if c.keeps_phase_until(sim.t_end) { Checked::Time } else { Checked::Nothing };
        Integration {
            sim,
            integrator,
            report,
            traj,
            record_dt,
            next_record: 0,
            rhs_evals: 0,
            memo,
            held_memo: (f64::NAN, SVector::zeros()),
            checked,
        }
    }

    /// The amplitudes that sampled mode holds from now on, `a(x(t_j))`'s: the inputs memoised
    /// for the last stage time belong to the previous ones.
    pub(super) fn hold(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
    ) -> Result<Amplitudes<f64, N>, SimError<N>> {
        self.held_memo.0 = f64::NAN;
        let c = self.sim.controller;
        c.coefficients(t, x).map(|a| c.amplitudes(&a)).map_err(|error| SimError::Control {
            error,
            t,
            x: *x,
        })
    }

    pub(super) fn progress(&self, t: f64) {
        if let (true, Some(report)) = (self.report, self.sim.progress) {
            report(t);
        }
    }

    /// The closed-loop vector field; `held` is what the sampled `a(x(t_j))` contributes to the
    /// inputs ([`Controller::amplitudes`](crate::Controller)) in sampled mode.
    #[inline]
    pub(super) fn rhs(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        held: Option<&Amplitudes<f64, N>>,
    ) -> Result<SVector<f64, N>, ControlError<N>> {
        let (base, n) = self.stage_start(t, x)?;
        // The drift first: what it calls (such as a sine of t) does not wait for the state's
        // chain through the law, and the next stage waits only for that chain.
        let drift = self.sim.drift.drift(t, x);
        let c = self.sim.controller;
        let control = match (held, &self.sim.saturation) {
            (Some(a), None) => self.held_control(t, x, base, &n, a),
            // Fields, frame, solve, oscillators and f(x) u in one emitted function when the
            // macro specialised the frame.
            (None, None) => c.control_rhs_at(t, base, x, &n, self.checked)?,
            (held, Some(limits)) => self.saturated_control(t, x, held, base, &n, limits)?,
        };
        Ok(drift + control)
    }

    /// [`Integration::rhs`] of sampled mode without saturation, apart so that a loop's stage
    /// in that mode carries no other mode's code (registers, stack frame, the dispatch).
    #[inline(always)]
    pub(super) fn held_rhs(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        held: &Amplitudes<f64, N>,
    ) -> Result<SVector<f64, N>, ControlError<N>> {
        let (base, n) = self.stage_start(t, x)?;
        let drift = self.sim.drift.drift(t, x);
        Ok(drift + self.held_control(t, x, base, &n, held))
    }

    /// What every stage starts with: its count, the state's check, and the base angle and the
    /// control errors at `t` (memoised: RK4's middle stages share their time).
    #[inline(always)]
    fn stage_start(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
    ) -> Result<((f64, f64), SVector<f64, M>), ControlError<N>> {
        self.rhs_evals += 1;
        // Before anything sees it: the drift below, and the held and saturated modes, which do
        // not solve.
        if !all_finite_by_sum(x) {
            return Err(ControlError::NonFiniteState { t, x: *x });
        }
        if self.memo.0 != t {
            let n = self.sim.input_errors.map_or_else(SVector::zeros, |n| n(t));
            self.memo = (t, self.sim.controller.base_angle(t), n);
        }
        Ok((self.memo.1, self.memo.2))
    }

    /// `f(x) (n + u)` with the inputs `u` of the held amplitudes `held` at `t`.
    #[inline(always)]
    fn held_control(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        base: (f64, f64),
        n: &SVector<f64, M>,
        held: &Amplitudes<f64, N>,
    ) -> SVector<f64, N> {
        let c = self.sim.controller;
        if self.held_memo.0 != t {
            let u = c.inputs_from_amplitudes(base, held);
            // The inputs of a sampled run depend on t alone: every stage is an instant of the
            // real input signal.
            self.track_peaks(&u);
            self.held_memo = (t, n + u);
        }
        c.system().fields_times(x, &self.held_memo.1)
    }

    /// `f(x)` times the inputs as the plant clips them to `limits` (`Simulation::saturation`).
    /// Out of line: the stage of the other modes stays small, and keeps its registers.
    #[inline(never)]
    fn saturated_control(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        held: Option<&Amplitudes<f64, N>>,
        base: (f64, f64),
        n: &SVector<f64, M>,
        limits: &[f64; M],
    ) -> Result<SVector<f64, N>, ControlError<N>> {
        let c = self.sim.controller;
        let u = match held {
            Some(a) => c.inputs_from_amplitudes(base, a),
            None => c.inputs(t, x)?,
        };
        self.track_peaks(&u);
        let clipped = SVector::<f64, M>::from_fn(|i, _| {
            let v = u[i] + n[i];
            // NaN passes through, to be refused as a non-finite state.
            if v.abs() > limits[i] {
                limits[i].copysign(v)
            } else {
                v
            }
        });
        Ok(c.system().fields_times(x, &clipped))
    }

    /// Keeps the largest `|u_i|` commanded so far.
    #[inline]
    fn track_peaks(&mut self, u: &SVector<f64, M>) {
        for (p, v) in self.traj.peak_inputs.iter_mut().zip(u.iter()) {
            *p = p.max(v.abs());
        }
    }

    pub(super) fn record(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        held: Option<&Amplitudes<f64, N>>,
    ) -> Result<(), ControlError<N>> {
        self.traj.times.push(t);
        self.traj.states.push(*x);
        if self.sim.settings.record_inputs {
            let c = self.sim.controller;
            let u = match held {
                Some(a) => c.inputs_from_amplitudes(c.base_angle(t), a),
                None => c.inputs(t, x)?,
            };
            // Continuous feedback's inputs are seen here (the fused path does not return them).
            self.track_peaks(&u);
            self.traj.inputs.push(u);
        }
        self.next_record += 1;
        Ok(())
    }

    pub(super) fn record_time(&self) -> f64 {
        self.next_record as f64 * self.record_dt
    }

    /// Checks a new state; errors carry the previous (last accepted) one.
    pub(super) fn accept(
        &self,
        t_prev: f64,
        x_prev: &SVector<f64, N>,
        x: &SVector<f64, N>,
    ) -> Result<(), SimError<N>> {
        if !all_finite_by_sum(x) {
            return Err(SimError::NonFinite { t: t_prev, x: *x_prev });
        }
        if !self.sim.domain.contains(x) {
            return Err(SimError::LeftDomain { t: t_prev, x: *x_prev });
        }
        if let Some(bound) = self.sim.settings.norm_bound {
            if norm(&(x - self.sim.controller.target())) > bound {
                return Err(SimError::NormBound { bound, t: t_prev, x: *x_prev });
            }
        }
        Ok(())
    }

    /// The step limit, checked after each step with the last accepted state.
    pub(super) fn check_steps(
        &self,
        steps: usize,
        t: f64,
        x: &SVector<f64, N>,
    ) -> Result<(), SimError<N>> {
        // The finer reference run needs more steps than the run it checks.
        let budget =
            self.sim.settings.max_steps.map(|m| if self.report { m } else { m.saturating_mul(3) });
        match budget {
            Some(max) if steps > max => Err(SimError::StepLimit { steps: max, t, x: *x }),
            _ => Ok(()),
        }
    }

    pub(super) fn run(mut self) -> Result<Trajectory<N, M>, RunError<N, M>> {
        let result = self.run_loop();
        self.traj.rhs_evals = self.rhs_evals;
        match result {
            Ok(()) => Ok(self.traj),
            Err(error) => Err(RunError::Interrupted {
                error: Box::new(error),
                trajectory: Box::new(self.traj),
            }),
        }
    }
}
