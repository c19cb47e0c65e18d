//! The emitted fast path (`solve_frame`, `fused_rhs` through `Controller::control_rhs`)
//! against the runtime's general path (block LU, `inputs_from_coefficients`) on the models:
//! one source of truth for the control law.

use std::f64::consts::PI;

use liestab::models::{
    ChainedForm, FrontWheelCar, Hovercraft, RollingPenny, ThreeInputNilpotent, TwoTrailers,
    UnderwaterVehicle, Unicycle,
};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, ControlError, Controller, Feedback, Integrator};
use liestab_symbolic::rng::Sampler;

/// `control_rhs`, `coefficients` and the condition estimates of both paths at random states
/// and times (coordinates in `[-scale, scale]`, clamped into `|x[k]| < limit` when given).
pub(crate) fn paths_agree<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    scale: f64,
    clamp: Option<(usize, f64)>,
) -> usize {
    assert!(S::FUSED, "{:?} is not specialised", S::COLUMN_NAMES);
    let mut s = Sampler::default();
    let mut compared = 0;
    for _ in 0..500 {
        let mut x = SVector::<f64, N>::from_fn(|_, _| scale * (2.0 * s.unit() - 1.0));
        if let Some((k, limit)) = clamp {
            x[k] = x[k].clamp(-limit, limit);
        }
        let t = 20.0 * s.unit();
        let (general, fused) = c.condition_estimates(&x);
        let fused = fused.expect("specialised");
        assert!((fused - general).abs() <= 1e-12 * general, "x = {x}: {fused} vs {general}");
        let tolerance = 1e-12 * (general / 1e3).max(1.0);
        let close = |f: &[f64], g: &[f64]| {
            f.iter().zip(g).all(|(f, g)| (f - g).abs() <= tolerance * (1.0 + g.abs()))
        };
        // Control errors on the inputs enter the fused sum and the general f(x) (u + n) alike.
        let n = SVector::<f64, M>::from_fn(|_, _| 2.0 * s.unit() - 1.0);
        match (c.control_rhs_with_input_errors(t, &x, &n), c.control_rhs_general(t, &x, &n)) {
            (Ok(f), Ok(g)) => {
                assert!(close(f.as_slice(), g.as_slice()), "x = {x}, n = {n}: {f} vs {g}")
            }
            (Err(ControlError::SingularFrame { .. }), Err(ControlError::SingularFrame { .. })) => {}
            (f, g) => panic!("x = {x}, n = {n}: fused {f:?}, general {g:?}"),
        }
        match (c.control_rhs(t, &x), c.control_rhs_general(t, &x, &SVector::zeros())) {
            (Ok(f), Ok(g)) => {
                assert!(close(f.as_slice(), g.as_slice()), "x = {x}, t = {t}: {f} vs {g}");
                compared += 1;
            }
            (
                Err(ControlError::SingularFrame { condition: a, .. }),
                Err(ControlError::SingularFrame { condition: b, .. }),
            ) => assert!((a - b).abs() <= 1e-9 * b || a == b, "{a} vs {b}"),
            (f, g) => panic!("x = {x}: fused {f:?}, general {g:?}"),
        }
        let (a, b) = (c.coefficients(t, &x), c.coefficients_general(t, &x));
        match (a, b) {
            (Ok(a), Ok(b)) => assert!(close(a.as_slice(), b.as_slice()), "x = {x}: {a} vs {b}"),
            (Err(ControlError::SingularFrame { .. }), Err(ControlError::SingularFrame { .. })) => {}
            (a, b) => panic!("x = {x}: fused {a:?}, general {b:?}"),
        }
    }
    compared
}

#[test]
fn every_model_is_specialised_and_both_paths_agree() {
    let auv = Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(0.1)
        .degree2_frequencies([1, 2])
        .build()
        .expect("valid");
    // Inside the domain |x5| < pi/2, up to condition estimates of about 1e5.
    assert_eq!(paths_agree(&auv, 3.0, Some((4, 1.5))), 500);
    let car = Controller::builder(FrontWheelCar)
        .column_gains([15.0, 15.0, 15.0 / 7.0, 3.0])
        .eps(0.5)
        .degree2_frequencies([7])
        .degree3_frequencies([(1, 4)])
        .build()
        .expect("valid");
    assert_eq!(paths_agree(&car, 4.0, None), 500);
    macro_rules! defaults {
        ($sys:expr) => {
            paths_agree(&Controller::builder($sys).build().expect("valid"), 3.0, None)
        };
    }
    assert_eq!(defaults!(Unicycle { r: 0.5 }), 500);
    assert_eq!(defaults!(ChainedForm), 500);
    assert_eq!(defaults!(ThreeInputNilpotent), 500);
    assert_eq!(defaults!(RollingPenny { r: 0.5 }), 500);
    assert_eq!(defaults!(Hovercraft), 500);
    // With its parameters: symbolic blocks beside an LU block (rows x4, x5).
    let trailers = Controller::builder(TwoTrailers::PAPER).build().expect("valid");
    assert_eq!(paths_agree(&trailers, 1.0, None), 500);
}

#[test]
fn the_vehicle_blocks_are_the_closed_forms() {
    // Rotation block, Euler-rate block, and the row of f2 = e4 (docs/paper-notes.md:
    // det F = 1 / cos x5 up to the sign of the block permutation).
    assert_eq!(UnderwaterVehicle::BLOCK_DETERMINANTS, ["-1", "-1/cos(x5)", "1"]);
    const { assert!(FrontWheelCar::FUSED) };
    // The unicycle's frame (roll, turn, [roll, turn]) has det r^2 in total.
    assert_eq!(Unicycle::BLOCK_DETERMINANTS, ["powi(r, 2)", "1"]);
}

#[test]
fn both_paths_refuse_the_singular_vehicle_frame_alike() {
    let c = Controller::builder(UnderwaterVehicle).gamma(1.0).eps(0.1).build().expect("valid");
    // At x5 = pi/2 (cos x5 = 6e-17 in f64) the condition estimate is about 1e16.
    let x = SVector::<f64, 6>::from([0.3, -0.2, 0.1, 0.4, PI / 2.0, 0.2]);
    let refused = |r: Result<SVector<f64, 6>, ControlError<6>>| match r {
        Err(ControlError::SingularFrame { condition, max_condition, .. }) => {
            assert!(condition > max_condition);
            condition
        }
        other => panic!("not refused: {other:?}"),
    };
    let (f, g) = (
        refused(c.control_rhs(0.3, &x)),
        refused(c.control_rhs_general(0.3, &x, &SVector::zeros())),
    );
    assert!(f > 1e15 && (f - g).abs() <= 1e-6 * g, "{f} vs {g}");
    let (f, g) = (refused(c.coefficients(0.3, &x)), refused(c.coefficients_general(0.3, &x)));
    assert!((f - g).abs() <= 1e-6 * g);
    // A tighter bound refuses a regular but poorly conditioned state on both paths.
    let tight = Controller::builder(UnderwaterVehicle).max_condition(2.0).build().expect("valid");
    let x = SVector::<f64, 6>::from([0.3, -0.2, 0.1, 0.4, 1.2, 0.2]);
    let (general, fused) = tight.condition_estimates(&x);
    assert!(general > 2.0 && (fused.expect("fused") - general).abs() < 1e-12 * general);
    refused(tight.control_rhs(0.0, &x));
    refused(tight.control_rhs_general(0.0, &x, &SVector::zeros()));
    // A non-finite state is refused before any solve.
    let nan = SVector::<f64, 6>::from([f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!(matches!(c.control_rhs(0.0, &nan), Err(ControlError::NonFiniteState { .. })));
}

#[test]
fn the_lean_rk4_is_the_simulation_s_rk4() {
    let c = Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(0.1)
        .degree2_frequencies([1, 2])
        .build()
        .expect("valid");
    let x0 = SVector::<f64, 6>::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI]);
    let drift =
        |t: f64, _x: &SVector<f64, 6>| SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0]);
    // 2 s: 640 steps at 32 per period.
    let lean = c.rk4_final_state(x0, 2.0, 640, drift, |_| SVector::zeros()).expect("runs");
    let tr = c
        .simulate(x0, 2.0)
        .drift(drift)
        .feedback(Feedback::Continuous)
        .integrator(Integrator::Rk4 { steps_per_period: Some(32) })
        .record_every(2.0)
        .run()
        .expect("runs");
    let sim = tr.states.last().expect("final state");
    assert_eq!(tr.steps, 640);
    assert!((lean - sim).norm() < 1e-9 * (1.0 + sim.norm()), "{lean} vs {sim}");
    // The same loop in f32 (the controller converts its parameters once) stays within f32's
    // accuracy of the f64 loop over this horizon.
    let c32 = Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(0.1)
        .degree2_frequencies([1, 2])
        .build_in::<f32>()
        .expect("valid");
    let lean32 = c32
        .rk4_final_state(
            x0.map(|v| v as f32),
            2.0,
            640,
            |t: f32, _x: &SVector<f32, 6>| SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0]),
            |_| SVector::zeros(),
        )
        .expect("runs");
    let diff = (lean32.map(f64::from) - lean).norm();
    assert!(diff < 1e-2 * (1.0 + lean.norm()), "f32 {lean32} vs f64 {lean}: {diff}");
}

#[test]
fn control_errors_on_the_inputs_are_the_drift_through_the_fields() {
    // Fig. 2: n = (2 cos 10 pi t, sin 20 pi t) as input errors, or as the drift f(x) n.
    let c = Controller::builder(FrontWheelCar)
        .column_gains([15.0, 15.0, 15.0 / 7.0, 3.0])
        .eps(0.5)
        .degree2_frequencies([7])
        .degree3_frequencies([(1, 4)])
        .build()
        .expect("valid");
    let x0 = SVector::<f64, 4>::from([5.0, 3.0, -PI / 2.0, PI / 4.0]);
    let n = |t: f64| SVector::<f64, 2>::new(2.0 * (10.0 * PI * t).cos(), (20.0 * PI * t).sin());
    let errors = c.rk4_final_state(x0, 2.0, 448, |_t, _x| SVector::zeros(), n).expect("runs");
    let drift = c
        .rk4_final_state(x0, 2.0, 448, |t, x| FrontWheelCar.fields(x) * n(t), |_| SVector::zeros())
        .expect("runs");
    assert!((errors - drift).norm() < 1e-9, "{errors} vs {drift}");
    // The simulation API with input errors is the same run.
    let tr = c
        .simulate(x0, 2.0)
        .input_errors(&n)
        .feedback(Feedback::Continuous)
        .integrator(Integrator::rk4())
        .record_every(2.0)
        .run()
        .expect("runs");
    assert_eq!(tr.steps, 448);
    let sim = tr.states.last().expect("final state");
    assert!((sim - drift).norm() < 1e-9, "{sim} vs {drift}");
    // And they matter: without them the run ends elsewhere.
    let none = c
        .rk4_final_state(x0, 2.0, 448, |_t, _x| SVector::zeros(), |_| SVector::zeros())
        .expect("runs");
    assert!((none - drift).norm() > 1e-3);
}
