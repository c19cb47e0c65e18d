//! The shortest complete use of liestab: declare a system, build a controller, simulate, and
//! read the verdict.
//!
//! `cargo run --release --example unicycle -- --help`

mod common;

use clap::Parser;
use common::*;
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, Feedback};

/// A unicycle with wheel radius `r`: it rolls along its heading and turns on the spot.
#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, 1] },
    frame = [roll, turn, [roll, turn]],
)]
struct Unicycle {
    r: f64,
}

fn main() {
    let cli = Cli::parse();
    let out = cli.out_dir("unicycle");
    let robot = Unicycle { r: 0.5 };
    println!("{}", robot.describe());

    // Sideways parking: the sideways direction is the bracket [roll, turn].
    let controller = or_exit(
        "invalid controller",
        Controller::builder(robot)
            .gamma(cli.gamma.unwrap_or(1.0))
            .eps(cli.eps.unwrap_or(0.1))
            .build(),
    );
    let feedback = cli.feedback_or(Feedback::Sampled);
    let t_end = cli.t_end.unwrap_or(10.0);
    println!(
        "gamma = {}, eps = {}, frequencies {:?}, {feedback:?} feedback",
        controller.max_gain(),
        controller.eps(),
        controller.frequencies()
    );
    cli.print_integrator();
    println!();

    let x0 = SVector::from([1.0, -1.0, 2.0]);
    let (run, wall) = with_progress("parking", t_end, |p| {
        controller
            .simulate(x0, t_end)
            .feedback(feedback)
            .integrator(cli.integrator())
            .estimate_error(true)
            .progress(p)
            .run()
    });
    print_table(&[Row::new("parking from (1, -1, 2)", &run, wall)]);
    println!();
    if let Some(tr) = run.as_ref().ok().or_else(|| run.as_ref().err().and_then(|e| e.trajectory()))
    {
        write_csv(&out, "parking.csv", tr);
        let run = Run::new("", tr);
        // The theorem's rate applies to sampled feedback with gamma * eps < 1.
        let (gamma, eps) = (controller.max_gain(), controller.eps());
        let run = if feedback == Feedback::Sampled && gamma * eps < 1.0 {
            run.with_reference(Reference { gamma, eps })
        } else {
            run
        };
        save_plot(&out, "parking.png", "Unicycle parking sideways", &[run]);
        let rover = pictures::Rover { length: 0.3 };
        save_top_views(
            &out,
            &rover,
            &[("parking_top.png", "Unicycle parking sideways, from above", tr)],
        );
    }
    println!("CSV and PNG files are in {}", out.display());
}
