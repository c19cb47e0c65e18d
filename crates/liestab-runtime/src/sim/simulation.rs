//! [`Simulation`]: a closed-loop run `xdot = g(t, x) + sum_i f_i(x) u_i` under the controller,
//! as it is configured and started.

use nalgebra::SVector;

use super::domain::{Domain, Everywhere};
use super::drift::{Drift, NoDrift};
use super::settings::SimSettings;
use crate::control::controller::Controller;
use crate::system::ControlAffine;

/// A closed-loop run being configured; start it with [`Controller::simulate`].
///
/// The plain settings (feedback, integrator, recording, stop conditions) are one
/// [`SimSettings`] value, set one by one by the methods of the same names or at once with
/// [`Simulation::settings`]; the drift, the domain, input errors, disturbance frequencies and
/// the progress report are set here.
pub struct Simulation<'c, S, G, D, const N: usize, const M: usize> {
    pub(super) controller: &'c Controller<S, N, M>,
    pub(super) x0: SVector<f64, N>,
    pub(super) t_end: f64,
    pub(super) drift: G,
    pub(super) domain: D,
    pub(super) settings: SimSettings,
    pub(super) disturbances: Option<&'c [f64]>,
    pub(super) progress: Option<&'c dyn Fn(f64)>,
    pub(super) input_errors: Option<&'c dyn Fn(f64) -> SVector<f64, M>>,
    pub(super) saturation: Option<[f64; M]>,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize> Controller<S, N, M> {
    /// Configures a run from `x0` over `[0, t_end]`: no drift, sampled feedback (the mode
    /// Theorem 1 covers), adaptive Dormand-Prince at `rtol = 1e-10` ([`SimSettings::new`]).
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
            settings: SimSettings::new(),
            disturbances: None,
            progress: None,
            input_errors: None,
            saturation: None,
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

    /// The drift as any [`Drift`] implementation (the sweeps' shared drift).
    pub(crate) fn drift_term<G2: Drift<N>>(self, drift: G2) -> Simulation<'c, S, G2, D, N, M> {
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

    /// The admissible domain as any [`Domain`] implementation (the sweeps' shared domain).
    pub(crate) fn domain_set<D2: Domain<N>>(self, domain: D2) -> Simulation<'c, S, G, D2, N, M> {
        self.map(|drift, _| (drift, domain))
    }

    /// The same settings with the drift and domain replaced.
    fn map<G2, D2>(self, f: impl FnOnce(G, D) -> (G2, D2)) -> Simulation<'c, S, G2, D2, N, M> {
        let (drift, domain) = f(self.drift, self.domain);
        Simulation {
            controller: self.controller,
            x0: self.x0,
            t_end: self.t_end,
            drift,
            domain,
            settings: self.settings,
            disturbances: self.disturbances,
            progress: self.progress,
            input_errors: self.input_errors,
            saturation: self.saturation,
        }
    }

    /// Replaces all plain settings at once (feedback, integrator, recording, stop conditions,
    /// error estimate).
    pub fn settings(mut self, settings: SimSettings) -> Self {
        self.settings = settings;
        self
    }

    /// The frequencies (in Hz) of a periodic drift or disturbance, e.g. `&[5.0, 10.0]` for
    /// `cos(10 pi t)` and `sin(20 pi t)`. A disturbance at `f` Hz acts like an input at
    /// `kappa = f eps`; one that meets a frequency of the controller gets a
    /// [`crate::Diagnostic::DisturbanceResonance`]. Non-finite values are ignored.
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

    /// Actuator saturation: the plant clips what it receives to `|u_i| <= limits[i]`
    /// (`f64::INFINITY` for none), whatever the controller commands (with the input errors
    /// added). [`Simulation::run`] refuses a limit that is NaN, not positive or subnormal
    /// ([`crate::SettingsError`] named `saturation`). A run whose commanded inputs exceed the limits gets a
    /// [`crate::Diagnostic::InputsSaturated`]; compare a controller designed with
    /// [`crate::ControllerBuilder::input_limits`]. The fused right-hand side is not used, since
    /// the inputs are needed one by one.
    pub fn saturation(mut self, limits: [f64; M]) -> Self {
        self.saturation = Some(limits);
        self
    }

    /// Calls `report(t)` at the start of every period (for a progress indicator).
    pub fn progress(mut self, report: &'c dyn Fn(f64)) -> Self {
        self.progress = Some(report);
        self
    }
}
