//! The Rust side of `bench.c`: `Controller::sample` and `Sample::try_inputs` (what
//! `car_sample` and `car_inputs` call) over the same 1024 states, median of 15 rounds, so that
//! the difference is the C ABI's cost. `cargo run --release -p liestab-c-example --example bench`.

use std::hint::black_box;
use std::time::Instant;

use liestab::models::FrontWheelCar;
use liestab::nalgebra::SVector;
use liestab::Controller;

const STATES: usize = 1024;
const REPEAT: usize = 200;

/// States with `|x_i| < 1.2` from a fixed linear congruential sequence.
fn states() -> Vec<SVector<f64, 4>> {
    let mut seed = 42u64;
    let mut next = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 2.4
    };
    (0..STATES).map(|_| SVector::from([next(), next(), next(), next()])).collect()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let c = Controller::builder(FrontWheelCar).build()?;
    let xs = states();
    let (mut sample_ns, mut inputs_ns, mut sink) = (Vec::new(), Vec::new(), 0.0);
    let per_call = |d: std::time::Duration| d.as_nanos() as f64 / (REPEAT * STATES) as f64;
    for _ in 0..15 {
        let t0 = Instant::now();
        for _ in 0..REPEAT {
            for x in &xs {
                sink += black_box(c.sample(0.0, black_box(x))?.coefficients()[0]);
            }
        }
        let t1 = Instant::now();
        let s = c.sample(0.0, &xs[STATES - 1])?;
        for _ in 0..REPEAT {
            for j in 0..STATES {
                sink += black_box(s.try_inputs(black_box(0.001 * j as f64))?[0]);
            }
        }
        sample_ns.push(per_call(t1 - t0));
        inputs_ns.push(per_call(t1.elapsed()));
    }
    println!(
        "Controller::sample {:.1} ns, Sample::try_inputs {:.1} ns (checksum {sink:e})",
        median(sample_ns),
        median(inputs_ns)
    );
    Ok(())
}
