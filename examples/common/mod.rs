//! What the examples share: the command line, the summary table, CSV files and pictures.

#![allow(dead_code)]

pub mod pictures;
pub mod scenarios;

use std::fs;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use clap::{Parser, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use liestab::{Diagnostic, Feedback, Integrator, RunError, Trajectory};
// Not every example uses every name.
#[allow(unused_imports)]
pub use pictures::{Extent, Planar, Reference, Run};

/// Command-line options common to every example.
#[derive(Parser, Debug, Clone)]
pub struct Cli {
    /// Period of the oscillations (default: the paper's value for this example).
    #[arg(long)]
    pub eps: Option<f64>,
    /// Gain gamma (default: the paper's value for this example).
    #[arg(long)]
    pub gamma: Option<f64>,
    /// Simulated time in seconds.
    #[arg(long)]
    pub t_end: Option<f64>,
    /// Feedback mode (default: sampled, the mode Theorem 1 covers, except where an example
    /// reproduces a figure of the paper, which uses continuous feedback).
    #[arg(long, value_enum)]
    pub feedback: Option<Mode>,
    /// Integrator: adaptive Dormand-Prince (rtol 1e-10, the library's default) or fixed-step
    /// RK4. Every run is compared with a finer one (tolerances 100x tighter, or half the step).
    #[arg(long, value_enum, default_value_t = Solver::Dp)]
    pub integrator: Solver,
    /// RK4 steps per period eps (default: 16 per oscillation of the highest frequency).
    #[arg(long)]
    pub steps_per_period: Option<usize>,
    /// Output folder for PNG and CSV files (default: target/liestab-examples/NAME).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// `--feedback`.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// u = h(t, x(t)), as in the paper's figures.
    Continuous,
    /// The theorem's pi_eps-solutions: x sampled at t_j = j eps.
    Sampled,
}

impl From<Mode> for Feedback {
    fn from(m: Mode) -> Feedback {
        match m {
            Mode::Continuous => Feedback::Continuous,
            Mode::Sampled => Feedback::Sampled,
        }
    }
}

/// `--integrator`.
#[derive(ValueEnum, Debug, Clone, Copy, PartialEq, Eq)]
pub enum Solver {
    /// Adaptive Dormand-Prince 5(4), rtol 1e-10, atol 1e-12 (the library's default).
    Dp,
    /// Fixed-step RK4.
    Rk4,
}

impl Cli {
    /// The integrator chosen on the command line.
    pub fn integrator(&self) -> Integrator {
        match self.integrator {
            Solver::Dp => Integrator::default(),
            Solver::Rk4 => Integrator::Rk4 { steps_per_period: self.steps_per_period },
        }
    }

    /// The feedback mode chosen on the command line, or the example's own.
    pub fn feedback_or(&self, example_default: Feedback) -> Feedback {
        self.feedback.map_or(example_default, Feedback::from)
    }

    /// Prints which integrator runs and what the accuracy column means.
    pub fn print_integrator(&self) {
        println!(
            "integrator: {}; every run is repeated with {} and the table's last column is the \
             distance |x(t_end) - x_ref(t_end)| of the two final states",
            self.integrator(),
            match self.integrator {
                Solver::Dp => "tolerances 100x tighter",
                Solver::Rk4 => "half the step",
            }
        );
    }

    /// The output folder, created.
    pub fn out_dir(&self, example: &str) -> PathBuf {
        let dir = self.out.clone().unwrap_or_else(|| {
            Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("target")
                .join("liestab-examples")
                .join(example)
        });
        if let Err(e) = fs::create_dir_all(&dir) {
            eprintln!("cannot create {}: {e}", dir.display());
            std::process::exit(1);
        }
        dir
    }
}

/// The value, or a message and exit code 2 (for invalid options).
pub fn or_exit<T, E: std::fmt::Display>(what: &str, r: Result<T, E>) -> T {
    r.unwrap_or_else(|e| {
        eprintln!("{what}: {e}");
        std::process::exit(2)
    })
}

/// One line of the summary table.
#[derive(Clone)]
pub struct Row {
    pub name: String,
    pub outcome: String,
    pub final_norm: f64,
    pub max_last_half: f64,
    pub mean_last_half: f64,
    pub rate: Option<f64>,
    pub verdict: String,
    /// `|x(t_end) - x_ref(t_end)|` against the finer run, if it was made.
    pub deviation: Option<f64>,
    /// Warnings from the run's diagnostics (sampling condition, inaccurate integration).
    pub warnings: Vec<String>,
    pub steps: usize,
    pub wall: Duration,
    /// The largest `|u_i|` commanded, per input.
    pub peaks: Vec<f64>,
}

impl Row {
    /// Summarises a run; an interrupted run reports its error and the part it recorded.
    pub fn new<const N: usize, const M: usize>(
        name: &str,
        run: &Result<Trajectory<N, M>, RunError<N, M>>,
        wall: Duration,
    ) -> Row {
        let (tr, outcome) = match run {
            Ok(tr) => (Some(tr), "ok".to_string()),
            Err(e) => (e.trajectory(), format!("stopped: {e}")),
        };
        let warnings = tr
            .map(|t| {
                t.diagnostics
                    .iter()
                    .filter(|d| !matches!(d, Diagnostic::Verdict(_)))
                    .map(|d| d.to_string())
                    .collect()
            })
            .unwrap_or_default();
        Row {
            name: name.to_string(),
            outcome,
            final_norm: tr.map_or(f64::NAN, |t| t.final_error()),
            max_last_half: tr.map_or(f64::NAN, |t| t.practical_radius()),
            mean_last_half: tr.map_or(f64::NAN, |t| {
                t.mean_error_after(0.5 * t.times.last().copied().unwrap_or(0.0))
            }),
            rate: tr.and_then(|t| t.decay_rate()),
            verdict: match run {
                Ok(t) => t.verdict().short(),
                Err(_) => "stopped".to_string(),
            },
            deviation: tr.and_then(|t| t.error_estimate).map(|e| e.final_deviation),
            warnings,
            steps: tr.map_or(0, |t| t.steps),
            wall,
            peaks: tr.map_or(vec![], |t| t.peak_inputs.iter().copied().collect()),
        }
    }
}

/// Prints the rows as a table; warnings follow the row they belong to.
pub fn print_table(rows: &[Row]) {
    println!(
        "{:<38} {:>10} {:>10} {:>10} {:>6} {:<18} {:>7} {:>9} {:>8}  peak |u_i|",
        "run",
        "final |x|",
        "mean t>T/2",
        "max t>T/2",
        "rate",
        "verdict",
        "steps",
        "wall",
        "finer Δ"
    );
    for r in rows {
        let rate = r.rate.map_or("-".to_string(), |l| format!("{l:.2}"));
        let dev = r.deviation.map_or("-".to_string(), |d| format!("{d:.1e}"));
        // NaN: not recorded (continuous feedback without `record_inputs`).
        let peaks: Vec<String> = r
            .peaks
            .iter()
            .map(|p| if p.is_nan() { "-".to_string() } else { format!("{p:.3}") })
            .collect();
        println!(
            "{:<38} {:>10.3e} {:>10.3e} {:>10.3e} {:>6} {:<18} {:>7} {:>7.1}ms {:>8}  {}",
            r.name,
            r.final_norm,
            r.mean_last_half,
            r.max_last_half,
            rate,
            r.verdict,
            r.steps,
            r.wall.as_secs_f64() * 1e3,
            dev,
            peaks.join(" ")
        );
        if r.outcome != "ok" {
            println!("    {}", r.outcome);
        }
        for w in &r.warnings {
            println!("    warning: {w}");
        }
    }
}

/// Runs `run` with a progress bar that appears only if it takes longer than a second.
pub fn with_progress<R>(
    label: &str,
    t_end: f64,
    run: impl FnOnce(&dyn Fn(f64)) -> R,
) -> (R, Duration) {
    let bar =
        ProgressBar::with_draw_target(Some((t_end * 1000.0) as u64), ProgressDrawTarget::hidden());
    bar.set_style(
        ProgressStyle::with_template("{msg:>28} [{bar:40}] t = {pos}/{len} ms simulated")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message(label.to_string());
    let start = Instant::now();
    let shown = std::cell::Cell::new(false);
    let report = |t: f64| {
        if !shown.get() && start.elapsed() > Duration::from_secs(1) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            shown.set(true);
        }
        bar.set_position((t * 1000.0) as u64);
    };
    let r = run(&report);
    let wall = start.elapsed();
    bar.finish_and_clear();
    (r, wall)
}

/// Writes a trajectory as CSV.
pub fn write_csv<const N: usize, const M: usize>(dir: &Path, file: &str, tr: &Trajectory<N, M>) {
    let path = dir.join(file);
    match fs::File::create(&path).map(std::io::BufWriter::new) {
        Ok(w) => {
            if let Err(e) = tr.write_csv(w) {
                eprintln!("cannot write {}: {e}", path.display());
            }
        }
        Err(e) => eprintln!("cannot create {}: {e}", path.display()),
    }
}

/// Draws a closed-loop figure (states, and the error on a log axis) and reports where it went.
pub fn save_plot<const N: usize, const M: usize>(
    dir: &Path,
    file: &str,
    title: &str,
    runs: &[Run<'_, N, M>],
) {
    let path = dir.join(file);
    report(&path, pictures::closed_loop(&path, title, runs));
}

/// Draws one top view per run, all at the same scale (`FILE_top_NAME.png` for the names
/// given), and reports where they went.
pub fn save_top_views<B: Planar<N>, const N: usize, const M: usize>(
    dir: &Path,
    body: &B,
    runs: &[(&str, &str, &Trajectory<N, M>)],
) {
    let extent = Extent::of(body, &runs.iter().map(|r| r.2).collect::<Vec<_>>());
    for (k, (file, title, tr)) in runs.iter().enumerate() {
        let path = dir.join(file);
        report(&path, pictures::top_view(&path, title, body, tr, k, extent));
    }
}

/// Says where a picture went, or why it is missing.
pub fn report(path: &Path, drawn: pictures::Drawn) {
    match drawn {
        Ok(()) => println!("wrote {}", path.display()),
        Err(e) => eprintln!("cannot draw {}: {e}", path.display()),
    }
}
