//! A three-input system whose frame needs the degree-3 bracket `[[f1, f2], f3]` of three
//! distinct fields. Without drift the closed loop converges exponentially; with a bounded drift
//! it stays in a small neighbourhood (practical stability, Theorem 1).
//!
//! `cargo run --release --example chained_form -- --help`

mod common;

use clap::Parser;
use common::scenarios::*;
use common::*;
use liestab::models::ThreeInputNilpotent;
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Feedback};

fn main() {
    let cli = Cli::parse();
    let out = cli.out_dir("chained_form");
    let gamma = cli.gamma.unwrap_or(1.0);
    let eps = cli.eps.unwrap_or(0.1);
    let t_end = cli.t_end.unwrap_or(12.0);
    println!("{}", ThreeInputNilpotent.describe());
    let controller = or_exit("invalid controller", three_input_controller(gamma, eps));
    let feedback = cli.feedback_or(Feedback::Sampled);
    println!(
        "gamma = {gamma}, eps = {eps}, frequencies {:?} (chosen automatically), {feedback:?} \
         feedback",
        controller.frequencies(),
    );
    cli.print_integrator();
    println!();
    let drift = |t: f64, _x: &SVector<f64, 5>| SVector::from([0.0, 0.0, 0.2 * t.cos(), 0.0, 0.1]);
    let (free, wall_free) = with_progress("no drift", t_end, |p| {
        controller
            .simulate(three_input_x0(), t_end)
            .feedback(feedback)
            .integrator(cli.integrator())
            .estimate_error(true)
            .progress(p)
            .run()
    });
    let (drifting, wall_drift) = with_progress("drift", t_end, |p| {
        controller
            .simulate(three_input_x0(), t_end)
            .drift(drift)
            .feedback(feedback)
            .integrator(cli.integrator())
            .estimate_error(true)
            .progress(p)
            .run()
    });
    print_table(&[
        Row::new("no drift", &free, wall_free),
        Row::new("drift (0, 0, 0.2 cos t, 0, 0.1)", &drifting, wall_drift),
    ]);
    println!();
    let runs: Vec<Run<'_, 5, 3>> = [("no drift", &free), ("with drift", &drifting)]
        .into_iter()
        .filter_map(|(l, r)| r.as_ref().ok().map(|t| Run::new(l, t)))
        // The theorem's rate applies without drift, sampled, with gamma * eps < 1.
        .map(|r| {
            let applies =
                r.label == "no drift" && feedback == Feedback::Sampled && gamma * eps < 1.0;
            if applies {
                r.with_reference(Reference { gamma, eps })
            } else {
                r
            }
        })
        .collect();
    for (run, file) in runs.iter().zip(["no_drift.csv", "drift.csv"]) {
        write_csv(&out, file, run.trajectory);
    }
    save_plot(&out, "chained_form.png", "Three-input system with [[f1, f2], f3]", &runs);
    println!("CSV and PNG files are in {}", out.display());
}
