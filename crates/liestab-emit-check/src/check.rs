//! The checks of one system: the emitted `fields`, `frame` and `fields_and_frame` against the
//! oracle, the specialised solve against the oracle's frame, and the controller's fused path
//! against its general one.

use liestab::nalgebra::SVector;
use liestab::ControlAffine;

use crate::derivatives;
use crate::jet::{column, jets};
use crate::oracle::Oracle;
use crate::report::{Report, MAX_MESSAGES, TOLERANCE};
use crate::rng::SplitMix64;

/// The oracle's fields (`[i][r]`) and frame (`[j][r]`) at one state.
type Wanted<const N: usize, const M: usize> = ([[f64; N]; M], [[f64; N]; N]);

/// The oracle on nested duals (second derivatives): columns of degree 1 to 3.
fn second_order<S: Oracle<N, M>, const N: usize, const M: usize>(
    sys: &S,
    x: &[f64; N],
) -> Wanted<N, M> {
    let d = derivatives(sys, x);
    (d.f, d.frame(&S::COLUMNS))
}

/// The oracle on hyper-hyper-dual numbers (third derivatives), every column as a jet: columns
/// of degree 1 to 4.
fn third_order<S: Oracle<N, M>, const N: usize, const M: usize>(
    sys: &S,
    x: &[f64; N],
) -> Wanted<N, M> {
    let fields = jets(sys, x);
    (fields.each_ref().map(|j| j.v), S::COLUMNS.map(|c| column(&fields, c)))
}

/// Evaluates the macro's `fields`, `frame` and `fields_and_frame` of `sys` at `states` random
/// states in `[-1, 1]^N` (from `seed`) and compares every entry with num-dual on the oracle;
/// for frames of degree at most 3 (the oracle's second derivatives).
pub fn check_system<S, const N: usize, const M: usize>(
    sys: &S,
    name: &str,
    seed: u64,
    states: usize,
    report: &mut Report,
) where
    S: ControlAffine<N, M> + Oracle<N, M> + Clone,
{
    check_with(sys, name, seed, states, report, second_order::<S, N, M>);
}

/// [`check_system`] for frames with a bracket of degree 4 (the oracle's third derivatives).
pub fn check_system_degree4<S, const N: usize, const M: usize>(
    sys: &S,
    name: &str,
    seed: u64,
    states: usize,
    report: &mut Report,
) where
    S: ControlAffine<N, M> + Oracle<N, M> + Clone,
{
    check_with(sys, name, seed, states, report, third_order::<S, N, M>);
}

fn check_with<S, const N: usize, const M: usize>(
    sys: &S,
    name: &str,
    seed: u64,
    states: usize,
    report: &mut Report,
    oracle: fn(&S, &[f64; N]) -> Wanted<N, M>,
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
        let (want_fields, want_frame) = oracle(sys, &x);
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
    let mut rng = SplitMix64::new(seed ^ 0xA5A5_5A5A);
    let Some(c) = controller_at_random_target(sys, &mut rng) else {
        report.fail(|| format!("{name}: no controller at 8 random targets"));
        return;
    };
    for _ in 0..states {
        let x = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let t = rng.uniform(0.0, 10.0);
        report.path_comparisons += 1;
        let cg = compare_conditions(&c, name, &x, report);
        // Control errors on the inputs, so that a dropped offset shows too.
        let n = SVector::<f64, M>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        compare_right_hand_sides(&c, name, (t, &x, &n), cg, report);
    }
}

/// A controller of `sys` at the first of 8 random targets where one builds: the random frames
/// are regular at generic states but often singular at the origin (their brackets come from
/// `x_r e_s` terms).
fn controller_at_random_target<S, const N: usize, const M: usize>(
    sys: &S,
    rng: &mut SplitMix64,
) -> Option<liestab::Controller<S, N, M>>
where
    S: ControlAffine<N, M> + Clone,
{
    (0..8).find_map(|_| {
        let target = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        liestab::Controller::builder(sys.clone()).target(target).build().ok()
    })
}

/// Compares the fused and the general condition estimates at `x`; returns the general one.
fn compare_conditions<S, const N: usize, const M: usize>(
    c: &liestab::Controller<S, N, M>,
    name: &str,
    x: &SVector<f64, N>,
    report: &mut Report,
) -> f64
where
    S: ControlAffine<N, M>,
{
    let (cg, cf) = c.condition_estimates(x);
    match cf {
        Some(cf) if cg.is_infinite() && cf.is_infinite() => {}
        Some(cf) => {
            let d = (cf - cg).abs() / cg;
            if d <= 1e-9 {
                report.worst_condition_difference = report.worst_condition_difference.max(d);
            } else {
                report.fail(|| {
                    format!("{name} at x = {x:?}: condition estimate {cf:e} fused, {cg:e} general")
                });
            }
        }
        None => report.fail(|| format!("{name}: FUSED but no emitted condition estimate")),
    }
    cg
}

/// Compares the fused and the general closed-loop right-hand sides at `(t, x)` with input
/// errors `n`, to a tolerance that grows with the condition estimate `cg` past
/// [`WELL_CONDITIONED`].
fn compare_right_hand_sides<S, const N: usize, const M: usize>(
    c: &liestab::Controller<S, N, M>,
    name: &str,
    (t, x, n): (f64, &SVector<f64, N>, &SVector<f64, M>),
    cg: f64,
    report: &mut Report,
) where
    S: ControlAffine<N, M>,
{
    use liestab::ControlError;
    match (c.control_rhs_with_input_errors(t, x, n), c.control_rhs_general(t, x, n)) {
        (Ok(f), Ok(g)) => {
            let d = (0..N).map(|k| (f[k] - g[k]).abs() / (1.0 + g[k].abs())).fold(0.0, f64::max);
            let tolerance = PATH_TOLERANCE * (cg / WELL_CONDITIONED).max(1.0);
            if cg <= WELL_CONDITIONED {
                report.path_well_conditioned += 1;
                report.worst_path_difference = report.worst_path_difference.max(d);
            }
            if d.is_nan() || d > tolerance {
                report.fail(|| {
                    format!(
                        "{name} at x = {x:?}, t = {t}: fused {f:?}, general {g:?} (condition {cg:e})"
                    )
                });
            }
        }
        (Err(ControlError::SingularFrame { .. }), Err(ControlError::SingularFrame { .. })) => {}
        (f, g) => report.fail(|| format!("{name} at x = {x:?}: fused {f:?}, general {g:?}")),
    }
}
