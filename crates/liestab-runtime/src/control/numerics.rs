//! Float tricks of the control law: exact period reduction, the period split in two halves,
//! the harmonics by binary powers, a fast cube root, and conversions for messages.

use nalgebra::SVector;

use crate::real::Real;

/// `v` as an `f64` (exact for `f32`), for errors and checks.
#[inline]
pub(crate) fn to_f64<T: Real>(v: T) -> f64 {
    v.to_subset().unwrap_or(f64::NAN)
}

/// A state as `f64`, for errors.
pub(crate) fn state_f64<T: Real, const N: usize>(x: &SVector<T, N>) -> SVector<f64, N> {
    x.map(to_f64)
}

/// The emitted solve's result as the general solve gives it: `None` for a zero or non-finite
/// pivot or solution (the general LU stops there), else the solution and the pivot ratio.
#[inline]
pub(crate) fn solved_with_condition<T: Real, const N: usize>(
    a: SVector<T, N>,
    hi: T,
    lo: T,
) -> Option<(SVector<T, N>, T)> {
    let regular = lo > T::zero() && lo.is_finite() && hi.is_finite();
    (regular && a.iter().all(|v| v.is_finite())).then(|| (a, hi / lo))
}

/// `p - round(p)`, in `[-1/2, 1/2]` and exact: the reduction of `p` periods to one period.
/// Rounds by adding and subtracting `1 / epsilon` (`2^52` in `f64`), which needs no `floor`
/// call on targets without SSE4.1; beyond that magnitude every float is an integer.
#[inline]
pub(crate) fn fraction<T: Real>(p: T) -> T {
    let big = T::one() / T::default_epsilon();
    if p.abs() < big {
        let rounded = if p >= T::zero() { (p + big) - big } else { (p - big) + big };
        p - rounded
    } else {
        T::zero()
    }
}

/// The real cube root of `v` (signed), for the amplitude of a degree-3 bracket. In `f64`
/// the libm crate's (musl's) `cbrt`, within an ulp and faster than the correctly rounded one
/// that Rust links on x86-64 Linux; other types their own (for `f32` on a microcontroller
/// libm's `cbrtf`, which needs no soft `f64`).
#[inline]
pub(crate) fn cbrt<T: Real>(v: T) -> T {
    match v.to_subset() {
        Some(x) if core::mem::size_of::<T>() == 8 => nalgebra::convert(libm::cbrt(x)),
        _ => v.cbrt(),
    }
}

/// `(sin 2 pi p, cos 2 pi p)` for a phase `p` in `[-1/2, 1/2]` (in turns). In `f32` its own
/// kernel: the quadrant `q = round(4 p)` is split off exactly, and on `|x| <= pi / 4` the
/// minimax polynomials of FreeBSD's `__kernel_sindf` and `__kernel_cosdf` are evaluated in
/// `f32` (within 1.2e-7 of the exact values over the whole range, tested), so that a
/// single-precision FPU needs no software `f64` (libm's `sinf` computes in `f64`). Other types
/// their own `sin_cos`, bit for bit.
#[inline]
pub(crate) fn sin_cos_turns<T: Real>(p: T) -> (T, T) {
    if core::mem::size_of::<T>() != 4 {
        return (T::two_pi() * p).sin_cos();
    }
    let c = |v: f64| -> T { nalgebra::convert(v) };
    let four = c(4.0);
    let q = four * p - fraction(four * p);
    // Exact: q / 4 is a multiple of 1/4 next to p.
    let x = T::two_pi() * (p - q / four);
    let z = x * x;
    let sin = x + x
        * z
        * (c(-0.166_666_666_416_265_24)
            + z * (c(0.008_333_329_385_889_463)
                + z * (c(-0.000_198_393_348_360_966_3) + z * c(2.718_311_493_989_822e-6))));
    let cos = T::one()
        + z * (c(-0.499_999_997_251_031)
            + z * (c(0.041_666_623_323_739_06)
                + z * (c(-0.001_388_676_377_460_993) + z * c(2.439_044_879_627_741e-5))));
    // q is one of -2, -1, 0, 1, 2.
    let quadrant = to_f64(q) as i32;
    match quadrant.rem_euclid(4) {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// `v = hi + lo` exactly, `hi` with half of `T`'s significand (Veltkamp's splitting).
pub(crate) fn split<T: Real>(v: T) -> [T; 2] {
    // Significand bits p from the machine epsilon 2^(1 - p): 24 for f32, 53 for f64.
    let (two, mut e, mut p) = (T::one() + T::one(), T::default_epsilon(), 1u32);
    while e < T::one() && p < 256 {
        e *= two;
        p += 1;
    }
    let mut factor = T::one();
    for _ in 0..p.div_ceil(2) {
        factor *= two;
    }
    let c = (factor + T::one()) * v;
    let hi = c - (c - v);
    [hi, v - hi]
}

/// `(sin k theta, cos k theta)` from `(sin theta, cos theta)` by binary powers of `e^{i theta}`.
#[inline]
pub(crate) fn harmonic<T: Real>((s, c): (T, T), k: u32) -> (T, T) {
    let (mut rs, mut rc) = (T::zero(), T::one());
    let (mut bs, mut bc) = (s, c);
    let mut k = k;
    while k > 0 {
        if k & 1 == 1 {
            (rs, rc) = (rs * bc + rc * bs, rc * bc - rs * bs);
        }
        k >>= 1;
        // No square after the highest bit: it would only lengthen the dependency chain.
        if k == 0 {
            break;
        }
        (bs, bc) = ((bs + bs) * bc, bc * bc - bs * bs);
    }
    (rs, rc)
}

#[cfg(test)]
mod tests {
    use super::{cbrt, fraction, harmonic, sin_cos_turns, split};

    #[test]
    fn f32_sines_are_within_1_2e_7_of_the_exact_ones() {
        let mut worst = 0.0f64;
        let n = 2_000_000;
        for i in 0..=n {
            let p = (i as f64 / n as f64 - 0.5) as f32;
            let (s, c) = sin_cos_turns(p);
            let x = std::f64::consts::TAU * p as f64;
            worst = worst.max((s as f64 - x.sin()).abs()).max((c as f64 - x.cos()).abs());
        }
        assert!(worst <= 1.2e-7, "{worst:e}");
        // The quadrants' signs and the ends of the range.
        assert_eq!(sin_cos_turns(0.25f32), (1.0, sin_cos_turns(0.25f32).1));
        assert!(sin_cos_turns(0.25f32).1.abs() < 1e-7);
        assert_eq!(sin_cos_turns(-0.5f32).1, -1.0);
        assert_eq!(sin_cos_turns(0.0f32), (0.0, 1.0));
        let (s, c) = sin_cos_turns(-0.3f32);
        let x = std::f64::consts::TAU * -0.3f32 as f64;
        assert!((s as f64 - x.sin()).abs() < 1.2e-7 && (c as f64 - x.cos()).abs() < 1.2e-7);
        // f64 is std's, bit for bit.
        assert_eq!(sin_cos_turns(0.123f64), (std::f64::consts::TAU * 0.123).sin_cos());
    }

    #[test]
    fn cube_roots_match_std_within_three_ulp() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            // Signs, magnitudes from 1e-300 to 1e300, subnormals, integers.
            let x = (i as f64 - 1e5) * 1.37e-3 * 10f64.powi((i % 601) - 300);
            let (got, want) = (cbrt(x), x.cbrt());
            if want != 0.0 {
                worst = worst.max(((got - want) / want).abs());
            } else {
                assert_eq!(got, 0.0);
            }
        }
        assert!(worst <= 5.6e-16, "{worst:e}");
        assert_eq!(cbrt(-27.0f64), -3.0);
        assert_eq!(cbrt(8.0f32), 2.0);
        assert_eq!(cbrt(5e-320f64), 5e-320f64.cbrt());
        assert!(cbrt(f64::NAN).is_nan() && cbrt(f64::NEG_INFINITY) == f64::NEG_INFINITY);
    }

    #[test]
    fn fractions_reduce_exactly() {
        for &(p, want) in
            &[(2.25f64, 0.25), (2.75, -0.25), (-2.25, -0.25), (-0.5, -0.5), (3e15, 0.0)]
        {
            assert_eq!(fraction(p), want, "{p}");
        }
        assert_eq!(fraction(1e300f64), 0.0);
        assert_eq!(fraction(1.75f32), -0.25);
        for i in 0..1000 {
            let p = i as f64 * 0.731 - 300.0;
            let f = fraction(p);
            assert!(f.abs() <= 0.5 && (p - f).fract() == 0.0, "{p}");
        }
    }

    /// Significant bits of `v` (its significand without trailing zeros).
    fn bits(v: f64) -> u32 {
        let m = (v.to_bits() & ((1 << 52) - 1)) | (1 << 52);
        53 - m.trailing_zeros()
    }

    #[test]
    fn the_period_splits_into_half_significands() {
        // As many bits as the exactness allows (0.1 has no trailing zeros to spare).
        assert_eq!(bits(split(0.1f64)[0]), 26);
        assert_eq!(bits(split(0.1f32)[0] as f64), 12);
        for v in [0.1f64, 0.05, 0.3, 1.0 / 3.0, 0.0123456789] {
            let [hi, lo] = split(v);
            assert_eq!(hi + lo, v);
            assert!(bits(hi) <= 26, "{v}: hi = {hi}");
            // n hi is exact for n < 2^27: the fused multiply-add sees no rounding error.
            for n in [3.0, 1000.0, 123_456.0, 134_217_727.0f64] {
                assert_eq!(n.mul_add(hi, -(n * hi)), 0.0, "n = {n}");
            }
            let v32 = v as f32;
            let [hi, lo] = split(v32);
            assert_eq!(hi + lo, v32);
            assert!(bits(hi as f64) <= 12, "{v32}: hi = {hi}");
            // n hi is exact in f32 for every n < 2^12.
            for n in 1..4096u32 {
                assert_eq!((n as f32 * hi) as f64, n as f64 * hi as f64, "n = {n}");
            }
        }
    }

    #[test]
    fn harmonics_match_direct_evaluation() {
        for k in 0..40u32 {
            for i in 0..100 {
                let theta = i as f64 * 0.0731 - 3.0;
                let (s, c) = harmonic(theta.sin_cos(), k);
                let (es, ec) = (k as f64 * theta).sin_cos();
                assert!(
                    (s - es).abs() < 1e-13 && (c - ec).abs() < 1e-13,
                    "k = {k}, theta = {theta}"
                );
            }
        }
    }
}
