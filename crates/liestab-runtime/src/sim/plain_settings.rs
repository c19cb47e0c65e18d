//! The setters of the plain settings, written once: [`SimSettings`]'s, and [`Simulation`]'s of
//! the same names, which set the simulation's [`SimSettings`].

use super::domain::Domain;
use super::drift::Drift;
use super::integrator::Integrator;
use super::settings::SimSettings;
use super::simulation::Simulation;
use crate::control::feedback::Feedback;
use crate::system::ControlAffine;

/// Each setter once, as `name(argument: type) => the field's new value;` (the field has the
/// setter's name).
macro_rules! plain_settings {
    ($($(#[$doc:meta])* $name:ident($arg:ident: $ty:ty) => $value:expr;)*) => {
        impl SimSettings {
            $(
                $(#[$doc])*
                pub fn $name(mut self, $arg: $ty) -> Self {
                    self.$name = $value;
                    self
                }
            )*
        }

        impl<S, G, D, const N: usize, const M: usize> Simulation<'_, S, G, D, N, M>
        where
            S: ControlAffine<N, M>,
            G: Drift<N>,
            D: Domain<N>,
        {
            $(
                $(#[$doc])*
                pub fn $name(mut self, $arg: $ty) -> Self {
                    self.settings = self.settings.$name($arg);
                    self
                }
            )*
        }
    };
}

plain_settings! {
    /// Continuous or sampled feedback.
    feedback(feedback: Feedback) => feedback;

    /// The integrator.
    integrator(integrator: Integrator) => integrator;

    /// Ends the run when `|x - x*|` exceeds `bound`.
    norm_bound(bound: f64) => Some(bound);

    /// Records every `dt` (by default [`crate::RECORDS_PER_OSCILLATION`] times per oscillation
    /// of the highest frequency).
    record_every(dt: f64) => Some(dt);

    /// Also records the inputs `u(t)`.
    record_inputs(yes: bool) => yes;

    /// Also runs the closed loop with a finer integrator ([`Integrator::finer`]: half the RK4
    /// step, or tolerances 100 times tighter) and stores the difference in
    /// [`crate::Trajectory::error_estimate`]; adds [`crate::Diagnostic::InaccurateIntegration`]
    /// when it is large. Costs about two to three times the run.
    estimate_error(yes: bool) => yes;

    /// Ends the run with [`crate::SimError::StepLimit`] after `n` integrator steps (accepted
    /// and rejected), e.g. to bound the cost of each run in a sweep. Continuous feedback is not
    /// smooth where a coefficient changes sign (`sqrt |a|`, `cbrt a`), and an adaptive
    /// integrator can take millions of steps there.
    max_steps(n: usize) => Some(n);
}
