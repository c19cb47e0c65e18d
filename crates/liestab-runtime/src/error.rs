//! Typed errors of the runtime.

use nalgebra::SVector;

use crate::frequency::FrequencyError;

/// An invalid controller parameter, found when the controller is built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum BuildError {
    /// A parameter outside its range (`gamma <= 0`, `eps <= 0`, non-finite values, ...).
    #[error("invalid parameter {name} = {value}: it must be positive and finite")]
    InvalidParameter {
        /// The parameter's name.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A setting of a simulation or integrator outside its range.
    #[error("invalid setting {name} = {value}: {reason}")]
    InvalidSetting {
        /// The setting's name.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// What is required.
        reason: &'static str,
    },
    /// The target has a non-finite entry.
    #[error("the target's entry {index} is {value}; the target must be finite")]
    NonFiniteTarget {
        /// Entry index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The frequencies break the rules.
    #[error(transparent)]
    Frequency(#[from] FrequencyError),
    /// Even the unchecked path needs `kappa > 0` and `kappa1 != kappa2`.
    #[error("column {column}: the oscillation is undefined (kappa = 0, or kappa1 = kappa2)")]
    DegenerateFrequency {
        /// The column.
        column: &'static str,
    },
    /// A frame description names a field that does not exist (hand-written systems only).
    #[error("column {column} of the frame names a field index out of range")]
    InvalidFrame {
        /// The column.
        column: &'static str,
    },
}

/// The control law cannot be evaluated at a state.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControlError<const N: usize> {
    /// `F(x)` is singular or its condition estimate exceeds the bound.
    #[error("the frame F(x) is singular or badly conditioned at t = {t} (condition estimate {condition:.3e}), x = {x:?}")]
    SingularFrame {
        /// Time.
        t: f64,
        /// State.
        x: SVector<f64, N>,
        /// Ratio of the largest to the smallest pivot of the LU factorisation.
        condition: f64,
    },
    /// The state has a non-finite entry.
    #[error("the state is not finite at t = {t}: x = {x:?}")]
    NonFiniteState {
        /// Time.
        t: f64,
        /// State.
        x: SVector<f64, N>,
    },
}

/// Why a simulation stopped early; carries the last good time and state.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SimError<const N: usize> {
    /// The control law failed (singular frame).
    #[error(transparent)]
    Control(#[from] ControlError<N>),
    /// The next state would not be finite.
    #[error("the state became non-finite after t = {t}; last good state x = {x:?}")]
    NonFinite {
        /// Last good time.
        t: f64,
        /// Last good state.
        x: SVector<f64, N>,
    },
    /// The next state leaves the domain.
    #[error("the state left the domain after t = {t}; last state inside x = {x:?}")]
    LeftDomain {
        /// Last good time.
        t: f64,
        /// Last good state.
        x: SVector<f64, N>,
    },
    /// The next state exceeds the norm bound.
    #[error("|x - x*| exceeded the bound {bound} after t = {t}; last good state x = {x:?}")]
    NormBound {
        /// The bound.
        bound: f64,
        /// Last good time.
        t: f64,
        /// Last good state.
        x: SVector<f64, N>,
    },
    /// The adaptive integrator could not meet its tolerance.
    #[error("the step size fell below {h:.3e} at t = {t}; x = {x:?}")]
    StepSizeUnderflow {
        /// The step size.
        h: f64,
        /// Last good time.
        t: f64,
        /// Last good state.
        x: SVector<f64, N>,
    },
}

impl<const N: usize> SimError<N> {
    /// The last good time and state.
    pub fn last_good(&self) -> (f64, &SVector<f64, N>) {
        match self {
            SimError::Control(ControlError::SingularFrame { t, x, .. })
            | SimError::Control(ControlError::NonFiniteState { t, x })
            | SimError::NonFinite { t, x }
            | SimError::LeftDomain { t, x }
            | SimError::NormBound { t, x, .. }
            | SimError::StepSizeUnderflow { t, x, .. } => (*t, x),
        }
    }
}
