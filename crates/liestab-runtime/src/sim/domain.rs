//! The domain of admissible states of a run.

use nalgebra::SVector;

/// A domain `D` of admissible states; any `Fn(&SVector<f64, N>) -> bool` is one.
pub trait Domain<const N: usize> {
    /// True if `x` lies in the domain.
    fn contains(&self, x: &SVector<f64, N>) -> bool;
}

impl<const N: usize, F: Fn(&SVector<f64, N>) -> bool> Domain<N> for F {
    #[inline]
    fn contains(&self, x: &SVector<f64, N>) -> bool {
        self(x)
    }
}

/// The whole space (the default domain).
#[derive(Clone, Copy, Debug, Default)]
pub struct Everywhere;

impl<const N: usize> Domain<N> for Everywhere {
    #[inline]
    fn contains(&self, _x: &SVector<f64, N>) -> bool {
        true
    }
}
