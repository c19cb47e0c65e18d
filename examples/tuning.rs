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
use common::or_exit;
use common::scenarios::*;
use indicatif::{ProgressBar, ProgressStyle};
use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{
    CellSummary, ControlAffine, Controller, Feedback, FrequencyChoice, Integrator, SimSettings,
    Sweep, SweepTable,
};
use plotters::prelude::*;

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
                .frequencies([FrequencyChoice { degree2: Some(vec![1, 2]), degree3: None }])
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
        .filter(|(a, b)| a.outcome.kind() != b.outcome.kind())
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
    let rate = |c: &CellSummary| c.median_decay_rate;
    let error = |c: &CellSummary| c.median_final_error.max(1e-12).log10();
    for (what, f, file, higher_is_better) in [
        ("median decay rate", &rate as &dyn Fn(&CellSummary) -> f64, "rate", true),
        ("log10 median final error", &error, "error", false),
    ] {
        let png = out.join(format!("{name}_{file}.png"));
        match heatmap(&png, &format!("{label}: {what}"), &cells, f, higher_is_better) {
            Ok(()) => println!("    wrote {}", png.display()),
            Err(e) => eprintln!("cannot plot {}: {e}", png.display()),
        }
    }
}

/// A heatmap over log eps and log gamma with the line gamma * eps = 1.
fn heatmap(
    path: &Path,
    title: &str,
    cells: &[CellSummary],
    value: &dyn Fn(&CellSummary) -> f64,
    higher_is_better: bool,
) -> Result<(), Box<dyn std::error::Error>> {
    common::register_font();
    let root = BitMapBackend::new(path, (760, 660)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut es: Vec<f64> = cells.iter().map(|c| c.eps).collect();
    let mut gs: Vec<f64> = cells.iter().map(|c| c.gamma).collect();
    es.sort_by(f64::total_cmp);
    es.dedup();
    gs.sort_by(f64::total_cmp);
    gs.dedup();
    let half = |v: &[f64]| if v.len() > 1 { 0.5 * (v[1] / v[0]).ln() } else { 0.5 };
    let (he, hg) = (half(&es), half(&gs));
    let (e0, e1) = (es[0].ln() - he, es[es.len() - 1].ln() + he);
    let (g0, g1) = (gs[0].ln() - hg, gs[gs.len() - 1].ln() + hg);
    let vals: Vec<f64> = cells.iter().map(value).filter(|v| v.is_finite()).collect();
    let (lo, hi) =
        vals.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let (top, body) = root.split_vertically(56);
    top.draw(&Text::new(title.to_string(), (12, 8), ("sans-serif", 20)))?;
    top.draw(&Text::new(
        "green = better; black line: gamma * eps = 1; grey: most runs failed",
        (12, 34),
        ("sans-serif", 13),
    ))?;
    let mut chart = ChartBuilder::on(&body)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(56)
        .build_cartesian_2d(e0..e1, g0..g1)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("eps (log scale)")
        .y_desc("gamma (log scale)")
        .x_label_formatter(&|v| format!("{:.3}", v.exp()))
        .y_label_formatter(&|v| format!("{:.2}", v.exp()))
        .label_style(("sans-serif", 13))
        .draw()?;
    chart.draw_series(cells.iter().map(|c| {
        let v = value(c);
        let color = if v.is_finite() && hi > lo {
            let s = (v - lo) / (hi - lo);
            let good = if higher_is_better { s } else { 1.0 - s };
            HSLColor(0.33 * good, 0.75, 0.5).to_rgba()
        } else if v.is_finite() {
            HSLColor(0.33, 0.75, 0.5).to_rgba()
        } else {
            RGBAColor(200, 200, 200, 1.0)
        };
        let (x, y) = (c.eps.ln(), c.gamma.ln());
        Rectangle::new([(x - he, y - hg), (x + he, y + hg)], color.filled())
    }))?;
    chart.draw_series(cells.iter().map(|c| {
        let v = value(c);
        let text = if v.is_finite() { format!("{v:.1}") } else { "-".to_string() };
        Text::new(text, (c.eps.ln() - 0.4 * he, c.gamma.ln()), ("sans-serif", 12))
    }))?;
    // gamma * eps = 1: ln gamma = -ln eps.
    chart.draw_series(LineSeries::new([(e0, -e0), (e1, -e1)], BLACK.stroke_width(3)))?;
    root.present()?;
    Ok(())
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
    let draw = || -> Result<(), Box<dyn std::error::Error>> {
        common::register_font();
        let root = BitMapBackend::new(&png, (760, 420)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption("Fraction of starts in the ball |x0| <= r that converge", ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d((0.4f64..10.0).log_scale(), 0.0f64..1.05)?;
        chart.configure_mesh().x_desc("r").y_desc("fraction").draw()?;
        for (k, (name, fr)) in series.iter().enumerate() {
            let color = Palette99::pick(k).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    radii.iter().copied().zip(fr.iter().copied()),
                    color.stroke_width(3),
                ))?
                .label(*name)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color));
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.85)).draw()?;
        root.present()?;
        Ok(())
    };
    match draw() {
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
