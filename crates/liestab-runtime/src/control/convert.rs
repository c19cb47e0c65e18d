//! Conversions of the working float type to `f64`, for messages and checks.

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
