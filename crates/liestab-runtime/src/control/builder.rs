//! [`ControllerBuilder`]: the parameters of a controller, checked once when it is built.

use liestab_core::{FrameColumn, MAX_STATES};
use nalgebra::SVector;

use super::constants::column_constants;
use super::controller::Controller;
use super::limits::{checked_limits, margined_limits};
use super::numerics::{split, to_f64};
use super::shaping::GainShaping;
use super::weights::term_weights;
use crate::error::BuildError;
use crate::frequency::choose::{complete, complete_unchecked};
use crate::frequency::column::ColumnFrequency;
use crate::frequency::error::FrequencyError;
use crate::frequency::given::Given;
use crate::frequency::rule::ResonanceRule;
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

/// Builds a [`Controller`], checking every parameter.
#[derive(Clone, Debug)]
pub struct ControllerBuilder<S, const N: usize, const M: usize> {
    pub(crate) system: S,
    pub(crate) gamma: f64,
    pub(crate) gains: Option<[f64; N]>,
    pub(crate) eps: f64,
    pub(crate) target: SVector<f64, N>,
    pub(crate) degree2: Option<Given<u32>>,
    pub(crate) degree3: Option<Given<(u32, u32)>>,
    pub(crate) degree4: Option<Given<ColumnFrequency>>,
    pub(crate) order: ResonanceRule,
    pub(crate) unchecked: bool,
    pub(crate) max_condition: Option<f64>,
    pub(crate) limits: Option<[f64; M]>,
    pub(crate) weights: Option<[f64; M]>,
    pub(crate) shaping: GainShaping,
    pub(crate) descent_limit: Option<f64>,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize> Controller<S, N, M> {
    /// Starts a builder with `gamma = 1`, `eps = 0.1`, target 0 and automatic frequencies.
    pub fn builder(system: S) -> ControllerBuilder<S, N, M> {
        ControllerBuilder {
            system,
            gamma: 1.0,
            gains: None,
            eps: 0.1,
            target: SVector::zeros(),
            degree2: None,
            degree3: None,
            degree4: None,
            order: ResonanceRule::SpoilsDisplacement,
            unchecked: false,
            max_condition: None,
            limits: None,
            weights: None,
            shaping: GainShaping::Constant,
            descent_limit: None,
        }
    }
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize> ControllerBuilder<S, N, M> {
    /// The gain `gamma > 0` of `a(x) = -gamma F(x)^{-1} (x - x*)`, the same for every column
    /// (the paper's law; replaces earlier `column_gains`).
    pub fn gamma(mut self, gamma: f64) -> Self {
        self.gamma = gamma;
        self.gains = None;
        self
    }

    /// A gain per frame column, in frame order: `a(x) = -Gamma F(x)^{-1} (x - x*)` with
    /// `Gamma = diag(gains)` (replaces `gamma`).
    ///
    /// A field column moves the state continuously, but a bracket column acts only through
    /// the average over one period, like a sampled loop, so its `gamma_j * eps` should stay
    /// below about 1 to 2 ([`crate::BRACKET_GAIN_LIMIT`]; a run above it gets a
    /// [`crate::Diagnostic::BracketGainTooLarge`]). The paper's printed car law is the general
    /// law with gains `(15, 15, 15/7, 15/4)`.
    ///
    /// What carries over from Theorem 1: the averaged one-period map becomes
    /// `x -> x - eps F Gamma F^{-1} (x - x*)`. `F Gamma F^{-1}` is similar to `Gamma`, so at a
    /// frozen `F` its eigenvalues `1 - eps gamma_j` lie in `(0, 1)` when every
    /// `eps gamma_j < 1`, and the averaged map contracts locally. The proof's decrease of
    /// `|x - x*|` in one step needs `F Gamma F^{-1}` to have a positive symmetric part, which
    /// is automatic for a scalar gain but not when `F` is far from orthogonal and the gains
    /// differ; that part is only checked numerically (the tests and the car example).
    pub fn column_gains(mut self, gains: [f64; N]) -> Self {
        self.gains = Some(gains);
        self
    }

    /// Input limits `u_max_i > 0` (`f64::INFINITY` for none), in field order: the controller
    /// never commands `|u_i(t)| > u_max_i`, at any instant and any state.
    ///
    /// The peak of each input over a period is bounded by the sum of its terms' amplitudes,
    /// an increasing closed form of the coefficients (see [`Controller::input_peaks`]).
    /// Where the bound exceeds a limit, `a(x)` is scaled by the largest `s` in `(0, 1]` that
    /// keeps every bound within its limit: the one-period displacement keeps its direction
    /// `-(x - x*)` and is only shorter, so far from the target the inputs run at their limits
    /// and near it the law is the unlimited one (the same bits), and the local exponential
    /// stability of Theorem 1 is untouched. Far from the target the rate is lower (only
    /// checked numerically: `tests/input_limits.rs`, `examples/turtlebot.rs`). `build`
    /// refuses a limit that is NaN, not positive, or subnormal in the controller's float type.
    ///
    /// Choosing `eps` under limits: a bracket column's inputs grow as `eps^(1/degree - 1)` for
    /// the same motion per period (`2 sqrt(pi kappa |a| / eps)` for degree 2), so a short
    /// period spends the limits on oscillation and leaves the law a small scale `s`: with the
    /// default `eps = 0.1`, a unicycle with limits `[0.22, 2.84]` does not park from 0.7 m in
    /// 300 s, where `eps = 1` (`examples/turtlebot.rs`) does.
    /// Lengthen `eps` until the limited law moves a useful fraction of `|x - x*|` per period
    /// (keeping `gamma eps < 1` for sampled feedback), or give the limited input's columns
    /// more room with [`ControllerBuilder::amplitude_weights`].
    pub fn input_limits(mut self, limits: [f64; M]) -> Self {
        self.limits = Some(limits);
        self
    }

    /// Shares each bracket column's oscillations among its fields in proportion to the
    /// weights `w_i > 0` (in field order; only their ratios matter): input `i`'s terms of a
    /// column whose word names the fields `l_1 .. l_d` times `w_i / (w_l1 ... w_ld)^(1/d)`.
    /// This is exactly the paper's law for the fields `w_i f_i` and inputs `u_i / w_i`, so
    /// Theorem 1 covers it; with weights equal to finite [`ControllerBuilder::input_limits`],
    /// a slow input and a fast one reach their limits together. Default: the paper's, all 1.
    pub fn amplitude_weights(mut self, weights: [f64; M]) -> Self {
        self.weights = Some(weights);
        self
    }

    /// A state-dependent factor of the gains, `a(x) = -Gamma h(x) F(x)^{-1} (x - x*)` with
    /// `h(x*) = 1`, the shapes of the authors' hardware runs (arXiv:2602.19334; see
    /// [`GainShaping`] for how their constants translate). Theorem 1 is stated for `h = 1`;
    /// near the target a shaped law is the paper's with the same gains, and far from it `h`
    /// only shortens the step (only checked numerically: `examples/turtlebot.rs`).
    pub fn gain_shaping(mut self, shaping: GainShaping) -> Self {
        self.shaping = shaping;
        self
    }

    /// The period `eps > 0` of the oscillations.
    pub fn eps(mut self, eps: f64) -> Self {
        self.eps = eps;
        self
    }

    /// The target `x*` (the origin by default).
    pub fn target(mut self, target: SVector<f64, N>) -> Self {
        self.target = target;
        self
    }

    /// `kappa` for each degree-2 column, in frame order.
    pub fn degree2_frequencies(mut self, kappas: impl IntoIterator<Item = u32>) -> Self {
        self.degree2 = Some(Given::new(kappas));
        self
    }

    /// `(kappa1, kappa2)` for each degree-3 column, in frame order.
    pub fn degree3_frequencies(mut self, kappas: impl IntoIterator<Item = (u32, u32)>) -> Self {
        self.degree3 = Some(Given::new(kappas));
        self
    }

    /// The frequencies of each degree-4 column, in frame order:
    /// [`ColumnFrequency::Degree4Thrice`] for a word with a field thrice (`[[[a, b], a], a]`),
    /// [`ColumnFrequency::Degree4Twice`] for one with both fields twice (`[[[a, b], a], b]`).
    pub fn degree4_frequencies(mut self, freqs: impl IntoIterator<Item = ColumnFrequency>) -> Self {
        self.degree4 = Some(Given::new(freqs));
        self
    }

    /// Which resonances count as invalid (also for the automatic choice).
    pub fn resonance_rule(mut self, order: ResonanceRule) -> Self {
        self.order = order;
        self
    }

    /// Skips the frequency rules (positivity is still required), e.g. to reproduce the
    /// paper's own values, which break them.
    pub fn unchecked_frequencies(mut self) -> Self {
        self.unchecked = true;
        self
    }

    /// The condition estimate of `F(x)` above which the frame counts as singular (by default
    /// [`DEFAULT_MAX_CONDITION`] = `1e10` in `f64`, less in `f32`); checked at the target by
    /// `build()` and at every evaluation of the control law.
    pub fn max_condition(mut self, bound: f64) -> Self {
        self.max_condition = Some(bound);
        self
    }

    /// Validates the parameters and builds the controller, computing in `f64` (simulations and
    /// sweeps need it); [`ControllerBuilder::build_in`] builds one in another float type.
    ///
    /// # Errors
    /// A [`BuildError`] for a non-positive or non-finite `gamma`, `eps` or target entry, for
    /// frequencies that break the rules (the message names the nearest valid choice), and for
    /// a frame that is singular at the target (condition estimate above `max_condition`) or not
    /// finite there ([`BuildError::NonFiniteFrameAtTarget`], most often a NaN parameter).
    pub fn build(self) -> Result<Controller<S, N, M>, BuildError> {
        self.build_in::<f64>()
    }

    /// Validates the parameters and builds the controller computing in `T`, e.g.
    /// `build_in::<f32>()` on a microcontroller. The parameters are checked in `f64` and
    /// converted once; each must survive the conversion (not become zero or infinite).
    ///
    /// # Errors
    /// As [`ControllerBuilder::build`], the frame's condition checked in `T`.
    pub fn build_in<T: Real>(self) -> Result<Controller<S, N, M, T>, BuildError> {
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
        let frame = S::FRAME;
        for (j, c) in frame.iter().enumerate() {
            // A degree-4 word of three or four fields has no law.
            let no_law = !c.is_field() && ColumnFrequency::kind_of(c) == ColumnFrequency::None;
            if !c.fields_below(M) || no_law {
                return Err(BuildError::InvalidFrame { column: S::COLUMN_NAMES[j] });
            }
        }
        let frequencies = self.frequencies(&frame)?;
        let mut kappa = [[0u32; 3]; N];
        let mut amplitude = [0.0; N];
        for j in 0..N {
            // A derived frequency that does not fit a u32 is refused by the ranges before it
            // is formed, so this only guards the arithmetic.
            (kappa[j], amplitude[j]) = column_constants(frequencies[j], self.eps)
                .ok_or(BuildError::DegenerateFrequency { column: S::COLUMN_NAMES[j] })?;
        }
        let limits = checked_limits::<T, M>(self.limits)?;
        let term_weights = term_weights(&frame, self.weights)?;
        let shaping = self.shaping.checked()?;
        let plan = BlockPlan::new(&S::FRAME_PATTERN);
        // a(x) must be defined where it acts: at the target itself, in the working type.
        // Every parameter must survive the conversion to T (f32 underflows below 1e-45 and
        // overflows above 3e38): a zero or infinite value would make a silently wrong law.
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
        let mut gains_t = [T::zero(); N];
        for (gt, g) in gains_t.iter_mut().zip(gains) {
            *gt = representable(gain_name, g, true)?;
        }
        let mut target = SVector::<T, N>::zeros();
        for (xt, v) in target.iter_mut().zip(self.target.iter()) {
            *xt = representable("target", *v, false)?;
        }
        let mut amplitude_t = [T::zero(); N];
        for (at, a) in amplitude_t.iter_mut().zip(amplitude) {
            *at = representable("the oscillation amplitude pi kappa / eps", a, false)?;
        }
        let frame_at_target = self.system.frame(&target);
        // A NaN or infinite parameter makes the frame non-finite, not singular: say so.
        if let Some(k) = frame_at_target.iter().position(|v| !v.is_finite()) {
            return Err(BuildError::NonFiniteFrameAtTarget {
                at_origin: self.target.iter().all(|v| *v == 0.0),
                column: S::COLUMN_NAMES[k / N],
                state: S::STATE_NAMES[k % N],
                value: to_f64(frame_at_target[k]),
                params: S::PARAM_NAMES,
            });
        }
        let solved = plan.solve(&frame_at_target, &SVector::repeat(T::one()));
        let condition = solved.map_or(f64::INFINITY, |(_, condition)| to_f64(condition));
        // A zero pivot is singular whatever the bound (even an infinite one).
        if solved.is_none() || condition.is_nan() || condition > max_condition {
            let at_origin = self.target.iter().all(|v| *v == 0.0);
            return Err(BuildError::SingularAtTarget {
                at_origin,
                condition: if condition.is_nan() { f64::INFINITY } else { condition },
                max_condition,
                suggestion: S::ORIGIN_SUGGESTION.filter(|_| at_origin),
            });
        }
        let descent_limit = self.checked_descent(&target)?;
        Ok(Controller {
            system: self.system,
            gains: gains_t,
            eps,
            eps_split: split(eps),
            inv_eps,
            target,
            frequencies,
            kappa,
            amplitude: amplitude_t,
            term_weights,
            shaping,
            descent_limit,
            max_condition: nalgebra::convert(max_condition),
            margined_limits: limits.map_or([T::zero(); M], |l| margined_limits(&l, &kappa)),
            limits,
            plan,
        })
    }

    fn frequencies(&self, frame: &[FrameColumn; N]) -> Result<[ColumnFrequency; N], BuildError> {
        let count = |pred: fn(&FrameColumn) -> bool| frame.iter().filter(|c| pred(c)).count();
        let wrong = |what, expected, given: Option<usize>| match given {
            Some(given) if given != expected => {
                Err(FrequencyError::WrongCount { what, expected, given })
            }
            _ => Ok(()),
        };
        wrong(
            "degree-2 brackets",
            count(|c| c.degree() == 2),
            self.degree2.as_ref().map(|p| p.given),
        )?;
        wrong(
            "degree-3 brackets",
            count(|c| c.degree() == 3),
            self.degree3.as_ref().map(|p| p.given),
        )?;
        wrong(
            "degree-4 brackets",
            count(|c| c.degree() == 4),
            self.degree4.as_ref().map(|p| p.given),
        )?;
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
            let kind = ColumnFrequency::kind_of(column);
            if let Some(g) = given[j].filter(|g| !g.same_kind(&kind)) {
                return Err(FrequencyError::WrongKind {
                    column: S::COLUMN_NAMES[j],
                    expected: kind.kind_name(),
                    given: g,
                }
                .into());
            }
        }
        let names = const { &S::COLUMN_NAMES };
        if !self.unchecked {
            return Ok(complete(frame, &given, names, self.order)?);
        }
        // Unchecked: the given values as they are (the paper's own break the rules), the rest
        // chosen around them. The amplitude still needs kappa > 0 and kappa1 != kappa2, and the
        // integrator a bounded kappa.
        let out = complete_unchecked(frame, &given, names, self.order);
        let bad = out.iter().zip(S::COLUMN_NAMES).find(|(f, _)| match f {
            ColumnFrequency::Degree2(k) => *k == 0,
            ColumnFrequency::Degree3(a, b) => *a == 0 || *b == 0 || a == b,
            ColumnFrequency::Degree4Thrice(k) => *k == 0,
            // In u64: 2 kappa1 overflows u32 for kappa1 > 2^31 (check_ranges then refuses it).
            ColumnFrequency::Degree4Twice(a, b) => {
                *a == 0 || *b == 0 || a == b || u64::from(*b) >= 2 * u64::from(*a)
            }
            ColumnFrequency::None => false,
        });
        if let Some((_, column)) = bad {
            return Err(BuildError::DegenerateFrequency { column });
        }
        check_ranges(&out, names)?;
        Ok(out)
    }
}

// Read by the sweeps' labels, which only the `std` build has.
#[allow(dead_code)]
impl<S, const N: usize, const M: usize> ControllerBuilder<S, N, M> {
    /// The given `kappa` of the degree-2 columns, if any (for a sweep's labels).
    pub(crate) fn given_degree2(&self) -> Option<&[u32]> {
        self.degree2.as_ref().map(|g| g.values.as_slice())
    }

    /// The given `(kappa1, kappa2)` of the degree-3 columns, if any.
    pub(crate) fn given_degree3(&self) -> Option<&[(u32, u32)]> {
        self.degree3.as_ref().map(|g| g.values.as_slice())
    }

    /// The given frequencies of the degree-4 columns, if any.
    pub(crate) fn given_degree4(&self) -> Option<&[ColumnFrequency]> {
        self.degree4.as_ref().map(|g| g.values.as_slice())
    }
}
