//! The descent direction, the right-hand side `b` of `F(x) a = b`: `x* - x` (the paper's law)
//! or `-grad P(x, t)` for a potential ([`ControllerBuilder::potential`]), shortened to the
//! descent limit if there is one.

use nalgebra::SVector;

use super::builder::ControllerBuilder;
use super::controller::Controller;
use super::convert::to_f64;
use crate::error::BuildError;
use crate::potential::{Potential, WithPotential};
use crate::real::Real;
use crate::system::ControlAffine;

impl<S: ControlAffine<N, M>, const N: usize, const M: usize> ControllerBuilder<S, N, M> {
    /// Shortens the descent direction (`x* - x`, or `-grad P`) to length `limit` where it is
    /// longer, keeping its direction: with a scalar gain, over one period the averaged state
    /// then moves by at most about `eps gamma limit`, so that the steep gradient near a barrier
    /// does not throw a sampled state far across it.
    pub fn descent_limit(mut self, limit: f64) -> Self {
        self.descent_limit = Some(limit);
        self
    }

    /// Descends the potential `P(x, t)` instead of the distance to the target:
    /// `a(x, t) = -Gamma F(x)^{-1} grad P(x, t)` (Grushkovskaya and Zuyev, Nonlinear Dynamics
    /// 111, 2023). With a scalar gain the state moves over one period by about
    /// `-eps gamma grad P`, so that `P` decreases from sample to sample for `eps` small against
    /// the curvature of `P` (`gamma eps lambda_max(Hess P) < 1` plays the role of the paper's
    /// `gamma eps < 1`); with column gains the step is `-eps F Gamma F^{-1} grad P`, not always
    /// a descent. `P = |x - x*|^2 / 2` gives the paper's law.
    ///
    /// Barrier terms of `P` keep the sampled states out of obstacles as long as no step
    /// crosses them: a term that is not defined beyond the boundary (a logarithm) makes a state
    /// there a [`crate::ControlError::NonFiniteGradient`], while a rational one (`w / (d - r)`)
    /// is finite, and attracting, inside; [`ControllerBuilder::descent_limit`] shortens the
    /// steps. A `P` that depends on `t` makes the robot follow a moving target.
    ///
    /// The target (`target`) still names where the verdicts and `final_error` measure the error
    /// and where the frame must be regular, and a gain shaping still reads `|x - x*|`. A second
    /// call replaces the first potential.
    pub fn potential<P: Potential<N>>(
        self,
        potential: P,
    ) -> ControllerBuilder<WithPotential<S, P>, N, M> {
        ControllerBuilder {
            system: WithPotential::new(self.system, potential),
            gamma: self.gamma,
            gains: self.gains,
            eps: self.eps,
            target: self.target,
            degree2: self.degree2,
            degree3: self.degree3,
            degree4: self.degree4,
            order: self.order,
            unchecked: self.unchecked,
            max_condition: self.max_condition,
            limits: self.limits,
            weights: self.weights,
            shaping: self.shaping,
            descent_limit: self.descent_limit,
        }
    }

    /// A potential must name the system's state variables, and its gradient must be finite at
    /// the target (at `t = 0`).
    fn check_potential<T: Real>(&self, target: &SVector<T, N>) -> Result<(), BuildError> {
        let Some(names) = S::POTENTIAL_STATE_NAMES else { return Ok(()) };
        if names != S::STATE_NAMES {
            return Err(BuildError::PotentialState {
                potential: S::POTENTIAL_STATE_NAMES.as_ref().map_or(&[], |n| n.as_slice()),
                system: S::STATE_NAMES.as_slice(),
            });
        }
        let descent = self.system.descent(T::zero(), target, target);
        match descent.iter().position(|v| !v.is_finite()) {
            Some(index) => {
                Err(BuildError::NonFiniteGradientAtTarget { index, value: to_f64(-descent[index]) })
            }
            None => Ok(()),
        }
    }

    /// The descent settings checked: the potential ([`Self::check_potential`]) and the descent
    /// limit, positive and finite, in `T`.
    pub(super) fn checked_descent<T: Real>(
        &self,
        target: &SVector<T, N>,
    ) -> Result<Option<T>, BuildError> {
        self.check_potential(target)?;
        let Some(v) = self.descent_limit else { return Ok(None) };
        let t: T = nalgebra::convert(v);
        if v > 0.0 && v.is_finite() && t.is_finite() && t > T::zero() {
            Ok(Some(t))
        } else {
            Err(BuildError::InvalidParameter { name: "descent_limit", value: v })
        }
    }
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// The right-hand side `b` of `F(x) a = b`: `x* - x` or `-grad P(x, t)`, shortened to the
    /// descent limit if there is one.
    #[inline(always)]
    pub(crate) fn descent(&self, t: T, x: &SVector<T, N>) -> SVector<T, N> {
        let b = self.system.descent(t, x, &self.target);
        match self.descent_limit {
            Some(limit) => shortened(b, limit),
            None => b,
        }
    }
}

/// `b` scaled to length `limit` where it is longer (NaN stays NaN). The norm is taken of `b`
/// divided by its largest entry, so that a long `b` (near a barrier, in `f32` from `1e19`)
/// is shortened instead of overflowing to a zero direction.
#[inline(never)]
fn shortened<T: Real, const N: usize>(b: SVector<T, N>, limit: T) -> SVector<T, N> {
    let largest = b.amax();
    if !(largest > T::zero() && largest.is_finite()) {
        return b;
    }
    let unit = b / largest;
    let norm = unit.norm() * largest;
    if norm > limit {
        unit * (limit / unit.norm())
    } else {
        b
    }
}
