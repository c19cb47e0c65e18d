//! A controller a real robot can execute: a differential-drive robot with the velocity limits
//! of a TurtleBot3 Burger (`|v| <= 0.22 m/s`, `|omega| <= 2.84 rad/s`), `eps = 1 s`, sampled at
//! the period as on the authors' hardware (Zuyev, Grushkovskaya and Eisner,
//! arXiv:2602.19334). The controller designed with `input_limits` and `amplitude_weights` parks
//! within the limits; beside it the same with equal weights, the hardware's shaped gain, and the
//! default design, which commands many times more, on a robot that clips its inputs. Then the same robot with one off-hooked trailer (degree 3; hitch offset 0.115 m
//! and trailer length 0.15 m are assumptions, the size of a small hobby kit).
//!
//! `cargo run --release --example turtlebot -- --help`

mod common;

use clap::Parser;
use common::scenarios::{
    burger_designs, burger_limited, parked, BURGER_DELTA, BURGER_LIMITS, BURGER_STARTS,
};
use common::*;
use liestab::models::{OneTrailer, Unicycle};
use liestab::nalgebra::SVector;
use liestab::{CellSummary, ControlAffine, Controller, Feedback, SimSettings, Sweep, Trajectory};

const LIMITS: [f64; 2] = BURGER_LIMITS;
const STARTS: [[f64; 4]; 3] = BURGER_STARTS;

fn print_parked<const N: usize, const M: usize>(name: &str, tr: &Trajectory<N, M>) {
    match parked(tr) {
        Some(t) => println!("  {name}: within 1 cm and 1 degree from t = {t:.1} s"),
        None if tr.states.last().is_some_and(|x| x[0].hypot(x[1]) < 0.01) => {
            println!("  {name}: within 1 cm and 1 degree from the start")
        }
        None => println!("  {name}: not within 1 cm and 1 degree by the end"),
    }
}

/// Runs `c` from each start, optionally on a plant that clips to `LIMITS`.
fn runs<S: ControlAffine<N, 2> + Clone, const N: usize>(
    cli: &Cli,
    name: &str,
    c: &Controller<S, N, 2>,
    clip: bool,
    t_end: f64,
) -> Vec<(String, Trajectory<N, 2>, Row)> {
    let mut out = Vec::new();
    for (k, x0) in STARTS.iter().enumerate() {
        let x0 = SVector::<f64, N>::from_fn(|i, _| x0[i]);
        let label = format!("{name}, start {}", k + 1);
        let (run, wall) = with_progress(&label, t_end, |p| {
            let sim = c
                .simulate(x0, t_end)
                .feedback(cli.feedback_or(Feedback::Sampled))
                .integrator(cli.integrator())
                .record_inputs(true)
                .record_every(0.02)
                .estimate_error(true)
                .progress(p);
            if clip {
                sim.saturation(LIMITS).run()
            } else {
                sim.run()
            }
        });
        let row = Row::new(&label, &run, wall);
        match run {
            Ok(tr) => out.push((label, tr, row)),
            Err(e) => {
                print_table(&[row]);
                eprintln!("{label}: {e}");
            }
        }
    }
    out
}

fn main() {
    let cli = Cli::parse();
    let out = cli.out_dir("turtlebot");
    let (gamma, eps) = (cli.gamma.unwrap_or(0.5), cli.eps.unwrap_or(1.0));
    let t_end = cli.t_end.unwrap_or(300.0);
    let robot = Unicycle { r: 1.0 };
    let designs = burger_designs(gamma, eps);
    let designs =
        designs.map(|(name, b, clip)| (name, or_exit("invalid controller", b.build()), clip));
    println!(
        "TurtleBot3 Burger: limits |v| <= {} m/s, |omega| <= {} rad/s; gamma = {gamma}, eps = {eps} s, \
         frequencies {:?}; shaped: h = {BURGER_DELTA} / sqrt(|x|^2 + {BURGER_DELTA}^2)",
        LIMITS[0],
        LIMITS[1],
        designs[0].1.frequencies()
    );
    cli.print_integrator();
    println!();
    let results: Vec<_> =
        designs.iter().map(|(name, c, clip)| runs(&cli, name, c, *clip, t_end)).collect();
    let rows: Vec<Row> = results.iter().flatten().map(|(_, _, r)| r.clone()).collect();
    print_table(&rows);
    println!();
    for (label, tr, _) in results.iter().flatten() {
        print_parked(label, tr);
    }
    println!();
    let (with, clipped) = (&results[0], &results[4]);

    let settings = SimSettings::new()
        .feedback(cli.feedback_or(Feedback::Sampled))
        .integrator(cli.integrator());
    let circle = (0..8).map(|k| {
        let a = std::f64::consts::TAU * k as f64 / 8.0;
        SVector::from([0.5 * a.cos(), 0.5 * a.sin(), 0.0])
    });
    recommend(
        "the Burger, starts on the circle |(x, y)| = 0.5 m",
        burger_limited(Controller::builder(robot)),
        circle,
        &[0.5, 1.0, 2.0],
        0.5 * t_end,
        settings,
    );

    // One trailer: degree 3. Its degree-3 amplitude (|a| / eps^2)^(1/3) caps |a| at a multiple
    // of eps^2 within the limits, so the helper looks at longer periods.
    let towing = OneTrailer { d0: 0.115, l1: 0.15 };
    let trailer_starts = STARTS.iter().map(|x| SVector::from(*x));
    let best = recommend(
        "the Burger with a trailer, the three starts",
        burger_limited(Controller::builder(towing)),
        trailer_starts,
        &[2.0, 4.0, 8.0],
        4.0 * t_end,
        settings,
    );
    let (t_eps, t_gamma, whose) =
        best.map_or((8.0, 0.75 / 8.0, "README's"), |c| (c.eps, c.gamma, "the helper's"));
    let trailer = or_exit(
        "invalid controller",
        burger_limited(Controller::builder(towing)).gamma(t_gamma).eps(t_eps).build(),
    );
    println!(
        "with a trailer (d0 = 0.115 m, l1 = 0.15 m, assumed): frame [{}], frequencies {:?}, \
         {whose} eps = {t_eps} s, gamma = {t_gamma:.4}",
        OneTrailer::COLUMN_NAMES.join(", "),
        trailer.frequencies()
    );
    let towed = runs(&cli, "trailer, limited", &trailer, false, 2.0 * t_end);
    print_table(&towed.iter().map(|(_, _, r)| r.clone()).collect::<Vec<_>>());
    for (label, tr, _) in &towed {
        print_parked(label, tr);
    }
    println!();

    let first = |v: &[(String, Trajectory<3, 2>, Row)]| v.first().map(|(_, t, _)| t.clone());
    if let (Some(a), Some(b)) = (first(with), first(clipped)) {
        let path = out.join("inputs.png");
        report(
            &path,
            pictures::inputs_against_limits(
                &path,
                "Burger, start 1: commanded inputs and the limits (dashed), first 20 s",
                &[("limited", &a), ("unlimited, as commanded (the plant clips at the dashes)", &b)],
                &LIMITS,
                20.0,
            ),
        );
        let curves = [Run::new("limited", &a), Run::new("unlimited, clipped", &b)];
        save_plot(&out, "parking.png", "Burger parking from (-0.5 m, -0.5 m, 0)", &curves);
        let rover = pictures::Rover { length: 0.14 };
        save_top_views(
            &out,
            &rover,
            &[
                ("top_limited.png", "Burger with input_limits, from above", &a),
                ("top_clipped.png", "Unlimited design on a clipping robot, from above", &b),
            ],
        );
    }
    if let Some((_, tr, _)) = towed.first() {
        let train = pictures::Train { length: 0.14, hitches: vec![(0.115, 0.15)] };
        save_top_views(
            &out,
            &train,
            &[("top_trailer.png", "Burger with a trailer, from above", tr)],
        );
    }
    println!("CSV and PNG files are in {}", out.display());
}

/// The design helper: for the Burger's limits, the given starts and a time budget, which `eps`
/// and `gamma` park best (the smallest worst-case error at the budget): one sweep over `eps`
/// and `gamma * eps` in {0.375, 0.75} (inside Theorem 1's `eps < 1 / gamma`) with the limited
/// controller as the template, ranked by `SweepTable::ranked_cells`. Returns the best cell.
fn recommend<S: ControlAffine<N, 2> + Clone + Sync, const N: usize>(
    what: &str,
    template: liestab::ControllerBuilder<S, N, 2>,
    starts: impl IntoIterator<Item = SVector<f64, N>>,
    eps: &[f64],
    budget: f64,
    settings: SimSettings,
) -> Option<CellSummary> {
    let table = Sweep::new(template, budget)
        .settings(settings)
        .eps(eps.iter().copied())
        .gamma_times_eps([0.375, 0.75])
        .initial_states(starts)
        .run();
    let cells = match table {
        Ok(t) => t.ranked_cells(Some(&LIMITS)),
        Err(e) => {
            eprintln!("design sweep: {e}");
            return None;
        }
    };
    println!("design helper for {what}: budget {budget} s, limits {LIMITS:?}");
    println!(
        "{:>6} {:>7} {:>16} {:>16} {:>18}",
        "eps", "gamma", "worst |x(T)|", "median |x(T)|", "worst peak |u|"
    );
    for c in &cells {
        let peaks: Vec<String> = c.worst_peak_inputs.iter().map(|p| format!("{p:.3}")).collect();
        println!(
            "{:>6} {:>7.4} {:>16.3e} {:>16.3e} {:>18}",
            c.eps,
            c.gamma,
            c.worst_final_error,
            c.median_final_error,
            peaks.join(" ")
        );
    }
    match cells.first() {
        Some(best) => println!(
            "recommendation: eps = {}, gamma = {:.4} (the smallest worst-case error after {budget} s)",
            best.eps, best.gamma
        ),
        None => println!("no cell parked every start within the limits"),
    }
    println!();
    cells.into_iter().next()
}
