//! Which integrator advances the closed loop, and its defaults.

/// Which integrator advances the closed loop.
///
/// The default is adaptive Dormand-Prince with `rtol = 1e-10`, `atol = 1e-12`
/// ([`DEFAULT_RTOL`], [`DEFAULT_ATOL`]): accurate enough that a run's conclusions hold (the
/// paper's Fig. 1a and 1b agree with an independent DOP853 solution at rtol 1e-10, and with
/// this integrator at rtol 1e-12). The paper's continuous loops are sensitive: Fig. 1b ends
/// at `|x(10)| = 3e-5` with rtol 1e-8, `9e-7` with 1e-10 and `5.6e-7` with 1e-12. Fixed-step
/// RK4 is faster and matches what a sampled controller on hardware does, but a coarse step can
/// change the answer qualitatively; [`crate::Simulation::estimate_error`] compares any run with a finer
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

/// RK4 steps per oscillation of the highest frequency, by default.
pub const RK4_STEPS_PER_OSCILLATION: usize = 16;

/// Relative tolerance of the default integrator.
pub const DEFAULT_RTOL: f64 = 1e-10;

/// Absolute tolerance of the default integrator.
pub const DEFAULT_ATOL: f64 = 1e-12;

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

    /// The finer run that [`crate::Simulation::estimate_error`] compares with: RK4 with half the step,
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

/// RK4 steps per period: as given, or enough to resolve the highest frequency.
pub(crate) fn rk4_steps(given: Option<usize>, max_kappa: u32) -> usize {
    given.unwrap_or(RK4_STEPS_PER_OSCILLATION * max_kappa as usize)
}
