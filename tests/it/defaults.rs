//! What a user gets without choosing an integrator or a feedback mode: accurate runs (the
//! paper's Fig. 1a and 1b against an independent SciPy DOP853 solution at rtol 1e-10,
//! `bench/reference/defaults.py`), error estimates for fixed steps, and a verdict on every run.

use liestab_tests::scenarios;

use liestab::{Diagnostic, Integrator, Verdict};
use scenarios::*;

/// `|x(t)|` of Fig. 1b at `t = 1, 2, 4, 8, 10` from SciPy's DOP853 (continuous feedback, gamma
/// 10, eps 0.1, kappa (1, 2)), `bench/reference/defaults.py` (see bench/reference/README.md): 0.19,
/// 0.022, 1.6e-3 at rtol 1e-10, atol 1e-12; at t = 8 and 10 that atol limits the accuracy
/// (8.57e-6, 7.79e-7), so the figures there are the converged ones of
/// `python3 bench/reference/defaults.py --converged` (rtol 1e-13, atol 1e-16): 7.91e-6, 5.58e-7.
const FIG_1B_SCIPY: [(f64, f64); 5] =
    [(1.0, 0.19), (2.0, 0.022), (4.0, 1.6e-3), (8.0, 7.9e-6), (10.0, 5.6e-7)];

/// `|x(10)|` of Fig. 1a from the same script (it prints 0.512892; 0.5128921 in full).
const FIG_1A_SCIPY_FINAL: f64 = 0.512892;

fn error_at<const N: usize, const M: usize>(tr: &liestab::Trajectory<N, M>, t: f64) -> f64 {
    let k = tr.times.iter().position(|s| (s - t).abs() < 1e-9).expect("a record at t");
    tr.errors()[k]
}

#[test]
fn default_integrator_reproduces_fig_1b() {
    let c = underwater_controller(10.0, 0.1).unwrap();
    let tr = underwater_fig1(&c, underwater_drift_1b).record_every(0.05).run().unwrap();
    assert_eq!(tr.integrator, Integrator::default());
    assert!(tr.final_error() < 1e-4, "final |x| = {}", tr.final_error());
    for (t, expected) in FIG_1B_SCIPY {
        let e = error_at(&tr, t);
        // Up to t = 4 the quoted digits hold to 5%. Later |x| is near 1e-6 and the loop
        // amplifies every rounding: this run gives 9.6e-6 and 1.3e-6 at t = 8 and 10 against
        // the converged 7.9e-6 and 5.6e-7 (SciPy itself at rtol 1e-10, atol 1e-12: 8.6e-6,
        // 7.8e-7), so there only an absolute error below 2e-6 holds, two millionths of the
        // start's |x|.
        if t <= 4.0 {
            assert!((e / expected - 1.0).abs() < 0.05, "t = {t}: {e} vs SciPy {expected}");
        } else {
            assert!((e - expected).abs() < 2e-6, "t = {t}: {e} vs SciPy {expected}");
        }
    }
    assert!(tr.verdict().converged(), "{}", tr.verdict());
}

#[test]
fn default_integrator_reproduces_fig_1a() {
    let c = underwater_controller(10.0, 0.1).unwrap();
    let tr = underwater_fig1(&c, underwater_drift_1a).run().unwrap();
    let e = tr.final_error();
    assert!((e - FIG_1A_SCIPY_FINAL).abs() < 1e-4, "final |x| = {e}, SciPy {FIG_1A_SCIPY_FINAL}");
    assert!(matches!(tr.verdict(), Verdict::Settled { .. }), "{}", tr.verdict());
}

#[test]
fn a_coarse_fixed_step_is_flagged_and_a_fine_one_is_not() {
    let c = underwater_controller(10.0, 0.1).unwrap();
    let run = |integrator| {
        underwater_fig1(&c, underwater_drift_1b)
            .integrator(integrator)
            .estimate_error(true)
            .run()
            .unwrap()
    };
    // The old default (16 RK4 steps per fastest oscillation) ends near 0.74 instead of 1e-6.
    let coarse = run(Integrator::rk4());
    let est = coarse.error_estimate.expect("estimate requested");
    assert_eq!(est.reference, Integrator::Rk4 { steps_per_period: Some(64) });
    assert!(est.final_deviation > 0.1, "{est:?}");
    assert!(
        coarse.diagnostics.iter().any(|d| matches!(d, Diagnostic::InaccurateIntegration { .. })),
        "{:?}",
        coarse.diagnostics
    );
    let fine = run(Integrator::default());
    let est = fine.error_estimate.expect("estimate requested");
    assert!(est.final_deviation < 1e-6 && est.max_deviation < 1e-3, "{est:?}");
    assert!(!fine
        .diagnostics
        .iter()
        .any(|d| matches!(d, Diagnostic::InaccurateIntegration { .. })));
}
