//! The controller: its parameters, their accessors, and the coefficients
//! `a(x) = -Gamma F(x)^{-1} b(x, t)` with `b = x* - x` or `-grad P` (see `descent.rs`) and the
//! singular-frame check.

use nalgebra::{SMatrix, SVector};

use super::shaping::Shaping;
use super::solve::{solved_with_condition, PivotTest};
use crate::error::ControlError;
use crate::frequency::column::ColumnFrequency;
use crate::frequency::list::named_frequencies;
use crate::linalg::BlockPlan;
use crate::real::Real;
use crate::system::ControlAffine;

/// `gamma_j * eps` above which a bracket column's gain overshoots: a bracket column acts only
/// through the average over one period, like a sampled loop (see [`crate::ControllerBuilder::column_gains`]).
pub const BRACKET_GAIN_LIMIT: f64 = 2.0;

/// The controller for one system: gains, target, frequencies and the frame's description.
///
/// `T` is the float type the control law computes in (`f64` by default; `f32` on a
/// microcontroller). The parameters are given and checked in `f64` by [`crate::ControllerBuilder`]
/// and converted once: [`crate::ControllerBuilder::build`] builds one in `f64`,
/// [`crate::ControllerBuilder::build_in`] in another type.
#[derive(Clone, Debug)]
pub struct Controller<S, const N: usize, const M: usize, T = f64> {
    pub(super) system: S,
    /// The gain per column (all equal to `gamma` unless set with `column_gains`).
    pub(super) gains: [T; N],
    pub(super) eps: T,
    /// `eps = eps_hi + eps_lo` with `eps_hi` on half the mantissa, so that `n eps_hi` is
    /// exact for `n` below `2^12` (`f32`) or `2^26` (`f64`) periods.
    pub(super) eps_split: [T; 2],
    /// `1 / eps`, so that the phase needs no division.
    pub(super) inv_eps: T,
    pub(super) target: SVector<T, N>,
    pub(super) frequencies: [ColumnFrequency; N],
    /// Harmonic numbers per column (the angular frequencies are `2 pi kappa / eps`): `[kappa]`,
    /// `[kappa1, kappa2]`, `[kappa, 3 kappa]` or `[kappa1, kappa2, 2 kappa1 - kappa2]`.
    pub(super) kappa: [[u32; 3]; N],
    /// The constant of the amplitude per column: `pi kappa / eps`, `2 pi^2 kappa3 kappa4 /
    /// eps^2`, `(kappa w)^3` or `8 kappa1 kappa2 kappa' w^3` with `w = 2 pi / eps`.
    pub(super) amplitude: [T; N],
    /// The factor of each term of each column (see [`crate::ControllerBuilder::amplitude_weights`]).
    pub(super) term_weights: [[T; 3]; N],
    pub(super) max_condition: T,
    /// The constants of the pivots' cheap test, from `max_condition`.
    pub(super) pivot_test: PivotTest<T>,
    /// The factor `h(x)` of the gains.
    pub(super) shaping: Shaping<T>,
    /// The longest descent direction (see [`crate::ControllerBuilder::descent_limit`]).
    pub(super) descent_limit: Option<T>,
    /// The largest `|u_i|` the law may command (see [`crate::ControllerBuilder::input_limits`]).
    pub(super) limits: Option<[T; M]>,
    /// The limits lowered by the law's roundings (`limits::margined_limits`; unused without).
    pub(super) margined_limits: [T; M],
    /// How `F(x) a = b` splits into blocks.
    pub(super) plan: BlockPlan<N>,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// The system.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The largest gain `max_j gamma_j` (`gamma` itself for a scalar gain).
    pub fn max_gain(&self) -> T {
        self.gains.iter().copied().fold(T::zero(), T::max)
    }

    /// The gain of each column, in frame order.
    pub fn column_gains(&self) -> &[T; N] {
        &self.gains
    }

    /// The bracket columns whose `gamma_j * eps` exceeds [`BRACKET_GAIN_LIMIT`]: column index
    /// and `gamma_j * eps`.
    pub fn overshooting_bracket_columns(&self) -> impl Iterator<Item = (usize, T)> + '_ {
        let limit: T = nalgebra::convert(BRACKET_GAIN_LIMIT);
        S::FRAME.iter().enumerate().filter_map(move |(j, c)| {
            let ge = self.gains[j] * self.eps;
            (!c.is_field() && ge > limit).then_some((j, ge))
        })
    }

    /// The period `eps`.
    pub fn eps(&self) -> T {
        self.eps
    }

    /// The target `x*`.
    pub fn target(&self) -> &SVector<T, N> {
        &self.target
    }

    /// The frequencies in use, per column.
    pub fn frequencies(&self) -> &[ColumnFrequency; N] {
        &self.frequencies
    }

    /// Every frequency of the inputs as `(column, name, kappa)`: `kappa` of a degree-2
    /// bracket column; `kappa1`, `kappa2`, `kappa3 = kappa1 + kappa2` and `kappa4 = kappa2 -
    /// kappa1` of a degree-3 one (`kappa4` as its absolute value, for unchecked choices);
    /// `kappa` and `kappa' = 3 kappa`, or `kappa1`, `kappa2` and `kappa' = 2 kappa1 - kappa2`,
    /// of a degree-4 one.
    pub fn frequency_list(&self) -> impl Iterator<Item = (&'static str, &'static str, u32)> {
        // Values are at most 2 MAX_KAPPA (checked when built), so they fit a u32.
        named_frequencies(&self.frequencies)
            .map(|(j, name, v)| (S::COLUMN_NAMES[j], name, v.unsigned_abs() as u32))
    }

    /// The largest `kappa` in use (1 when the frame has no brackets).
    pub fn max_kappa(&self) -> u32 {
        self.frequencies.iter().map(ColumnFrequency::largest).fold(1, u32::max)
    }

    /// True when sampled feedback runs outside the theorem's `eps < 1/gamma` (with column gains:
    /// the largest `gamma_j`, which a gain shaping keeps at the target).
    pub fn violates_sampling_condition(&self) -> bool {
        self.max_gain() * self.eps >= T::one()
    }

    /// `a(x) = Gamma F(x)^{-1} b` (`b = x* - x`, or `-grad P`) by an LU solve of the given frame (block by block
    /// along its structural zeros, partial pivoting within each block).
    pub fn coefficients_with_frame(
        &self,
        t: T,
        x: &SVector<T, N>,
        frame: &SMatrix<T, N, N>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        self.check_state(t, x)?;
        let rhs = self.descent(t, x);
        self.scale_solution(t, x, self.plan.solve(frame, &rhs))
    }

    /// `a(x)`, evaluating the frame: through the macro's straight-line solve when it
    /// specialised the frame (`S::FUSED`), else through the general block LU.
    pub fn coefficients(&self, t: T, x: &SVector<T, N>) -> Result<SVector<T, N>, ControlError<N>> {
        if S::FUSED {
            self.check_state(t, x)?;
            let b = self.descent(t, x);
            // `FUSED` promises `Some`; an implementation that breaks it reads as singular, and
            // the general path is not compiled in beside the emitted one.
            return self.scale_pivoted(t, x, self.system.solve_frame(x, &b));
        }
        // coefficients_with_frame refuses a non-finite x.
        self.coefficients_with_frame(t, x, &self.system.frame(x))
    }

    /// `a(x)` through the general block LU, whatever the frame (the reference that the
    /// emitted solve and the unrolled LU of small blocks are tested against; for tests, not
    /// part of the API).
    #[doc(hidden)]
    pub fn coefficients_general(
        &self,
        t: T,
        x: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        self.check_state(t, x)?;
        let rhs = self.descent(t, x);
        self.scale_solution(t, x, self.plan.solve_general(&self.system.frame(x), &rhs))
    }

    /// The condition estimate of `F(x)` that the singular-frame check compares with
    /// `max_condition` (the ratio of the largest to the smallest LU pivot over the diagonal
    /// blocks; infinite for a zero or non-finite pivot), from the general block LU and from
    /// the macro's emitted solve (`None` when the frame is not specialised). Both see the same
    /// pivots, so they agree to rounding.
    pub fn condition_estimates(&self, x: &SVector<T, N>) -> (T, Option<T>) {
        let inf = T::one() / T::zero();
        let b = SVector::repeat(T::one());
        let general = self.plan.solve_general(&self.system.frame(x), &b).map_or(inf, |(_, c)| c);
        let fused = self
            .system
            .solve_frame(x, &b)
            .map(|(a, hi, lo)| solved_with_condition(a, hi, lo).map_or(inf, |(_, c)| c));
        (general, fused)
    }

    /// The inputs `u(t, x)` of continuous feedback.
    ///
    /// # Errors
    /// As [`Controller::coefficients`], and [`ControlError::Overflow`] when an input is not
    /// finite.
    pub fn inputs(&self, t: T, x: &SVector<T, N>) -> Result<SVector<T, M>, ControlError<N>> {
        let a = self.coefficients(t, x)?;
        self.finite_output(t, x, self.inputs_from_coefficients(t, &a))
    }
}
