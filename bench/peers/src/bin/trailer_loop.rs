//! The two-trailer robot with its parameters (`TwoTrailers::PAPER`): ns per right-hand-side
//! evaluation of the lean RK4 loop (`rk4_final_state`, 20000 steps) and ns per `a(x)`
//! (`Controller::coefficients`), the least of 15 repetitions each, and the final state (to
//! compare builds). `cargo run --release -p liestab-peers --bin trailer_loop`.

use std::hint::black_box;
use std::time::Instant;

use liestab::models::TwoTrailers;
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller};

const STEPS: usize = 20_000;
const REPETITIONS: usize = 15;

fn main() {
    let Ok(c) = Controller::builder(TwoTrailers::PAPER).build() else {
        eprintln!("the two-trailer controller does not build");
        std::process::exit(1);
    };
    let x0 = SVector::from([0.3, -0.2, 0.1, 0.05, -0.05]);
    let (mut loop_ns, mut a_ns) = (f64::INFINITY, f64::INFINITY);
    let mut last = Ok(x0);
    for _ in 0..REPETITIONS {
        let start = Instant::now();
        last = c.rk4_final_state(
            black_box(x0),
            2.0,
            STEPS,
            |_, _| SVector::zeros(),
            |_| SVector::zeros(),
        );
        loop_ns = loop_ns.min(start.elapsed().as_secs_f64() / (4 * STEPS) as f64 * 1e9);
        let start = Instant::now();
        let mut acc = 0.0;
        for i in 0..STEPS {
            let x = x0 * (1.0 + 1e-5 * i as f64);
            acc += c.coefficients(0.0, black_box(&x)).map_or(f64::NAN, |a| a[4]);
        }
        black_box(acc);
        a_ns = a_ns.min(start.elapsed().as_secs_f64() / STEPS as f64 * 1e9);
    }
    let fused = <TwoTrailers as ControlAffine<5, 2>>::FUSED;
    println!(
        "FUSED {fused}, blocks {:?}",
        <TwoTrailers as ControlAffine<5, 2>>::BLOCK_DETERMINANTS
    );
    println!("ns per evaluation {loop_ns:.1}, ns per a(x) {a_ns:.1}, final state {last:?}");
}
