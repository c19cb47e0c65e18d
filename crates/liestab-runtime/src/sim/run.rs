//! Running a [`Simulation`]: the notes that apply to it, the run, the error estimate and the
//! verdict.

use super::compare::{compare, inaccuracy};
use super::diagnostic::Diagnostic;
use super::domain::Domain;
use super::drift::Drift;
use super::error::RunError;
use super::integration::Integration;
use super::simulation::Simulation;
use super::trajectory::Trajectory;
use super::verdict::Verdict;
use crate::control::controller::Controller;
use crate::control::feedback::Feedback;
use crate::control::limits::checked_positive;
use crate::system::ControlAffine;

impl<S, G, D, const N: usize, const M: usize> Simulation<'_, S, G, D, N, M>
where
    S: ControlAffine<N, M>,
    G: Drift<N>,
    D: Domain<N>,
{
    /// Notes that apply to this configuration: sampling with `max_j gamma_j * eps >= 1`, and
    /// bracket columns whose `gamma_j * eps` exceeds [`crate::BRACKET_GAIN_LIMIT`].
    pub fn diagnostics(&self) -> Vec<Diagnostic> {
        let c = self.controller;
        let mut notes = Vec::new();
        if self.settings.feedback == Feedback::Sampled && c.violates_sampling_condition() {
            notes.push(Diagnostic::SamplingConditionViolated { gamma_eps: c.max_gain() * c.eps() });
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

    /// Runs the simulation.
    ///
    /// The trajectory's diagnostics always end with a [`Diagnostic::Verdict`]: converged,
    /// settled in a neighbourhood, or diverged.
    ///
    /// # Errors
    /// [`RunError::Invalid`] for invalid settings before anything runs (among them a
    /// saturation limit that is not positive, NaN or subnormal);
    /// [`RunError::Interrupted`], with the last accepted state and the trajectory so far, when
    /// the state stops being finite, leaves the domain or the norm bound, or the frame becomes
    /// singular.
    pub fn run(self) -> Result<Trajectory<N, M>, RunError<N, M>> {
        let (c, settings) = (self.controller, self.settings);
        settings.check(self.t_end, c.eps(), c.max_kappa())?;
        if let Some(limits) = self.saturation {
            checked_positive::<f64, M>(
                "saturation",
                limits,
                "each limit must be positive (f64::INFINITY for none)",
                true,
            )?;
        }
        let record_dt = settings.record_dt(settings.integrator, c.eps(), c.max_kappa());
        let mut traj = Integration::new(&self, settings.integrator, record_dt, true).run()?;
        if settings.estimate_error {
            let finer = settings.integrator.finer(c.max_kappa());
            let reference = Integration::new(&self, finer, record_dt, false).run();
            let estimate = compare(&traj, reference.as_ref().ok(), finer);
            if let Some(d) = inaccuracy(&estimate, &traj) {
                traj.diagnostics.push(d);
            }
            traj.error_estimate = Some(estimate);
        }
        if let Some(limits) = &self.saturation {
            for (i, (&peak, &limit)) in traj.peak_inputs.iter().zip(limits).enumerate() {
                if peak > limit {
                    let input = S::FIELD_NAMES[i];
                    traj.diagnostics.push(Diagnostic::InputsSaturated { input, peak, limit });
                }
            }
        }
        let verdict = traj.verdict();
        if let Some(d) = limited_law_slow(c, &traj, &verdict) {
            traj.diagnostics.push(d);
        }
        traj.diagnostics.push(Diagnostic::Verdict(verdict));
        Ok(traj)
    }
}

/// Below this limiter scale at the end of a run that did not converge, the limits are the
/// likely reason.
const SLOW_SCALE: f64 = 0.1;

/// [`Diagnostic::LimitedLawSlow`] for a limited run that did not converge and ends with the
/// law scaled below [`SLOW_SCALE`].
fn limited_law_slow<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    traj: &Trajectory<N, M>,
    verdict: &Verdict,
) -> Option<Diagnostic> {
    if verdict.converged() {
        return None;
    }
    let (t, x) = (traj.times.last()?, traj.states.last()?);
    let scale = c.limiter_scale(c.eps() * (t / c.eps()).floor(), x)?;
    (scale < SLOW_SCALE).then_some(Diagnostic::LimitedLawSlow { scale, eps: c.eps() })
}
