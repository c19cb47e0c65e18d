//! Sweep throughput: 10^4 closed-loop runs of Fig. 1a's size (underwater vehicle, continuous
//! feedback, RK4 with 32 steps per period over 10 s) on 1 and 2 threads, three repetitions
//! each; prints the medians and the speed-up.
//!
//! `cargo bench -p liestab-tests --bench sweep` (about two minutes on 2 cores).

use liestab_tests::scenarios;

use std::time::Instant;

use liestab::models::UnderwaterVehicle;
use liestab::{Controller, Feedback, FrequencyChoice, Integrator, SimSettings, Sweep};

fn main() {
    let runs: usize =
        std::env::var("SWEEP_RUNS").ok().and_then(|s| s.parse().ok()).unwrap_or(10_000);
    // 10 x 10 parameter cells around the paper's (eps, gamma), 100 starts each.
    let cells = 10;
    let starts = runs / (cells * cells);
    let sweep = |threads: usize| {
        Sweep::new(Controller::builder(UnderwaterVehicle), 10.0)
            .eps((0..cells).map(|i| 0.08 + 0.004 * i as f64))
            .gamma((0..cells).map(|i| 8.0 + 0.4 * i as f64))
            .frequencies([FrequencyChoice {
                degree2: Some(vec![1, 2]),
                degree3: None,
                degree4: None,
            }])
            .sample_ball(scenarios::underwater_x0(), 0.5, starts, 1)
            .drift(scenarios::underwater_drift_1a)
            .settings(
                SimSettings::new()
                    .feedback(Feedback::Continuous)
                    .integrator(Integrator::Rk4 { steps_per_period: Some(32) })
                    .norm_bound(1e3),
            )
            .threads(threads)
    };
    let mut medians = Vec::new();
    for threads in [1, 2] {
        let mut times = Vec::new();
        for _ in 0..3 {
            let s = sweep(threads);
            let start = Instant::now();
            let table = s.run().expect("a valid shard");
            times.push(start.elapsed().as_secs_f64());
            assert_eq!(table.rows.len(), cells * cells * starts);
        }
        times.sort_by(f64::total_cmp);
        let median = times[1];
        println!(
            "{threads} thread(s): {} runs in {median:.2} s (median of 3: {times:.2?}), {:.0} runs/s",
            cells * cells * starts,
            (cells * cells * starts) as f64 / median
        );
        medians.push(median);
    }
    println!("speed-up on 2 threads: {:.2}x", medians[0] / medians[1]);
}
