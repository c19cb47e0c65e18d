//! The steps of [`ControllerBuilder::build_in`]: the parameters validated, the frequencies
//! completed, the law's constants, their conversion to the working type and the frame checked
//! at the target.

use liestab_core::{FrameColumn, MAX_STATES};
use nalgebra::SVector;

use super::builder::ControllerBuilder;
use super::controller::Controller;
use super::convert::to_f64;
use super::limits::{checked_limits, margined_limits};
use super::phase::split;
use super::solve::PivotTest;
use super::weights::term_weights;
use crate::error::BuildError;
use crate::frequency::choose::{complete, complete_unchecked};
use crate::frequency::column::ColumnFrequency;
use crate::frequency::error::FrequencyError;
use crate::frequency::kind::ColumnKind;
use crate::frequency::validate::check_ranges;
use crate::linalg::BlockPlan;
use crate::real::Real;
use crate::system::ControlAffine;

/// Default bound on the condition estimate of `F(x)` (the ratio of the largest to the smallest
/// LU pivot) beyond which the frame counts as singular, for `f64`: `1e10`. A controller in a
/// less precise type `T` uses `min(1e10, 1e-3 / T::epsilon())` (about `8.4e3` for `f32`), so
/// that the solve keeps about three digits. The ratio depends on the units of the states (a
/// unicycle with wheel radius `1e-4` has `1e4`, and the solve loses nothing to such a pure
/// scaling): with badly scaled states in `f32`, rescale them or raise `max_condition`.
pub const DEFAULT_MAX_CONDITION: f64 = 1e10;

/// The default `max_condition` for a controller computing in `T`.
fn default_max_condition<T: Real>() -> f64 {
    DEFAULT_MAX_CONDITION.min(1e-3 / to_f64(T::default_epsilon()))
}

/// The parameters in the working type `T`.
pub(super) struct Converted<T, const N: usize> {
    pub(super) eps: T,
    pub(super) inv_eps: T,
    pub(super) gains: [T; N],
    pub(super) target: SVector<T, N>,
    pub(super) amplitude: [T; N],
}

/// The law's constants of every column: its harmonics and the constant of its amplitude.
pub(super) fn law_constants<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    frequencies: &[ColumnFrequency; N],
    eps: f64,
) -> Result<([[u32; 3]; N], [f64; N]), BuildError> {
    let mut harmonics = [[0u32; 3]; N];
    for (j, f) in frequencies.iter().enumerate() {
        // A derived frequency that does not fit a u32 is refused by the ranges before it
        // is formed, so this only guards the arithmetic.
        harmonics[j] =
            f.harmonics().ok_or(BuildError::DegenerateFrequency { column: S::COLUMN_NAMES[j] })?;
    }
    Ok((harmonics, frequencies.map(|f| f.amplitude_constant(eps))))
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize> ControllerBuilder<S, N, M> {
    /// Validates the parameters and builds the controller computing in `T`, e.g.
    /// `build_in::<f32>()` on a microcontroller. The parameters are checked in `f64` and
    /// converted once; each must survive the conversion (not become zero or infinite).
    ///
    /// # Errors
    /// As [`ControllerBuilder::build`], the frame's condition checked in `T`.
    pub fn build_in<T: Real>(self) -> Result<Controller<S, N, M, T>, BuildError> {
        let (gains, max_condition) = self.validated::<T>()?;
        let frequencies = self.frequencies(&S::FRAME)?;
        let (harmonics, amplitude) = law_constants::<S, N, M>(&frequencies, self.eps)?;
        let limits = checked_limits::<T, M>(self.limits)?;
        let term_weights = term_weights(&S::FRAME, self.weights)?;
        let shaping = self.shaping.checked()?;
        let converted = self.converted::<T>(&gains, &frequencies, &amplitude)?;
        let plan = BlockPlan::new(&S::FRAME_PATTERN);
        self.check_frame_at_target(&plan, &converted.target, max_condition)?;
        let descent_limit = self.checked_descent(&converted.target)?;
        Ok(Controller {
            system: self.system,
            gains: converted.gains,
            eps: converted.eps,
            eps_split: split(converted.eps),
            inv_eps: converted.inv_eps,
            target: converted.target,
            frequencies,
            kappa: harmonics,
            amplitude: converted.amplitude,
            term_weights,
            shaping,
            descent_limit,
            max_condition: nalgebra::convert(max_condition),
            pivot_test: PivotTest::new(nalgebra::convert(max_condition)),
            margined_limits: limits.map_or([T::zero(); M], |l| margined_limits(&l, &harmonics)),
            limits,
            plan,
        })
    }

    /// The checks of the plain parameters and the frame's words, in `f64`: the gains of
    /// every column and the bound on the condition estimate.
    pub(super) fn validated<T: Real>(&self) -> Result<([f64; N], f64), BuildError> {
        if N > MAX_STATES {
            return Err(BuildError::TooManyStates { states: N, max: MAX_STATES });
        }
        if !(self.gamma > 0.0 && self.gamma.is_finite()) {
            return Err(BuildError::InvalidParameter { name: "gamma", value: self.gamma });
        }
        let gains = self.gains.unwrap_or([self.gamma; N]);
        if let Some(&g) = gains.iter().find(|g| !(**g > 0.0 && g.is_finite())) {
            return Err(BuildError::InvalidParameter { name: "column_gains", value: g });
        }
        if !(self.eps > 0.0 && self.eps.is_finite()) {
            return Err(BuildError::InvalidParameter { name: "eps", value: self.eps });
        }
        let max_condition = self.max_condition.unwrap_or_else(default_max_condition::<T>);
        if max_condition.is_nan() || max_condition <= 1.0 {
            return Err(BuildError::InvalidSetting {
                name: "max_condition",
                value: max_condition,
                reason: "it must be greater than 1",
            });
        }
        if let Some(k) = self.target.iter().position(|v| !v.is_finite()) {
            return Err(BuildError::NonFiniteTarget { index: k, value: self.target[k] });
        }
        for (j, c) in S::FRAME.iter().enumerate() {
            if !c.fields_below(M) || ColumnKind::of(c) == ColumnKind::NoLaw {
                return Err(BuildError::InvalidFrame { column: S::COLUMN_NAMES[j] });
            }
        }
        Ok((gains, max_condition))
    }

    /// Every parameter in `T`. Each must survive the conversion (`f32` underflows below
    /// `1e-45` and overflows above `3e38`): a zero or infinite value would make a silently
    /// wrong law.
    pub(super) fn converted<T: Real>(
        &self,
        gains: &[f64; N],
        frequencies: &[ColumnFrequency; N],
        amplitude: &[f64; N],
    ) -> Result<Converted<T, N>, BuildError> {
        let representable = |name: &'static str, value: f64, nonzero: bool| {
            let v: T = nalgebra::convert(value);
            if v.is_finite() && (!nonzero || v != T::zero()) {
                Ok(v)
            } else {
                Err(BuildError::InvalidSetting {
                    name,
                    value,
                    reason: "it is zero or infinite in the controller's float type",
                })
            }
        };
        let eps = representable("eps", self.eps, true)?;
        let inv_eps = representable("1 / eps", 1.0 / self.eps, true)?;
        let gain_name = if self.gains.is_some() { "column_gains" } else { "gamma" };
        let mut out = Converted {
            eps,
            inv_eps,
            gains: [T::zero(); N],
            target: SVector::zeros(),
            amplitude: [T::zero(); N],
        };
        for (gt, &g) in out.gains.iter_mut().zip(gains) {
            *gt = representable(gain_name, g, true)?;
        }
        for (xt, v) in out.target.iter_mut().zip(self.target.iter()) {
            *xt = representable("target", *v, false)?;
        }
        for ((at, &a), f) in out.amplitude.iter_mut().zip(amplitude).zip(frequencies) {
            *at = representable(f.amplitude_name(), a, false)?;
        }
        Ok(out)
    }

    /// `a(x)` must be defined where it acts: the frame at the target, in the working type, is
    /// finite and its condition estimate at most `max_condition`.
    pub(super) fn check_frame_at_target<T: Real>(
        &self,
        plan: &BlockPlan<N>,
        target: &SVector<T, N>,
        max_condition: f64,
    ) -> Result<(), BuildError> {
        let frame = self.system.frame(target);
        let at_origin = self.target.iter().all(|v| *v == 0.0);
        // A NaN or infinite parameter makes the frame non-finite, not singular: say so.
        if let Some(k) = frame.iter().position(|v| !v.is_finite()) {
            return Err(BuildError::NonFiniteFrameAtTarget {
                at_origin,
                column: S::COLUMN_NAMES[k / N],
                state: S::STATE_NAMES[k % N],
                value: to_f64(frame[k]),
                params: S::PARAM_NAMES,
            });
        }
        let solved = plan.solve_general(&frame, &SVector::repeat(T::one()));
        let condition = solved.map_or(f64::INFINITY, |(_, condition)| to_f64(condition));
        // A zero pivot is singular whatever the bound (even an infinite one).
        if solved.is_none() || condition.is_nan() || condition > max_condition {
            return Err(BuildError::SingularAtTarget {
                at_origin,
                condition: if condition.is_nan() { f64::INFINITY } else { condition },
                max_condition,
                suggestion: S::ORIGIN_SUGGESTION.filter(|_| at_origin),
            });
        }
        Ok(())
    }

    /// The frequencies of every column: the given ones, counted and of the right kind, checked
    /// and completed with automatic ones (or, unchecked, only kept away from degenerate values).
    pub(super) fn frequencies(
        &self,
        frame: &[FrameColumn; N],
    ) -> Result<[ColumnFrequency; N], BuildError> {
        self.check_counts(frame)?;
        let given = self.given(frame)?;
        let names = const { &S::COLUMN_NAMES };
        if !self.unchecked {
            return Ok(complete(frame, &given, names, self.order)?);
        }
        // Unchecked: the given values as they are (the paper's own break the rules), the rest
        // chosen around them. The amplitude still needs positive, distinct harmonics, and the
        // integrator a bounded kappa.
        let out = complete_unchecked(frame, &given, names, self.order);
        if let Some((_, column)) = out.iter().zip(S::COLUMN_NAMES).find(|(f, _)| f.is_degenerate())
        {
            return Err(BuildError::DegenerateFrequency { column });
        }
        check_ranges(&out, names)?;
        Ok(out)
    }

    /// As many given frequencies of each degree as the frame has brackets of it.
    fn check_counts(&self, frame: &[FrameColumn; N]) -> Result<(), FrequencyError> {
        let count = |degree| frame.iter().filter(|c| c.degree() == degree).count();
        let given = [
            ("degree-2 brackets", 2, self.degree2.as_ref().map(|p| p.given)),
            ("degree-3 brackets", 3, self.degree3.as_ref().map(|p| p.given)),
            ("degree-4 brackets", 4, self.degree4.as_ref().map(|p| p.given)),
        ];
        for (what, degree, given) in given {
            let expected = count(degree);
            match given {
                Some(given) if given != expected => {
                    return Err(FrequencyError::WrongCount { what, expected, given })
                }
                _ => {}
            }
        }
        Ok(())
    }

    /// The given frequencies by column (`None` where the column's are automatic), each of the
    /// kind its word takes.
    fn given(&self, frame: &[FrameColumn; N]) -> Result<[Option<ColumnFrequency>; N], BuildError> {
        let mut given = [None; N];
        let (mut degree2, mut degree3, mut degree4) = (
            self.degree2.iter().flat_map(|p| p.values.iter()),
            self.degree3.iter().flat_map(|p| p.values.iter()),
            self.degree4.iter().flat_map(|p| p.values.iter()),
        );
        for (j, column) in frame.iter().enumerate() {
            given[j] = match column.degree() {
                2 => degree2.next().map(|&k| ColumnFrequency::Degree2(k)),
                3 => degree3.next().map(|&(a, b)| ColumnFrequency::Degree3(a, b)),
                4 => degree4.next().copied(),
                _ => None,
            };
            let kind = ColumnKind::of(column);
            if let Some(g) = given[j].filter(|g| !g.fits(kind)) {
                return Err(FrequencyError::WrongKind {
                    column: S::COLUMN_NAMES[j],
                    expected: kind.name(),
                    given: g,
                }
                .into());
            }
        }
        Ok(given)
    }
}
