//! [`ControllerBuilder`]: the parameters of a controller, checked once when it is built.

use nalgebra::SVector;

use super::controller::Controller;
use super::shaping::GainShaping;
use crate::error::BuildError;
use crate::frequency::column::ColumnFrequency;
use crate::frequency::given::Given;
use crate::frequency::rule::ResonanceRule;
use crate::system::ControlAffine;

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
    /// checked numerically: `tests/it/input_limits.rs`, `examples/turtlebot.rs`). `build`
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
    /// [`crate::DEFAULT_MAX_CONDITION`] = `1e10` in `f64`, less in `f32`); checked at the target by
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
