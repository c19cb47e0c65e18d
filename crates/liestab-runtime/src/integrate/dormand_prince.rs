//! Dormand-Prince 5(4) with error control and dense output, in `f64`.

use nalgebra::SVector;

// Dormand-Prince 5(4) coefficients (Hairer, Norsett, Wanner, Solving ODE I, table 5.2).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's DOPRI5, `contd5`).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Below this error estimate a step grows by the largest factor, 5: `0.9 err^(-1/5)` is at
/// least 5.04 there (5 at `err = 1.89e-4`), so the clamp gives 5 exactly and `powf` (on the
/// path from one step to the next) is not needed.
const SMALL_ERROR: f64 = 1.8e-4;

/// Settings of the adaptive integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step.
    pub max_step: f64,
}

/// An accepted Dormand-Prince step with its dense output.
#[derive(Clone, Copy, Debug)]
pub struct DenseStep<const N: usize> {
    /// Start of the step.
    pub t0: f64,
    /// Its length.
    pub h: f64,
    r: [SVector<f64, N>; 5],
}

impl<const N: usize> DenseStep<N> {
    /// The continuous extension at `t` in `[t0, t0 + h]` (fourth order).
    pub fn at(&self, t: f64) -> SVector<f64, N> {
        let s = (t - self.t0) / self.h;
        let s1 = 1.0 - s;
        let [r1, r2, r3, r4, r5] = &self.r;
        r1 + (r2 + (r3 + (r4 + r5 * s1) * s) * s1) * s
    }
}

/// The state of an adaptive Dormand-Prince integration: the step size to try next and the
/// first stage of the next step (first same as last).
#[derive(Clone, Copy, Debug)]
pub struct DormandPrince<const N: usize> {
    tol: Tolerances,
    h: f64,
    k1: Option<SVector<f64, N>>,
    /// Accepted steps so far.
    pub accepted: usize,
    /// Rejected steps so far.
    pub rejected: usize,
}

/// Outcome of [`DormandPrince::step`].
pub enum Step<const N: usize, E> {
    /// An accepted step: new time, new state, dense output.
    Accepted(f64, SVector<f64, N>, DenseStep<N>),
    /// The right-hand side failed.
    Failed(E),
    /// The step size underflowed.
    Underflow(f64),
}

/// Outcome of the crate's [`DormandPrince::step_with`]: a [`Step`] with `D`, what the caller
/// made of the stages, in place of the dense output.
pub(crate) enum StepWith<const N: usize, E, D> {
    /// An accepted step: new time, new state, what the caller made of the stages.
    Accepted(f64, SVector<f64, N>, D),
    /// The right-hand side failed.
    Failed(E),
    /// The step size underflowed.
    Underflow(f64),
}

/// An accepted step's start, end and the stages its dense output needs (`k2` is not).
pub(crate) struct Stages<const N: usize> {
    t0: f64,
    h: f64,
    x: SVector<f64, N>,
    x1: SVector<f64, N>,
    /// `k1, k3, k4, k5, k6, k7`.
    k: [SVector<f64, N>; 6],
}

impl<const N: usize> Stages<N> {
    /// The coefficients of the continuous extension (Hairer's `contd5`).
    pub(crate) fn dense(&self) -> DenseStep<N> {
        let (h, x) = (self.h, &self.x);
        let [k1, k3, k4, k5, k6, k7] = &self.k;
        let ydiff = self.x1 - x;
        let bspl = k1 * h - ydiff;
        let r = [
            *x,
            ydiff,
            bspl,
            ydiff - k7 * h - bspl,
            (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h,
        ];
        DenseStep { t0: self.t0, h, r }
    }
}

impl<const N: usize> DormandPrince<N> {
    /// A new integration with an initial step guess.
    pub fn new(tol: Tolerances, h0: f64) -> Self {
        DormandPrince { tol, h: h0.min(tol.max_step), k1: None, accepted: 0, rejected: 0 }
    }

    /// Forgets the stored first stage (after the right-hand side has jumped, as at a sample).
    pub fn reset_stage(&mut self) {
        self.k1 = None;
    }

    /// Takes one accepted step from `(t, x)` that does not pass `t_stop`.
    pub fn step<E>(
        &mut self,
        f: &mut impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
        t: f64,
        x: &SVector<f64, N>,
        t_stop: f64,
    ) -> Step<N, E> {
        match self.step_with(f, t, x, t_stop, |_, stages| stages.dense()) {
            StepWith::Accepted(t1, x1, dense) => Step::Accepted(t1, x1, dense),
            StepWith::Failed(e) => Step::Failed(e),
            StepWith::Underflow(h) => Step::Underflow(h),
        }
    }

    /// [`DormandPrince::step`] with what `dense` makes of the new time and the stages in place
    /// of the dense output: the simulation builds it only for a step that a recording time
    /// falls inside (building and moving it out for every step shows in the run's time).
    pub(crate) fn step_with<E, D>(
        &mut self,
        f: &mut impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
        t: f64,
        x: &SVector<f64, N>,
        t_stop: f64,
        dense: impl FnOnce(f64, &Stages<N>) -> D,
    ) -> StepWith<N, E, D> {
        let k1 = match self.k1 {
            Some(k) => k,
            None => match f(t, x) {
                Ok(k) => k,
                Err(e) => return StepWith::Failed(e),
            },
        };
        loop {
            let mut h = self.h.min(self.tol.max_step);
            let last = t + h >= t_stop - 1e-12 * t_stop.abs().max(1.0);
            if last {
                h = t_stop - t;
            }
            if h <= 1e-14 * t.abs().max(1.0) {
                return StepWith::Underflow(h);
            }
            let (k3, k4, k5, k6, k7, x1) = match stages(f, t, x, &k1, h) {
                Ok(s) => s,
                Err(e) => return StepWith::Failed(e),
            };
            let err_vec = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;
            let err = self.error_norm(&err_vec, x, &x1);
            if err.is_finite() && err <= 1.0 {
                let fac = if err <= SMALL_ERROR {
                    5.0
                } else {
                    (0.9 * err.max(1e-10).powf(-0.2)).clamp(0.2, 5.0)
                };
                if !last {
                    self.h = h * fac;
                } else {
                    // Keep the proposal that the tolerance allows, not the shortened last step.
                    self.h = self.h.max(h * fac).min(self.tol.max_step);
                }
                self.k1 = Some(k7);
                self.accepted += 1;
                let t1 = if last { t_stop } else { t + h };
                let stages = Stages { t0: t, h, x: *x, x1, k: [k1, k3, k4, k5, k6, k7] };
                let dense = dense(t1, &stages);
                return StepWith::Accepted(t1, x1, dense);
            }
            self.rejected += 1;
            let fac = if err.is_finite() { (0.9 * err.powf(-0.2)).clamp(0.2, 1.0) } else { 0.2 };
            self.h = h * fac;
        }
    }

    /// The root mean square of the error estimate, each entry scaled by its tolerance.
    #[inline(always)]
    fn error_norm(&self, err: &SVector<f64, N>, x: &SVector<f64, N>, x1: &SVector<f64, N>) -> f64 {
        let mut sum = 0.0;
        for i in 0..N {
            // `f64::max` without its NaN case: `x` is an accepted (finite) state, so the two
            // agree for every `x1` (a NaN there makes the error NaN either way), and this is one
            // `maxpd` instead of six instructions for each pair of entries.
            let (a, b) = (x[i].abs(), x1[i].abs());
            let sc = self.tol.atol + self.tol.rtol * if b > a { b } else { a };
            sum += (err[i] / sc).powi(2);
        }
        (sum / N.max(1) as f64).sqrt()
    }
}

/// The stages `k3` to `k7` of a step of length `h` from `(t, x)` and the new state (`k2` only
/// enters them).
type Stages6<const N: usize> = (
    SVector<f64, N>,
    SVector<f64, N>,
    SVector<f64, N>,
    SVector<f64, N>,
    SVector<f64, N>,
    SVector<f64, N>,
);

/// The stages of one try of a step: `k3` to `k7` and the new state.
#[inline(always)]
fn stages<const N: usize, E>(
    f: &mut impl FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
    t: f64,
    x: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    h: f64,
) -> Result<Stages6<N>, E> {
    let k2 = f(t + C2 * h, &(x + k1 * (h * A21)))?;
    let k3 = f(t + C3 * h, &(x + (k1 * A31 + k2 * A32) * h))?;
    let k4 = f(t + C4 * h, &(x + (k1 * A41 + k2 * A42 + k3 * A43) * h))?;
    let k5 = f(t + C5 * h, &(x + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h))?;
    let k6 = f(t + h, &(x + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h))?;
    let x1 = x + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
    let k7 = f(t + h, &x1)?;
    Ok((k3, k4, k5, k6, k7, x1))
}

#[cfg(test)]
mod tests {
    use super::*;

    type V2 = SVector<f64, 2>;

    fn oscillator(_t: f64, x: &V2) -> Result<V2, ()> {
        Ok(V2::new(x[1], -x[0]))
    }

    #[test]
    fn dormand_prince_meets_tolerance_and_dense_output_is_accurate() {
        let tol = Tolerances { rtol: 1e-9, atol: 1e-12, max_step: 0.5 };
        let mut dp = DormandPrince::new(tol, 0.01);
        let (mut t, mut x) = (0.0, V2::new(1.0, 0.0));
        let mut worst_dense = 0.0f64;
        while t < 10.0 {
            match dp.step(&mut oscillator, t, &x, 10.0) {
                Step::Accepted(t1, x1, dense) => {
                    let tm = 0.5 * (t + t1);
                    let exact = V2::new(tm.cos(), -tm.sin());
                    worst_dense = worst_dense.max((dense.at(tm) - exact).norm());
                    t = t1;
                    x = x1;
                }
                _ => panic!("step failed"),
            }
        }
        assert_eq!(t, 10.0);
        let exact = V2::new(10.0f64.cos(), -10.0f64.sin());
        assert!((x - exact).norm() < 1e-7, "{}", (x - exact).norm());
        assert!(worst_dense < 1e-7, "dense output error {worst_dense}");
        assert!(dp.accepted < 400, "{} steps", dp.accepted);
    }
}
