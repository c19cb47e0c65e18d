//! The drift `g(t, x)` of the closed loop.

use nalgebra::SVector;

/// A drift term `g(t, x)`; any `Fn(f64, &SVector<f64, N>) -> SVector<f64, N>` is one.
pub trait Drift<const N: usize> {
    /// The drift at `(t, x)`.
    fn drift(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N>;
}

impl<const N: usize, F: Fn(f64, &SVector<f64, N>) -> SVector<f64, N>> Drift<N> for F {
    #[inline]
    fn drift(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self(t, x)
    }
}

/// No drift (the default).
#[derive(Clone, Copy, Debug, Default)]
pub struct NoDrift;

impl<const N: usize> Drift<N> for NoDrift {
    #[inline]
    fn drift(&self, _t: f64, _x: &SVector<f64, N>) -> SVector<f64, N> {
        SVector::zeros()
    }
}
