//! The control law of Grushkovskaya and Zuyev: `a(x) = -Gamma F(x)^{-1} (x - x*)` with
//! `Gamma = gamma I` (the paper's) or a gain per column, and the oscillating inputs of
//! equations (3) to (5), with the corrections listed in the notes.

use core::cmp::Ordering::{Equal, Less};
use core::f64::consts::PI;

use nalgebra::{SMatrix, SVector};

use crate::blocks::BlockPlan;
use crate::error::{BuildError, ControlError};
use crate::frequency::{
    check_ranges, complete, complete_unchecked, named_frequencies, ColumnFrequency, FrequencyError,
    ResonanceRule,
};
use crate::system::{ControlAffine, FrameColumn, MAX_STATES};
use crate::Real;

/// How the state enters the feedback.
///
/// [`Feedback::Sampled`] is the default: it is the mode Theorem 1 covers (for
/// `eps < 1 / gamma` and `eps` small enough). [`Feedback::Continuous`] is what the paper's
/// figures show, but it has no guarantee: the rolling penny `roll = (r cos phi, r sin phi, 1,
/// 0)`, `steer = (0, 0, 0, 1)` with `r = 0.5`, frame `[roll, steer, [roll, steer], [[roll,
/// steer], steer]]`, `gamma = 1`, `eps = 0.1` and automatic frequencies, started at
/// `(0.5, -0.5, 0.5, 0.5)`, grows to `|x| = 43` by `t = 5` under continuous feedback and
/// reaches `1e-9` under sampled feedback (the test `continuous_feedback_has_no_guarantee`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Feedback {
    /// `u = h(t, x(t))`, what the paper's figures show; no convergence guarantee.
    Continuous,
    /// The theorem's pi_eps-solutions: `x` is sampled at `t_j = j eps` and held over the period.
    #[default]
    Sampled,
}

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

/// `v` as an `f64` (exact for `f32`), for errors and checks.
#[inline]
pub(crate) fn to_f64<T: Real>(v: T) -> f64 {
    v.to_subset().unwrap_or(f64::NAN)
}

/// A state as `f64`, for errors.
fn state_f64<T: Real, const N: usize>(x: &SVector<T, N>) -> SVector<f64, N> {
    x.map(to_f64)
}

/// `gamma_j * eps` above which a bracket column's gain overshoots: a bracket column acts only
/// through the average over one period, like a sampled loop (see [`ControllerBuilder::column_gains`]).
pub const BRACKET_GAIN_LIMIT: f64 = 2.0;

/// The controller for one system: gains, target, frequencies and the frame's description.
///
/// `T` is the float type the control law computes in (`f64` by default; `f32` on a
/// microcontroller). The parameters are given and checked in `f64` by [`ControllerBuilder`]
/// and converted once; [`ControllerBuilder::build`] infers `T` from how the controller is used.
#[derive(Clone, Debug)]
pub struct Controller<S, const N: usize, const M: usize, T = f64> {
    system: S,
    /// The gain per column (all equal to `gamma` unless set with `column_gains`).
    gains: [T; N],
    eps: T,
    /// `eps = eps_hi + eps_lo` with `eps_hi` on half the mantissa, so that `n eps_hi` is
    /// exact for `n` below `2^12` (`f32`) or `2^26` (`f64`) periods.
    eps_split: [T; 2],
    /// `1 / eps`, so that the phase needs no division.
    inv_eps: T,
    target: SVector<T, N>,
    frequencies: [ColumnFrequency; N],
    /// Harmonic numbers per column: `[kappa or kappa1, kappa2]` (the angular frequencies are
    /// `2 pi kappa / eps`).
    kappa: [[u32; 2]; N],
    /// The constant of the amplitude per column: `pi kappa / eps` or `2 pi^2 kappa3 kappa4 / eps^2`.
    amplitude: [T; N],
    max_condition: T,
    /// How `F(x) a = b` splits into blocks.
    plan: BlockPlan<N>,
}

/// Builds a [`Controller`], checking every parameter.
#[derive(Clone, Debug)]
pub struct ControllerBuilder<S, const N: usize, const M: usize> {
    system: S,
    gamma: f64,
    gains: Option<[f64; N]>,
    eps: f64,
    target: SVector<f64, N>,
    pairs: Option<Given<u32>>,
    triples: Option<Given<(u32, u32)>>,
    order: ResonanceRule,
    unchecked: bool,
    max_condition: Option<f64>,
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
    /// below about 1 to 2 ([`BRACKET_GAIN_LIMIT`]; a run above it gets a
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

    /// `kappa` for each first-order bracket column, in frame order.
    pub fn pair_frequencies(mut self, kappas: impl IntoIterator<Item = u32>) -> Self {
        self.pairs = Some(Given::new(kappas));
        self
    }

    /// `(kappa1, kappa2)` for each second-order bracket column, in frame order.
    pub fn triple_frequencies(mut self, kappas: impl IntoIterator<Item = (u32, u32)>) -> Self {
        self.triples = Some(Given::new(kappas));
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

    /// Validates the parameters and builds the controller, computing in `T` (`f64` or `f32`,
    /// inferred from use: `c.inputs(t, &x)` with `x: SVector<f32, N>` makes it `f32`, a
    /// simulation `f64`; write `build::<f64>()` where nothing fixes it).
    ///
    /// # Errors
    /// A [`BuildError`] for a non-positive or non-finite `gamma`, `eps` or target entry, for
    /// frequencies that break the rules (the message names the nearest valid choice), and for
    /// a frame that is singular at the target in `T` (condition estimate above
    /// `max_condition`).
    pub fn build<T: Real>(self) -> Result<Controller<S, N, M, T>, BuildError> {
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
            if !c.fields_below(M) || c.degree() > 3 {
                return Err(BuildError::InvalidFrame { column: S::COLUMN_NAMES[j] });
            }
        }
        let frequencies = self.frequencies(&frame)?;
        let mut kappa = [[0u32; 2]; N];
        let mut amplitude = [0.0; N];
        for j in 0..N {
            match frequencies[j] {
                ColumnFrequency::None => {}
                ColumnFrequency::Pair(k) => {
                    kappa[j] = [k, 0];
                    amplitude[j] = PI * k as f64 / self.eps;
                }
                ColumnFrequency::Triple(k1, k2) => {
                    kappa[j] = [k1, k2];
                    let (k1, k2) = (k1 as f64, k2 as f64);
                    amplitude[j] = 2.0 * PI * PI * (k1 + k2) * (k2 - k1) / (self.eps * self.eps);
                }
            }
        }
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
        let at_target = self.system.frame(&target);
        let solved = plan.solve(&at_target, &SVector::repeat(T::one()));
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
            max_condition: nalgebra::convert(max_condition),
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
            "first-order brackets",
            count(|c| c.degree() == 2),
            self.pairs.as_ref().map(|p| p.given),
        )?;
        wrong(
            "second-order brackets",
            count(|c| c.degree() == 3),
            self.triples.as_ref().map(|p| p.given),
        )?;
        let mut given = [None; N];
        let (mut pairs, mut triples) = (
            self.pairs.iter().flat_map(|p| p.values.iter()),
            self.triples.iter().flat_map(|p| p.values.iter()),
        );
        for (j, column) in frame.iter().enumerate() {
            given[j] = match column.degree() {
                2 => pairs.next().map(|&k| ColumnFrequency::Pair(k)),
                3 => triples.next().map(|&(a, b)| ColumnFrequency::Triple(a, b)),
                _ => None,
            };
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
            ColumnFrequency::Pair(k) => *k == 0,
            ColumnFrequency::Triple(a, b) => *a == 0 || *b == 0 || a == b,
            ColumnFrequency::None => false,
        });
        if let Some((_, column)) = bad {
            return Err(BuildError::DegenerateFrequency { column });
        }
        check_ranges(&out, names)?;
        Ok(out)
    }
}

/// Frequencies given to the builder: the first [`MAX_STATES`] values and how many were given.
#[derive(Clone, Debug)]
struct Given<V> {
    values: heapless::Vec<V, MAX_STATES>,
    given: usize,
}

impl<V> Given<V> {
    fn new(values: impl IntoIterator<Item = V>) -> Self {
        let mut out = Given { values: heapless::Vec::new(), given: 0 };
        for v in values {
            // More values than columns is reported by the count alone.
            let _ = out.values.push(v);
            out.given += 1;
        }
        out
    }
}

/// The coefficients `a(x(t_j))` of one sampling period: the theorem's pi_eps feedback as a
/// control task runs it. At `t_j` the task measures `x` and calls [`Controller::sample`] (the
/// frame and the solve, the expensive part); until `t_j + eps` it only calls
/// [`Sample::inputs`] at the actuator rate (one `sin_cos` and the harmonics). Measured for
/// the underwater vehicle on the 2-core x86 sandbox (`cargo bench --bench float`, f64):
/// `sample` 44 ns, `inputs` 25 ns, against 89 ns for `Controller::inputs(t, x)` per call.
///
/// The inputs depend on `t` only modulo `eps`, so a task that counts periods can call
/// `sample(0, &x)` at each `t_j = j eps` and `inputs(tau)` with the time `tau` since `t_j`. In
/// `f32` that is how long runs stay exact: an absolute `f32` time loses the oscillators' phase
/// after about `2^12` periods (`t = 410 s` at `eps = 0.1`; 0.5% of `u` at `t = 1000 s`).
#[derive(Clone, Copy, Debug)]
pub struct Sample<'c, S, const N: usize, const M: usize, T = f64> {
    controller: &'c Controller<S, N, M, T>,
    t: T,
    a: SVector<T, N>,
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Sample<'_, S, N, M, T> {
    /// The inputs `u(t)` of equations (3)-(5) with the held coefficients; meant for
    /// `t` in `[t_j, t_j + eps)`.
    #[inline]
    pub fn inputs(&self, t: T) -> SVector<T, M> {
        self.controller.inputs_from_coefficients(t, &self.a)
    }

    /// The held coefficients `a(x(t_j))`.
    pub fn coefficients(&self) -> &SVector<T, N> {
        &self.a
    }

    /// The sampling time `t_j`.
    pub fn time(&self) -> T {
        self.t
    }

    /// When the next sample is due: `t_j + eps`.
    pub fn next_time(&self) -> T {
        self.t + self.controller.eps
    }
}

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

/// `p - round(p)`, in `[-1/2, 1/2]` and exact: the reduction of `p` periods to one period.
/// Rounds by adding and subtracting `1 / epsilon` (`2^52` in `f64`), which needs no `floor`
/// call on targets without SSE4.1; beyond that magnitude every float is an integer.
#[inline]
fn fraction<T: Real>(p: T) -> T {
    let big = T::one() / T::default_epsilon();
    if p.abs() < big {
        let rounded = if p >= T::zero() { (p + big) - big } else { (p - big) + big };
        p - rounded
    } else {
        T::zero()
    }
}

/// The real cube root of `v` (signed), for the amplitude of a second-order bracket. In `f64`
/// the libm crate's (musl's) `cbrt`, within an ulp and faster than the correctly rounded one
/// that Rust links on x86-64 Linux; other types their own (for `f32` on a microcontroller
/// libm's `cbrtf`, which needs no soft `f64`).
#[inline]
fn cbrt<T: Real>(v: T) -> T {
    match v.to_subset() {
        Some(x) if core::mem::size_of::<T>() == 8 => nalgebra::convert(libm::cbrt(x)),
        _ => v.cbrt(),
    }
}

/// `v = hi + lo` exactly, `hi` with half of `T`'s significand (Veltkamp's splitting).
fn split<T: Real>(v: T) -> [T; 2] {
    // Significand bits p from the machine epsilon 2^(1 - p): 24 for f32, 53 for f64.
    let (two, mut e, mut p) = (T::one() + T::one(), T::default_epsilon(), 1u32);
    while e < T::one() && p < 256 {
        e *= two;
        p += 1;
    }
    let mut factor = T::one();
    for _ in 0..p.div_ceil(2) {
        factor *= two;
    }
    let c = (factor + T::one()) * v;
    let hi = c - (c - v);
    [hi, v - hi]
}

/// `(sin k theta, cos k theta)` from `(sin theta, cos theta)` by binary powers of `e^{i theta}`.
#[inline]
fn harmonic<T: Real>((s, c): (T, T), k: u32) -> (T, T) {
    let (mut rs, mut rc) = (T::zero(), T::one());
    let (mut bs, mut bc) = (s, c);
    let mut k = k;
    while k > 0 {
        if k & 1 == 1 {
            (rs, rc) = (rs * bc + rc * bs, rc * bc - rs * bs);
        }
        k >>= 1;
        // No square after the highest bit: it would only lengthen the dependency chain.
        if k == 0 {
            break;
        }
        (bs, bc) = ((bs + bs) * bc, bc * bc - bs * bs);
    }
    (rs, rc)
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
            pairs: None,
            triples: None,
            order: ResonanceRule::Expansion,
            unchecked: false,
            max_condition: None,
        }
    }
}

impl<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real> Controller<S, N, M, T> {
    /// The system.
    pub fn system(&self) -> &S {
        &self.system
    }

    /// The largest gain `max_j gamma_j` (`gamma` itself for a scalar gain).
    pub fn gamma(&self) -> T {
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

    /// Every frequency of the inputs as `(column, name, kappa)`: `kappa` of a first-order
    /// bracket column; `kappa1`, `kappa2`, `kappa3 = kappa1 + kappa2` and `kappa4 = kappa2 -
    /// kappa1` of a second-order one (`kappa4` as its absolute value, for unchecked choices).
    pub fn frequency_list(&self) -> impl Iterator<Item = (&'static str, &'static str, u32)> {
        // Values are at most 2 MAX_KAPPA (checked when built), so they fit a u32.
        named_frequencies(&self.frequencies)
            .map(|(j, name, v)| (S::COLUMN_NAMES[j], name, v.unsigned_abs() as u32))
    }

    /// The largest `kappa` in use (1 when the frame has no brackets).
    pub fn max_kappa(&self) -> u32 {
        self.frequencies
            .iter()
            .map(|f| match *f {
                ColumnFrequency::None => 1,
                ColumnFrequency::Pair(k) => k,
                ColumnFrequency::Triple(a, b) => a + b,
            })
            .max()
            .unwrap_or(1)
    }

    /// True when sampled feedback runs outside the theorem's `eps < 1/gamma` (with column gains:
    /// the largest `gamma_j`).
    pub fn violates_sampling_condition(&self) -> bool {
        self.gamma() * self.eps >= T::one()
    }

    /// `a(x) = -Gamma F(x)^{-1} (x - x*)` by an LU solve of the given frame (block by block
    /// along its structural zeros, partial pivoting within each block).
    pub fn coefficients_with_frame(
        &self,
        t: T,
        x: &SVector<T, N>,
        frame: &SMatrix<T, N, N>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        self.check_state(t, x)?;
        let rhs = self.target - x;
        self.scale_solution(t, x, self.plan.solve(frame, &rhs))
    }

    /// Refuses a non-finite state.
    #[inline]
    pub(crate) fn check_state(&self, t: T, x: &SVector<T, N>) -> Result<(), ControlError<N>> {
        if x.iter().any(|v| !v.is_finite()) {
            return Err(ControlError::NonFiniteState { t: to_f64(t), x: state_f64(x) });
        }
        Ok(())
    }

    /// The control law's half of the coefficients, shared by the general and the emitted
    /// solve: `a = Gamma F^{-1} (x* - x)` from the solution and its condition estimate (the
    /// ratio of the largest to the smallest LU pivot), refusing a failed solve, an estimate
    /// above `max_condition` (or NaN) and non-finite coefficients.
    #[inline]
    pub(crate) fn scale_solution(
        &self,
        t: T,
        x: &SVector<T, N>,
        solved: Option<(SVector<T, N>, T)>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        let singular = |condition: f64| ControlError::SingularFrame {
            t: to_f64(t),
            x: state_f64(x),
            condition,
            max_condition: to_f64(self.max_condition),
        };
        let Some((mut a, condition)) = solved else {
            return Err(singular(f64::INFINITY));
        };
        for (aj, g) in a.iter_mut().zip(&self.gains) {
            *aj *= *g;
        }
        // A NaN estimate is refused too (it compares as neither less nor equal).
        let within = matches!(condition.partial_cmp(&self.max_condition), Some(Less | Equal));
        if !within || a.iter().any(|v| !v.is_finite()) {
            return Err(singular(to_f64(condition)));
        }
        Ok(a)
    }

    /// `a(x)`, evaluating the frame: through the macro's straight-line solve when it
    /// specialised the frame (`S::FUSED`), else through the general block LU.
    pub fn coefficients(&self, t: T, x: &SVector<T, N>) -> Result<SVector<T, N>, ControlError<N>> {
        if S::FUSED {
            self.check_state(t, x)?;
            let b = self.target - x;
            // `FUSED` promises `Some`; an implementation that breaks it reads as singular, and
            // the general path is not compiled in beside the emitted one.
            let solved = self.system.solve_frame(x, &b);
            let solved = solved.and_then(|(a, hi, lo)| solved_with_condition(a, hi, lo));
            return self.scale_solution(t, x, solved);
        }
        // coefficients_with_frame refuses a non-finite x.
        self.coefficients_with_frame(t, x, &self.system.frame(x))
    }

    /// `a(x)` through the general block LU, whatever the frame (the reference that the
    /// emitted solve is tested against).
    pub fn coefficients_general(
        &self,
        t: T,
        x: &SVector<T, N>,
    ) -> Result<SVector<T, N>, ControlError<N>> {
        self.coefficients_with_frame(t, x, &self.system.frame(x))
    }

    /// The condition estimate of `F(x)` that the singular-frame check compares with
    /// `max_condition` (the ratio of the largest to the smallest LU pivot over the diagonal
    /// blocks; infinite for a zero or non-finite pivot), from the general block LU and from
    /// the macro's emitted solve (`None` when the frame is not specialised). Both see the same
    /// pivots, so they agree to rounding.
    pub fn condition_estimates(&self, x: &SVector<T, N>) -> (T, Option<T>) {
        let inf = T::one() / T::zero();
        let b = self.target - x;
        let general = self.plan.solve(&self.system.frame(x), &b).map_or(inf, |(_, c)| c);
        let fused = self
            .system
            .solve_frame(x, &b)
            .map(|(a, hi, lo)| solved_with_condition(a, hi, lo).map_or(inf, |(_, c)| c));
        (general, fused)
    }

    /// `(sin, cos)` of the base angle `2 pi t / eps`, reduced modulo the period first (to an
    /// angle in `[-pi, pi]`): every oscillation is a harmonic of it.
    #[inline]
    pub(crate) fn base_angle(&self, t: T) -> (T, T) {
        // The remainder t - n eps is exact while n eps_hi is (Cody-Waite); the quotient's
        // fraction alone would lose the phase's low bits at large t (2e-5 of the inputs at
        // t = 10 in f32). n is the nearest integer, so the phase is in [-1/2, 1/2].
        let q = t * self.inv_eps;
        let n = q - fraction(q);
        let phase = (t - n * self.eps_split[0] - n * self.eps_split[1]) * self.inv_eps;
        (T::two_pi() * phase).sin_cos()
    }

    /// The terms `(u_j1, u_j2)` of first-order bracket column `j` with coefficient `aj`
    /// (equation (4)): `2 sqrt(pi kappa |a| / eps) (sign(a) cos(w t), sin(w t))`.
    #[inline]
    pub(crate) fn pair_terms(&self, j: usize, aj: T, base: (T, T)) -> (T, T) {
        let two = T::one() + T::one();
        let c = two * (self.amplitude[j] * aj.abs()).sqrt();
        let (s, co) = harmonic(base, self.kappa[j][0]);
        (c * aj.signum() * co, c * s)
    }

    /// The terms `(u_l1, u_l2, u_l3)` of second-order bracket column `j` with coefficient
    /// `aj` (equation (5)): `c (cos(w1 t), sin(w2 t), cos(w1 t) sin(w2 t))` with the signed
    /// cube root `c = 2 cbrt(2 pi^2 kappa3 kappa4 a / eps^2)`.
    #[inline]
    pub(crate) fn triple_terms(&self, j: usize, aj: T, base: (T, T)) -> (T, T, T) {
        let two = T::one() + T::one();
        let c = two * cbrt(self.amplitude[j] * aj);
        let c1 = harmonic(base, self.kappa[j][0]).1;
        let s2 = harmonic(base, self.kappa[j][1]).0;
        (c * c1, c * s2, c * c1 * s2)
    }

    /// The oscillating inputs `u = h(t, .)` for frozen coefficients `a` (equations (3)-(5)).
    pub fn inputs_from_coefficients(&self, t: T, a: &SVector<T, N>) -> SVector<T, M> {
        let mut u = SVector::<T, M>::zeros();
        let base = self.base_angle(t);
        for (j, column) in S::FRAME.iter().enumerate() {
            let aj = a[j];
            match *column.letters() {
                [i] => u[i] += aj,
                [j1, j2] => {
                    let (p, q) = self.pair_terms(j, aj, base);
                    u[j1] += p;
                    u[j2] += q;
                }
                [l1, l2, l3] => {
                    let (p, q, r) = self.triple_terms(j, aj, base);
                    u[l1] += p;
                    u[l2] += q;
                    u[l3] += r;
                }
                // `build` refuses other degrees.
                _ => {}
            }
        }
        u
    }

    /// Samples the state at `t` (a sampling time `t_j`) for the pi_eps feedback: computes and
    /// holds `a(x)` for the period (see [`Sample`]).
    ///
    /// # Errors
    /// As [`Controller::coefficients`]: a non-finite state or a singular frame.
    pub fn sample(
        &self,
        t: T,
        x: &SVector<T, N>,
    ) -> Result<Sample<'_, S, N, M, T>, ControlError<N>> {
        Ok(Sample { controller: self, t, a: self.coefficients(t, x)? })
    }

    /// `u = h(t, x)`.
    pub fn inputs(&self, t: T, x: &SVector<T, N>) -> Result<SVector<T, M>, ControlError<N>> {
        let a = self.coefficients(t, x)?;
        Ok(self.inputs_from_coefficients(t, &a))
    }
}

#[cfg(test)]
mod tests {
    use super::{cbrt, fraction, harmonic, split};

    #[test]
    fn cube_roots_match_std_within_three_ulp() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            // Signs, magnitudes from 1e-300 to 1e300, subnormals, integers.
            let x = (i as f64 - 1e5) * 1.37e-3 * 10f64.powi((i % 601) - 300);
            let (got, want) = (cbrt(x), x.cbrt());
            if want != 0.0 {
                worst = worst.max(((got - want) / want).abs());
            } else {
                assert_eq!(got, 0.0);
            }
        }
        assert!(worst <= 5.6e-16, "{worst:e}");
        assert_eq!(cbrt(-27.0f64), -3.0);
        assert_eq!(cbrt(8.0f32), 2.0);
        assert_eq!(cbrt(5e-320f64), 5e-320f64.cbrt());
        assert!(cbrt(f64::NAN).is_nan() && cbrt(f64::NEG_INFINITY) == f64::NEG_INFINITY);
    }

    #[test]
    fn fractions_reduce_exactly() {
        for &(p, want) in
            &[(2.25f64, 0.25), (2.75, -0.25), (-2.25, -0.25), (-0.5, -0.5), (3e15, 0.0)]
        {
            assert_eq!(fraction(p), want, "{p}");
        }
        assert_eq!(fraction(1e300f64), 0.0);
        assert_eq!(fraction(1.75f32), -0.25);
        for i in 0..1000 {
            let p = i as f64 * 0.731 - 300.0;
            let f = fraction(p);
            assert!(f.abs() <= 0.5 && (p - f).fract() == 0.0, "{p}");
        }
    }

    /// Significant bits of `v` (its significand without trailing zeros).
    fn bits(v: f64) -> u32 {
        let m = (v.to_bits() & ((1 << 52) - 1)) | (1 << 52);
        53 - m.trailing_zeros()
    }

    #[test]
    fn the_period_splits_into_half_significands() {
        // As many bits as the exactness allows (0.1 has no trailing zeros to spare).
        assert_eq!(bits(split(0.1f64)[0]), 26);
        assert_eq!(bits(split(0.1f32)[0] as f64), 12);
        for v in [0.1f64, 0.05, 0.3, 1.0 / 3.0, 0.0123456789] {
            let [hi, lo] = split(v);
            assert_eq!(hi + lo, v);
            assert!(bits(hi) <= 26, "{v}: hi = {hi}");
            // n hi is exact for n < 2^27: the fused multiply-add sees no rounding error.
            for n in [3.0, 1000.0, 123_456.0, 134_217_727.0f64] {
                assert_eq!(n.mul_add(hi, -(n * hi)), 0.0, "n = {n}");
            }
            let v32 = v as f32;
            let [hi, lo] = split(v32);
            assert_eq!(hi + lo, v32);
            assert!(bits(hi as f64) <= 12, "{v32}: hi = {hi}");
            // n hi is exact in f32 for every n < 2^12.
            for n in 1..4096u32 {
                assert_eq!((n as f32 * hi) as f64, n as f64 * hi as f64, "n = {n}");
            }
        }
    }

    #[test]
    fn harmonics_match_direct_evaluation() {
        for k in 0..40u32 {
            for i in 0..100 {
                let theta = i as f64 * 0.0731 - 3.0;
                let (s, c) = harmonic(theta.sin_cos(), k);
                let (es, ec) = (k as f64 * theta).sin_cos();
                assert!(
                    (s - es).abs() < 1e-13 && (c - ec).abs() < 1e-13,
                    "k = {k}, theta = {theta}"
                );
            }
        }
    }
}
