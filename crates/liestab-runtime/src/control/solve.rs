//! What the emitted straight-line solve's result means: the semantics of the general block LU
//! (a zero or non-finite pivot or solution is singular), so both paths agree; and the cheap
//! test of its pivots that the law's checks start with (`checks.rs`).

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
    (regular && a.as_slice().iter().all(|v| v.is_finite())).then(|| (a, hi / lo))
}

/// The pivot half of the cheap test, with its constants computed once from `max_condition`
/// (`Controller::pivot_test`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct PivotTest<T> {
    /// `max_condition (1 - 4 epsilon)`: `hi <= scale lo` gives `hi / lo <= max_condition`
    /// after any rounding of either side.
    scale: T,
    /// `scale 1e-30`: `hi` is raised to it, so that the test also needs `lo >= 1e-30`, well
    /// above underflow in `f32` and `f64` (where `scale lo` would be inexact). Zero for an
    /// infinite `max_condition`, which bounds nothing.
    floor: T,
    /// The largest finite `T`: `scale lo` is lowered to it, so that the test also needs a
    /// finite `hi`.
    cap: T,
}

impl<T: Real> PivotTest<T> {
    pub(crate) fn new(max_condition: T) -> Self {
        let c = |v: f64| -> T { nalgebra::convert(v) };
        let scale = max_condition * (T::one() - c(4.0) * T::default_epsilon());
        let floor = scale * c(1e-30);
        let floor = if floor.is_finite() { floor } else { T::zero() };
        // Every `RealField` that is a float has a largest value; one that has none is
        // unbounded, and `hi` finite means below infinity there.
        let cap = T::max_value().unwrap_or_else(|| T::one() / T::zero());
        Self { scale, floor, cap }
    }

    /// True only where the pivot range `[lo, hi]` passes the exact checks (finite, `lo` above
    /// zero, `hi / lo <= max_condition`): `max(hi, floor) <= min(scale lo, cap)`, one
    /// comparison. A NaN `lo` fails (the minimum keeps it); a NaN `hi`, which the emitted
    /// maximum may drop, comes from a NaN entry and so a NaN solution, refused by the
    /// finiteness test.
    #[inline(always)]
    pub(crate) fn passes(&self, hi: T, lo: T) -> bool {
        let bound = self.scale * lo;
        let bound = if self.cap < bound { self.cap } else { bound };
        let hi = if hi > self.floor { hi } else { self.floor };
        hi <= bound
    }
}

#[cfg(test)]
mod tests {
    use super::PivotTest;

    /// What the exact checks require of the pivot range (`solved_with_condition` and the
    /// comparison of the estimate with `max_condition`).
    fn exact(hi: f64, lo: f64, max_condition: f64) -> bool {
        lo > 0.0 && lo.is_finite() && hi.is_finite() && hi / lo <= max_condition
    }

    #[test]
    fn the_pivot_test_passes_only_where_the_exact_checks_do() {
        let tiny = f64::MIN_POSITIVE;
        let values = [0.0, tiny / 4.0, tiny, 1e-31, 1e-30, 1e-3, 0.5, 1.0, 3.0, 1e10, 1e300];
        let specials = [f64::MAX, f64::INFINITY, f64::NAN];
        for max_condition in [1.5, 3.0, 1e10, 1e300, f64::MAX, f64::INFINITY] {
            let test = PivotTest::new(max_condition);
            for &lo in values.iter().chain(&specials) {
                for &hi in values.iter().chain(&specials) {
                    // The emitted maximum and minimum see the same pivots: lo <= hi, or NaN.
                    if lo > hi || (hi.is_nan() != lo.is_nan()) {
                        continue;
                    }
                    if test.passes(hi, lo) {
                        assert!(exact(hi, lo, max_condition), "{hi} / {lo} at {max_condition}");
                    }
                }
            }
            // The common case passes: a well-conditioned frame.
            assert!(test.passes(1.2, 1.0) && test.passes(1.0, 1.0), "{max_condition}");
        }
    }

    #[test]
    fn the_pivot_test_keeps_a_margin_for_rounding() {
        for max_condition in [3.0_f64, 1e10] {
            let test = PivotTest::new(max_condition);
            for lo in [1e-20, 0.3, 1.0, 7.0, 1e20] {
                // The largest hi that passes still gives an estimate within the bound, and
                // a range just inside the bound passes.
                let hi = max_condition * lo * (1.0 - 8.0 * f64::EPSILON);
                assert!(test.passes(hi, lo), "{hi} / {lo}");
                let mut h = max_condition * lo;
                while !test.passes(h, lo) {
                    h = h.next_down();
                }
                assert!(h / lo <= max_condition, "{h} / {lo} = {}", h / lo);
            }
        }
    }

    #[test]
    fn the_pivot_test_works_in_f32() {
        let test = PivotTest::new(1e6_f32);
        assert!(test.passes(2.0, 1.0));
        assert!(!test.passes(f32::INFINITY, 1.0) && !test.passes(1.0, f32::NAN));
        assert!(!test.passes(1e-38, 1e-38) && !test.passes(2e6, 1.0));
    }
}
