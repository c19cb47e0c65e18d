//! Notes about a run that did not stop it.

use super::integrator::Integrator;
use super::verdict::Verdict;

/// A note about a run that did not stop it.
#[derive(Clone, Debug, PartialEq)]
pub enum Diagnostic {
    /// Sampled feedback with `gamma * eps >= 1`: Theorem 1 needs `eps < 1 / gamma`.
    SamplingConditionViolated {
        /// The product `gamma * eps`.
        gamma_eps: f64,
    },
    /// A bracket column's `gamma_j * eps` exceeds [`crate::BRACKET_GAIN_LIMIT`]: the column acts
    /// only through the average over one period, like a sampled loop, and overshoots.
    BracketGainTooLarge {
        /// The column, e.g. `[drive, steer]`.
        column: &'static str,
        /// Its `gamma_j * eps`.
        gamma_eps: f64,
        /// A gain with `gamma_j * eps = 1`, i.e. `1 / eps`.
        suggested_gain: f64,
    },
    /// A disturbance named with [`crate::Simulation::disturbance_frequencies`] oscillates at one
    /// of the controller's frequencies (`f = kappa / eps`), so its average over a period need
    /// not vanish and it can masquerade as a bracket input.
    DisturbanceResonance {
        /// The disturbance's frequency in Hz.
        frequency_hz: f64,
        /// The column whose frequency it meets.
        column: &'static str,
        /// `kappa`, `kappa1`, ... of that column.
        name: &'static str,
        /// The value.
        kappa: u32,
    },
    /// A finer integration ([`crate::Simulation::estimate_error`]) ends elsewhere: the
    /// trajectory is not accurate enough to draw conclusions from.
    InaccurateIntegration {
        /// The integrator that was compared with.
        reference: Integrator,
        /// `|x(t_end) - x_ref(t_end)|` (infinite if the finer run stopped early).
        final_deviation: f64,
        /// The final error `|x_ref(t_end) - x*|` of the finer run.
        reference_final_error: f64,
    },
    /// The controller commanded more than the plant's saturation
    /// ([`crate::Simulation::saturation`]) passes: the plant clipped it.
    InputsSaturated {
        /// The input's name.
        input: &'static str,
        /// The largest `|u_i|` commanded.
        peak: f64,
        /// The plant's limit.
        limit: f64,
    },
    /// The run did not converge, and at its end the input limits scale the law down to a small
    /// fraction of its unlimited coefficients: the oscillations spend the limits, and each
    /// period moves the state little.
    LimitedLawSlow {
        /// `|a| / |a without limits|` at the end of the run.
        scale: f64,
        /// The period.
        eps: f64,
    },
    /// What the run did: converged, settled in a neighbourhood, or diverged (see [`Verdict`]).
    Verdict(Verdict),
}

impl std::fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Diagnostic::SamplingConditionViolated { gamma_eps } => write!(
                f,
                "sampled feedback with gamma*eps = {gamma_eps} >= 1: Theorem 1 needs eps < 1/gamma, \
                 so convergence is not guaranteed"
            ),
            Diagnostic::BracketGainTooLarge { column, gamma_eps, suggested_gain } => write!(
                f,
                "bracket column {column} has gamma_j*eps = {gamma_eps} > 2: it acts only through \
                 the average over a period and overshoots; try column_gains with {suggested_gain} \
                 (gamma_j*eps = 1) for it"
            ),
            Diagnostic::DisturbanceResonance { frequency_hz, column, name, kappa } => write!(
                f,
                "the disturbance at {frequency_hz} Hz oscillates at {name} = {kappa} of column \
                 {column} (f eps = kappa); choose other frequencies or another eps"
            ),
            Diagnostic::InaccurateIntegration {
                reference,
                final_deviation,
                reference_final_error,
            } => write!(
                f,
                "inaccurate integration: a finer run ({reference}) ends {final_deviation:.2e} \
                 away (its final |x - x*| is {reference_final_error:.3e}); refine the step or \
                 the tolerance before drawing conclusions"
            ),
            Diagnostic::InputsSaturated { input, peak, limit } => write!(
                f,
                "the controller commanded |{input}| up to {peak:.3e}, above the plant's limit \
                 {limit}: the plant clipped it; design the controller with input_limits"
            ),
            Diagnostic::LimitedLawSlow { scale, eps } => write!(
                f,
                "the input limits scale the law down to {scale:.1e} of its coefficients at the \
                 end of the run (eps = {eps}): the oscillations spend the limits, and each \
                 period moves the state little; a longer eps (a bracket's inputs shrink as eps \
                 grows, for the same motion per period) or amplitude_weights let it move \
                 farther"
            ),
            Diagnostic::Verdict(v) => write!(f, "{v}"),
        }
    }
}
