//! The closed loops of Fig. 1a (underwater vehicle, gamma 10, eps 0.1, kappa (1, 2)) and of the
//! car (Fig. 2 with valid frequencies: gains (15, 15, 15/7, 3), eps 0.5, kappa (7; 1, 4)) over
//! 10 s, continuous feedback, fixed-step RK4 at liestab's default 16 steps per fastest
//! oscillation (3200 and 2240 steps). Three ways each: the simulation API (`simulate` with
//! `Integrator::Rk4`, records and checks included; the car's control errors as a drift
//! `f(x) n(t)` and, fourth, as `.input_errors(n)`, sharing the fields with the law), the lean
//! `Controller::rk4_final_state` (control errors as input errors), and the lean path in
//! `f32`; and sampled feedback through the simulation API (`Feedback::Sampled`: `a(x(t_j))`
//! at every `t_j = j eps`, held over the period; the car's control errors as input errors).
//! Prints the median
//! wall time of repeated runs and the final states as one JSON line, for `bench/peers/run.py`.
//!
//! `cargo run --release -p liestab-peers --bin closed_loop_rk4 -- REPEATS`

use std::f64::consts::PI;
use std::time::Instant;

use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, Feedback, Integrator, Real};

/// Sampled feedback within the theorem's `eps < 1 / gamma` (Fig. 1a's `gamma eps = 1` and
/// the car's `eps = 0.5` diverge when sampled): the vehicle at `gamma eps = 0.2`, the car at
/// `max gamma_j eps = 0.75`.
const AUV_SAMPLED_EPS: f64 = 0.02;
const CAR_SAMPLED_EPS: f64 = 0.05;

/// Median wall time of `repeats` calls of `run`, and the last result.
fn timed<R>(repeats: usize, mut run: impl FnMut() -> R) -> (f64, R) {
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let start = Instant::now();
        let r = run();
        times.push(start.elapsed().as_secs_f64());
        last = Some(r);
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], last.expect("one run"))
}

fn json(median: f64, final_state: &[f64], rhs_evals: usize) -> String {
    let xs: Vec<String> = final_state.iter().map(|v| format!("{v:.15e}")).collect();
    format!(
        "{{\"median_s\": {median:.6e}, \"rhs_evals\": {rhs_evals}, \"final\": [{}]}}",
        xs.join(", ")
    )
}

fn state<T: Real, const N: usize>(x: &SVector<T, N>) -> Vec<f64> {
    x.iter().map(|v| v.to_subset().unwrap_or(f64::NAN)).collect()
}

fn auv_controller<T: Real>(eps: f64) -> Controller<UnderwaterVehicle, 6, 4, T> {
    Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(eps)
        .degree2_frequencies([1, 2])
        .build_in()
        .expect("valid controller")
}

fn car_controller<T: Real>(eps: f64) -> Controller<FrontWheelCar, 4, 2, T> {
    Controller::builder(FrontWheelCar)
        .column_gains([15.0, 15.0, 15.0 / 7.0, 3.0])
        .eps(eps)
        .degree2_frequencies([7])
        .degree3_frequencies([(1, 4)])
        .build_in()
        .expect("valid controller")
}

/// Fig. 1a's drift `(0, 2, 5 sin t, 0, 0, 0)`.
fn auv_drift<T: Real>(t: T, _x: &SVector<T, 6>) -> SVector<T, 6> {
    let c = |v: f64| -> T { liestab::nalgebra::convert(v) };
    SVector::from([T::zero(), c(2.0), c(5.0) * t.sin(), T::zero(), T::zero(), T::zero()])
}

/// Fig. 2's control errors `(2 cos 10 pi t, sin 20 pi t)`.
fn car_errors<T: Real>(t: T) -> SVector<T, 2> {
    let c = |v: f64| -> T { liestab::nalgebra::convert(v) };
    SVector::from([c(2.0) * (c(10.0 * PI) * t).cos(), (c(20.0 * PI) * t).sin()])
}

fn main() {
    let repeats: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(51);
    let (auv_steps, car_steps) = (3200, 2240);
    // The same 16 steps per fastest oscillation at the sampled runs' shorter periods.
    let (auv_sampled_steps, car_sampled_steps) = (16_000, 22_400);

    let auv = auv_controller::<f64>(0.1);
    let auv32 = auv_controller::<f32>(0.1);
    let auv_sampled = auv_controller::<f64>(AUV_SAMPLED_EPS);
    let x0 = SVector::<f64, 6>::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI]);
    let (t_sim, run) = timed(repeats, || {
        auv.simulate(x0, 10.0)
            .drift(auv_drift::<f64>)
            .feedback(Feedback::Continuous)
            .integrator(Integrator::rk4())
            .record_every(10.0)
            .run()
            .expect("runs")
    });
    assert_eq!(run.steps, auv_steps);
    let sim_final = state(run.states.last().expect("recorded"));
    let (t_sampled, sampled) = timed(repeats, || {
        auv_sampled
            .simulate(x0, 10.0)
            .drift(auv_drift::<f64>)
            .feedback(Feedback::Sampled)
            .integrator(Integrator::rk4())
            .record_every(10.0)
            .run()
            .expect("runs")
    });
    assert_eq!(sampled.steps, auv_sampled_steps);
    let sampled_final = state(sampled.states.last().expect("recorded"));
    let (t_lean, lean) = timed(repeats, || {
        auv.rk4_final_state(x0, 10.0, auv_steps, auv_drift::<f64>, |_| SVector::zeros())
            .expect("runs")
    });
    let x0_32 = x0.map(|v| v as f32);
    let (t_32, lean32) = timed(repeats, || {
        auv32
            .rk4_final_state(x0_32, 10.0, auv_steps, auv_drift::<f32>, |_| SVector::zeros())
            .expect("runs")
    });
    let evals = 4 * auv_steps;
    let auv_json = format!(
        "{{\"f64\": {}, \"f64_sampled\": {}, \"f64_lean\": {}, \"f32\": {}}}",
        json(t_sim, &sim_final, run.rhs_evals),
        json(t_sampled, &sampled_final, sampled.rhs_evals),
        json(t_lean, &state(&lean), evals),
        json(t_32, &state(&lean32), evals)
    );

    let car = car_controller::<f64>(0.5);
    let car32 = car_controller::<f32>(0.5);
    let car_sampled = car_controller::<f64>(CAR_SAMPLED_EPS);
    let x0 = SVector::<f64, 4>::from([5.0, 3.0, -PI / 2.0, PI / 4.0]);
    let (t_sim, run) = timed(repeats, || {
        car.simulate(x0, 10.0)
            .drift(|t: f64, x: &SVector<f64, 4>| FrontWheelCar.fields(x) * car_errors(t))
            .feedback(Feedback::Continuous)
            .integrator(Integrator::rk4())
            .record_every(10.0)
            .run()
            .expect("runs")
    });
    assert_eq!(run.steps, car_steps);
    let sim_final = state(run.states.last().expect("recorded"));
    let errors = |t: f64| car_errors(t);
    let (t_sim_errors, run_errors) = timed(repeats, || {
        car.simulate(x0, 10.0)
            .input_errors(&errors)
            .feedback(Feedback::Continuous)
            .integrator(Integrator::rk4())
            .record_every(10.0)
            .run()
            .expect("runs")
    });
    let sim_errors_final = state(run_errors.states.last().expect("recorded"));
    let (t_sampled, sampled) = timed(repeats, || {
        car_sampled
            .simulate(x0, 10.0)
            .input_errors(&errors)
            .feedback(Feedback::Sampled)
            .integrator(Integrator::rk4())
            .record_every(10.0)
            .run()
            .expect("runs")
    });
    assert_eq!(sampled.steps, car_sampled_steps);
    let sampled_final = state(sampled.states.last().expect("recorded"));
    let none = |_t, _x: &SVector<f64, 4>| SVector::zeros();
    let (t_lean, lean) = timed(repeats, || {
        car.rk4_final_state(x0, 10.0, car_steps, none, car_errors::<f64>).expect("runs")
    });
    let x0_32 = x0.map(|v| v as f32);
    let none32 = |_t, _x: &SVector<f32, 4>| SVector::zeros();
    let (t_32, lean32) = timed(repeats, || {
        car32.rk4_final_state(x0_32, 10.0, car_steps, none32, car_errors::<f32>).expect("runs")
    });
    let evals = 4 * car_steps;
    let car_json = format!(
        "{{\"f64\": {}, \"f64_input_errors\": {}, \"f64_sampled\": {}, \"f64_lean\": {}, \
         \"f32\": {}}}",
        json(t_sim, &sim_final, run.rhs_evals),
        json(t_sim_errors, &sim_errors_final, run_errors.rhs_evals),
        json(t_sampled, &sampled_final, sampled.rhs_evals),
        json(t_lean, &state(&lean), evals),
        json(t_32, &state(&lean32), evals)
    );
    println!("{{\"auv\": {auv_json}, \"car\": {car_json}}}");
}
