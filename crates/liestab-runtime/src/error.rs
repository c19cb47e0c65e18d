//! Typed errors of the runtime.

use core::fmt;

use nalgebra::SVector;

use crate::frequency::error::FrequencyError;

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

/// Shows a number as [`StateFmt`] shows an entry (`1e308`, not 309 digits).
pub(crate) struct NumFmt(pub(crate) f64);

impl fmt::Display for NumFmt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (v, a) = (self.0, self.0.abs());
        if a != 0.0 && a.is_finite() && !(1e-4..1e6).contains(&a) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

/// Shows names as `x, y, theta` in messages (without allocating).
struct NamesFmt<'a>(&'a [&'static str]);

impl fmt::Display for NamesFmt<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (k, name) in self.0.iter().enumerate() {
            if k > 0 {
                write!(f, ", ")?;
            }
            write!(f, "{name}")?;
        }
        Ok(())
    }
}

/// The suggestion a [`BuildError::SingularAtTarget`] ends with, if any.
struct Suggestion(Option<&'static str>);

impl fmt::Display for Suggestion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(line) => write!(f, "; `frame = auto` would choose `{line}`"),
            None => Ok(()),
        }
    }
}

/// The likely cause a [`BuildError::NonFiniteFrameAtTarget`] ends with.
struct ParamsFmt<'a>(&'a [&'static str]);

impl fmt::Display for ParamsFmt<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            [] => write!(f, "the system's formulas overflow or divide by zero there"),
            [one] => write!(
                f,
                "is the parameter {one} NaN or infinite? (else the system's formulas overflow \
                 or divide by zero there)"
            ),
            names => write!(
                f,
                "is one of the parameters {} NaN or infinite? (else the system's formulas \
                 overflow or divide by zero there)",
                NamesFmt(names)
            ),
        }
    }
}

/// A setting of a simulation (or a limit-like setting of the builder) outside its range;
/// nothing ran.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("invalid setting {name} = {value}: {reason}")]
pub struct SettingsError {
    /// The setting's name.
    pub name: &'static str,
    /// The rejected value.
    pub value: f64,
    /// What is required.
    pub reason: &'static str,
}

impl From<SettingsError> for BuildError {
    fn from(e: SettingsError) -> Self {
        BuildError::InvalidSetting { name: e.name, value: e.value, reason: e.reason }
    }
}

/// An invalid controller parameter, found when the controller is built.
///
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
    /// A setting of the builder outside its range (`max_condition`, `input_limits`, a
    /// parameter that the float type cannot hold, ...).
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
    #[error("column {column}: the oscillation is undefined (kappa = 0, kappa1 = kappa2, or kappa' = 2 kappa1 - kappa2 <= 0)")]
    DegenerateFrequency {
        /// The column.
        column: &'static str,
    },
    /// `F(x)` is singular, or its condition estimate exceeds `max_condition`, at the target
    /// itself, so `a(x) = -gamma F(x)^{-1} (x - x*)` is undefined where it must act.
    #[error(
        "the frame F(x) is singular at the target x* {} (condition estimate {condition:.3e} \
         exceeds max_condition = {max_condition:.1e}); choose other frame columns or another \
         target{}",
        if *.at_origin { "= 0" } else { "given to `target`" },
        Suggestion(*.suggestion)
    )]
    SingularAtTarget {
        /// The target is the origin (the default).
        at_origin: bool,
        /// The condition estimate of `F(x*)` (infinite when a pivot is zero).
        condition: f64,
        /// The bound it was checked against.
        max_condition: f64,
        /// At the origin, for a written frame: the `frame = [...]` line that `frame = auto`
        /// would choose there.
        suggestion: Option<&'static str>,
    },
    /// `F(x*)` has a non-finite entry: most likely a parameter of the system is NaN or
    /// infinite (the runtime cannot read parameter values, so the message names them all).
    #[error(
        "the frame F(x) is not finite at the target x* {}: column {column} has {value} in \
         state {state}; {}",
        if *.at_origin { "= 0" } else { "given to `target`" },
        ParamsFmt(.params)
    )]
    NonFiniteFrameAtTarget {
        /// The target is the origin (the default).
        at_origin: bool,
        /// The first column with a non-finite entry.
        column: &'static str,
        /// The state (row) of that entry.
        state: &'static str,
        /// The entry.
        value: f64,
        /// The system's parameters (`ControlAffine::PARAM_NAMES`), the likely cause.
        params: &'static [&'static str],
    },
    /// The system has more states than the controller's fixed-size storage holds.
    #[error("the system has {states} states; the controller supports at most {max}")]
    TooManyStates {
        /// The system's number of states `N`.
        states: usize,
        /// [`crate::MAX_STATES`].
        max: usize,
    },
    /// The potential's state variables differ from the system's.
    #[error(
        "the potential's state [{}] differs from the system's [{}]; declare both with the \
         same state variables in the same order",
        NamesFmt(.potential),
        NamesFmt(.system)
    )]
    PotentialState {
        /// The potential's state names.
        potential: &'static [&'static str],
        /// The system's state names.
        system: &'static [&'static str],
    },
    /// The potential's gradient is not finite at the target at `t = 0`.
    #[error(
        "the potential's gradient is not finite at the target x* given to `target` (the \
         origin by default): entry {index} is {value}; P must be finite and differentiable \
         there"
    )]
    NonFiniteGradientAtTarget {
        /// Entry index.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A frame description names a field that does not exist (hand-written systems only).
    #[error("column {column} of the frame names a field index out of range, or is a degree-4 word of three or more fields (which has no law)")]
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
    /// The potential's gradient is not finite at the state: outside the region where `P` is
    /// finite (inside an obstacle or beyond a barrier), or overflowing.
    #[error(
        "the potential's gradient is not finite at t = {t}, x = {}: the state is outside the \
         region where P is finite (inside an obstacle or beyond a barrier), P is not \
         differentiable there, or P overflows",
        StateFmt(.x.as_slice())
    )]
    NonFiniteGradient {
        /// Time.
        t: f64,
        /// State.
        x: SVector<f64, N>,
    },
    /// The time is not finite, or so large that the oscillators' phase `t / eps` (modulo 1)
    /// is lost in the controller's float type.
    #[error(
        "the time t = {} is not finite or too large for the period eps = {eps}: the phase \
         t / eps is lost; pass the time since the last sample (the law is eps-periodic in t)",
        NumFmt(*.t)
    )]
    InvalidTime {
        /// The time.
        t: f64,
        /// The controller's period.
        eps: f64,
    },
    /// An oscillation's amplitude or an input overflows the controller's float type, though
    /// the coefficients `a(x)` are finite.
    #[error(
        "the control law overflows at t = {t}, x = {}: an oscillation's amplitude or an input \
         is not finite in the controller's float type; lower the gains or rescale the states",
        StateFmt(.x.as_slice())
    )]
    Overflow {
        /// Time.
        t: f64,
        /// State.
        x: SVector<f64, N>,
    },
    /// No positive scale of the coefficients keeps the inputs within the input limits in
    /// the controller's float type: every scaled coefficient underflows to zero.
    #[error(
        "the input limits cannot be met at t = {t}, x = {}: every positive scale of a(x) \
         small enough underflows to zero in the controller's float type; raise the limits, \
         lower the gains or use f64",
        StateFmt(.x.as_slice())
    )]
    LimitsUnreachable {
        /// Time.
        t: f64,
        /// State.
        x: SVector<f64, N>,
    },
    /// A fixed-step loop was asked for no step or for more than [`crate::MAX_STEPS`].
    #[error("{steps} RK4 steps: at least one and at most {max:e} are allowed")]
    InvalidSteps {
        /// The steps asked for.
        steps: usize,
        /// [`crate::MAX_STEPS`].
        max: f64,
    },
}
