//! The 2-norm of an error, without overflow at large scales.

use nalgebra::SVector;

/// `|v|`, the 2-norm: nalgebra's (the same bits) where it neither overflows nor underflows,
/// else scaled by the largest entry, so that an error of `1e200` is `1e200` and not `inf`.
pub(crate) fn norm<const N: usize>(v: &SVector<f64, N>) -> f64 {
    let plain = v.norm();
    if plain.is_nan() || (plain.is_finite() && plain > 1e-150) {
        return plain;
    }
    let scale = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if scale == 0.0 || !scale.is_finite() {
        return scale;
    }
    scale * v.iter().map(|x| (x / scale) * (x / scale)).sum::<f64>().sqrt()
}

#[cfg(test)]
mod tests {
    use nalgebra::SVector;

    use super::norm;

    #[test]
    fn norms_neither_overflow_nor_underflow() {
        let v = SVector::from([3e200, -4e200]);
        assert!((norm(&v) / 5e200 - 1.0).abs() < 1e-15);
        let w = SVector::from([3e-200, 4e-200]);
        assert!((norm(&w) / 5e-200 - 1.0).abs() < 1e-15);
        let u = SVector::from([0.3, -1.2, 2.0]);
        assert_eq!(norm(&u), u.norm());
        assert_eq!(norm(&SVector::<f64, 2>::zeros()), 0.0);
        assert!(norm(&SVector::from([f64::INFINITY, 1.0])).is_infinite());
        assert!(norm(&SVector::from([f64::NAN, 1.0])).is_nan());
    }
}
