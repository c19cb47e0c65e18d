//! The paper's Fig. 1: the underwater vehicle under a bounded drift (1a) and a drift that
//! vanishes at the origin (1b), with continuous feedback as in the figures, and a sampled run
//! whose `eps` satisfies the theorem's `eps < 1 / gamma`.
//!
//! `cargo run --release --example underwater_vehicle -- --help`

mod common;

use clap::Parser;
use common::scenarios::*;
use common::*;
use liestab::models::UnderwaterVehicle;
use liestab::nalgebra::SVector;

/// A drift of the vehicle.
type Drift6 = fn(f64, &SVector<f64, 6>) -> SVector<f64, 6>;
use liestab::{ControlAffine, Feedback};

fn main() {
    let cli = Cli::parse();
    let out = cli.out_dir("underwater_vehicle");
    let gamma = cli.gamma.unwrap_or(10.0);
    let eps = cli.eps.unwrap_or(0.1);
    let t_end = cli.t_end.unwrap_or(10.0);
    let feedback = cli.feedback_or(Feedback::Continuous);

    println!("Underwater vehicle (Grushkovskaya & Zuyev, section 4.1)");
    println!("{}", UnderwaterVehicle.describe());
    let controller = or_exit("invalid controller", underwater_controller(gamma, eps));
    println!(
        "gamma = {gamma}, eps = {eps} (gamma*eps = {}), kappa13 = 1, kappa14 = 2, {:?} feedback{}",
        gamma * eps,
        feedback,
        if feedback == Feedback::Continuous {
            " (u = h(t, x(t)), as in the paper's figures)"
        } else {
            ""
        }
    );
    cli.print_integrator();

    let mut rows = Vec::new();
    let figures: [(&str, Drift6); 2] = [
        ("Fig. 1a: g = (0, 2, 5 sin t, 0, 0, 0)", underwater_drift_1a),
        ("Fig. 1b: g = (0, x1^3, x2^3 sin t, ...)", underwater_drift_1b),
    ];
    let mut runs = Vec::new();
    for (label, drift) in figures {
        let (run, wall) = with_progress(label, t_end, |p| {
            controller
                .simulate(underwater_x0(), t_end)
                .drift(drift)
                .domain(underwater_domain)
                .feedback(feedback)
                .integrator(cli.integrator())
                .estimate_error(true)
                .progress(p)
                .run()
        });
        rows.push(Row::new(label, &run, wall));
        runs.push(run);
    }

    // The theorem's setting: sampled feedback with eps < 1/gamma (here gamma*eps = 0.2).
    let eps_sampled = 0.2 / gamma;
    let sampled = underwater_controller(gamma, eps_sampled).map(|c| {
        with_progress("sampled 1a", t_end, |p| {
            c.simulate(underwater_x0(), t_end)
                .drift(underwater_drift_1a)
                .domain(underwater_domain)
                .feedback(Feedback::Sampled)
                .integrator(cli.integrator())
                .estimate_error(true)
                .progress(p)
                .run()
        })
    });
    if let Ok((run, wall)) = &sampled {
        rows.push(Row::new(&format!("1a sampled, eps = {eps_sampled}"), run, *wall));
    }
    println!();
    print_table(&rows);
    println!();

    let files = [
        ("fig1a", "Fig. 1a: underwater vehicle, drift g = (0, 2, 5 sin t, 0, 0, 0)"),
        ("fig1b", "Fig. 1b: underwater vehicle, drift g = (0, x1^3, x2^3 sin t, 0, 0, 0)"),
    ];
    let recorded = |run: &Result<_, liestab::RunError<6, 4>>| {
        run.as_ref().ok().or_else(|| run.as_ref().err().and_then(|e| e.trajectory())).cloned()
    };
    let mut tops: Vec<(String, String, liestab::Trajectory<6, 4>)> = Vec::new();
    for (run, (name, title)) in runs.iter().zip(files) {
        if let Some(tr) = recorded(run) {
            write_csv(&out, &format!("{name}.csv"), &tr);
            save_plot(&out, &format!("{name}.png"), title, &[Run::new("", &tr)]);
            // The decay alone, for README.
            let path = out.join(format!("{name}_error.png"));
            let short_title = format!(
                "{}: |x - x*| on a log axis (gamma = {gamma}, eps = {eps}, {feedback:?} feedback)",
                &title[..7]
            );
            report(&path, pictures::error_figure(&path, &short_title, &[Run::new("", &tr)]));
            tops.push((format!("{name}_top.png"), format!("{} from above", &title[..7]), tr));
        }
    }
    if let Ok((run, _)) = &sampled {
        if let Some(tr) = recorded(run) {
            write_csv(&out, "fig1a_sampled.csv", &tr);
            let title = format!("Fig. 1a with sampled feedback, eps = {eps_sampled} < 1/gamma");
            save_plot(&out, "fig1a_sampled.png", &title, &[Run::new("", &tr)]);
            let top = format!("Fig. 1a, sampled (eps = {eps_sampled}) from above");
            tops.push(("fig1a_sampled_top.png".into(), top, tr));
        }
    }
    // The three runs start alike: one scale for all three.
    let tops: Vec<(&str, &str, &liestab::Trajectory<6, 4>)> =
        tops.iter().map(|(f, t, tr)| (f.as_str(), t.as_str(), tr)).collect();
    save_top_views(&out, &pictures::Submarine { length: 2.0 }, &tops);
    println!("CSV and PNG files are in {}", out.display());
}
