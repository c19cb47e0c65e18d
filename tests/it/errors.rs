//! Every error variant's payload: runs stop with the last accepted time and state, the control
//! law's failure keeps the (stage) state where it was evaluated, and extreme settings are typed
//! errors instead of panics.

use liestab::models::{Hovercraft, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{
    BuildError, ControlAffine, ControlError, Controller, Feedback, Integrator, RunError,
    SettingsError, SimError, MAX_KAPPA,
};

type V3 = SVector<f64, 3>;

/// Checks that the interrupted trajectory ends at or before the last accepted state.
fn last_record_before<const N: usize, const M: usize>(e: &RunError<N, M>, t: f64) {
    let tr = e.trajectory().expect("it ran");
    assert!(tr.times.last().is_some_and(|&tl| tl <= t), "{:?} > {t}", tr.times.last());
}

#[test]
fn a_non_finite_stage_reports_its_state_and_the_last_accepted_one() {
    let c = Controller::builder(Hovercraft).build().unwrap();
    // The drift is finite up to t = 0.5 and NaN after: the first stage beyond sees a NaN state.
    let drift = |t: f64, _x: &V3| if t > 0.5 { V3::repeat(f64::NAN) } else { V3::zeros() };
    for feedback in [Feedback::Sampled, Feedback::Continuous] {
        let e = c
            .simulate(V3::new(0.3, 0.2, 0.1), 2.0)
            .drift(drift)
            .feedback(feedback)
            .integrator(Integrator::Rk4 { steps_per_period: Some(10) })
            .run()
            .unwrap_err();
        match e.sim_error() {
            Some(SimError::Control {
                error: ControlError::NonFiniteState { t: ts, x: xs },
                t,
                x,
            }) => {
                assert!(x.iter().all(|v| v.is_finite()), "last accepted state {x}");
                assert!(xs.iter().any(|v| v.is_nan()), "stage state {xs}");
                assert!(*t <= 0.5 + 1e-12 && *t > 0.5 - 0.01 - 1e-12, "last accepted t = {t}");
                assert!(*ts > *t && *ts <= *t + 0.01 + 1e-12, "stage t = {ts}");
                last_record_before(&e, *t);
            }
            other => panic!("{feedback:?}: {other:?}"),
        }
    }
}

#[test]
fn a_frame_singular_inside_a_stage_reports_the_last_accepted_state() {
    // A drift turns the vehicle's pitch x5 towards pi/2, where det F = 1 / cos x5 blows up.
    let c = Controller::builder(UnderwaterVehicle).gamma(0.1).max_condition(1e3).build().unwrap();
    let drift = |_t: f64, _x: &SVector<f64, 6>| SVector::from([0.0, 0.0, 0.0, 0.0, 2.0, 0.0]);
    let e = c
        .simulate(SVector::zeros(), 5.0)
        .drift(drift)
        .feedback(Feedback::Continuous)
        .integrator(Integrator::rk4())
        .run()
        .unwrap_err();
    match e.sim_error() {
        Some(SimError::Control {
            error: ControlError::SingularFrame { t: ts, x: xs, condition, .. },
            t,
            x,
        }) => {
            assert!(*condition > 1e3, "{condition}");
            assert!(*ts >= *t && *ts - *t <= 0.1 / 32.0 + 1e-12, "stage t = {ts}, accepted {t}");
            assert!(xs[4] > x[4], "the stage went further: {} vs {}", xs[4], x[4]);
            // The last accepted state is still acceptable to the control law.
            assert!(c.coefficients(*t, x).is_ok());
            last_record_before(&e, *t);
        }
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("; last accepted state at t = "), "{e}");
}

#[test]
fn leaving_bounds_and_blowing_up_keep_the_last_accepted_state() {
    let c = Controller::builder(Hovercraft).build().unwrap();
    let x0 = V3::new(0.3, 0.2, 0.1);
    let push = |_t: f64, _x: &V3| V3::new(5.0, 0.0, 0.0);
    let e = c.simulate(x0, 5.0).drift(push).norm_bound(2.0).run().unwrap_err();
    match e.sim_error() {
        Some(SimError::NormBound { bound, t, x }) => {
            assert_eq!(*bound, 2.0);
            assert!(x.norm() <= 2.0 && x.norm() > 1.5, "{x}");
            assert!(*t > 0.0 && *t < 1.0);
            last_record_before(&e, *t);
        }
        other => panic!("{other:?}"),
    }
    let e = c.simulate(x0, 5.0).drift(push).domain(|x| x[0] < 1.0).run().unwrap_err();
    match e.sim_error() {
        Some(SimError::LeftDomain { t, x }) => {
            assert!(x[0] < 1.0 && x[0] > 0.5, "{x}");
            last_record_before(&e, *t);
        }
        other => panic!("{other:?}"),
    }
    // xdot = x1^2 in the first entry blows up at t = 1 / x1(0).
    let blow = |_t: f64, x: &V3| V3::new(1e3 * x[0] * x[0], 0.0, 0.0);
    let e = c
        .simulate(V3::new(1.0, 0.0, 0.0), 1.0)
        .drift(blow)
        .integrator(Integrator::Rk4 { steps_per_period: Some(4) })
        .run()
        .unwrap_err();
    let (t, x) = e.sim_error().expect("ran").last_good();
    // RK4 steps over the pole with huge but finite values until one overflows.
    assert!(
        matches!(
            e.sim_error(),
            Some(SimError::Control { error: ControlError::NonFiniteState { .. }, .. })
        ),
        "{e}"
    );
    assert!(x.iter().all(|v| v.is_finite()) && t > 0.0, "t = {t}, x = {x}");
    assert!(e.to_string().contains("last accepted state at t = 0.05: x = (1.188"), "{e}");
    let e = c.simulate(V3::new(1.0, 0.0, 0.0), 1.0).drift(blow).run().unwrap_err();
    match e.sim_error() {
        Some(SimError::StepSizeUnderflow { h, t, x }) => {
            assert!(*h < 1e-13 && *t > 9e-4 && *t < 1.1e-3, "h = {h}, t = {t}");
            assert!(x[0] > 1e3, "{x}");
        }
        Some(SimError::NonFinite { t, x }) => {
            assert!(*t > 9e-4 && *t < 1.1e-3 && x[0].is_finite(), "t = {t}, {x}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn extreme_settings_are_typed_errors() {
    let e = Controller::builder(Hovercraft).degree2_frequencies([u32::MAX]).build().unwrap_err();
    assert_eq!(
        e.to_string(),
        format!(
            "kappa = {} of column [thrust, turn] exceeds the largest accepted value {MAX_KAPPA}",
            u32::MAX
        )
    );
    let e = Controller::builder(Hovercraft)
        .degree2_frequencies([u32::MAX])
        .unchecked_frequencies()
        .build()
        .unwrap_err();
    assert!(e.to_string().contains("exceeds the largest accepted value"), "{e}");
    let c = Controller::builder(Hovercraft).build().unwrap();
    let x0 = V3::new(0.3, 0.2, 0.1);
    let e = c.simulate(x0, 1e300).record_every(1e-10).run().unwrap_err();
    assert!(matches!(e, RunError::Invalid(SettingsError { name: "record_every", .. })), "{e}");
    assert_eq!(
        e.to_string(),
        "invalid setting record_every = 0.0000000001: the run would record more than 1e8 states"
    );
    let e = c.simulate(x0, 1e300).run().unwrap_err();
    assert!(matches!(e, RunError::Invalid(SettingsError { .. })), "{e}");
    let e =
        c.simulate(x0, 1e9).record_every(100.0).integrator(Integrator::rk4()).run().unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid setting t_end = 1000000000: the run would take more than 1e11 RK4 steps"
    );
    for bad in [f64::NAN, -1.0, f64::INFINITY] {
        let e = c.simulate(x0, 1.0).record_every(bad).run().unwrap_err();
        assert!(matches!(e, RunError::Invalid(SettingsError { .. })), "{e}");
    }
}

#[test]
fn a_nan_state_is_not_a_singular_frame() {
    let c = Controller::builder(Hovercraft).build().unwrap();
    let x = V3::new(f64::NAN, 0.0, 0.0);
    let frame = c.system().frame(&V3::zeros());
    match c.coefficients_with_frame(0.25, &x, &frame) {
        Err(ControlError::NonFiniteState { t, x: at }) => {
            assert_eq!(t, 0.25);
            assert!(at[0].is_nan() && at[1] == 0.0);
        }
        other => panic!("{other:?}"),
    }
    let e = c.simulate(x, 1.0).run().unwrap_err();
    assert!(
        matches!(
            e.sim_error(),
            Some(SimError::Control { error: ControlError::NonFiniteState { .. }, t, .. })
                if *t == 0.0
        ),
        "{e}"
    );
}

/// The lean loop checks the time once for a run whose every stage time keeps the phase, and in
/// every evaluation otherwise: the first stage time that loses it is refused, as before.
#[test]
fn the_lean_loop_refuses_the_first_time_that_loses_the_phase() {
    let c = Controller::builder(UnderwaterVehicle).gamma(1.0).eps(0.1).build_in::<f32>().unwrap();
    // At the target the state stays there, whatever the step.
    let x0 = SVector::<f32, 6>::zeros();
    let none = |_t: f32, _x: &SVector<f32, 6>| SVector::zeros();
    let zero = |_t: f32| SVector::zeros();
    // 2^23 periods of 0.1 end near t = 838861: a run to 1e6 in 4 steps of 2.5e5 passes every
    // stage time up to 7.5e5 and refuses the next one, 8.75e5.
    match c.rk4_final_state(x0, 1e6, 4, none, zero) {
        Err(ControlError::InvalidTime { t, eps }) => {
            assert_eq!(t, 8.75e5);
            assert!((eps - 0.1).abs() < 1e-7, "{eps}");
        }
        other => panic!("{other:?}"),
    }
    for t_end in [f32::NAN, f32::INFINITY] {
        let e = c.rk4_final_state(x0, t_end, 4, none, zero).unwrap_err();
        assert!(matches!(e, ControlError::InvalidTime { .. }), "{t_end}: {e:?}");
    }
    // Within the limit the run goes through without a per-evaluation check of the time.
    assert_eq!(c.rk4_final_state(x0, 4e5, 4, none, zero), Ok(x0));
    // Nor of the state: the emitted solve's checks still refuse a NaN stage state as such.
    let nan_after = |t: f32, _x: &SVector<f32, 6>| {
        if t > 1.0 {
            SVector::repeat(f32::NAN)
        } else {
            SVector::zeros()
        }
    };
    match c.rk4_final_state(x0, 2.0, 4, nan_after, zero) {
        Err(ControlError::NonFiniteState { t, x }) => {
            // The drift is NaN from the stage at 1.25 on; the next stage (also at 1.25) sees it.
            assert_eq!(t, 1.25);
            assert!(x.iter().all(|v| v.is_nan()), "{x:?}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn review_findings_stay_fixed() {
    let c = Controller::builder(Hovercraft).build().unwrap();
    // A start outside the domain says so (it never was "inside").
    let e = c.simulate(V3::new(2.0, 0.0, 0.0), 1.0).domain(|x| x[0] < 1.0).run().unwrap_err();
    assert!(matches!(e.sim_error(), Some(SimError::StartOutsideDomain { .. })), "{e}");
    assert_eq!(e.to_string(), "the initial state x = (2, 0, 0) lies outside the domain");
    // The finer reference run gets a larger step budget than the run it checks.
    let tr = c
        .simulate(V3::new(0.3, 0.2, 0.1), 2.0)
        .integrator(Integrator::rk4())
        .max_steps(400)
        .estimate_error(true)
        .run()
        .unwrap();
    let est = tr.error_estimate.unwrap();
    assert!(est.final_deviation.is_finite() && est.reference_final_error.is_finite(), "{est:?}");
    // Starting at the target without drift: no deviation, no warning.
    let tr = c.simulate(V3::zeros(), 1.0).estimate_error(true).run().unwrap();
    assert!(!tr
        .diagnostics
        .iter()
        .any(|d| matches!(d, liestab::Diagnostic::InaccurateIntegration { .. })));
    // The finer integrator is never looser than the run.
    let fine = Integrator::dormand_prince(1e-14, 1e-18).finer(1);
    assert_eq!(fine, Integrator::DormandPrince { rtol: 1e-14, atol: 1e-18, max_step: None });
    // An adaptive run that could not end is refused.
    let e = c.simulate(V3::zeros(), 1e11).record_every(1e9).run().unwrap_err();
    assert!(e.to_string().contains("more than 1e11 steps"), "{e}");
    // max_condition must exceed 1; an infinite one still refuses a zero pivot at the target.
    let e = Controller::builder(Hovercraft).max_condition(0.5).build().unwrap_err();
    assert_eq!(e.to_string(), "invalid setting max_condition = 0.5: it must be greater than 1");
}

#[test]
fn a_steadily_growing_error_is_a_divergence() {
    use liestab::{Trajectory, Verdict};
    let traj = |errors: &dyn Fn(f64) -> f64| {
        let times: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect();
        let states = times.iter().map(|&t| V3::new(errors(t), 0.0, 0.0)).collect();
        Trajectory::<3, 2> {
            times,
            states,
            inputs: vec![],
            target: V3::zeros(),
            eps: 0.1,
            state_names: ["x", "y", "theta"],
            input_names: ["thrust", "turn"],
            steps: 0,
            rejected_steps: 0,
            rhs_evals: 0,
            integrator: Integrator::default(),
            error_estimate: None,
            peak_inputs: Default::default(),
            diagnostics: vec![],
        }
    };
    // From the target, growing linearly: diverged although nothing "ends above" a start > 0.
    assert!(traj(&|t| t).verdict().diverged());
    // Drops from 5 to 0.1, then grows linearly to 4: diverged.
    let v = traj(&|t| if t < 2.0 { 5.0 - 2.45 * t } else { 0.1 + 0.4875 * (t - 2.0) }).verdict();
    assert!(v.diverged(), "{v}");
    // A periodic error around a level, started at its peak: settled. (Started below its end,
    // the rule "ends above its start" would call it diverged.)
    let v = traj(&|t| 0.5 + 0.1 * (7.0 * t).cos()).verdict();
    assert!(matches!(v, Verdict::Settled { .. }), "{v}");
    // Exponential decay: converged.
    assert!(traj(&|t| 3.0 * (-2.0 * t).exp()).verdict().converged());
}

/// Parameters that are fine in `f64` but zero or infinite in `f32` are build errors, not a
/// silently wrong law.
#[test]
fn parameters_must_survive_the_conversion_to_the_float_type() {
    use liestab::models::UnderwaterVehicle;
    let b = || Controller::builder(UnderwaterVehicle);
    let name = |r: Result<Controller<UnderwaterVehicle, 6, 4, f32>, BuildError>| match r {
        Err(BuildError::InvalidSetting { name, reason, .. }) => {
            assert_eq!(reason, "it is zero or infinite in the controller's float type");
            name
        }
        other => panic!("expected InvalidSetting, got {other:?}"),
    };
    assert_eq!(name(b().eps(1e-46).build_in()), "eps");
    assert_eq!(name(b().eps(1e-39).build_in()), "1 / eps");
    assert_eq!(name(b().gamma(1e-50).build_in()), "gamma");
    assert_eq!(name(b().column_gains([1.0, 1.0, 1.0, 1.0, 1e39, 1.0]).build_in()), "column_gains");
    let far = SVector::from([1e39, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert_eq!(name(b().target(far).build_in()), "target");
    assert_eq!(name(b().eps(1e-38).build_in()), "the oscillation amplitude pi kappa / eps");
    // The same settings are fine in f64.
    assert!(b().eps(1e-39).build().is_ok());
    assert!(b().target(far).max_condition(f64::INFINITY).build().is_ok());
}

#[test]
fn a_nan_parameter_is_named_not_called_a_singular_frame() {
    let err = Controller::builder(liestab::models::Unicycle { r: f64::NAN }).build().unwrap_err();
    assert_eq!(
        err.to_string(),
        "the frame F(x) is not finite at the target x* = 0: column roll has NaN in state x; is \
         the parameter r NaN or infinite? (else the system's formulas overflow or divide by \
         zero there)"
    );
}
