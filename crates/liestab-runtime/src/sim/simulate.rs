//! Closed-loop simulation `xdot = g(t, x) + sum_i f_i(x) u_i` under the controller.

use nalgebra::SVector;

use super::error::SimError;
use super::integrate::{rk4_step, DormandPrince, Step, Tolerances};
use super::trajectory::{Diagnostic, ErrorEstimate, Trajectory};
use crate::control::{Controller, Feedback};
use crate::error::{BuildError, ControlError};
use crate::system::ControlAffine;

/// A drift term `g(t, x)`; any `Fn(f64, &SVector<f64, N>) -> SVector<f64, N>` is one.
pub trait Drift<const N: usize> {
    /// The drift at `(t, x)`.
    fn drift(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N>;
}

impl<const N: usize, F: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>> Drift<N> for F {
    #[inline]
    fn drift(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self(t, x)
    }
}

/// No drift (the default).
#[derive(Clone, Copy, Debug, Default)]
pub struct NoDrift;

impl<const N: usize> Drift<N> for NoDrift {
    #[inline]
    fn drift(&self, _t: f64, _x: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::zeros()
    }
}

/// A domain `D` of admissible states; any `Fn(&SVector<f64, N>) -> bool` is one.
pub trait Domain<const N: usize> {
    /// True if `x` lies in the domain.
    fn contains(&self, x: &SVector<f64, N>) -> bool;
}

impl<const N: usize, F: Fn(&SVector<f64, N>) -> bool> Domain<N> for F {
    #[inline]
    fn contains(&self, x: &SVector<f64, N>) -> bool {
        self(x)
    }
}

/// The whole space (the default domain).
#[derive(Clone, Copy, Debug, Default)]
pub struct Everywhere;

impl<const N: usize> Domain<N> for Everywhere {
    #[inline]
    fn contains(&self, _x: &SVector<f64, N>) -> bool {
        true
    }
}

/// Which integrator advances the closed loop.
///
/// The default is adaptive Dormand-Prince with `rtol = 1e-10`, `atol = 1e-12`
/// ([`DEFAULT_RTOL`], [`DEFAULT_ATOL`]): accurate enough that a run's conclusions hold (the
/// paper's Fig. 1a and 1b agree with an independent DOP853 solution at rtol 1e-10, and with
/// this integrator at rtol 1e-12). The paper's continuous loops are sensitive: Fig. 1b ends
/// at `|x(10)| = 3e-5` with rtol 1e-8, `9e-7` with 1e-10 and `5.6e-7` with 1e-12. Fixed-step
/// RK4 is faster and matches what a sampled controller on hardware does, but a coarse step can
/// change the answer qualitatively; [`Simulation::estimate_error`] compares any run with a finer
/// one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Classical RK4 with a fixed number of steps per period `eps`; `None` resolves the
    /// highest frequency with [`crate::RK4_STEPS_PER_OSCILLATION`] steps per oscillation.
    Rk4 {
        /// Steps per period.
        steps_per_period: Option<usize>,
    },
    /// Dormand-Prince 5(4) with error control; `max_step` defaults to a quarter of the
    /// fastest oscillation's period `eps / (4 kappa_max)`.
    DormandPrince {
        /// Relative tolerance.
        rtol: f64,
        /// Absolute tolerance.
        atol: f64,
        /// Largest step.
        max_step: Option<f64>,
    },
}

/// Recordings per oscillation of the highest frequency, by default.
pub const RECORDS_PER_OSCILLATION: f64 = 8.0;

/// RK4 steps per oscillation of the highest frequency, by default.
pub const RK4_STEPS_PER_OSCILLATION: usize = 16;

/// Relative tolerance of the default integrator.
pub const DEFAULT_RTOL: f64 = 1e-10;

/// Absolute tolerance of the default integrator.
pub const DEFAULT_ATOL: f64 = 1e-12;

/// The most states a run records (`t_end / record_every`); more is refused as a setting error.
pub const MAX_RECORDS: f64 = 1e8;

/// The most fixed steps a run may take; more is refused as a setting error.
pub const MAX_STEPS: f64 = 1e11;

impl Default for Integrator {
    fn default() -> Self {
        Integrator::dormand_prince(DEFAULT_RTOL, DEFAULT_ATOL)
    }
}

impl Integrator {
    /// Dormand-Prince with tolerances `rtol` and `atol`.
    pub fn dormand_prince(rtol: f64, atol: f64) -> Self {
        Integrator::DormandPrince { rtol, atol, max_step: None }
    }

    /// RK4 with the default step ([`crate::RK4_STEPS_PER_OSCILLATION`] steps per oscillation of
    /// the highest frequency).
    pub fn rk4() -> Self {
        Integrator::Rk4 { steps_per_period: None }
    }

    /// The finer run that [`Simulation::estimate_error`] compares with: RK4 with half the step,
    /// or Dormand-Prince with tolerances 100 times tighter (but `rtol` at least `1e-13`, where
    /// rounding takes over, and never looser than the run itself).
    pub fn finer(self, max_kappa: u32) -> Self {
        match self {
            Integrator::Rk4 { steps_per_period } => Integrator::Rk4 {
                steps_per_period: Some(rk4_steps(steps_per_period, max_kappa).saturating_mul(2)),
            },
            // Never looser than the run itself.
            Integrator::DormandPrince { rtol, atol, max_step } => Integrator::DormandPrince {
                rtol: (rtol / 100.0).max(1e-13).min(rtol),
                atol: (atol / 100.0).max(1e-16).min(atol),
                max_step,
            },
        }
    }
}

impl std::fmt::Display for Integrator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Integrator::Rk4 { steps_per_period: Some(n) } => write!(f, "RK4, {n} steps per period"),
            Integrator::Rk4 { steps_per_period: None } => {
                write!(f, "RK4, {RK4_STEPS_PER_OSCILLATION} steps per fastest oscillation")
            }
            Integrator::DormandPrince { rtol, atol, .. } => {
                write!(f, "Dormand-Prince, rtol {rtol:e}, atol {atol:e}")
            }
        }
    }
}

/// Why [`Simulation::run`] returned no complete trajectory.
#[derive(Clone, Debug, thiserror::Error)]
pub enum RunError<const N: usize, const M: usize> {
    /// A setting is invalid; nothing ran.
    #[error(transparent)]
    Invalid(#[from] BuildError),
    /// The run stopped early: the error (with the last good state) and the trajectory so far.
    #[error("{error}")]
    Interrupted {
        /// Why it stopped.
        error: Box<SimError<N>>,
        /// Everything recorded before.
        trajectory: Box<Trajectory<N, M>>,
    },
}

impl<const N: usize, const M: usize> RunError<N, M> {
    /// The trajectory recorded before the run stopped, if it ran.
    pub fn trajectory(&self) -> Option<&Trajectory<N, M>> {
        match self {
            RunError::Interrupted { trajectory, .. } => Some(trajectory),
            RunError::Invalid(_) => None,
        }
    }

    /// The error that stopped the run, if it ran.
    pub fn sim_error(&self) -> Option<&SimError<N>> {
        match self {
            RunError::Interrupted { error, .. } => Some(error),
            RunError::Invalid(_) => None,
        }
    }
}

fn positive(v: f64) -> bool {
    v > 0.0 && v.is_finite()
}

/// A closed-loop run being configured; start it with [`Controller::simulate`].
pub struct Simulation<'c, S, G, D, const N: usize, const M: usize> {
    controller: &'c Controller<S, N, M>,
    x0: SVector<f64, N>,
    t_end: f64,
    drift: G,
    domain: D,
    norm_bound: Option<f64>,
    feedback: Feedback,
    integrator: Integrator,
    record_every: Option<f64>,
    record_inputs: bool,
    estimate: bool,
    max_steps: Option<usize>,
    disturbances: Option<&'c [f64]>,
    progress: Option<&'c dyn Fn(f64)>,
    input_errors: Option<&'c dyn Fn(f64) -> SVector<f64, M>>,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize> Controller<S, N, M> {
    /// Configures a run from `x0` over `[0, t_end]`: no drift, sampled feedback (the mode
    /// Theorem 1 covers), adaptive Dormand-Prince at `rtol = 1e-10`.
    pub fn simulate(
        &self,
        x0: SVector<f64, N>,
        t_end: f64,
    ) -> Simulation<'_, S, NoDrift, Everywhere, N, M> {
        Simulation {
            controller: self,
            x0,
            t_end,
            drift: NoDrift,
            domain: Everywhere,
            norm_bound: None,
            feedback: Feedback::default(),
            integrator: Integrator::default(),
            record_every: None,
            record_inputs: false,
            estimate: false,
            max_steps: None,
            disturbances: None,
            progress: None,
            input_errors: None,
        }
    }
}

impl<'c, S, G, D, const N: usize, const M: usize> Simulation<'c, S, G, D, N, M>
where
    S: ControlAffine<N, M>,
    G: Drift<N>,
    D: Domain<N>,
{
    /// The drift `g(t, x)` as a closure or function; its argument types are inferred:
    /// `.drift(|t, x| SVector::from([0.1 * t.sin(), x[0], 0.0]))`.
    pub fn drift<G2>(self, drift: G2) -> Simulation<'c, S, G2, D, N, M>
    where
        G2: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>,
    {
        self.drift_term(drift)
    }

    /// The drift as any [`Drift`] implementation (a type with parameters, say).
    pub fn drift_term<G2: Drift<N>>(self, drift: G2) -> Simulation<'c, S, G2, D, N, M> {
        self.map(|_, domain| (drift, domain))
    }

    /// The admissible domain as a closure, `.domain(|x| x[4].abs() < 1.5)`; leaving it ends
    /// the run.
    pub fn domain<D2>(self, domain: D2) -> Simulation<'c, S, G, D2, N, M>
    where
        D2: Fn(&SVector<f64, N>) -> bool,
    {
        self.domain_set(domain)
    }

    /// The admissible domain as any [`Domain`] implementation.
    pub fn domain_set<D2: Domain<N>>(self, domain: D2) -> Simulation<'c, S, G, D2, N, M> {
        self.map(|drift, _| (drift, domain))
    }

    /// The same settings with the drift and domain replaced.
    fn map<G2, D2>(self, f: impl FnOnce(G, D) -> (G2, D2)) -> Simulation<'c, S, G2, D2, N, M> {
        let Simulation {
            controller,
            x0,
            t_end,
            drift,
            domain,
            norm_bound,
            feedback,
            integrator,
            record_every,
            record_inputs,
            estimate,
            max_steps,
            disturbances,
            progress,
            input_errors,
        } = self;
        let (drift, domain) = f(drift, domain);
        Simulation {
            controller,
            x0,
            t_end,
            drift,
            domain,
            norm_bound,
            feedback,
            integrator,
            record_every,
            record_inputs,
            estimate,
            max_steps,
            disturbances,
            progress,
            input_errors,
        }
    }

    /// Ends the run when `|x - x*|` exceeds `bound`.
    pub fn norm_bound(mut self, bound: f64) -> Self {
        self.norm_bound = Some(bound);
        self
    }

    /// Continuous or sampled feedback.
    pub fn feedback(mut self, feedback: Feedback) -> Self {
        self.feedback = feedback;
        self
    }

    /// The integrator.
    pub fn integrator(mut self, integrator: Integrator) -> Self {
        self.integrator = integrator;
        self
    }

    /// Records every `dt` (by default [`crate::RECORDS_PER_OSCILLATION`] times per oscillation of the
    /// highest frequency).
    pub fn record_every(mut self, dt: f64) -> Self {
        self.record_every = Some(dt);
        self
    }

    /// Also records the inputs `u(t)`.
    pub fn record_inputs(mut self, yes: bool) -> Self {
        self.record_inputs = yes;
        self
    }

    /// Also runs the closed loop with a finer integrator ([`Integrator::finer`]: half the RK4
    /// step, or tolerances 100 times tighter) and stores the difference in
    /// [`Trajectory::error_estimate`]; adds [`Diagnostic::InaccurateIntegration`] when it is
    /// large. Costs about two to three times the run.
    pub fn estimate_error(mut self, yes: bool) -> Self {
        self.estimate = yes;
        self
    }

    /// Ends the run with [`SimError::StepLimit`] after `n` integrator steps (accepted and
    /// rejected), e.g. to bound the cost of each run in a sweep. Continuous feedback is not
    /// smooth where a coefficient changes sign (`sqrt |a|`, `cbrt a`), and an adaptive
    /// integrator can take millions of steps there.
    pub fn max_steps(mut self, n: usize) -> Self {
        self.max_steps = Some(n);
        self
    }

    /// The frequencies (in Hz) of a periodic drift or disturbance, e.g. `&[5.0, 10.0]` for
    /// `cos(10 pi t)` and `sin(20 pi t)`. A disturbance at `f` Hz acts like an input at
    /// `kappa = f eps`; one that meets a frequency of the controller gets a
    /// [`Diagnostic::DisturbanceResonance`]. Non-finite values are ignored.
    pub fn disturbance_frequencies(mut self, hz: &'c [f64]) -> Self {
        self.disturbances = Some(hz);
        self
    }

    /// Control errors `n(t)` on the inputs: the closed loop becomes `xdot = g(t, x) + f(x)
    /// (u + n(t))` (Fig. 2's `n1 = 2 cos(10 pi t)`, `n2 = sin(20 pi t)`). The same as the drift
    /// `f(x) n(t)`, but the fields are evaluated once, together with the control law. Recorded
    /// inputs are the controller's `u`, without `n`.
    pub fn input_errors(mut self, n: &'c dyn Fn(f64) -> SVector<f64, M>) -> Self {
        self.input_errors = Some(n);
        self
    }

    /// Calls `report(t)` at the start of every period (for a progress indicator).
    pub fn progress(mut self, report: &'c dyn Fn(f64)) -> Self {
        self.progress = Some(report);
        self
    }

    /// Notes that apply to this configuration: sampling with `max_j gamma_j * eps >= 1`, and
    /// bracket columns whose `gamma_j * eps` exceeds [`crate::BRACKET_GAIN_LIMIT`].
    pub fn diagnostics(&self) -> Vec<Diagnostic> {
        let c = self.controller;
        let mut notes = Vec::new();
        if self.feedback == Feedback::Sampled && c.violates_sampling_condition() {
            notes.push(Diagnostic::SamplingConditionViolated { gamma_eps: c.gamma() * c.eps() });
        }
        for &hz in self.disturbances.unwrap_or(&[]).iter().filter(|f| f.is_finite()) {
            let kappa = hz.abs() * c.eps();
            for (column, name, k) in c.frequency_list() {
                if (kappa - k as f64).abs() <= 1e-9 * kappa.max(1.0) {
                    notes.push(Diagnostic::DisturbanceResonance {
                        frequency_hz: hz,
                        column,
                        name,
                        kappa: k,
                    });
                }
            }
        }
        for (j, gamma_eps) in c.overshooting_bracket_columns() {
            notes.push(Diagnostic::BracketGainTooLarge {
                column: S::COLUMN_NAMES[j],
                gamma_eps,
                suggested_gain: 1.0 / c.eps(),
            });
        }
        notes
    }

    fn check_settings(&self) -> Result<(), BuildError> {
        let bad = |name, value, reason| Err(BuildError::InvalidSetting { name, value, reason });
        if !positive(self.t_end) {
            return bad("t_end", self.t_end, "it must be positive and finite");
        }
        if let Some(dt) = self.record_every {
            if !positive(dt) {
                return bad("record_every", dt, "it must be positive and finite");
            }
        }
        if self.t_end / self.record_dt(self.integrator) > MAX_RECORDS {
            let dt = self.record_dt(self.integrator);
            return bad("record_every", dt, "the run would record more than 1e8 states");
        }
        if let Some(b) = self.norm_bound {
            if !positive(b) {
                return bad("norm_bound", b, "it must be positive and finite");
            }
        }
        let c = self.controller;
        match self.integrator {
            Integrator::Rk4 { steps_per_period: Some(0) } => {
                bad("steps_per_period", 0.0, "at least one step per period")
            }
            Integrator::Rk4 { steps_per_period } => {
                let per = rk4_steps(steps_per_period, c.max_kappa()) as f64;
                let factor = if self.estimate { 3.0 } else { 1.0 };
                if factor * self.t_end / c.eps() * per > MAX_STEPS {
                    bad("t_end", self.t_end, "the run would take more than 1e11 RK4 steps")
                } else {
                    Ok(())
                }
            }
            Integrator::DormandPrince { rtol, atol, max_step } => {
                // At least 4 steps per fastest oscillation (the default largest step).
                let min_steps = 4.0 * c.max_kappa() as f64 * self.t_end / c.eps();
                if min_steps > MAX_STEPS {
                    return bad("t_end", self.t_end, "the run would take more than 1e11 steps");
                }
                if !positive(rtol) {
                    bad("rtol", rtol, "it must be positive and finite")
                } else if !positive(atol) {
                    bad("atol", atol, "it must be positive and finite")
                } else if let Some(h) = max_step.filter(|h| !positive(*h)) {
                    bad("max_step", h, "it must be positive and finite")
                } else {
                    Ok(())
                }
            }
        }
    }

    /// The recording interval: as given, or a fraction of the fastest oscillation; for RK4 a
    /// whole multiple of its step (so a finer run records at the same times).
    fn record_dt(&self, integrator: Integrator) -> f64 {
        let c = self.controller;
        let dt =
            self.record_every.unwrap_or(c.eps() / (RECORDS_PER_OSCILLATION * c.max_kappa() as f64));
        match integrator {
            Integrator::Rk4 { steps_per_period } => {
                let h = c.eps() / rk4_steps(steps_per_period, c.max_kappa()) as f64;
                (dt / h).round().max(1.0) * h
            }
            Integrator::DormandPrince { .. } => dt,
        }
    }

    /// Runs the simulation.
    ///
    /// The trajectory's diagnostics always end with a [`Diagnostic::Verdict`]: converged,
    /// settled in a neighbourhood, or diverged.
    ///
    /// # Errors
    /// [`RunError::Invalid`] for invalid settings before anything runs;
    /// [`RunError::Interrupted`], with the last accepted state and the trajectory so far, when
    /// the state stops being finite, leaves the domain or the norm bound, or the frame becomes
    /// singular.
    pub fn run(self) -> Result<Trajectory<N, M>, RunError<N, M>> {
        self.check_settings()?;
        let record_dt = self.record_dt(self.integrator);
        let mut traj = Runner::new(&self, self.integrator, record_dt, true).run()?;
        if self.estimate {
            let finer = self.integrator.finer(self.controller.max_kappa());
            let reference = Runner::new(&self, finer, record_dt, false).run();
            let estimate = ErrorEstimate::compare(&traj, reference.as_ref().ok(), finer);
            if let Some(d) = estimate.diagnostic(&traj) {
                traj.diagnostics.push(d);
            }
            traj.error_estimate = Some(estimate);
        }
        traj.diagnostics.push(Diagnostic::Verdict(traj.verdict()));
        Ok(traj)
    }
}

/// RK4 steps per period: as given, or enough to resolve the highest frequency.
fn rk4_steps(given: Option<usize>, max_kappa: u32) -> usize {
    given.unwrap_or(RK4_STEPS_PER_OSCILLATION * max_kappa as usize)
}

/// The largest preallocation of the recording buffers; longer runs grow them.
const MAX_PREALLOCATED_RECORDS: usize = 1 << 20;

/// The state of a run: everything the step loop touches, preallocated.
struct Runner<'s, 'c, S, G, D, const N: usize, const M: usize> {
    sim: &'s Simulation<'c, S, G, D, N, M>,
    integrator: Integrator,
    /// Reports progress (the main run, not the finer reference).
    report: bool,
    traj: Trajectory<N, M>,
    record_dt: f64,
    next_record: usize,
    rhs_evals: usize,
    /// The last stage time with what depends on it only (the oscillators' angle, the input
    /// errors): RK4's middle stages share their time.
    memo: (f64, (f64, f64), SVector<f64, M>),
}

impl<'s, 'c, S, G, D, const N: usize, const M: usize> Runner<'s, 'c, S, G, D, N, M>
where
    S: ControlAffine<N, M>,
    G: Drift<N>,
    D: Domain<N>,
{
    fn new(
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
            inputs: Vec::with_capacity(if sim.record_inputs { capacity } else { 0 }),
            target: *c.target(),
            state_names: S::STATE_NAMES,
            input_names: S::FIELD_NAMES,
            steps: 0,
            rejected_steps: 0,
            rhs_evals: 0,
            integrator,
            error_estimate: None,
            diagnostics: sim.diagnostics(),
        };
        let memo = (f64::NAN, (0.0, 1.0), SVector::zeros());
        Runner { sim, integrator, report, traj, record_dt, next_record: 0, rhs_evals: 0, memo }
    }

    fn progress(&self, t: f64) {
        if let (true, Some(report)) = (self.report, self.sim.progress) {
            report(t);
        }
    }

    /// The closed-loop vector field; `held` is the sampled `a(x(t_j))` in sampled mode.
    #[inline]
    fn rhs(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        held: Option<&SVector<f64, N>>,
    ) -> Result<SVector<f64, N>, ControlError<N>> {
        self.rhs_evals += 1;
        let c = self.sim.controller;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ControlError::NonFiniteState { t, x: *x });
        }
        if self.memo.0 != t {
            let n = self.sim.input_errors.map_or_else(SVector::zeros, |n| n(t));
            // Held coefficients take their oscillators from inputs_from_coefficients.
            let base = if held.is_none() { c.base_angle(t) } else { (0.0, 1.0) };
            self.memo = (t, base, n);
        }
        let (_, base, n) = self.memo;
        let control = match held {
            Some(a) => c.system().fields(x) * (n + c.inputs_from_coefficients(t, a)),
            // Fields, frame, solve, oscillators and f(x) u in one emitted function when the
            // macro specialised the frame.
            None => c.control_rhs_at(t, base, x, &n)?,
        };
        Ok(self.sim.drift.drift(t, x) + control)
    }

    fn record(
        &mut self,
        t: f64,
        x: &SVector<f64, N>,
        held: Option<&SVector<f64, N>>,
    ) -> Result<(), ControlError<N>> {
        self.traj.times.push(t);
        self.traj.states.push(*x);
        if self.sim.record_inputs {
            let c = self.sim.controller;
            let u = match held {
                Some(a) => c.inputs_from_coefficients(t, a),
                None => c.inputs(t, x)?,
            };
            self.traj.inputs.push(u);
        }
        self.next_record += 1;
        Ok(())
    }

    fn record_time(&self) -> f64 {
        self.next_record as f64 * self.record_dt
    }

    /// Checks a new state; errors carry the previous (last accepted) one.
    fn accept(
        &self,
        t_prev: f64,
        x_prev: &SVector<f64, N>,
        x: &SVector<f64, N>,
    ) -> Result<(), SimError<N>> {
        if x.iter().any(|v| !v.is_finite()) {
            return Err(SimError::NonFinite { t: t_prev, x: *x_prev });
        }
        if !self.sim.domain.contains(x) {
            return Err(SimError::LeftDomain { t: t_prev, x: *x_prev });
        }
        if let Some(bound) = self.sim.norm_bound {
            if (x - self.sim.controller.target()).norm() > bound {
                return Err(SimError::NormBound { bound, t: t_prev, x: *x_prev });
            }
        }
        Ok(())
    }

    /// The step limit, checked after each step with the last accepted state.
    fn check_steps(&self, steps: usize, t: f64, x: &SVector<f64, N>) -> Result<(), SimError<N>> {
        // The finer reference run needs more steps than the run it checks.
        let budget = self.sim.max_steps.map(|m| if self.report { m } else { m.saturating_mul(3) });
        match budget {
            Some(max) if steps > max => Err(SimError::StepLimit { steps: max, t, x: *x }),
            _ => Ok(()),
        }
    }

    fn run(mut self) -> Result<Trajectory<N, M>, RunError<N, M>> {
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

    fn run_loop(&mut self) -> Result<(), SimError<N>> {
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
        let sampled = self.sim.feedback == Feedback::Sampled;
        let periods = (self.sim.t_end / eps).ceil() as usize;
        let (mut t, mut x) = (0.0, x0);
        // A failure of the control law, at (t, x) or inside a stage, with the last accepted
        // time and state.
        let at = |t: f64, x: SVector<f64, N>| move |e| SimError::Control { error: e, t, x };
        match self.integrator {
            Integrator::Rk4 { steps_per_period } => {
                let per = rk4_steps(steps_per_period, c.max_kappa());
                let h = eps / per as f64;
                // Whole steps, the last one shortened so that the run ends exactly at t_end.
                let t_end = self.sim.t_end;
                let total = ((t_end / h) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
                let every = ((self.record_dt / h).round() as usize).max(1);
                let mut held = SVector::<f64, N>::zeros();
                // Countdowns instead of `k % per` and `k % every`: two integer divisions per
                // step cost about as much as the control law's checks.
                let (mut to_period, mut to_record) = (0, 0);
                for k in 0..total {
                    let tk = k as f64 * h;
                    if to_period == 0 {
                        to_period = per;
                        self.progress(tk);
                        if sampled {
                            held = c.coefficients(tk, &x).map_err(at(tk, x))?;
                        }
                    }
                    to_period -= 1;
                    let hold = sampled.then_some(&held);
                    if to_record == 0 {
                        to_record = every;
                        self.record(tk, &x, hold).map_err(at(tk, x))?;
                    }
                    to_record -= 1;
                    let hk = if k + 1 == total { t_end - tk } else { h };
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
                        held = Some(c.coefficients(t, &x).map_err(at(t, x))?);
                    }
                    if sampled {
                        dp.reset_stage();
                    }
                    while t < t_seg {
                        let step = {
                            let mut f = |s: f64, y: &SVector<f64, N>| self.rhs(s, y, held.as_ref());
                            dp.step(&mut f, t, &x, t_seg)
                        };
                        match step {
                            Step::Accepted(t1, x1, dense) => {
                                self.accept(t, &x, &x1)?;
                                self.check_steps(dp.accepted + dp.rejected, t, &x)?;
                                while self.record_time() <= t1 + 1e-12 * t1.abs().max(1.0)
                                    && self.record_time() <= self.sim.t_end + 1e-12
                                {
                                    let tr = self.record_time().min(t1);
                                    let xr = if tr >= t1 { x1 } else { dense.at(tr) };
                                    self.record(tr, &xr, held.as_ref()).map_err(at(t, x))?;
                                }
                                t = t1;
                                x = x1;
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
