//! Fig. 1a's closed loop (continuous feedback, eps = 0.1, gamma = 10, kappa = 1, 2) over 10 s
//! with Dormand-Prince at the given tolerances; prints the final state and the median wall
//! time of repeated runs as one JSON line, for `bench/peers/run.py`.
//!
//! `cargo run --release -p liestab-peers --bin closed_loop -- RTOL ATOL MAX_STEP REPEATS`

use std::time::Instant;

use liestab::models::UnderwaterVehicle;
use liestab::nalgebra::SVector;
use liestab::{Controller, Feedback, Integrator};

fn main() {
    let args: Vec<f64> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let (rtol, atol, max_step) = (
        args.first().copied().unwrap_or(1e-8),
        args.get(1).copied().unwrap_or(1e-10),
        args.get(2).copied().unwrap_or(0.0125),
    );
    let repeats = args.get(3).copied().unwrap_or(21.0) as usize;
    let c = Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(0.1)
        .degree2_frequencies([1, 2])
        .build()
        .expect("valid controller");
    let x0 = SVector::<f64, 6>::from([
        5.0,
        10.0,
        10.0,
        1.5 * std::f64::consts::PI,
        std::f64::consts::FRAC_PI_4,
        -std::f64::consts::PI,
    ]);
    let run = || {
        c.simulate(x0, 10.0)
            .drift(|t: f64, _x: &SVector<f64, 6>| {
                SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0])
            })
            .feedback(Feedback::Continuous)
            .integrator(Integrator::DormandPrince { rtol, atol, max_step: Some(max_step) })
            .record_every(10.0)
            .run()
            .expect("runs")
    };
    let mut times = Vec::with_capacity(repeats);
    let mut last = None;
    for _ in 0..repeats.max(1) {
        let start = Instant::now();
        let tr = run();
        times.push(start.elapsed().as_secs_f64());
        last = Some(tr);
    }
    times.sort_by(f64::total_cmp);
    let tr = last.expect("one run");
    let x = tr.states.last().expect("recorded");
    let xs: Vec<String> = x.iter().map(|v| format!("{v:.12e}")).collect();
    println!(
        "{{\"median_s\": {:.6e}, \"steps\": {}, \"rhs_evals\": {}, \"final\": [{}]}}",
        times[times.len() / 2],
        tr.steps,
        tr.rhs_evals,
        xs.join(", ")
    );
}
