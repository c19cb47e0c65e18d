//! The fixed-step time grid: how many steps of which size cover `[t0, t_end]`.

use crate::real::Real;

/// The most fixed steps a run may take (a simulation, [`crate::Controller::rk4_final_state`]);
/// more is refused as an error.
pub const MAX_STEPS: f64 = 1e11;

/// A fixed-step grid over `[t0, t_end]`: step `k` starts at `t_k = t0 + k h` and is `h` long,
/// except the last, which ends exactly at `t_end`.
///
/// The one grid of every fixed-step loop in liestab: the simulation's RK4
/// ([`crate::Integrator::Rk4`], [`TimeGrid::with_step`] over the run), the lean loop
/// [`crate::Controller::rk4_final_state`] ([`TimeGrid::with_steps`] over the run) and a
/// firmware's task loop ([`TimeGrid::with_steps`] over one period).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimeGrid<T> {
    t0: T,
    t_end: T,
    h: T,
    steps: usize,
}

impl<T: Real> TimeGrid<T> {
    /// `steps` equal steps over `[t0, t_end]`, `h = (t_end - t0) / steps`; `None` for no step.
    pub fn with_steps(t0: T, t_end: T, steps: usize) -> Option<Self> {
        (steps > 0).then(|| {
            let h = (t_end - t0) / nalgebra::convert::<f64, T>(steps as f64);
            TimeGrid { t0, t_end, h, steps }
        })
    }

    /// Steps of size `h` over `[t0, t_end]`, as many as cover it (at least one), the last one
    /// shortened to end at `t_end`; a remainder below `1e-12` of a step adds no step.
    pub fn with_step(t0: T, t_end: T, h: T) -> Self {
        let ratio = (t_end - t0) / h * nalgebra::convert::<f64, T>(1.0 - 1e-12);
        let ratio: f64 = ratio.ceil().to_subset().unwrap_or(f64::NAN);
        // `as` saturates (and maps NaN to 0); callers bound the count beforehand.
        let steps = ratio.max(1.0) as usize;
        TimeGrid { t0, t_end, h, steps }
    }

    /// The number of steps.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// The step size `h` (all steps but the last).
    pub fn step_size(&self) -> T {
        self.h
    }

    /// The start `t_k = t0 + k h` and the length of step `k` (`h`, or `t_end - t_k` for the
    /// last step).
    #[inline]
    pub fn step(&self, k: usize) -> (T, T) {
        let tk = self.t0 + nalgebra::convert::<f64, T>(k as f64) * self.h;
        let hk = if k + 1 == self.steps { self.t_end - tk } else { self.h };
        (tk, hk)
    }

    /// The end of the grid.
    pub fn end(&self) -> T {
        self.t_end
    }
}

#[cfg(test)]
mod tests {
    use super::TimeGrid;

    #[test]
    fn grids_end_exactly_at_t_end() {
        let g = TimeGrid::with_steps(0.0, 2.0, 640).unwrap();
        assert_eq!((g.steps(), g.step_size()), (640, 2.0 / 640.0));
        let (t, h) = g.step(639);
        assert_eq!(t + h, 2.0);
        assert_eq!(g.step(3), (3.0 * (2.0 / 640.0), 2.0 / 640.0));
        assert!(TimeGrid::<f64>::with_steps(0.0, 1.0, 0).is_none());
        // 10 / (0.1 / 16) is 1600 up to rounding: no sliver of a 1601st step.
        let g = TimeGrid::with_step(0.0, 10.0, 0.1 / 16.0);
        assert_eq!(g.steps(), 1600);
        let (t, h) = g.step(1599);
        assert_eq!(t + h, 10.0);
        // A remainder is a shortened last step.
        let g = TimeGrid::<f64>::with_step(0.0, 1.05, 0.1);
        assert_eq!(g.steps(), 11);
        assert!((g.step(10).1 - 0.05).abs() < 1e-12);
        assert_eq!(TimeGrid::with_step(0.0, 1e-9, 0.1).steps(), 1);
    }
}
