//! Phase arithmetic of the oscillators: exact period reduction, the period split in two
//! halves, and the harmonics by binary powers.

use crate::real::Real;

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
    use super::{fraction, harmonic, split};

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
