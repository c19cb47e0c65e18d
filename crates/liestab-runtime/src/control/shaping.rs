//! Gain shaping: a state-dependent factor `h(x)` of the coefficients,
//! `a(x) = -Gamma h(x) F(x)^{-1} (x - x*)`, as on the authors' hardware (Zuyev, Grushkovskaya
//! and Eisner, arXiv:2602.19334): another Lyapunov function than the quadratic one.

use nalgebra::SVector;

use crate::error::BuildError;
use crate::real::Real;

/// The factor `h` of `a(x) = -Gamma h(x) F(x)^{-1} (x - x*)`, a function of the Euclidean
/// distance `r = |x - x*|` in the states' units.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub enum GainShaping {
    /// `h = 1`: the paper's law (Lyapunov function `|x - x*|^2 / 2`).
    #[default]
    Quadratic,
    /// `h = 1 / (1 + c r^2)` with `c > 0` (Lyapunov function `log(1 + c r^2) / (2 c)`).
    Rational {
        /// The constant `c`.
        c: f64,
    },
    /// `h = 1 / sqrt(r^2 + delta^2)` with `delta > 0` (Lyapunov function
    /// `sqrt(r^2 + delta^2) - delta`): near the target the gain is `Gamma / delta`.
    InverseNorm {
        /// The constant `delta`.
        delta: f64,
    },
}

/// [`GainShaping`] in the controller's float type.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Shaping<T> {
    Quadratic,
    Rational(T),
    InverseNorm(T),
}

impl GainShaping {
    /// Checks the constant and converts it to `T`.
    pub(crate) fn checked<T: Real>(self) -> Result<Shaping<T>, BuildError> {
        let (name, v) = match self {
            GainShaping::Quadratic => return Ok(Shaping::Quadratic),
            GainShaping::Rational { c } => ("gain_shaping c", c),
            GainShaping::InverseNorm { delta } => ("gain_shaping delta", delta),
        };
        let t: T = nalgebra::convert(v);
        if !(v.is_finite() && v > 0.0 && t.is_finite() && t > T::zero()) {
            return Err(BuildError::InvalidSetting {
                name,
                value: v,
                reason: "it must be positive and finite in the controller's float type",
            });
        }
        Ok(match self {
            GainShaping::Rational { .. } => Shaping::Rational(t),
            _ => Shaping::InverseNorm(t),
        })
    }
}

impl<T: Real> Shaping<T> {
    /// `h` at the target, where the shaped law is the paper's with gains `Gamma h(x*)`.
    pub(crate) fn at_target(&self) -> T {
        match *self {
            Shaping::InverseNorm(d) => T::one() / d,
            _ => T::one(),
        }
    }

    /// `h` at the offset `e = x - x*` (1 for the quadratic law).
    #[inline]
    pub(crate) fn factor<const N: usize>(&self, e: &SVector<T, N>) -> T {
        match *self {
            Shaping::Quadratic => T::one(),
            Shaping::Rational(c) => T::one() / (T::one() + c * e.norm_squared()),
            Shaping::InverseNorm(d) => T::one() / (e.norm_squared() + d * d).sqrt(),
        }
    }
}
