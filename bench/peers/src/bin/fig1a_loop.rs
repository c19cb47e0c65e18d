//! One of Fig. 1a's loops alone, so that a profiler or `valgrind --tool=callgrind` sees nothing
//! else: the lean continuous loop `rk4_final_state` (3200 steps), the sampled simulation at
//! `eps = 0.02` (16000 steps), both as in `closed_loop_rk4`, the continuous RK4 simulation
//! (`simulation`, 3200 steps) and Dormand-Prince at rtol 1e-8 (`dopri5`, as `closed_loop` for
//! `run.py`'s per-evaluation ratio). `bench/peers/ablate.py` builds it with pieces of the law
//! removed. Prints the median and least wall time of repeated runs, the evaluations per run and
//! the final state as one JSON line.
//!
//! `cargo run --release -p liestab-peers --bin fig1a_loop -- continuous|sampled|simulation|dopri5 REPEATS`

use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Instant;

use liestab::models::UnderwaterVehicle;
use liestab::nalgebra::SVector;
use liestab::{Controller, Feedback, Integrator};

/// Fig. 1a's drift `(0, 2, 5 sin t, 0, 0, 0)`.
fn drift(t: f64, _x: &SVector<f64, 6>) -> SVector<f64, 6> {
    SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0])
}

fn controller(eps: f64) -> Controller<UnderwaterVehicle, 6, 4, f64> {
    Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(eps)
        .degree2_frequencies([1, 2])
        .build()
        .expect("valid controller")
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "continuous".into());
    let (sampled, integrator) = match mode.as_str() {
        "continuous" => (false, None),
        "sampled" => (true, Some(Integrator::rk4())),
        "simulation" => (false, Some(Integrator::rk4())),
        "dopri5" => (
            false,
            Some(Integrator::DormandPrince { rtol: 1e-8, atol: 1e-10, max_step: Some(0.1 / 8.0) }),
        ),
        other => {
            eprintln!("unknown loop {other:?}: continuous, sampled, simulation or dopri5");
            std::process::exit(2);
        }
    };
    let repeats: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(51);
    let x0 = SVector::<f64, 6>::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI]);
    let c = if sampled { controller(0.02) } else { controller(0.1) };
    let feedback = if sampled { Feedback::Sampled } else { Feedback::Continuous };
    let run = || match integrator {
        Some(integrator) => {
            let tr = c
                .simulate(black_box(x0), 10.0)
                .drift(drift)
                .feedback(feedback)
                .integrator(integrator)
                .record_every(10.0)
                .run()
                .expect("runs");
            (*tr.states.last().expect("recorded"), tr.rhs_evals)
        }
        None => {
            let x = c.rk4_final_state(black_box(x0), 10.0, 3200, drift, |_| SVector::zeros());
            (x.expect("runs"), 4 * 3200)
        }
    };
    let mut times = Vec::with_capacity(repeats.max(1));
    let (mut last, mut evals) = (x0, 0);
    for _ in 0..repeats.max(1) {
        let start = Instant::now();
        (last, evals) = run();
        times.push(start.elapsed().as_secs_f64());
    }
    times.sort_by(f64::total_cmp);
    // The shortest form that reads back as the same float: final states compare to the bit.
    let xs: Vec<String> = last.iter().map(|v| format!("{v:e}")).collect();
    println!(
        "{{\"median_s\": {:.6e}, \"min_s\": {:.6e}, \"rhs_evals\": {evals}, \"final\": [{}]}}",
        times[times.len() / 2],
        times[0],
        xs.join(", ")
    );
}
