//! Beyond the paper: a differential-drive robot pulling one off-hooked trailer (its frame needs
//! a bracket of degree 3) and two (degree 4: the construction of Zuyev and Grushkovskaya,
//! arXiv:2403.03341), parked by the default sampled controller with `frame = auto` from
//! several starts, for the paper's parameters (`d0 = d1 = 0.1`, `l1 = l2 = 1`) and with every
//! length 1.
//!
//! `cargo run --release --example trailers -- --help`

mod common;

use clap::Parser;
use common::*;
use liestab::models::{OneTrailer, TwoTrailers};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, Feedback, RunError, Trajectory};

/// Starts at up to 0.6 from the target (position, heading, trailer headings).
const STARTS: [[f64; 5]; 3] =
    [[0.1, -0.1, 0.1, 0.05, -0.05], [-0.3, 0.2, -0.2, 0.1, 0.3], [0.2, 0.3, 0.4, 0.2, -0.3]];

type Run5 = Result<Trajectory<5, 2>, RunError<5, 2>>;

/// Parks `system` from each start and returns the table rows and the runs.
fn park<S: ControlAffine<N, 2> + Clone, const N: usize>(
    cli: &Cli,
    name: &str,
    system: S,
) -> (Vec<Row>, Vec<Result<Trajectory<N, 2>, RunError<N, 2>>>) {
    let controller = or_exit(
        "invalid controller",
        Controller::builder(system)
            .gamma(cli.gamma.unwrap_or(1.0))
            .eps(cli.eps.unwrap_or(0.1))
            .build(),
    );
    println!(
        "{name}: frame [{}], frequencies {:?}",
        S::COLUMN_NAMES.join(", "),
        controller.frequencies()
    );
    let t_end = cli.t_end.unwrap_or(20.0);
    let (mut rows, mut runs) = (Vec::new(), Vec::new());
    for x0 in STARTS {
        let x0 = SVector::<f64, N>::from_fn(|k, _| x0[k]);
        let label = format!("{name} from {:.2}", x0.norm());
        let (run, wall) = with_progress(&label, t_end, |p| {
            controller
                .simulate(x0, t_end)
                .feedback(cli.feedback_or(Feedback::Sampled))
                .integrator(cli.integrator())
                .estimate_error(true)
                .progress(p)
                .run()
        });
        rows.push(Row::new(&label, &run, wall));
        runs.push(run);
    }
    (rows, runs)
}

fn main() {
    let cli = Cli::parse();
    let out = cli.out_dir("trailers");
    let one = OneTrailer { d0: 0.1, l1: 1.0 };
    println!("{}", TwoTrailers::PAPER.describe());
    cli.print_integrator();
    let (mut rows, one_runs) = park(&cli, "one trailer", one);
    let mut two_runs: Vec<(&str, Vec<Run5>)> = Vec::new();
    for (name, p) in
        [("two, d = 0.1, l = 1", TwoTrailers::PAPER), ("two, all 1", TwoTrailers::UNIT)]
    {
        let (r, runs) = park(&cli, name, p);
        rows.extend(r);
        two_runs.push((name, runs));
    }
    println!();
    print_table(&rows);
    println!();

    let train1 = pictures::Train { length: 0.3, hitches: vec![(0.1, 1.0)] };
    let done1: Vec<&Trajectory<4, 2>> = one_runs.iter().filter_map(|r| r.as_ref().ok()).collect();
    let labels = ["start 1", "start 2", "start 3"];
    if !done1.is_empty() {
        let runs: Vec<Run<'_, 4, 2>> =
            done1.iter().zip(labels).map(|(tr, l)| Run::new(l, tr)).collect();
        save_plot(&out, "one_trailer.png", "Robot with one off-hooked trailer (degree 3)", &runs);
        let files = ["one_trailer_top_1.png", "one_trailer_top_2.png", "one_trailer_top_3.png"];
        let views: Vec<(&str, &str, &Trajectory<4, 2>)> =
            done1.iter().zip(files).map(|(tr, f)| (f, "One trailer, from above", *tr)).collect();
        save_top_views(&out, &train1, &views);
    }
    for ((name, runs), (hitch, length, stem)) in
        two_runs.iter().zip([(0.1, 1.0, "two_trailers"), (1.0, 1.0, "two_trailers_unit")])
    {
        let done: Vec<&Trajectory<5, 2>> = runs.iter().filter_map(|r| r.as_ref().ok()).collect();
        if done.is_empty() {
            continue;
        }
        let curves: Vec<Run<'_, 5, 2>> =
            done.iter().zip(labels).map(|(tr, l)| Run::new(l, tr)).collect();
        let title = format!("Robot with two off-hooked trailers ({name}; degree 4)");
        save_plot(&out, &format!("{stem}.png"), &title, &curves);
        let train =
            pictures::Train { length: 0.3, hitches: vec![(hitch, length), (hitch, length)] };
        let files: Vec<String> = (1..=done.len()).map(|k| format!("{stem}_top_{k}.png")).collect();
        let top = format!("Two trailers ({name}), from above");
        let views: Vec<(&str, &str, &Trajectory<5, 2>)> =
            done.iter().zip(&files).map(|(tr, f)| (f.as_str(), top.as_str(), *tr)).collect();
        save_top_views(&out, &train, &views);
        for (k, tr) in done.iter().enumerate() {
            write_csv(&out, &format!("{stem}_{}.csv", k + 1), tr);
        }
    }
    println!("CSV and PNG files are in {}", out.display());
}
