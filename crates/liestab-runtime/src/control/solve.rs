//! What the emitted straight-line solve's result means: the semantics of the general block LU
//! (a zero or non-finite pivot or solution is singular), so both paths agree.

use nalgebra::SVector;

use crate::real::Real;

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
