//! Gain shaping: a state-dependent factor `h(x)` of the coefficients,
//! `a(x) = -Gamma h(x) F(x)^{-1} (x - x*)` with `h(x*) = 1`, the shapes used on the authors'
//! hardware (Zuyev, Grushkovskaya and Eisner, arXiv:2602.19334): another Lyapunov function
//! than the quadratic one.

use nalgebra::SVector;

use crate::error::BuildError;
use crate::math::sqrt;
use crate::real::Real;

/// The factor `h` of `a(x) = -Gamma h(x) F(x)^{-1} (x - x*)`, a function of the Euclidean
/// distance `r = |x - x*|` in the states' units, with `h = 1` at the target (so `Gamma` is the
/// gain there, and Theorem 1's conditions on it, such as `gamma eps < 1` for sampling, read
/// the same). The hardware papers write `h` on privileged coordinates and unnormalised: their
/// `gamma / sqrt(r^2 + delta^2)` is `InverseNorm { delta }` with gain `gamma / delta` here.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[non_exhaustive]
pub enum GainShaping {
    /// `h = 1`: the paper's law (Lyapunov function `r^2 / 2`).
    #[default]
    Constant,
    /// `h = 1 / (1 + c r^2)` with `c > 0` (Lyapunov function `log(1 + c r^2) / (2 c)`).
    Rational {
        /// The constant `c`.
        c: f64,
    },
    /// `h = delta / sqrt(r^2 + delta^2)` with `delta > 0` (Lyapunov function
    /// `sqrt(r^2 + delta^2) - delta`): far from the target `|a|` stops growing with `r`.
    InverseNorm {
        /// The constant `delta`, in the states' units.
        delta: f64,
    },
}

/// [`GainShaping`] in the controller's float type.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Shaping<T> {
    Constant,
    Rational(T),
    InverseNorm(T),
}

impl GainShaping {
    /// Checks the constant and converts it to `T`.
    pub(crate) fn checked<T: Real>(self) -> Result<Shaping<T>, BuildError> {
        let (name, v) = match self {
            GainShaping::Constant => return Ok(Shaping::Constant),
            GainShaping::Rational { c } => ("gain_shaping c", c),
            GainShaping::InverseNorm { delta } => ("gain_shaping delta", delta),
        };
        let t: T = nalgebra::convert(v);
        // delta^2 must not underflow (h would be 0 / 0 at the target) nor c r^2 overflow early.
        if !(v.is_finite() && v > 0.0 && (t * t).is_finite() && t * t > T::zero()) {
            return Err(BuildError::InvalidSetting {
                name,
                value: v,
                reason:
                    "it and its square must be positive and finite in the controller's float type",
            });
        }
        Ok(match self {
            GainShaping::Rational { .. } => Shaping::Rational(t),
            _ => Shaping::InverseNorm(t),
        })
    }
}

impl<T: Real> Shaping<T> {
    /// `h` at the offset `e = x - x*` (1 at the target and for the constant shaping).
    #[inline]
    pub(crate) fn factor<const N: usize>(&self, e: &SVector<T, N>) -> T {
        match *self {
            Shaping::Constant => T::one(),
            Shaping::Rational(c) => T::one() / (T::one() + c * e.norm_squared()),
            Shaping::InverseNorm(d) => d / sqrt(e.norm_squared() + d * d),
        }
    }
}
