//! The closed loops of Fig. 1a (underwater vehicle, gamma 10, eps 0.1, kappa (1, 2)) and of the
//! car (Fig. 2 with valid frequencies: gains (15, 15, 15/7, 3), eps 0.5, kappa (7; 1, 4)) over
//! 10 s, continuous feedback, fixed-step RK4 at liestab's default 16 steps per fastest
//! oscillation (3200 and 2240 steps), through the public simulation API. Prints the median
//! wall time of repeated runs and the final states as one JSON line, for `bench/peers/run.py`.
//!
//! `cargo run --release -p liestab-peers --bin closed_loop_rk4 -- REPEATS`

use std::f64::consts::PI;
use std::time::Instant;

use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, Feedback, Integrator};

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

fn main() {
    let repeats: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(51);
    let rk4 = Integrator::rk4();

    let auv = Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(0.1)
        .pair_frequencies([1, 2])
        .build()
        .expect("valid controller");
    let auv_x0 = SVector::<f64, 6>::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI]);
    let (auv_t, auv_run) = timed(repeats, || {
        auv.simulate(auv_x0, 10.0)
            .drift(|t: f64, _x: &SVector<f64, 6>| {
                SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0])
            })
            .feedback(Feedback::Continuous)
            .integrator(rk4)
            .record_every(10.0)
            .run()
            .expect("runs")
    });

    let car = Controller::builder(FrontWheelCar)
        .column_gains([15.0, 15.0, 15.0 / 7.0, 3.0])
        .eps(0.5)
        .pair_frequencies([7])
        .triple_frequencies([(1, 4)])
        .build()
        .expect("valid controller");
    let car_x0 = SVector::<f64, 4>::from([5.0, 3.0, -PI / 2.0, PI / 4.0]);
    let (car_t, car_run) = timed(repeats, || {
        car.simulate(car_x0, 10.0)
            .drift(|t: f64, x: &SVector<f64, 4>| {
                FrontWheelCar.fields(x)
                    * SVector::<f64, 2>::new(2.0 * (10.0 * PI * t).cos(), (20.0 * PI * t).sin())
            })
            .feedback(Feedback::Continuous)
            .integrator(rk4)
            .record_every(10.0)
            .run()
            .expect("runs")
    });

    let last = |tr: &liestab::Trajectory<6, 4>| {
        tr.states.last().map(|x| x.iter().copied().collect::<Vec<f64>>())
    };
    let auv_final = last(&auv_run).unwrap_or_default();
    let car_final: Vec<f64> =
        car_run.states.last().map(|x| x.iter().copied().collect()).unwrap_or_default();
    println!(
        "{{\"auv\": {{\"f64\": {}}}, \"car\": {{\"f64\": {}}}}}",
        json(auv_t, &auv_final, auv_run.rhs_evals),
        json(car_t, &car_final, car_run.rhs_evals)
    );
}
