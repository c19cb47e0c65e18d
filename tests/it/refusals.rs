//! Where the control law refuses a run: the exact error and the stage at which each run stops,
//! pinned for every closed loop (continuous and sampled feedback under RK4 and
//! Dormand-Prince, and the lean RK4 loop), so that cheaper checks refuse the same runs at the
//! same step (issue 32). Each refusal is also re-derived: the stage state it names is refused
//! by `coefficients` with the same error, and (in continuous feedback, where each stage is
//! checked) the last accepted state is not.

use liestab::models::UnderwaterVehicle;
use liestab::nalgebra::SVector;
use liestab::{ControlError, Controller, Feedback, Integrator, SimError};

type V6 = SVector<f64, 6>;
type Auv = Controller<UnderwaterVehicle, 6, 4, f64>;

/// A closed loop that can refuse a run.
#[derive(Clone, Copy, Debug)]
enum Loop {
    /// A simulation under fixed-step RK4 (the default steps: 32 per period of 0.1).
    Rk4(Feedback),
    /// A simulation under Dormand-Prince at rtol 1e-8.
    Dp(Feedback),
    /// `rk4_final_state` with 32 steps per period.
    Lean,
}

const CONTINUOUS: Loop = Loop::Rk4(Feedback::Continuous);
const SAMPLED: Loop = Loop::Rk4(Feedback::Sampled);
const DP_CONTINUOUS: Loop = Loop::Dp(Feedback::Continuous);
const DP_SAMPLED: Loop = Loop::Dp(Feedback::Sampled);

/// How a run was refused: the law's error and, for a simulation, the last accepted time and
/// state.
struct Refusal {
    error: ControlError<6>,
    accepted: Option<(f64, V6)>,
}

/// Runs `c` from `x0` to `t_end` under `drift` in `lp`; the refusal, or a panic if the run
/// ends any other way.
fn refusal(c: &Auv, lp: Loop, x0: V6, t_end: f64, drift: fn(f64, &V6) -> V6) -> Refusal {
    let sim = |feedback, integrator| {
        let e = c
            .simulate(x0, t_end)
            .drift(drift)
            .feedback(feedback)
            .integrator(integrator)
            .run()
            .expect_err("the run is refused");
        match e.sim_error() {
            Some(SimError::Control { error, t, x }) => {
                Refusal { error: error.clone(), accepted: Some((*t, *x)) }
            }
            other => panic!("{lp:?}: not refused by the law: {other:?}"),
        }
    };
    match lp {
        Loop::Rk4(feedback) => sim(feedback, Integrator::rk4()),
        Loop::Dp(feedback) => sim(feedback, Integrator::dormand_prince(1e-8, 1e-10)),
        Loop::Lean => {
            let steps = (t_end / 0.1 * 32.0).round() as usize;
            let r = c.rk4_final_state(x0, t_end, steps, drift, |_| SVector::zeros());
            Refusal { error: r.expect_err("the run is refused"), accepted: None }
        }
    }
}

/// The time and state that `error` names.
fn at(error: &ControlError<6>) -> (f64, V6) {
    match error {
        ControlError::SingularFrame { t, x, .. }
        | ControlError::NonFiniteState { t, x }
        | ControlError::Overflow { t, x } => (*t, *x),
        other => panic!("not a refusal of a state: {other:?}"),
    }
}

/// Checks `r` against the pinned stage time `t` and, for a simulation, last accepted time
/// `accepted` (exact: both are times of the integrator's grid or of its accepted steps), and
/// re-derives the error from the state it names.
fn check(c: &Auv, lp: Loop, r: &Refusal, t: f64, accepted: f64) {
    let (ts, xs) = at(&r.error);
    assert_eq!(ts, t, "{lp:?}: refused at another time: {:?}", r.error);
    // Debug strings compare NaN states as equal.
    let again = c.coefficients(ts, &xs).expect_err("the named state is refused");
    assert_eq!(format!("{again:?}"), format!("{:?}", r.error), "{lp:?}");
    // The fused right-hand side of continuous feedback refuses it the same way.
    let fused = c.control_rhs(ts, &xs).expect_err("the named state is refused");
    assert_eq!(format!("{fused:?}"), format!("{:?}", r.error), "{lp:?}");
    if let Some((ta, xa)) = r.accepted {
        assert_eq!(ta, accepted, "{lp:?}: last accepted time");
        let continuous =
            matches!(lp, Loop::Rk4(Feedback::Continuous) | Loop::Dp(Feedback::Continuous));
        if continuous && ta < ts && xa.iter().all(|v| v.is_finite()) {
            assert!(c.coefficients(ta, &xa).is_ok(), "{lp:?}: the last accepted state is refused");
        }
    }
}

/// The lean loop stops with the error of the simulation under RK4 (continuous feedback), to
/// the bit: the same steps, the same stages.
fn lean_as_simulation(c: &Auv, x0: V6, t_end: f64, drift: fn(f64, &V6) -> V6) {
    let lean = refusal(c, Loop::Lean, x0, t_end, drift).error;
    let sim = refusal(c, CONTINUOUS, x0, t_end, drift).error;
    assert_eq!(format!("{lean:?}"), format!("{sim:?}"));
}

/// Relative closeness of pinned values that depend on rounding (states, estimates).
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.abs()
}

/// The vehicle whose frame is refused above a condition estimate of 3 (`|x5|` beyond about
/// 1.23 rad), and a drift that turns its pitch `x5` towards `pi / 2`, where `det F = 1 / cos x5`
/// blows up.
fn pitch_limited() -> Auv {
    Controller::builder(UnderwaterVehicle).gamma(0.1).max_condition(3.0).build().unwrap()
}

fn pitch_up(_t: f64, _x: &V6) -> V6 {
    V6::from([0.0, 0.0, 0.0, 0.0, 2.0, 0.0])
}

#[test]
fn a_frame_beyond_max_condition_is_refused_at_the_same_stage_in_every_loop() {
    let c = pitch_limited();
    // (loop, stage time, last accepted time, x5 there, condition estimate)
    let pinned: [(Loop, f64, f64, f64, f64); 5] = [
        // Step 199 (of h = 0.1 / 32), a middle stage.
        (
            CONTINUOUS,
            0.6234375000000001,
            0.6218750000000001,
            1.2088030779569805,
            3.0194308088368498,
        ),
        // The 8th sample, t_7 = 7 eps: the frame is only evaluated at the samples.
        (SAMPLED, 0.7000000000000001, 0.7000000000000001, 1.3586930418602037, 4.8591123874799464),
        (DP_CONTINUOUS, 0.6225, 0.6125, 1.2070410939784875, 3.0074625683834033),
        (DP_SAMPLED, 0.7000000000000001, 0.7000000000000001, 1.3586930418602008, 4.859112387479884),
        // As the simulation under RK4.
        (Loop::Lean, 0.6234375000000001, 0.0, 1.2088030779569805, 3.0194308088368498),
    ];
    for (lp, t, accepted, x5, condition) in pinned {
        let r = refusal(&c, lp, V6::zeros(), 5.0, pitch_up);
        let ControlError::SingularFrame { x, condition: k, max_condition, .. } = &r.error else {
            panic!("{lp:?}: {:?}", r.error)
        };
        assert!(
            *max_condition == 3.0 && close(*k, condition) && close(x[4], x5),
            "{lp:?}: {:?}",
            r.error
        );
        check(&c, lp, &r, t, accepted);
    }
    lean_as_simulation(&c, V6::zeros(), 5.0, pitch_up);
}

/// A drift that is finite up to `t = 0.5` and NaN after: the first stage beyond sees a NaN
/// state.
fn nan_after_half(t: f64, _x: &V6) -> V6 {
    if t > 0.5 {
        V6::repeat(f64::NAN)
    } else {
        V6::zeros()
    }
}

#[test]
fn a_non_finite_state_is_refused_at_the_same_stage_in_every_loop() {
    let c = pitch_limited();
    // (loop, stage time, last accepted time)
    let pinned: [(Loop, f64, f64); 5] = [
        // The first stage of step 160 (t_160 = 0.5) after the last finite one.
        (CONTINUOUS, 0.5015625, 0.5),
        (SAMPLED, 0.5015625, 0.5),
        (DP_CONTINUOUS, 0.50375, 0.5),
        (DP_SAMPLED, 0.50375, 0.5),
        (Loop::Lean, 0.5015625, 0.0),
    ];
    for (lp, t, accepted) in pinned {
        let r = refusal(&c, lp, V6::zeros(), 5.0, nan_after_half);
        let ControlError::NonFiniteState { x, .. } = &r.error else {
            panic!("{lp:?}: {:?}", r.error)
        };
        assert!(x.iter().all(|v| v.is_nan()), "{lp:?}: {x}");
        check(&c, lp, &r, t, accepted);
    }
    // An infinite start is refused at t = 0, before any step.
    let inf = V6::from([f64::INFINITY, 0.0, 0.0, 0.0, 0.0, 0.0]);
    for lp in [CONTINUOUS, SAMPLED, DP_CONTINUOUS, DP_SAMPLED, Loop::Lean] {
        let r = refusal(&c, lp, inf, 5.0, |_, _| V6::zeros());
        assert!(matches!(r.error, ControlError::NonFiniteState { x, .. } if x == inf), "{lp:?}");
        check(&c, lp, &r, 0.0, 0.0);
    }
    lean_as_simulation(&c, V6::zeros(), 5.0, nan_after_half);
    // A drift infinite only at t = 0.5, the last stage of step 159: every stage of that step
    // passes the law, the step's result does not, and the lean loop refuses it in the first
    // stage of step 160 (the simulations stop at the non-finite state before the law sees it).
    let kick = |t: f64, _x: &V6| if t == 0.5 { V6::repeat(f64::INFINITY) } else { V6::zeros() };
    let r = c.rk4_final_state(V6::zeros(), 5.0, 1600, kick, |_| SVector::zeros());
    match r {
        Err(ControlError::NonFiniteState { t, x }) => {
            assert!(t == 0.5 && x.iter().all(|v| v.is_infinite()), "{t}, {x}")
        }
        other => panic!("{other:?}"),
    }
}

/// A strong gain and a drift that grows the depth `x3` ten-fold per 0.23 s from `1e300`:
/// the coefficient of the bracket column `[f1, f4]` stays finite while its product with the
/// amplitude constant overflows.
fn strong() -> Auv {
    Controller::builder(UnderwaterVehicle).gamma(10.0).build().unwrap()
}

fn dive(_t: f64, x: &V6) -> V6 {
    V6::from([0.0, 0.0, 10.0 * x[2], 0.0, 0.0, 0.0])
}

#[test]
fn an_overflowing_law_is_refused_at_the_same_stage_in_every_loop() {
    let c = strong();
    let x0 = V6::from([0.0, 0.0, 1e300, 0.0, 0.0, 0.0]);
    // (loop, stage time, last accepted time, x3 there). Dormand-Prince is left out: its
    // absolute tolerance makes it refuse such states as a step-size underflow first.
    let pinned: [(Loop, f64, f64, f64); 3] = [
        // Step 851 (of h = 0.1 / 32), a middle stage.
        (CONTINUOUS, 2.6609375, 2.6593750000000003, 6.032986657378055e305),
        // The 15th sample, t_14 = 14 eps.
        (SAMPLED, 1.4000000000000001, 1.4000000000000001, 1.0948449840023119e306),
        (Loop::Lean, 2.6609375, 0.0, 6.032986657378055e305),
    ];
    for (lp, t, accepted, x3) in pinned {
        let r = refusal(&c, lp, x0, 10.0, dive);
        let ControlError::Overflow { x, .. } = &r.error else { panic!("{lp:?}: {:?}", r.error) };
        assert!(close(x[2], x3) && x.iter().all(|v| v.is_finite()), "{lp:?}: {x}");
        check(&c, lp, &r, t, accepted);
    }
    lean_as_simulation(&c, x0, 10.0, dive);
}
