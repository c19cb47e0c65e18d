//! The paper's Fig. 2: the front-wheel drive car with control errors `n1 = 2 cos(10 pi t)`,
//! `n2 = sin(20 pi t)`: as published (the printed law is the general law with the bracket
//! columns' gains divided by 7 and 4; the paper's frequencies go through the unchecked path,
//! since they break Assumption 3), with valid frequencies and bracket gains below `2 / eps`,
//! and with the scalar gain of the paper's text, which overshoots.
//!
//! `cargo run --release --example front_wheel_car -- --help`; `-- --gif` also writes the
//! animation of the published law (README's).

mod common;

use clap::Parser;
use common::scenarios::*;
use common::*;
use liestab::models::FrontWheelCar;
use liestab::{ControlAffine, Feedback};

/// The common options and the animation.
#[derive(Parser, Debug)]
struct Args {
    #[command(flatten)]
    cli: Cli,
    /// Also write fig2_parking.gif: the car parking under the published law (a few seconds).
    #[arg(long)]
    gif: bool,
}

fn main() {
    let Args { cli, gif } = Args::parse();
    let out = cli.out_dir("front_wheel_car");
    let gamma = cli.gamma.unwrap_or(15.0);
    let eps = cli.eps.unwrap_or(0.5);
    let t_end = cli.t_end.unwrap_or(10.0);
    let feedback = cli.feedback_or(Feedback::Continuous);

    println!("Front-wheel drive car (Grushkovskaya & Zuyev, section 4.2)");
    println!("{}", FrontWheelCar.describe());
    println!(
        "The paper's k12 = 7, k1121 = 3, k2121 = 1 are invalid:\n    {}",
        car_paper_rejection()
    );
    println!(
        "(kappa4 = kappa2 - kappa1 < 0 leaves a spurious drift in the heading; (1, 3) instead"
    );
    println!(
        " would give 2*kappa1 = kappa4, an order-3 resonance; (1, 4) is the smallest clean pair.)"
    );
    println!(
        "gamma = {gamma}, eps = {eps} (gamma*eps = {}), {:?} feedback{}",
        gamma * eps,
        feedback,
        if feedback == Feedback::Continuous {
            " (u = h(t, x(t)), as in the paper's figure)"
        } else {
            ""
        }
    );
    cli.print_integrator();
    println!();

    let controllers = [
        ("published: (7; 3, 1), gains /7, /4", car_controller_published(gamma, eps)),
        ("valid: (7; 1, 4), gains /7, 3", car_controller_valid_gains(gamma, eps)),
        ("scalar gain: (7; 3, 1), unchecked", car_controller_paper(gamma, eps)),
        ("scalar gain: (7; 1, 4)", car_controller_valid(gamma, eps)),
    ];
    let mut rows = Vec::new();
    let mut runs = Vec::new();
    for (label, controller) in controllers {
        let controller = match controller {
            Ok(c) => c,
            Err(e) => {
                eprintln!("{label}: invalid controller: {e}");
                continue;
            }
        };
        let (run, wall) = with_progress(label, t_end, |p| {
            controller
                .simulate(car_x0(), t_end)
                .drift(car_drift)
                .disturbance_frequencies(&[5.0, 10.0])
                .feedback(feedback)
                .integrator(cli.integrator())
                .estimate_error(true)
                .progress(p)
                .run()
        });
        rows.push(Row::new(label, &run, wall));
        runs.push((label, run));
    }
    print_table(&rows);
    println!();
    let trajectories: Vec<(&str, &liestab::Trajectory<4, 2>)> = runs
        .iter()
        .filter_map(|(l, r)| {
            r.as_ref()
                .ok()
                .or_else(|| r.as_ref().err().and_then(|e| e.trajectory()))
                .map(|t| (*l, t))
        })
        .collect();
    println!(
        "The printed law of the paper is the general law with the bracket columns' gains divided \
         by kappa = 7\nand kappa3 = 4: a bracket column acts only through the average over a \
         period, so gamma_j * eps above ~2\novershoots (the scalar gain has 15 * 0.5 = 7.5).\n"
    );
    let files = ["published", "valid", "scalar", "scalar_valid"];
    for ((_, tr), file) in trajectories.iter().zip(files) {
        write_csv(&out, &format!("fig2_{file}.csv"), tr);
    }
    let shown: Vec<Run<'_, 4, 2>> =
        trajectories.iter().take(3).map(|(l, t)| Run::new(l, t)).collect();
    save_plot(
        &out,
        "fig2.png",
        "Fig. 2: front-wheel drive car, published (bracket gains 15/7, 15/4) vs valid vs scalar",
        &shown,
    );
    // One top view per run, at the same scale.
    let names: Vec<(String, String)> = trajectories
        .iter()
        .zip(files)
        .map(|((l, _), f)| (format!("fig2_top_{f}.png"), format!("Fig. 2 from above: {l}")))
        .collect();
    let tops: Vec<(&str, &str, &liestab::Trajectory<4, 2>)> = names
        .iter()
        .zip(&trajectories)
        .map(|((f, t), (_, tr))| (f.as_str(), t.as_str(), *tr))
        .collect();
    let car = pictures::Car { wheelbase: 1.0 };
    save_top_views(&out, &car, &tops);
    if let (true, Some((_, tr))) = (gif, trajectories.first()) {
        let path = out.join("fig2_parking.gif");
        let extent = Extent::of(&car, &[*tr]);
        report(
            &path,
            pictures::animation(&path, "Fig. 2, published law", &car, tr, extent, 49, 100, 5),
        );
    }
    println!("CSV and PNG files are in {}", out.display());
}
