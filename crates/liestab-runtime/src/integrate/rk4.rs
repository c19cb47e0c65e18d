//! Classical RK4: one step, and a run over a [`TimeGrid`].

use nalgebra::SVector;

use super::grid::TimeGrid;
use crate::real::Real;

/// The arithmetic of one classical RK4 step of size `h` from `(t, x)`, with `$stage` written
/// out at each of the four stages: an expression in the stage's time `$s` and state
/// `$y: &SVector` of type `Result<SVector, _>`, whose error ends the step through `?` (`$T` is
/// the float type). The one definition of the step, for [`rk4_step`] and for a loop whose
/// stage must be inlined into all four (a closure called four times stays out of line, and
/// passing its result through memory costs a small stage a tenth of its instructions). The
/// two middle stages are evaluated at the same time `t + h / 2`.
macro_rules! rk4_step_with {
    ($T:ty; |$s:ident, $y:ident| $stage:expr; $t:expr, $x:expr, $h:expr) => {{
        let (t, x, h): ($T, _, $T) = ($t, $x, $h);
        let half: $T = nalgebra::convert(0.5);
        let two: $T = nalgebra::convert(2.0);
        let six: $T = nalgebra::convert(6.0);
        let k1 = {
            let ($s, $y) = (t, x);
            $stage?
        };
        let k2 = {
            let ($s, $y) = (t + half * h, &(x + k1 * (half * h)));
            $stage?
        };
        let k3 = {
            let ($s, $y) = (t + half * h, &(x + k2 * (half * h)));
            $stage?
        };
        let k4 = {
            let ($s, $y) = (t + h, &(x + k3 * h));
            $stage?
        };
        x + (k1 + k2 * two + k3 * two + k4) * (h / six)
    }};
}
#[cfg(feature = "std")]
pub(crate) use rk4_step_with;

/// One classical Runge-Kutta step of size `h` from `(t, x)`; the two middle stages are
/// evaluated at the same time `t + h / 2` (a right-hand side may reuse what depends on the
/// time only).
#[inline]
pub fn rk4_step<T: Real, const N: usize, E>(
    f: &mut impl FnMut(T, &SVector<T, N>) -> Result<SVector<T, N>, E>,
    t: T,
    x: &SVector<T, N>,
    h: T,
) -> Result<SVector<T, N>, E> {
    Ok(rk4_step_with!(T; |s, y| f(s, y); t, x, h))
}

/// Integrates from `x0` over the steps of `grid`; the final state.
///
/// # Errors
/// The right-hand side's first error.
pub fn rk4_over<T: Real, const N: usize, E>(
    grid: &TimeGrid<T>,
    x0: SVector<T, N>,
    mut f: impl FnMut(T, &SVector<T, N>) -> Result<SVector<T, N>, E>,
) -> Result<SVector<T, N>, E> {
    let mut x = x0;
    for k in 0..grid.steps() {
        let (tk, hk) = grid.step(k);
        x = rk4_step(&mut f, tk, &x, hk)?;
    }
    Ok(x)
}

/// Integrates with `steps` RK4 steps from `t0` to `t1` ([`TimeGrid::with_steps`]); no step
/// for `steps = 0`.
///
/// # Errors
/// The right-hand side's first error.
pub fn rk4<T: Real, const N: usize, E>(
    f: impl FnMut(T, &SVector<T, N>) -> Result<SVector<T, N>, E>,
    t0: T,
    t1: T,
    x0: SVector<T, N>,
    steps: usize,
) -> Result<SVector<T, N>, E> {
    match TimeGrid::with_steps(t0, t1, steps) {
        Some(grid) => rk4_over(&grid, x0, f),
        None => Ok(x0),
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::SVector;

    use super::rk4;

    type V2 = SVector<f64, 2>;

    fn oscillator(_t: f64, x: &V2) -> Result<V2, ()> {
        Ok(V2::new(x[1], -x[0]))
    }

    #[test]
    fn rk4_has_order_four() {
        let exact = V2::new(1.0f64.cos(), -1.0f64.sin());
        let errs: Vec<f64> = [10, 20, 40, 80]
            .iter()
            .map(|&n| (rk4(oscillator, 0.0, 1.0, V2::new(1.0, 0.0), n).unwrap() - exact).norm())
            .collect();
        for w in errs.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!((order - 4.0).abs() < 0.15, "observed order {order}, errors {errs:?}");
        }
    }
}
