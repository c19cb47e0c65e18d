//! A differential test of the code that `#[liestab::system]` emits.
//!
//! The crate's build script writes a few hundred machine-generated systems (and the systems of
//! the repository's DSL data files) twice: once as `#[liestab::system(...)]` invocations, whose
//! expansion is compiled like any user's, and once as plain Rust over num-dual's [`DualNum`],
//! the [`Oracle`]. [`check_system`] then evaluates the compiled `fields`, `frame` and
//! `fields_and_frame` at random states and compares every entry with what num-dual derives
//! from the oracle: the fields themselves, degree-2 brackets from forward-mode Jacobians and
//! degree-3 brackets from the Hessians that nested duals (`Dual<Dual<f64>>`) give. Nothing
//! here uses `liestab-symbolic`, so a mistake in the symbolic engine or in its code emission
//! shows up as a disagreement.
//!
//! The tests live in `tests/emitted_code.rs`; this library holds the oracle machinery. The
//! oracle is evaluated on [`Dual2`] only: one instantiation per system keeps the crate's
//! compile time (which is dominated by the generated code) down.

#![warn(missing_docs)]

use std::fmt;

use liestab::nalgebra::SVector;
use liestab::{ControlAffine, FrameColumn};
use num_dual::{Dual, DualNum};

pub use num_dual;

/// The number types an [`Oracle`] can be evaluated on: `f64` and num-dual's duals over it.
pub trait Scalar: DualNum<Primitive = f64> + Copy {}

impl<D: DualNum<Primitive = f64> + Copy> Scalar for D {}

/// The same fields as a macro-generated system, written as generic Rust by the build script.
pub trait Oracle<const N: usize, const M: usize> {
    /// The frame's columns, as the generator meant them.
    const COLUMNS: [FrameColumn; N];
    /// The `#[liestab::system(...)]` arguments, for failure messages.
    const SOURCE: &'static str;
    /// `fields[i][k]`: entry `k` of field `i` at `x`.
    fn oracle_fields<D: Scalar>(&self, x: &[D; N]) -> [[D; N]; M];
}

/// Functions of the DSL that num-dual spells differently.
pub mod ops {
    use super::Scalar;

    /// `1 / cos(a)`.
    pub fn sec<D: Scalar>(a: D) -> D {
        a.cos().recip()
    }

    /// `1 / sin(a)`.
    pub fn csc<D: Scalar>(a: D) -> D {
        a.sin().recip()
    }

    /// `cos(a) / sin(a)`.
    pub fn cot<D: Scalar>(a: D) -> D {
        a.cos() / a.sin()
    }
}

/// Second-order nested dual numbers: `re.re` is the value, `re.eps` and `eps.re` are
/// derivatives along two directions and `eps.eps` the mixed second derivative.
pub type Dual2 = Dual<Dual<f64>>;

/// The oracle's fields at one state with their first and second derivatives.
#[derive(Clone, Debug)]
pub struct Derivatives<const N: usize, const M: usize> {
    /// `f[i][r]`: entry `r` of field `i`.
    pub f: [[f64; N]; M],
    /// `jac[i][r][k] = d f_i[r] / d x_k`.
    pub jac: [[[f64; N]; N]; M],
    /// `hess[i][r][k][l] = d^2 f_i[r] / (d x_k d x_l)`.
    pub hess: [[[[f64; N]; N]; N]; M],
}

/// The fields, Jacobians and Hessians of the oracle at `x`, by evaluating it once per pair of
/// directions `k <= l` on nested duals (`x_i + eps1 [i = l] + eps2 [i = k]`).
pub fn derivatives<O: Oracle<N, M>, const N: usize, const M: usize>(
    o: &O,
    x: &[f64; N],
) -> Derivatives<N, M> {
    let mut d =
        Derivatives { f: [[0.0; N]; M], jac: [[[0.0; N]; N]; M], hess: [[[[0.0; N]; N]; N]; M] };
    for k in 0..N {
        for l in k..N {
            let lifted: [Dual2; N] = std::array::from_fn(|i| {
                let along = |j: usize| if i == j { 1.0 } else { 0.0 };
                Dual::new(Dual::new(x[i], along(l)), Dual::new(along(k), 0.0))
            });
            let v = o.oracle_fields(&lifted);
            for (i, vi) in v.iter().enumerate() {
                for (r, y) in vi.iter().enumerate() {
                    d.f[i][r] = y.re.re;
                    d.jac[i][r][l] = y.re.eps;
                    d.jac[i][r][k] = y.eps.re;
                    d.hess[i][r][k][l] = y.eps.eps;
                    d.hess[i][r][l][k] = y.eps.eps;
                }
            }
        }
    }
    d
}

/// `J v`.
fn apply<const N: usize>(j: &[[f64; N]; N], v: &[f64; N]) -> [f64; N] {
    j.map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum())
}

impl<const N: usize, const M: usize> Derivatives<N, M> {
    /// `[f_a, f_b] = Jac(f_b) f_a - Jac(f_a) f_b`.
    pub fn degree2(&self, a: usize, b: usize) -> [f64; N] {
        let (jb_fa, ja_fb) = (apply(&self.jac[b], &self.f[a]), apply(&self.jac[a], &self.f[b]));
        std::array::from_fn(|r| jb_fa[r] - ja_fb[r])
    }

    /// The Jacobian of `[f_a, f_b]`, differentiating the product rule by hand:
    /// `d_l [f_a, f_b]_r = sum_k (d_l Jb_rk) fa_k + Jb_rk Ja_kl - (d_l Ja_rk) fb_k - Ja_rk Jb_kl`.
    pub fn degree2_jacobian(&self, a: usize, b: usize) -> [[f64; N]; N] {
        let (fa, fb, ja, jb) = (&self.f[a], &self.f[b], &self.jac[a], &self.jac[b]);
        let (ha, hb) = (&self.hess[a], &self.hess[b]);
        std::array::from_fn(|r| {
            std::array::from_fn(|l| {
                (0..N)
                    .map(|k| {
                        hb[r][k][l] * fa[k] + jb[r][k] * ja[k][l]
                            - ha[r][k][l] * fb[k]
                            - ja[r][k] * jb[k][l]
                    })
                    .sum()
            })
        })
    }

    /// `[[f_a, f_b], f_c] = Jac(f_c) g - Jac(g) f_c` with `g = [f_a, f_b]`.
    pub fn degree3(&self, a: usize, b: usize, c: usize) -> [f64; N] {
        let g = self.degree2(a, b);
        let jg = self.degree2_jacobian(a, b);
        let (jc_g, jg_fc) = (apply(&self.jac[c], &g), apply(&jg, &self.f[c]));
        std::array::from_fn(|r| jc_g[r] - jg_fc[r])
    }

    /// The frame's columns.
    pub fn frame(&self, columns: &[FrameColumn; N]) -> [[f64; N]; N] {
        columns.map(|c| match *c.letters() {
            [i] => self.f[i],
            [a, b] => self.degree2(a, b),
            [a, b, c] => self.degree3(a, b, c),
            _ => panic!("no oracle for {c:?}"),
        })
    }
}

/// A small deterministic generator (splitmix64) for the evaluation states.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// Starts from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}

/// How far a value may be from the oracle's: `TOLERANCE * (1 + |oracle|)`.
pub const TOLERANCE: f64 = 1e-9;

/// How far `fields_and_frame` may be from `fields` and `frame` (they share subexpressions, so
/// only the rounding may differ).
pub const JOINT_TOLERANCE: f64 = 1e-12;

/// Failure messages kept in a [`Report`]; later failures are only counted.
const MAX_MESSAGES: usize = 30;

/// What [`check_system`] compared and what disagreed.
#[derive(Debug, Default)]
pub struct Report {
    /// Systems checked.
    pub systems: usize,
    /// States at which systems were evaluated.
    pub states: usize,
    /// Entries compared with the oracle (fields, frame, and both outputs of
    /// `fields_and_frame`).
    pub comparisons: usize,
    /// Entries of `fields_and_frame` compared with `fields` and `frame`.
    pub joint_comparisons: usize,
    /// Of those, the entries that were not bit-for-bit equal (still within
    /// [`JOINT_TOLERANCE`]).
    pub joint_inexact: usize,
    /// Entries that `FRAME_PATTERN` declares structurally zero, checked to be exactly zero.
    pub pattern_zeros: usize,
    /// Systems whose solve the macro specialised (`FUSED`).
    pub solve_systems: usize,
    /// Residual entries of `F a = b` checked for `solve_frame`, with `F` from num-dual.
    pub solve_comparisons: usize,
    /// States at which the controller's fused and general paths were compared.
    pub path_comparisons: usize,
    /// Of those, the states whose condition estimate is at most [`WELL_CONDITIONED`], where
    /// the paths must agree to [`PATH_TOLERANCE`].
    pub path_well_conditioned: usize,
    /// Largest relative difference between the paths at well-conditioned states.
    pub worst_path_difference: f64,
    /// Largest relative difference between the paths' condition estimates.
    pub worst_condition_difference: f64,
    /// Largest `|emitted - oracle| / (1 + |oracle|)` seen.
    pub worst_error: f64,
    /// All disagreements.
    pub failures: usize,
    /// The first disagreements, described.
    pub messages: Vec<String>,
}

impl Report {
    fn fail(&mut self, message: impl FnOnce() -> String) {
        self.failures += 1;
        if self.messages.len() < MAX_MESSAGES {
            self.messages.push(message());
        }
    }

    /// Compares `got` with `want` within `TOLERANCE * (1 + |want|)`; non-finite values fail.
    fn compare(&mut self, got: f64, want: f64, what: impl FnOnce() -> String) {
        self.comparisons += 1;
        let err = (got - want).abs() / (1.0 + want.abs());
        if got.is_finite() && want.is_finite() && err <= TOLERANCE {
            self.worst_error = self.worst_error.max(err);
        } else {
            self.fail(|| format!("{}: emitted {got:e}, num-dual {want:e}", what()));
        }
    }

    fn compare_joint(&mut self, joint: f64, separate: f64, what: impl FnOnce() -> String) {
        self.joint_comparisons += 1;
        if joint.to_bits() == separate.to_bits() {
            return;
        }
        self.joint_inexact += 1;
        let close = (joint - separate).abs() <= JOINT_TOLERANCE * (1.0 + separate.abs());
        if !close {
            self.fail(|| {
                format!("{}: fields_and_frame gives {joint:e}, separately {separate:e}", what())
            });
        }
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} systems, {} states, {} comparisons with num-dual (worst relative error {:e}), \
             {} joint-vs-separate comparisons ({} not bit-identical), {} structural zeros, \
             {} specialised solves ({} residuals, fused vs general path at {} states, {} well \
             conditioned: worst difference {:e}, condition estimates {:e}); {} failures",
            self.systems,
            self.states,
            self.comparisons,
            self.worst_error,
            self.joint_comparisons,
            self.joint_inexact,
            self.pattern_zeros,
            self.solve_systems,
            self.solve_comparisons,
            self.path_comparisons,
            self.path_well_conditioned,
            self.worst_path_difference,
            self.worst_condition_difference,
            self.failures
        )?;
        for m in &self.messages {
            writeln!(f, "  {m}")?;
        }
        if self.failures > self.messages.len() {
            writeln!(f, "  ... and {} more", self.failures - self.messages.len())?;
        }
        Ok(())
    }
}

/// Evaluates the macro's `fields`, `frame` and `fields_and_frame` of `sys` at `states` random
/// states in `[-1, 1]^N` (from `seed`) and compares every entry with num-dual on the oracle.
pub fn check_system<S, const N: usize, const M: usize>(
    sys: &S,
    name: &str,
    seed: u64,
    states: usize,
    report: &mut Report,
) where
    S: ControlAffine<N, M> + Oracle<N, M> + Clone,
{
    report.systems += 1;
    let failures_before = report.failures;
    if S::FRAME != S::COLUMNS {
        report.fail(|| format!("{name}: FRAME is {:?}, meant {:?}", S::FRAME, S::COLUMNS));
    }
    report.solve_systems += usize::from(S::FUSED);
    let mut rng = SplitMix64::new(seed);
    for _ in 0..states {
        report.states += 1;
        let x: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        let xv = SVector::from(x);
        let fields = sys.fields(&xv);
        let frame = sys.frame(&xv);
        let (joint_fields, joint_frame) = sys.fields_and_frame(&xv);
        let oracle = derivatives(sys, &x);
        let (want_fields, want_frame) = (oracle.f, oracle.frame(&S::COLUMNS));
        for r in 0..N {
            for j in 0..M {
                let want = want_fields[j][r];
                let what = |kind: &str| format!("{name} at x = {x:?}: {kind} ({r}, {j})");
                report.compare(fields[(r, j)], want, || what("fields"));
                report.compare(joint_fields[(r, j)], want, || what("fields_and_frame fields"));
                report.compare_joint(joint_fields[(r, j)], fields[(r, j)], || what("fields"));
            }
            for j in 0..N {
                let want = want_frame[j][r];
                let what = |kind: &str| {
                    format!("{name} at x = {x:?}: {kind} ({r}, {j}), column {:?}", S::COLUMNS[j])
                };
                report.compare(frame[(r, j)], want, || what("frame"));
                report.compare(joint_frame[(r, j)], want, || what("fields_and_frame frame"));
                report.compare_joint(joint_frame[(r, j)], frame[(r, j)], || what("frame"));
                if !S::FRAME_PATTERN[r][j] {
                    report.pattern_zeros += 1;
                    if frame[(r, j)] != 0.0 {
                        report.fail(|| format!("{} is declared zero", what("frame")));
                    }
                }
            }
        }
        if S::FUSED {
            check_solve(sys, name, &xv, &want_frame, &mut rng, report);
        }
    }
    if S::FUSED {
        check_paths(sys, name, seed, states, report);
    }
    if report.failures > failures_before && report.messages.len() < MAX_MESSAGES {
        report.messages.push(format!("{name} is\n{}", S::SOURCE));
    }
}

/// `solve_frame(x, b)` for a random `b`: the residual `F a - b` with the oracle's `F` must be
/// at rounding level, and the pivot magnitudes ordered and positive.
fn check_solve<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    sys: &S,
    name: &str,
    x: &SVector<f64, N>,
    frame: &[[f64; N]; N],
    rng: &mut SplitMix64,
    report: &mut Report,
) {
    let b = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
    let Some((a, hi, lo)) = sys.solve_frame(x, &b) else {
        report.fail(|| format!("{name}: FUSED but solve_frame gives None"));
        return;
    };
    if !(hi >= lo && lo > 0.0 && hi.is_finite()) {
        report.fail(|| format!("{name} at x = {x:?}: pivots {hi:e} / {lo:e}"));
    }
    // The scale of the products in `F a`, so that the residual is relative to it.
    let scale: f64 =
        (0..N).map(|r| (0..N).map(|j| (frame[j][r] * a[j]).abs()).sum::<f64>()).fold(1.0, f64::max);
    let condition = hi / lo;
    for r in 0..N {
        report.solve_comparisons += 1;
        let fa: f64 = (0..N).map(|j| frame[j][r] * a[j]).sum();
        let residual = (fa - b[r]).abs() / scale;
        // A NaN residual fails too.
        if residual.is_nan() || residual > TOLERANCE {
            report.fail(|| {
                format!(
                    "{name} at x = {x:?}: solve_frame residual {residual:e} in row {r} \
                     (condition estimate {condition:e})"
                )
            });
        }
    }
}

/// Condition estimate up to which the fused and the general path must agree to
/// [`PATH_TOLERANCE`] (beyond it both only agree to about `condition * 1e-16`).
pub const WELL_CONDITIONED: f64 = 1e3;

/// How far the fused right-hand side may be from the general one: `PATH_TOLERANCE * (1 +
/// |general|)` in every entry.
pub const PATH_TOLERANCE: f64 = 1e-12;

/// The controller's fused path (`control_rhs`, `coefficients` through the emitted solve)
/// against its general path (block LU, `inputs_from_coefficients`) at random states and
/// times, with default settings (`gamma = 1`, `eps = 0.1`, automatic frequencies): the same
/// results, the same refusals, the same condition estimates.
fn check_paths<S, const N: usize, const M: usize>(
    sys: &S,
    name: &str,
    seed: u64,
    states: usize,
    report: &mut Report,
) where
    S: ControlAffine<N, M> + Clone,
{
    use liestab::{ControlError, Controller};
    // The random frames are regular at generic states but often singular at the origin
    // (their brackets come from `x_r e_s` terms): the target is a random state.
    let mut rng = SplitMix64::new(seed ^ 0xA5A5_5A5A);
    let mut built = None;
    for _ in 0..8 {
        let target = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        if let Ok(c) = Controller::builder(sys.clone()).target(target).build() {
            built = Some(c);
            break;
        }
    }
    let Some(c) = built else {
        report.fail(|| format!("{name}: no controller at 8 random targets"));
        return;
    };
    for _ in 0..states {
        let x = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let t = rng.uniform(0.0, 10.0);
        report.path_comparisons += 1;
        let (cg, cf) = c.condition_estimates(&x);
        match cf {
            Some(cf) if cg.is_infinite() && cf.is_infinite() => {}
            Some(cf) => {
                let d = (cf - cg).abs() / cg;
                if d <= 1e-9 {
                    report.worst_condition_difference = report.worst_condition_difference.max(d);
                } else {
                    report.fail(|| {
                        format!(
                            "{name} at x = {x:?}: condition estimate {cf:e} fused, {cg:e} general"
                        )
                    });
                }
            }
            None => report.fail(|| format!("{name}: FUSED but no emitted condition estimate")),
        }
        // Control errors on the inputs, so that a dropped offset shows too.
        let n = SVector::<f64, M>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        match (c.control_rhs_with_input_errors(t, &x, &n), c.control_rhs_general(t, &x, &n)) {
            (Ok(f), Ok(g)) => {
                let d =
                    (0..N).map(|k| (f[k] - g[k]).abs() / (1.0 + g[k].abs())).fold(0.0, f64::max);
                let tolerance = PATH_TOLERANCE * (cg / WELL_CONDITIONED).max(1.0);
                if cg <= WELL_CONDITIONED {
                    report.path_well_conditioned += 1;
                    report.worst_path_difference = report.worst_path_difference.max(d);
                }
                if d.is_nan() || d > tolerance {
                    report.fail(|| format!("{name} at x = {x:?}, t = {t}: fused {f:?}, general {g:?} (condition {cg:e})"));
                }
            }
            (Err(ControlError::SingularFrame { .. }), Err(ControlError::SingularFrame { .. })) => {}
            (f, g) => report.fail(|| format!("{name} at x = {x:?}: fused {f:?}, general {g:?}")),
        }
    }
}
