//! Potentials (costs) `P(x, t)` and the gradient-flow law of Grushkovskaya and Zuyev
//! (Nonlinear Dynamics 111, 2023): `a(x, t) = -Gamma F(x)^{-1} grad P(x, t)`, so that over one
//! period the state moves by about `-eps Gamma grad P` and the closed loop follows the
//! gradient flow of `P`. With `P = |x - x*|^2 / 2` it is the paper's law.

use nalgebra::{SMatrix, SVector};

use crate::real::Real;
use crate::system::{ColumnLaw, ControlAffine, FrameColumn};

/// A cost `P(x, t)` on the state whose gradient the controller descends.
///
/// Implemented by `#[liestab::potential]`, which differentiates `value` exactly at compile
/// time; a hand-written implementation must return the gradient of its own `value`.
pub trait Potential<const N: usize> {
    /// State variable names, in order (checked against the system's when the controller is
    /// built).
    const STATE_NAMES: [&'static str; N];
    /// `P` as a formula.
    const VALUE_FORMULA: &'static str;
    /// `dP / dx_k` as formulas.
    const GRADIENT_FORMULAS: [&'static str; N];

    /// `P(x, t)`.
    fn value<T: Real>(&self, t: T, x: &SVector<T, N>) -> T;

    /// `grad P(x, t)`, the derivatives by the state variables; NaN wherever `P` is not
    /// finite (the controller refuses such states with
    /// [`crate::ControlError::NonFiniteGradient`]).
    fn gradient<T: Real>(&self, t: T, x: &SVector<T, N>) -> SVector<T, N>;
}

/// A system paired with the potential its controller descends
/// ([`crate::ControllerBuilder::potential`]): the system's fields and frame, and
/// `-grad P(x, t)` in place of `x* - x`.
#[derive(Clone, Copy, Debug)]
pub struct WithPotential<S, P> {
    system: S,
    potential: P,
}

impl<S, P> WithPotential<S, P> {
    /// Pairs `system` with `potential`.
    pub fn new(system: S, potential: P) -> Self {
        WithPotential { system, potential }
    }

    /// The system.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The potential.
    pub fn potential(&self) -> &P {
        &self.potential
    }
}

impl<S: ControlAffine<N, M>, P: Potential<N>, const N: usize, const M: usize> ControlAffine<N, M>
    for WithPotential<S, P>
{
    const STATE_NAMES: [&'static str; N] = S::STATE_NAMES;
    const PARAM_NAMES: &'static [&'static str] = S::PARAM_NAMES;
    const FIELD_NAMES: [&'static str; M] = S::FIELD_NAMES;
    const FRAME: [FrameColumn; N] = S::FRAME;
    const COLUMN_NAMES: [&'static str; N] = S::COLUMN_NAMES;
    const FIELD_FORMULAS: [[&'static str; N]; M] = S::FIELD_FORMULAS;
    const FRAME_FORMULAS: [[&'static str; N]; N] = S::FRAME_FORMULAS;
    const FRAME_PATTERN: [[bool; N]; N] = S::FRAME_PATTERN;
    const ORIGIN_SUGGESTION: Option<&'static str> = S::ORIGIN_SUGGESTION;
    const FUSED: bool = S::FUSED;
    const BLOCK_DETERMINANTS: &'static [&'static str] = S::BLOCK_DETERMINANTS;
    const POTENTIAL_STATE_NAMES: Option<[&'static str; N]> = Some(P::STATE_NAMES);

    #[inline(always)]
    fn fields<T: Real>(&self, x: &SVector<T, N>) -> SMatrix<T, N, M> {
        self.system.fields(x)
    }

    #[inline(always)]
    fn fields_times<T: Real>(&self, x: &SVector<T, N>, u: &SVector<T, M>) -> SVector<T, N> {
        self.system.fields_times(x, u)
    }

    #[inline(always)]
    fn frame<T: Real>(&self, x: &SVector<T, N>) -> SMatrix<T, N, N> {
        self.system.frame(x)
    }

    #[inline(always)]
    fn fields_and_frame<T: Real>(&self, x: &SVector<T, N>) -> (SMatrix<T, N, M>, SMatrix<T, N, N>) {
        self.system.fields_and_frame(x)
    }

    #[inline(always)]
    fn solve_frame<T: Real>(
        &self,
        x: &SVector<T, N>,
        b: &SVector<T, N>,
    ) -> Option<(SVector<T, N>, T, T)> {
        self.system.solve_frame(x, b)
    }

    #[inline(always)]
    fn fused_rhs<T: Real, L: ColumnLaw<T, N>>(
        &self,
        x: &SVector<T, N>,
        b: &SVector<T, N>,
        law: &L,
    ) -> Option<Result<SVector<T, N>, L::Error>> {
        self.system.fused_rhs(x, b, law)
    }

    /// `-grad P(x, t)`, whatever the target.
    #[inline(always)]
    fn descent<T: Real>(&self, t: T, x: &SVector<T, N>, _target: &SVector<T, N>) -> SVector<T, N> {
        -self.potential.gradient(t, x)
    }

    #[cfg(feature = "std")]
    fn describe(&self) -> String {
        let mut s = self.system.describe();
        s.push_str(&format!("potential P = {}\n", P::VALUE_FORMULA));
        s
    }
}
