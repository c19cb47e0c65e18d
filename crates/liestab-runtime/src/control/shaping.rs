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
    /// `h` at the offset `e = x - x*` as two factors `(h1, h2)`, `h = h1 h2` (`(1, 1)` at the
    /// target and for the constant shaping), computed without overflow at any finite `e`.
    ///
    /// Where `|e|^2` (or `c |e|^2`) is representable, the formulas as written, with `h2 = 1`.
    /// Beyond, a scaled norm: with `m = max_i |e_i|` and `q = |e / m|^2` (in `[1, N]`),
    /// - `InverseNorm`: `h1 = (delta / m') / sqrt(q' + (delta / m')^2)`, `m' = max(m, delta)`
    ///   and `q' = |e / m'|^2` (a `hypot`: `h1 ~ delta / |e|`, representable unless that is),
    ///   `h2 = 1`;
    /// - `Rational`: `1 + c |e|^2` rounds to `c |e|^2` there, and `h1 = h2 = 1 / (m sqrt(c q))`,
    ///   so that `h ~ 1 / (c |e|^2)`, which underflows long before `|e|` overflows, is applied
    ///   as two factors near `1 / (sqrt(c) |e|)` and `Gamma h F^{-1} (x* - x)` (about
    ///   `gamma / (c |e|)`) stays accurate.
    #[inline]
    pub(crate) fn factor<const N: usize>(&self, e: &SVector<T, N>) -> (T, T) {
        let one = T::one();
        match *self {
            Shaping::Constant => (one, one),
            Shaping::Rational(c) => {
                let p = c * e.norm_squared();
                // Below 1 / epsilon^2, 1 + p is accurate and 1 / (1 + p) normal (1e-14 in f32,
                // 5e-32 in f64); NaN (a non-finite state) takes the scaled path and stays NaN.
                let eps = T::default_epsilon();
                if p < one / (eps * eps) {
                    return (one / (one + p), one);
                }
                let (m, q) = scaled_norm(e, T::zero());
                let w = one / (m * sqrt(c * q));
                (w, w)
            }
            Shaping::InverseNorm(d) => {
                let s = e.norm_squared() + d * d;
                // 1e-30 is normal in f32 and f64, and subnormal squares are negligible
                // beside it.
                let tiny: T = nalgebra::convert(1e-30);
                if s.is_finite() && s >= tiny {
                    return (d / sqrt(s), one);
                }
                let (m, q) = scaled_norm(e, d);
                let v = d / m;
                (v / sqrt(q + v * v), one)
            }
        }
    }
}

/// `m = max(max_i |e_i|, floor)` and `|e / m|^2` (`m > 0` when `floor > 0` or `e != 0`; for
/// `e = 0` and `floor = 0`, `(1, 0)`).
fn scaled_norm<T: Real, const N: usize>(e: &SVector<T, N>, floor: T) -> (T, T) {
    let mut m = floor;
    for v in e.iter() {
        let a = v.abs();
        // A NaN entry makes m NaN (and then keeps it), and so h.
        #[allow(clippy::eq_op)]
        if a > m || a != a {
            m = a;
        }
    }
    if m == T::zero() {
        return (T::one(), T::zero());
    }
    let mut q = T::zero();
    for v in e.iter() {
        let u = *v / m;
        q += u * u;
    }
    (m, q)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    fn close(got: f64, want: f64, ulps: f64, eps: f64) {
        assert!(got > 0.0, "h = {got}, want {want}");
        assert!((got - want).abs() <= ulps * eps * want, "h = {got}, want {want}");
    }

    /// `h` at huge distances, against the closed form of a 3-4-5 offset (`|e| = 5 s` exactly):
    /// `delta / sqrt(25 s^2 + delta^2)` and `1 / (1 + 25 c s^2)`, both `~ 1 / (5 s)`,
    /// `1 / (25 s^2)` there.
    #[test]
    fn huge_distances_in_f64() {
        let s = 1e160;
        let e = Vector2::<f64>::new(3.0 * s, 4.0 * s);
        assert!(!e.norm_squared().is_finite());
        let (h, one) = Shaping::InverseNorm(1.0).factor(&e);
        assert_eq!(one, 1.0);
        close(h, 1.0 / (5.0 * s), 4.0, f64::EPSILON);
        let (h, one) = Shaping::InverseNorm(2.0).factor(&Vector2::new(-s, 0.0));
        assert_eq!(one, 1.0);
        close(h, 2e-160, 4.0, f64::EPSILON);
        // Rational: h = 1 / (25 s^2) = 4e-322 (subnormal) as two normal factors 1 / (5 s).
        let (h1, h2) = Shaping::Rational(1.0).factor(&e);
        close(h1, 1.0 / (5.0 * s), 4.0, f64::EPSILON);
        assert_eq!(h1, h2);
        let (h1, h2) = Shaping::Rational(4.0).factor(&e);
        close(h1 * 10.0 * s, 1.0, 4.0, f64::EPSILON);
        assert_eq!(h1, h2);
        // At the largest finite offsets h1 is still positive and right.
        let e = Vector2::new(f64::MAX, f64::MAX);
        let (h, _) = Shaping::InverseNorm(1e10).factor(&e);
        close(h, 1e10 / f64::MAX / 2f64.sqrt(), 4.0, f64::EPSILON);
        // Tiny offsets and delta: the scaled form, no 0 / 0.
        let (h, _) = Shaping::InverseNorm(1e-160).factor(&Vector2::new(1e-160, 0.0));
        close(h, 0.5f64.sqrt(), 4.0, f64::EPSILON);
        // The formulas as written where they are representable.
        let e = Vector2::new(3.0, 4.0);
        assert_eq!(Shaping::InverseNorm(1.0).factor(&e), (1.0 / 26f64.sqrt(), 1.0));
        assert_eq!(Shaping::Rational(1.0).factor(&e), (1.0 / 26.0, 1.0));
        assert_eq!(Shaping::<f64>::Constant.factor(&e), (1.0, 1.0));
        assert_eq!(Shaping::InverseNorm(1.0).factor(&Vector2::zeros()), (1.0, 1.0));
        // A NaN offset stays NaN (the law's checks refuse it).
        let e = Vector2::new(f64::NAN, 1e200);
        assert!(Shaping::InverseNorm(1.0).factor(&e).0.is_nan());
        assert!(Shaping::Rational(1.0).factor(&e).0.is_nan());
    }

    /// The same in f32 at `|e| = 5e19` (`|e|^2` overflows f32), against the formulas in f64.
    #[test]
    fn huge_distances_in_f32() {
        let e = Vector2::new(3e19f32, 4e19);
        assert!(!e.norm_squared().is_finite());
        let r2 = 3e19f64 * 3e19 + 4e19 * 4e19;
        for delta in [1.0f32, 0.25, 1e10] {
            let d = delta as f64;
            let (h, one) = Shaping::InverseNorm(delta).factor(&e);
            assert_eq!(one, 1.0);
            close(h as f64, d / (r2 + d * d).sqrt(), 4.0, f32::EPSILON as f64);
        }
        for c in [1.0f32, 3.0] {
            let want = 1.0 / (1.0 + c as f64 * r2);
            let (h1, h2) = Shaping::Rational(c).factor(&e);
            assert!(h1 > 0.0 && h2 > 0.0);
            close(h1 as f64 * h2 as f64, want, 8.0, f32::EPSILON as f64);
        }
        let e = Vector2::new(f32::MAX, -f32::MAX);
        let (h, _) = Shaping::InverseNorm(1.0f32).factor(&e);
        close(h as f64, 1.0 / (f32::MAX as f64 * 2f64.sqrt()), 4.0, f32::EPSILON as f64);
    }
}
