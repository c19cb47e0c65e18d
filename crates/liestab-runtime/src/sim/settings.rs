//! The settings of a closed-loop run, as one plain value.

use super::integrator::{rk4_steps, Integrator};
use crate::control::feedback::Feedback;
use crate::error::SettingsError;
use crate::integrate::MAX_STEPS;

/// Recordings per oscillation of the highest frequency, by default.
pub const RECORDS_PER_OSCILLATION: f64 = 8.0;

/// The most states a run records (`t_end / record_every`); more is refused as a setting error.
pub const MAX_RECORDS: f64 = 1e8;

/// The settings of a closed-loop run that are plain values: the feedback, the integrator, what
/// is recorded, the stop conditions and the error estimate, each with a setter of its name
/// (`plain_settings.rs`). A [`crate::Simulation`] holds one (its setters of the same names set
/// it, [`crate::Simulation::settings`] replaces it); a
/// [`crate::Sweep`] applies one to every run, so that every setting here works in sweeps.
///
/// What borrows or has its own type stays with the simulation: the drift, the domain, input
/// errors, disturbance frequencies and the progress report.
///
/// ```
/// use liestab_runtime::{Feedback, Integrator, SimSettings};
///
/// let settings = SimSettings::new()
///     .feedback(Feedback::Continuous)
///     .integrator(Integrator::rk4())
///     .norm_bound(10.0);
/// assert_eq!(settings.feedback, Feedback::Continuous);
/// assert_eq!(settings.max_steps, None);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Default)]
#[non_exhaustive]
pub struct SimSettings {
    /// Sampled (the default, the mode Theorem 1 covers) or continuous feedback.
    pub feedback: Feedback,
    /// The integrator (by default Dormand-Prince at `rtol = 1e-10`, `atol = 1e-12`).
    pub integrator: Integrator,
    /// Ends the run when `|x - x*|` exceeds it.
    pub norm_bound: Option<f64>,
    /// The recording interval (by default [`RECORDS_PER_OSCILLATION`] records per oscillation
    /// of the highest frequency).
    pub record_every: Option<f64>,
    /// Also records the inputs `u(t)`.
    pub record_inputs: bool,
    /// Also runs a finer integration and compares (see [`SimSettings::estimate_error`]).
    pub estimate_error: bool,
    /// Ends the run after this many integrator steps (accepted and rejected).
    pub max_steps: Option<usize>,
}

fn positive(v: f64) -> bool {
    v > 0.0 && v.is_finite()
}

impl SimSettings {
    /// The defaults: sampled feedback, Dormand-Prince at `rtol = 1e-10`, no bound, recording
    /// at the default interval, no inputs, no error estimate, no step limit.
    pub fn new() -> Self {
        Self::default()
    }

    /// Checks the settings for a run over `[0, t_end]` of a controller with period `eps` and
    /// largest `kappa` `max_kappa`.
    pub(crate) fn check(&self, t_end: f64, eps: f64, max_kappa: u32) -> Result<(), SettingsError> {
        let bad = |name, value, reason| Err(SettingsError { name, value, reason });
        if !positive(t_end) {
            return bad("t_end", t_end, "it must be positive and finite");
        }
        if let Some(dt) = self.record_every {
            if !positive(dt) {
                return bad("record_every", dt, "it must be positive and finite");
            }
        }
        let record_dt = self.record_dt(self.integrator, eps, max_kappa);
        if t_end / record_dt > MAX_RECORDS {
            return bad("record_every", record_dt, "the run would record more than 1e8 states");
        }
        if let Some(b) = self.norm_bound {
            if !positive(b) {
                return bad("norm_bound", b, "it must be positive and finite");
            }
        }
        match self.integrator {
            Integrator::Rk4 { steps_per_period: Some(0) } => {
                bad("steps_per_period", 0.0, "at least one step per period")
            }
            Integrator::Rk4 { steps_per_period } => {
                let per = rk4_steps(steps_per_period, max_kappa) as f64;
                let factor = if self.estimate_error { 3.0 } else { 1.0 };
                if factor * t_end / eps * per > MAX_STEPS {
                    bad("t_end", t_end, "the run would take more than 1e11 RK4 steps")
                } else {
                    Ok(())
                }
            }
            Integrator::DormandPrince { rtol, atol, max_step } => {
                // At least 4 steps per fastest oscillation (the default largest step).
                let min_steps = 4.0 * max_kappa as f64 * t_end / eps;
                if min_steps > MAX_STEPS {
                    return bad("t_end", t_end, "the run would take more than 1e11 steps");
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
    pub(crate) fn record_dt(&self, integrator: Integrator, eps: f64, max_kappa: u32) -> f64 {
        let dt = self.record_every.unwrap_or(eps / (RECORDS_PER_OSCILLATION * max_kappa as f64));
        match integrator {
            Integrator::Rk4 { steps_per_period } => {
                let h = eps / rk4_steps(steps_per_period, max_kappa) as f64;
                (dt / h).round().max(1.0) * h
            }
            Integrator::DormandPrince { .. } => dt,
        }
    }
}
