//! Typed errors of the runtime.

use std::fmt;

use nalgebra::SVector;

use crate::frequency::FrequencyError;

/// Shows a state as `(0, 1, 0.5)` in messages.
pub(crate) struct StateFmt<'a>(pub(crate) &'a [f64]);

impl fmt::Display for StateFmt<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "(")?;
        for (k, v) in self.0.iter().enumerate() {
            if k > 0 {
                write!(f, ", ")?;
            }
            // Shortest round-trip digits; scientific notation where they would be long.
            let a = v.abs();
            if a != 0.0 && a.is_finite() && !(1e-4..1e6).contains(&a) {
                write!(f, "{v:e}")?;
            } else {
                write!(f, "{v}")?;
            }
        }
        write!(f, ")")
    }
}

/// A state written as `(0, 1, 0.5)`, as in the runtime's messages.
pub fn format_state<const N: usize>(x: &SVector<f64, N>) -> String {
    StateFmt(x.as_slice()).to_string()
}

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
    /// `F(x)` is singular, or its condition estimate exceeds `max_condition`, at the target
    /// itself, so `a(x) = -gamma F(x)^{-1} (x - x*)` is undefined where it must act.
    #[error(
        "the frame F(x) is singular at the target x* = {} (condition estimate {condition:.3e} \
         exceeds max_condition = {max_condition:.1e}); choose other frame columns or another \
         target{hint}",
        StateFmt(.target)
    )]
    SingularAtTarget {
        /// The target, one entry per state.
        target: Vec<f64>,
        /// The condition estimate of `F(x*)` (infinite when a pivot is zero).
        condition: f64,
        /// The bound it was checked against.
        max_condition: f64,
        /// At the origin: the frame `frame = auto` would choose (`; frame = auto would choose
        /// ...`), or nothing.
        hint: String,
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
    /// `F(x)` is singular or its condition estimate exceeds the bound
    /// ([`crate::DEFAULT_MAX_CONDITION`] = 1e10 unless set with `max_condition`).
    #[error(
        "the frame F(x) is singular or badly conditioned at t = {t}, x = {}: condition \
         estimate {condition:.3e} (ratio of the largest to the smallest LU pivot) above \
         max_condition = {max_condition:.1e}",
        StateFmt(.x.as_slice())
    )]
    SingularFrame {
        /// Time.
        t: f64,
        /// State.
        x: SVector<f64, N>,
        /// Ratio of the largest to the smallest pivot of the LU factorisation.
        condition: f64,
        /// The bound it exceeded (the controller's `max_condition`).
        max_condition: f64,
    },
    /// The state has a non-finite entry.
    #[error("the state is not finite at t = {t}: x = {}", StateFmt(.x.as_slice()))]
    NonFiniteState {
        /// Time.
        t: f64,
        /// State.
        x: SVector<f64, N>,
    },
}

/// Why a simulation stopped early. Every variant carries the last accepted time and state
/// (`t`, `x`): the state the run had reached when it stopped.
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
