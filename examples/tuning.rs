//! Which `eps` and `gamma` work? Parallel sweeps over `(eps, gamma)` for the underwater
//! vehicle and the front-wheel car in sampled and continuous mode, drawn as heatmaps of the
//! decay rate and the final error with the theorem's `gamma * eps = 1` line, and a basin
//! picture: the fraction of initial states in growing balls that converge.
//!
//! `cargo run --release --example tuning -- --help`

mod common;

use std::path::{Path, PathBuf};
use std::time::Instant;

use clap::Parser;
use common::scenarios::*;
use common::{or_exit, pictures};
use indicatif::{ProgressBar, ProgressStyle};
use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{
    CellSummary, ControlAffine, Controller, Feedback, FrequencyChoice, Integrator, SimSettings,
    Sweep, SweepTable,
};

/// Command line of the tuning example.
#[derive(Parser, Debug)]
struct Args {
    /// Output folder for PNG and CSV files (default: target/liestab-examples/tuning).
    #[arg(long)]
    out: Option<PathBuf>,
    /// Run only shard k of n (`--shard 2/4`); the shards' CSV files merge into the whole sweep.
    #[arg(long, value_parser = parse_shard)]
    shard: Option<(usize, usize)>,
    /// Grid points per axis.
    #[arg(long, default_value_t = 6)]
    grid: usize,
    /// Simulated time per run in seconds.
    #[arg(long, default_value_t = 6.0)]
    t_end: f64,
    /// Also run every sweep at tolerances 100x tighter and count the runs whose outcome changes.
    #[arg(long)]
    verify: bool,
}

fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let (k, n) = s.split_once('/').ok_or("expected k/n, e.g. 0/4")?;
    let (k, n): (usize, usize) =
        (k.parse().map_err(|_| "k is not a number")?, n.parse().map_err(|_| "n is not a number")?);
    if n == 0 || k >= n {
        return Err(format!("shard {k}/{n}: need 0 <= k < n"));
    }
    Ok((k, n))
}

/// `count` values from `lo` to `hi`, evenly spaced on a log scale.
fn log_grid(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let n = count.max(2);
    (0..n).map(|i| lo * (hi / lo).powf(i as f64 / (n - 1) as f64)).collect()
}

/// A bar that counts finished runs.
fn bar(label: &str, total: usize) -> ProgressBar {
    let bar = ProgressBar::new(total as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg:>34} [{bar:40}] {pos}/{len} runs, {elapsed}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message(label.to_string());
    bar
}

fn main() {
    let args = Args::parse();
    let out = args.out.clone().unwrap_or_else(|| {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("target/liestab-examples/tuning")
    });
    if let Err(e) = std::fs::create_dir_all(&out) {
        eprintln!("cannot create {}: {e}", out.display());
        std::process::exit(1);
    }
    let (k, n) = args.shard.unwrap_or((0, 1));
    let start = Instant::now();
    let eps = log_grid(0.02, 0.5, args.grid);
    let gamma = log_grid(0.5, 20.0, args.grid);
    println!(
        "eps in [0.02, 0.5] x gamma in [0.5, 20], {} x {} cells; Dormand-Prince rtol 1e-10; \
         runs end at t = {}, when |x| > 20 or after 2e5 steps",
        args.grid, args.grid, args.t_end
    );

    let car_drift_small = |t: f64, x: &SVector<f64, 4>| {
        FrontWheelCar.fields(x)
            * SVector::<f64, 2>::new(
                0.2 * (10.0 * std::f64::consts::PI * t).cos(),
                0.1 * (20.0 * std::f64::consts::PI * t).sin(),
            )
    };
    for feedback in [Feedback::Sampled, Feedback::Continuous] {
        let mode = format!("{feedback:?}").to_lowercase();
        // The underwater vehicle from the paper's start and three more at distance 2 (a start
        // inside the neighbourhood that the drift allows would count as diverging).
        // Every run: this feedback and integrator, a norm bound and a step limit.
        let settings = |integrator: Integrator| {
            SimSettings::new()
                .feedback(feedback)
                .integrator(integrator)
                .norm_bound(20.0)
                .max_steps(200_000)
        };
        let vehicle = |integrator: Integrator| {
            Sweep::new(Controller::builder(UnderwaterVehicle), args.t_end)
                .eps(eps.iter().copied())
                .gamma(gamma.iter().copied())
                .frequencies([FrequencyChoice {
                    degree2: Some(vec![1, 2]),
                    degree3: None,
                    degree4: None,
                }])
                .initial_states([underwater_x0()])
                .sample_sphere(SVector::zeros(), 2.0, 3, 1)
                .drift(underwater_drift_1a)
                .settings(settings(integrator))
                .shard(k, n)
        };
        let label = format!("underwater vehicle, {mode}");
        let table = run_sweep(&label, vehicle(Integrator::default()));
        if args.verify {
            verify(&table, &run_sweep(&label, vehicle(Integrator::default().finer(2))));
        }
        report_table(&out, &format!("underwater_{mode}"), &label, &table, args.shard.is_some());

        let car = |integrator: Integrator| {
            Sweep::new(Controller::builder(FrontWheelCar), args.t_end)
                .eps(eps.iter().copied())
                .gamma(gamma.iter().copied())
                .initial_states([car_x0()])
                .sample_sphere(SVector::zeros(), 2.0, 3, 2)
                .drift(car_drift_small)
                .settings(settings(integrator))
                .shard(k, n)
        };
        let label = format!("front-wheel car, {mode}");
        let table = run_sweep(&label, car(Integrator::default()));
        if args.verify {
            verify(&table, &run_sweep(&label, car(Integrator::default().finer(7))));
        }
        report_table(&out, &format!("car_{mode}"), &label, &table, args.shard.is_some());
    }

    if args.shard.is_none() {
        basin(&out);
    }
    println!(
        "total {:.1} s; CSV and PNG files are in {}",
        start.elapsed().as_secs_f64(),
        out.display()
    );
}

/// Runs a sweep with a progress bar and reports its wall time.
fn run_sweep<S, G, const N: usize, const M: usize>(
    label: &str,
    sweep: Sweep<'_, S, G, N, M>,
) -> SweepTable<N>
where
    S: ControlAffine<N, M> + Clone + Sync,
    G: liestab::Drift<N> + Sync,
{
    let progress = bar(label, sweep.len());
    let report = |done: usize, _total: usize| progress.set_position(done as u64);
    let t0 = Instant::now();
    let table = or_exit(label, sweep.progress(&report).run());
    progress.finish_and_clear();
    println!("{label}: {} runs in {:.1} s", table.rows.len(), t0.elapsed().as_secs_f64());
    table
}

/// Compares a sweep with the same sweep at tolerances 100x tighter: how many runs change
/// their outcome.
fn verify<const N: usize>(table: &SweepTable<N>, finer: &SweepTable<N>) {
    let changed = table
        .rows
        .iter()
        .zip(&finer.rows)
        .filter(|(a, b)| a.outcome.name() != b.outcome.name())
        .count();
    println!("    at rtol 1e-12, {changed} of {} runs end with another outcome", table.rows.len());
}

/// Writes the CSV; for a whole sweep also the heatmaps and the safe region.
fn report_table<const N: usize>(
    out: &Path,
    name: &str,
    label: &str,
    table: &SweepTable<N>,
    shard: bool,
) {
    let path = out.join(format!("{name}.csv"));
    let written = std::fs::File::create(&path)
        .map_err(|e| e.to_string())
        .and_then(|f| table.write_csv(std::io::BufWriter::new(f)).map_err(|e| e.to_string()));
    if let Err(e) = written {
        eprintln!("cannot write {}: {e}", path.display());
    }
    if shard {
        println!("{label}: {} runs of this shard written to {}", table.rows.len(), path.display());
        return;
    }
    let cells = table.cells();
    let safe: Vec<&CellSummary> = cells.iter().filter(|c| c.fraction_failed == 0.0).collect();
    let converged = cells.iter().filter(|c| c.fraction_converged == 1.0).count();
    println!(
        "{label}: {} runs; {} of {} cells settle or converge from every start ({converged} \
         converge from every start)",
        table.rows.len(),
        safe.len(),
        cells.len()
    );
    if let (Some(lo), Some(hi)) = (
        safe.iter().map(|c| c.gamma * c.eps).min_by(f64::total_cmp),
        safe.iter().map(|c| c.gamma * c.eps).max_by(f64::total_cmp),
    ) {
        let below = safe.iter().filter(|c| c.gamma * c.eps < 1.0).count();
        println!(
            "    those cells have gamma*eps from {lo:.3} to {hi:.2}; {below} of them lie below \
             the theorem's gamma*eps = 1"
        );
    }
    let mut es: Vec<f64> = cells.iter().map(|c| c.eps).collect();
    let mut gs: Vec<f64> = cells.iter().map(|c| c.gamma).collect();
    for v in [&mut es, &mut gs] {
        v.sort_by(f64::total_cmp);
        v.dedup();
    }
    let theorem = |eps: f64| 1.0 / eps;
    let maps = [
        (
            "median decay rate",
            "rate",
            "median fitted decay rate of |x - x*| (1/s)",
            false,
            true,
            "grey: no run of the cell has a fitted rate",
            cells.iter().map(|c| (c.eps, c.gamma, c.median_decay_rate)).collect::<Vec<_>>(),
        ),
        (
            "median final error",
            "error",
            "median final |x - x*| at t_end (the state's units, log scale)",
            true,
            false,
            "grey: the median run failed (stopped early, or the controller could not be built)",
            cells.iter().map(|c| (c.eps, c.gamma, c.median_final_error)).collect(),
        ),
    ];
    for (what, file, quantity, log, bright_is_large, grey, values) in &maps {
        let png = out.join(format!("{name}_{file}.png"));
        let title = format!("{label}: {what}");
        let note = format!("bright = better; {grey}");
        let map = pictures::Heatmap {
            title: &title,
            note: &note,
            x: ("eps", &es),
            y: ("gamma", &gs),
            cells: values,
            quantity,
            log: *log,
            bright_is_large: *bright_is_large,
            curve: Some(("gamma * eps = 1 (Theorem 1 needs eps < 1 / gamma)", &theorem)),
        };
        match pictures::heatmap(&png, &map) {
            Ok(()) => println!("    wrote {}", png.display()),
            Err(e) => eprintln!("cannot plot {}: {e}", png.display()),
        }
    }
}

/// The fraction of 24 initial states in balls of growing radius that converge, for the car
/// and the vehicle at a setting inside the safe region (sampled, gamma = 1, eps = 0.05).
fn basin(out: &Path) {
    let radii = [0.5, 1.0, 2.0, 4.0, 8.0];
    let mut series = Vec::new();
    for (name, fractions) in [
        ("front-wheel car", basin_of(FrontWheelCar, &radii)),
        ("underwater vehicle", basin_of(UnderwaterVehicle, &radii)),
    ] {
        println!(
            "basin, {name} (sampled, gamma 1, eps 0.05, no drift, 12 s): fraction converged {}",
            radii
                .iter()
                .zip(&fractions)
                .map(|(r, f)| format!("{:.0}% within |x0| <= {r}", 100.0 * f))
                .collect::<Vec<_>>()
                .join(", ")
        );
        series.push((name, fractions));
    }
    let png = out.join("basin.png");
    let title = "Fraction of 24 starts with |x0| <= r that converge (sampled, γ = 1, ε = 0.05)";
    match pictures::basin_plot(&png, title, &radii, &series) {
        Ok(()) => println!("    wrote {}", png.display()),
        Err(e) => eprintln!("cannot plot {}: {e}", png.display()),
    }
}

fn basin_of<S, const N: usize, const M: usize>(system: S, radii: &[f64]) -> Vec<f64>
where
    S: ControlAffine<N, M> + Clone + Sync,
{
    radii
        .iter()
        .enumerate()
        .map(|(k, &r)| {
            let table = Sweep::new(Controller::builder(system.clone()), 12.0)
                .eps([0.05])
                .gamma([1.0])
                .sample_ball(SVector::zeros(), r, 24, 100 + k as u64)
                .settings(SimSettings::new().norm_bound(1e3))
                .run();
            table.ok().and_then(|t| t.cells().first().map(|c| c.fraction_converged)).unwrap_or(0.0)
        })
        .collect()
}
