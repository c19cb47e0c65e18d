//! Why a simulation stopped early, or did not run.

use nalgebra::SVector;

use super::trajectory::Trajectory;
use crate::error::{ControlError, SettingsError, StateFmt};

/// Why a simulation stopped early. Every variant carries the last accepted state `x` (the state
/// the run had reached when it stopped), and all but [`SimError::StartOutsideDomain`] its time
/// `t` ([`SimError::last_good`] gives both).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError<const N: usize> {
    /// The control law failed, at the last accepted state or inside an integrator stage;
    /// `error` holds the time and state where it was evaluated.
    #[error("{error}; last accepted state at t = {t}: x = {}", StateFmt(.x.as_slice()))]
    Control {
        /// Why the control law failed, with the time and (stage) state where it was evaluated.
        error: ControlError<N>,
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        x: SVector<f64, N>,
    },
    /// The next state would not be finite.
    #[error(
        "the state became non-finite after t = {t}; last accepted state x = {}",
        StateFmt(.x.as_slice())
    )]
    NonFinite {
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        x: SVector<f64, N>,
    },
    /// The initial state lies outside the domain; nothing ran.
    #[error("the initial state x = {} lies outside the domain", StateFmt(.x.as_slice()))]
    StartOutsideDomain {
        /// The initial state.
        x: SVector<f64, N>,
    },
    /// The next state leaves the domain.
    #[error(
        "the state left the domain after t = {t}; last state inside x = {}",
        StateFmt(.x.as_slice())
    )]
    LeftDomain {
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        x: SVector<f64, N>,
    },
    /// The next state exceeds the norm bound.
    #[error(
        "|x - x*| exceeded the bound {bound} after t = {t}; last accepted state x = {}",
        StateFmt(.x.as_slice())
    )]
    NormBound {
        /// The bound.
        bound: f64,
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        x: SVector<f64, N>,
    },
    /// The run took more integrator steps than `max_steps` allows.
    #[error("the run took more than {steps} steps by t = {t}; x = {}", StateFmt(.x.as_slice()))]
    StepLimit {
        /// The limit.
        steps: usize,
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        x: SVector<f64, N>,
    },
    /// The adaptive integrator could not meet its tolerance.
    #[error("the step size fell below {h:.3e} at t = {t}; x = {}", StateFmt(.x.as_slice()))]
    StepSizeUnderflow {
        /// The step size.
        h: f64,
        /// Last accepted time.
        t: f64,
        /// Last accepted state.
        x: SVector<f64, N>,
    },
}

impl<const N: usize> SimError<N> {
    /// The last accepted time and state (the initial state at `t = 0` for
    /// [`SimError::StartOutsideDomain`]).
    pub fn last_good(&self) -> (f64, &SVector<f64, N>) {
        match self {
            SimError::StartOutsideDomain { x } => (0.0, x),
            SimError::Control { t, x, .. }
            | SimError::NonFinite { t, x }
            | SimError::LeftDomain { t, x }
            | SimError::NormBound { t, x, .. }
            | SimError::StepLimit { t, x, .. }
            | SimError::StepSizeUnderflow { t, x, .. } => (*t, x),
        }
    }

    /// The control law's failure with the last accepted time and state.
    pub(crate) fn control(error: ControlError<N>, t: f64, x: &SVector<f64, N>) -> Self {
        SimError::Control { error, t, x: *x }
    }
}

/// Why [`crate::Simulation::run`] returned no complete trajectory.
///
/// Its `Debug` (what `?` in `main` prints) shows the error and a summary of the trajectory
/// so far (samples, time span, steps), not every sample: read those with
/// [`RunError::trajectory`].
#[derive(Clone, thiserror::Error)]
pub enum RunError<const N: usize, const M: usize> {
    /// A setting is invalid; nothing ran.
    #[error(transparent)]
    Invalid(#[from] SettingsError),
    /// The run stopped early: the error (with the last good state) and the trajectory so far.
    #[error("{error}")]
    Interrupted {
        /// Why it stopped.
        error: Box<SimError<N>>,
        /// Everything recorded before.
        trajectory: Box<Trajectory<N, M>>,
    },
}

impl<const N: usize, const M: usize> std::fmt::Debug for RunError<N, M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RunError::Invalid(e) => f.debug_tuple("Invalid").field(e).finish(),
            RunError::Interrupted { error, trajectory } => f
                .debug_struct("Interrupted")
                .field("error", error)
                .field("message", &format_args!("{error}"))
                .field("trajectory", &Summary(trajectory))
                .finish(),
        }
    }
}

/// A trajectory in a few words: `41 samples, t = 0 to 0.2, 80 steps`.
struct Summary<'a, const N: usize, const M: usize>(&'a Trajectory<N, M>);

impl<const N: usize, const M: usize> std::fmt::Debug for Summary<'_, N, M> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let t = &self.0.times;
        write!(f, "{} samples", t.len())?;
        if let (Some(first), Some(last)) = (t.first(), t.last()) {
            write!(f, ", t = {first} to {last}")?;
        }
        write!(f, ", {} steps (read them with RunError::trajectory)", self.0.steps)
    }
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
