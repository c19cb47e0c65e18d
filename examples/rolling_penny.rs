//! A four-state system with a parameter whose frame needs the degree-3 bracket
//! `[[roll, steer], steer]`: a rolling penny, parked at the origin and at a non-zero target
//! with default settings (sampled feedback), and the same loop with continuous feedback, which
//! has no guarantee and here runs away.
//!
//! `cargo run --release --example rolling_penny -- --help`

mod common;

use clap::Parser;
use common::*;
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, Feedback};

/// A disc of radius `r` rolling upright: contact point `(x, y)`, rolling angle `theta`,
/// heading `phi`.
#[liestab::system(
    state = [x, y, theta, phi],
    fields = { roll: [r * cos(phi), r * sin(phi), 1, 0], steer: [0, 0, 0, 1] },
    frame = [roll, steer, [roll, steer], [[roll, steer], steer]],
)]
struct Penny {
    r: f64,
}

fn main() {
    let cli = Cli::parse();
    let out = cli.out_dir("rolling_penny");
    let penny = Penny { r: 0.5 };
    println!("{}", penny.describe());
    let (gamma, eps) = (cli.gamma.unwrap_or(1.0), cli.eps.unwrap_or(0.1));
    let t_end = cli.t_end.unwrap_or(20.0);
    let x0 = SVector::from([0.5, -0.5, 0.5, 0.5]);
    let target = SVector::from([1.0, 0.5, 0.0, 1.0]);
    let to_origin = or_exit(
        "invalid controller",
        Controller::builder(Penny { r: 0.5 }).gamma(gamma).eps(eps).build(),
    );
    let to_target = or_exit(
        "invalid controller",
        Controller::builder(Penny { r: 0.5 }).gamma(gamma).eps(eps).target(target).build(),
    );
    println!(
        "gamma = {gamma}, eps = {eps}, frequencies {:?} (chosen automatically)",
        to_origin.frequencies()
    );
    cli.print_integrator();
    println!();

    let feedback = cli.feedback_or(Feedback::Sampled);
    let mut rows = Vec::new();
    let mut runs = Vec::new();
    let cases = [
        (format!("{feedback:?} feedback, to the origin"), &to_origin, feedback),
        (format!("{feedback:?} feedback, to (1, 0.5, 0, 1)"), &to_target, feedback),
        ("Continuous feedback, to the origin".to_string(), &to_origin, Feedback::Continuous),
    ];
    for (label, controller, mode) in cases {
        let (run, wall) = with_progress(&label, t_end, |p| {
            controller
                .simulate(x0, t_end)
                .feedback(mode)
                .integrator(cli.integrator())
                .estimate_error(true)
                .progress(p)
                .run()
        });
        rows.push(Row::new(&label, &run, wall));
        runs.push((label, run));
    }
    print_table(&rows);
    println!();
    println!(
        "Continuous feedback u = h(t, x(t)) is outside Theorem 1: here theta runs off while \
         sampled feedback, the theorem's mode, converges."
    );
    let files = ["origin", "target", "continuous"];
    let mut tops = Vec::new();
    for ((label, run), file) in runs.iter().zip(files) {
        if let Some(tr) =
            run.as_ref().ok().or_else(|| run.as_ref().err().and_then(|e| e.trajectory()))
        {
            write_csv(&out, &format!("{file}.csv"), tr);
            // The theorem's rate applies to sampled feedback with gamma * eps < 1.
            let sampled = label.starts_with("Sampled") && gamma * eps < 1.0;
            let run = Run::new("", tr);
            let run = if sampled { run.with_reference(Reference { gamma, eps }) } else { run };
            save_plot(&out, &format!("{file}.png"), &format!("Rolling penny: {label}"), &[run]);
            tops.push((
                format!("{file}_top.png"),
                format!("Rolling penny from above: {label}"),
                tr,
            ));
        }
    }
    // The two sampled runs at one scale; the continuous run, which runs off, at its own.
    let disc = pictures::Disc { r: 0.5 };
    let (near, far) = tops.split_at(tops.len().min(2));
    for group in [near, far] {
        let group: Vec<(&str, &str, &liestab::Trajectory<4, 2>)> =
            group.iter().map(|(f, t, tr)| (f.as_str(), t.as_str(), *tr)).collect();
        save_top_views(&out, &disc, &group);
    }
    println!("CSV and PNG files are in {}", out.display());
}
