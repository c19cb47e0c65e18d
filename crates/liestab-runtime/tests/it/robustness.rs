//! Bad inputs are typed errors, never `Ok(NaN)`, a panic or a hang: times, step
//! counts, overflowing amplitudes, huge scales, mismatched slices. The system is the unicycle
//! of `common.rs`.

use liestab_runtime::frequency::{validate, ColumnFrequency, FrequencyError, ResonanceRule};
use liestab_runtime::{ControlError, Controller, Integrator};
use nalgebra::SVector;

use crate::common::Unicycle;

fn x0() -> SVector<f64, 3> {
    SVector::from([1.0, -0.5, 0.3])
}

#[test]
fn build_needs_no_float_annotation() {
    // f64 without `::<f64>`; other types with `build_in`.
    assert!(Controller::builder(Unicycle).eps(-1.0).build().is_err());
    let c = Controller::builder(Unicycle).build().unwrap();
    assert_eq!(c.eps(), 0.1f64);
    let c32 = Controller::builder(Unicycle).build_in::<f32>().unwrap();
    assert!(c32.inputs(0.0f32, &x0().cast::<f32>()).is_ok());
}

#[test]
fn non_finite_or_absurd_times_are_typed_errors() {
    let c = Controller::builder(Unicycle).build().unwrap();
    for t in [f64::NAN, f64::INFINITY, 1e308, 1e20] {
        match c.sample(t, &x0()) {
            Err(ControlError::InvalidTime { .. }) => {}
            other => panic!("sample({t}): {other:?}"),
        }
        assert!(matches!(c.inputs(t, &x0()), Err(ControlError::InvalidTime { .. })), "{t}");
        assert!(matches!(c.control_rhs(t, &x0()), Err(ControlError::InvalidTime { .. })), "{t}");
    }
    // Ordinary times still work, and what comes back is finite.
    let s = c.sample(1e6, &x0()).unwrap();
    assert!(s.next_time().is_finite());
    let e = c.inputs(f64::NAN, &x0()).unwrap_err().to_string();
    assert!(e.contains("time"), "{e}");
}

#[test]
fn overflowing_amplitudes_are_errors_not_nan() {
    // a = -gamma F^{-1} (x - x*) is finite, but the degree-2 amplitude
    // 2 sqrt(pi kappa |a| / eps) overflows.
    let c = Controller::builder(Unicycle).gamma(1e307).eps(0.1).build().unwrap();
    let x = SVector::from([10.0, 10.0, 0.5]);
    assert!(c.coefficients_general(0.0, &x).map_or(true, |a| a.iter().all(|v| v.is_finite())));
    let got = c.inputs(0.01, &x);
    assert!(matches!(got, Err(ControlError::Overflow { .. })), "inputs: {got:?}");
    let got = c.control_rhs(0.01, &x);
    assert!(matches!(got, Err(ControlError::Overflow { .. })), "control_rhs: {got:?}");
    assert!(c.sample(0.0, &x).is_err());
    // In f32: gamma = 1e37.
    let c32 = Controller::builder(Unicycle).gamma(1e37).build_in::<f32>().unwrap();
    let got = c32.inputs(0.01, &x.cast::<f32>());
    assert!(matches!(got, Err(ControlError::Overflow { .. })), "f32 inputs: {got:?}");
}

#[test]
fn the_lean_loop_refuses_bad_step_counts_and_non_finite_results() {
    let c = Controller::builder(Unicycle).build().unwrap();
    let none = |_t: f64, _x: &SVector<f64, 3>| SVector::zeros();
    let zero = |_t: f64| SVector::<f64, 2>::zeros();
    let e = c.rk4_final_state(x0(), 1.0, 0, none, zero).unwrap_err();
    assert!(matches!(e, ControlError::InvalidSteps { steps: 0, .. }), "{e:?}");
    // usize::MAX steps would run for ever: refused like the simulation's step limit.
    let e = c.rk4_final_state(x0(), 1.0, usize::MAX, none, zero).unwrap_err();
    assert!(matches!(e, ControlError::InvalidSteps { .. }), "{e:?}");
    // NaN input errors at t_end only: the final state is checked.
    let late_nan = |t: f64| {
        if t >= 1.0 {
            SVector::from([f64::NAN, 0.0])
        } else {
            SVector::zeros()
        }
    };
    let e = c.rk4_final_state(x0(), 1.0, 40, none, late_nan).unwrap_err();
    assert!(matches!(e, ControlError::NonFiniteState { .. }), "{e:?}");
    // A valid run is still Ok.
    let x = c.rk4_final_state(x0(), 1.0, 40, none, zero).unwrap();
    assert!(x.iter().all(|v| v.is_finite()));
}

#[test]
fn errors_at_a_huge_scale_do_not_overflow() {
    // Far from a target at 1e200: |x - x*| = 1e200 * sqrt(2), not inf.
    let target = SVector::from([1e200, -1e200, 0.0]);
    let c = Controller::builder(Unicycle).target(target).build().unwrap();
    // RK4: an absolute tolerance of 1e-12 means nothing at this scale.
    let tr = c.simulate(SVector::zeros(), 10.0).integrator(Integrator::rk4()).run().unwrap();
    let e0 = tr.errors()[0];
    assert!((e0 / (1e200 * 2f64.sqrt()) - 1.0).abs() < 1e-12, "{e0}");
    // The errors' norm does not overflow at any sample, not only at the end (a non-finite
    // state would have failed the run). Whether it converges is not asked: at this scale the
    // heading winds by ~1e85 rad, which no step resolves, so the error's course depends on the
    // last bits of every sine.
    assert!(tr.errors().iter().all(|e| e.is_finite()), "{:?}", tr.errors());
}

#[test]
fn validate_refuses_mismatched_slices() {
    let f = [ColumnFrequency::None, ColumnFrequency::None, ColumnFrequency::Degree2(1)];
    let e = validate(&f, &["roll", "turn"], ResonanceRule::default()).unwrap_err();
    assert_eq!(e, FrequencyError::MismatchedNames { frequencies: 3, names: 2 });
    assert!(validate(&f, &["roll", "turn", "[roll, turn]"], ResonanceRule::default()).is_ok());
}

/// `?` in `main` prints a `RunError` with `Debug`: the error and a summary of the trajectory,
/// not every recorded sample.
#[test]
fn a_run_error_debugs_as_the_error_and_a_summary() {
    let c = Controller::builder(Unicycle).build().unwrap();
    let away = |t: f64, _x: &SVector<f64, 3>| SVector::from([t * t, 0.0, 0.0]);
    let e = c.simulate(x0(), 20.0).drift(away).norm_bound(8.0).run().unwrap_err();
    let tr = e.trajectory().unwrap();
    let (n, (last, _)) = (tr.times.len(), tr.last().unwrap());
    assert!(n > 100 && tr.steps > 100, "{n} samples, {} steps", tr.steps);
    let debug = format!("{e:?}");
    assert!(debug.starts_with("Interrupted { error: NormBound { bound: 8.0, t: "), "{debug}");
    let message = format!("message: {e}, ");
    assert!(debug.contains(&message), "{debug}");
    let summary = format!(
        "trajectory: {n} samples, t = 0 to {last}, {} steps (read them with \
         RunError::trajectory) }}",
        tr.steps
    );
    assert!(debug.ends_with(&summary), "{debug}");
    assert!(debug.len() < 600, "{} bytes: {debug}", debug.len());
    // A setting error has no trajectory.
    let e = c.simulate(x0(), f64::NAN).run().unwrap_err();
    assert!(format!("{e:?}").starts_with("Invalid(SettingsError {"), "{e:?}");
}
