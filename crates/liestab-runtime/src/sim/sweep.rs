//! Parallel sweeps: a grid over `eps`, `gamma` and frequencies crossed with a set of initial
//! states, every run with the same drift, feedback, integrator and stop conditions; a table of
//! results with CSV export, per-cell summaries, and shards that merge into the whole sweep.
//!
//! The crate documentation of `liestab` has a complete example.

use std::io::{Read, Write};
use std::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use rayon::prelude::*;

use super::simulate::{Drift, Integrator, NoDrift};
use super::trajectory::{Trajectory, Verdict};
use crate::control::{Controller, Feedback};
use crate::system::ControlAffine;

/// The frequencies of one sweep cell: `None` for a kind means "chosen automatically".
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FrequencyChoice {
    /// `kappa` per first-order bracket column, in frame order.
    pub pairs: Option<Vec<u32>>,
    /// `(kappa1, kappa2)` per second-order bracket column, in frame order.
    pub triples: Option<Vec<(u32, u32)>>,
}

impl FrequencyChoice {
    /// All frequencies chosen automatically.
    pub fn automatic() -> Self {
        Self::default()
    }

    /// A label for tables: `auto`, or e.g. `7; 1-4` (pairs; triples).
    pub fn label(&self) -> String {
        if self.pairs.is_none() && self.triples.is_none() {
            return "auto".to_string();
        }
        let pairs = self.pairs.as_ref().map_or("auto".to_string(), |p| {
            p.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")
        });
        let triples = self.triples.as_ref().map_or("auto".to_string(), |t| {
            t.iter().map(|(a, b)| format!("{a}-{b}")).collect::<Vec<_>>().join(" ")
        });
        format!("{pairs}; {triples}")
    }
}

/// How one run of a sweep ended.
#[derive(Clone, Debug, PartialEq)]
pub enum RunOutcome {
    /// The run reached `t_end`; its verdict.
    Finished(Verdict),
    /// The run stopped early (singular frame, non-finite state, norm bound, ...): the message.
    Stopped(String),
    /// The controller could not be built (invalid parameters or frequencies): the message.
    Invalid(String),
}

impl RunOutcome {
    /// `converged`, `settled`, `diverged`, `stopped` or `invalid`.
    pub fn kind(&self) -> &'static str {
        match self {
            RunOutcome::Finished(Verdict::Converged { .. }) => "converged",
            RunOutcome::Finished(Verdict::Settled { .. }) => "settled",
            RunOutcome::Finished(Verdict::Diverged { .. }) => "diverged",
            RunOutcome::Stopped(_) => "stopped",
            RunOutcome::Invalid(_) => "invalid",
        }
    }
}

/// One run of a sweep: its parameters, initial state and figures of merit.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow<const N: usize> {
    /// Position in the whole (unsharded) sweep.
    pub index: usize,
    /// The period.
    pub eps: f64,
    /// The gain.
    pub gamma: f64,
    /// The frequencies' label ([`FrequencyChoice::label`]).
    pub frequencies: String,
    /// The initial state.
    pub x0: SVector<f64, N>,
    /// `|x0 - x*|`.
    pub initial_error: f64,
    /// `|x - x*|` at the end (of what was recorded, for a stopped run; NaN if invalid).
    pub final_error: f64,
    /// The fitted decay rate, if enough points qualified.
    pub decay_rate: Option<f64>,
    /// The largest `|x - x*|` over the last half.
    pub practical_radius: f64,
    /// Integrator steps.
    pub steps: usize,
    /// How it ended.
    pub outcome: RunOutcome,
}

/// Per-cell summary over the initial states of one `(eps, gamma, frequencies)`.
#[derive(Clone, Debug, PartialEq)]
pub struct CellSummary {
    /// The period.
    pub eps: f64,
    /// The gain.
    pub gamma: f64,
    /// The frequencies' label.
    pub frequencies: String,
    /// Runs in the cell.
    pub runs: usize,
    /// Median final error (runs that stopped early or could not be built count as infinite).
    pub median_final_error: f64,
    /// Largest final error (infinite if a run stopped early or could not be built).
    pub worst_final_error: f64,
    /// Fraction of runs with the verdict "converged".
    pub fraction_converged: f64,
    /// Fraction of runs that diverged, stopped early or could not be built.
    pub fraction_failed: f64,
    /// Median fitted decay rate over the runs that have one (NaN if none).
    pub median_decay_rate: f64,
}

/// The results of a sweep, one row per run, ordered by index.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepTable<const N: usize> {
    /// State names, for the CSV header.
    pub state_names: Vec<String>,
    /// The rows.
    pub rows: Vec<SweepRow<N>>,
}

/// A grid of closed-loop runs: `eps`, `gamma` and frequency choices crossed with initial
/// states, each run with the same drift, feedback, integrator and stop conditions, in parallel.
/// The crate documentation of `liestab` has a complete example.
pub struct Sweep<'p, S, G, const N: usize, const M: usize> {
    grid: Grid<'p, S, N>,
    drift: G,
}

/// Everything of a sweep but its drift (whose type changes with [`Sweep::drift`]).
struct Grid<'p, S, const N: usize> {
    system: S,
    t_end: f64,
    eps: Vec<f64>,
    gamma: Vec<f64>,
    /// Column gains `gamma * factor_j` instead of `gamma` for every column.
    gain_factors: Option<[f64; N]>,
    frequencies: Vec<FrequencyChoice>,
    unchecked: bool,
    max_condition: Option<f64>,
    target: SVector<f64, N>,
    initial: Vec<SVector<f64, N>>,
    feedback: Feedback,
    integrator: Integrator,
    norm_bound: Option<f64>,
    max_steps: Option<usize>,
    threads: Option<usize>,
    shard: (usize, usize),
    progress: Option<&'p (dyn Fn(usize, usize) + Sync)>,
}

impl<'p, S, const N: usize, const M: usize> Sweep<'p, S, NoDrift, N, M>
where
    S: ControlAffine<N, M> + Clone + Sync,
{
    /// A sweep of `system` over `[0, t_end]`: by default `eps = 0.1`, `gamma = 1`, automatic
    /// frequencies, the origin as target, no drift, sampled feedback, the default integrator.
    pub fn new(system: S, t_end: f64) -> Self {
        let grid = Grid {
            system,
            t_end,
            eps: vec![0.1],
            gamma: vec![1.0],
            gain_factors: None,
            frequencies: vec![FrequencyChoice::automatic()],
            unchecked: false,
            max_condition: None,
            target: SVector::zeros(),
            initial: Vec::new(),
            feedback: Feedback::default(),
            integrator: Integrator::default(),
            norm_bound: None,
            max_steps: None,
            threads: None,
            shard: (0, 1),
            progress: None,
        };
        Sweep { grid, drift: NoDrift }
    }
}

impl<'p, S, G, const N: usize, const M: usize> Sweep<'p, S, G, N, M>
where
    S: ControlAffine<N, M> + Clone + Sync,
    G: Drift<N> + Sync,
{
    /// The periods to try.
    pub fn eps(mut self, values: impl IntoIterator<Item = f64>) -> Self {
        self.grid.eps = values.into_iter().collect();
        self
    }

    /// The gains to try.
    pub fn gamma(mut self, values: impl IntoIterator<Item = f64>) -> Self {
        self.grid.gamma = values.into_iter().collect();
        self
    }

    /// A gain per frame column that scales with the cell's `gamma`: column `j` gets
    /// `gamma * factors[j]` (see [`crate::ControllerBuilder::column_gains`]); e.g. the paper's
    /// printed car law is `[1, 1, 1/7, 1/4]`.
    pub fn column_gain_factors(mut self, factors: [f64; N]) -> Self {
        self.grid.gain_factors = Some(factors);
        self
    }

    /// Skips the frequency rules for every run (see
    /// [`crate::ControllerBuilder::unchecked_frequencies`]), e.g. for the paper's own values.
    pub fn unchecked_frequencies(mut self) -> Self {
        self.grid.unchecked = true;
        self
    }

    /// The condition bound of every run's frame (see
    /// [`crate::ControllerBuilder::max_condition`]).
    pub fn max_condition(mut self, bound: f64) -> Self {
        self.grid.max_condition = Some(bound);
        self
    }

    /// The frequency choices to try (by default one, automatic).
    pub fn frequencies(mut self, choices: impl IntoIterator<Item = FrequencyChoice>) -> Self {
        self.grid.frequencies = choices.into_iter().collect();
        self
    }

    /// The target `x*` of every run.
    pub fn target(mut self, target: SVector<f64, N>) -> Self {
        self.grid.target = target;
        self
    }

    /// Adds the given initial states.
    pub fn initial_states(mut self, states: impl IntoIterator<Item = SVector<f64, N>>) -> Self {
        self.grid.initial.extend(states);
        self
    }

    /// Adds `count` initial states drawn uniformly from the box `[lo, hi]` with `seed`.
    pub fn sample_box(
        mut self,
        lo: SVector<f64, N>,
        hi: SVector<f64, N>,
        count: usize,
        seed: u64,
    ) -> Self {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        for _ in 0..count {
            let x = SVector::from_fn(|k, _| lo[k] + (hi[k] - lo[k]) * rng.random::<f64>());
            self.grid.initial.push(x);
        }
        self
    }

    /// Adds `count` initial states drawn uniformly from the ball of `radius` around `center`
    /// with `seed`.
    pub fn sample_ball(
        mut self,
        center: SVector<f64, N>,
        radius: f64,
        count: usize,
        seed: u64,
    ) -> Self {
        let points = unit_ball::<N>(count, seed);
        self.grid.initial.extend(points.into_iter().map(|v| center + v * radius));
        self
    }

    /// Adds `count` initial states drawn uniformly from the sphere of `radius` around `center`
    /// with `seed` (all at the same distance, e.g. to judge practical stability from outside
    /// the neighbourhood that a drift allows).
    pub fn sample_sphere(
        mut self,
        center: SVector<f64, N>,
        radius: f64,
        count: usize,
        seed: u64,
    ) -> Self {
        // Points of the ball have uniform directions; scale each to the radius.
        let points = unit_ball::<N>(count, seed);
        let on_sphere = |v: SVector<f64, N>| {
            let n = v.norm();
            if n > 0.0 {
                v * (radius / n)
            } else {
                v
            }
        };
        self.grid.initial.extend(points.into_iter().map(|v| center + on_sphere(v)));
        self
    }

    /// The drift of every run.
    pub fn drift<G2>(self, drift: G2) -> Sweep<'p, S, G2, N, M>
    where
        G2: Fn(f64, &SVector<f64, N>) -> SVector<f64, N> + Sync,
    {
        Sweep { grid: self.grid, drift }
    }

    /// Sampled (the default) or continuous feedback.
    pub fn feedback(mut self, feedback: Feedback) -> Self {
        self.grid.feedback = feedback;
        self
    }

    /// The integrator of every run.
    pub fn integrator(mut self, integrator: Integrator) -> Self {
        self.grid.integrator = integrator;
        self
    }

    /// Ends a run when `|x - x*|` exceeds `bound` (a diverging run then costs little).
    pub fn norm_bound(mut self, bound: f64) -> Self {
        self.grid.norm_bound = Some(bound);
        self
    }

    /// Ends a run after `n` integrator steps (it becomes a stopped row).
    pub fn max_steps(mut self, n: usize) -> Self {
        self.grid.max_steps = Some(n);
        self
    }

    /// Runs on `n` threads (by default rayon's, one per core).
    pub fn threads(mut self, n: usize) -> Self {
        self.grid.threads = Some(n.max(1));
        self
    }

    /// Runs only shard `k` of `n` (`0 <= k < n`, checked by [`Sweep::run`]): the runs whose
    /// index is `k` modulo `n`. The shards' tables (or CSV files) merge into the whole sweep's
    /// with [`SweepTable::merge`].
    pub fn shard(mut self, k: usize, n: usize) -> Self {
        self.grid.shard = (k, n);
        self
    }

    /// Calls `report(done, total)` after every run, from the worker threads.
    pub fn progress(mut self, report: &'p (dyn Fn(usize, usize) + Sync)) -> Self {
        self.grid.progress = Some(report);
        self
    }

    /// The number of runs of the whole sweep (all shards).
    pub fn len(&self) -> usize {
        self.grid.eps.len()
            * self.grid.gamma.len()
            * self.grid.frequencies.len()
            * self.grid.initial.len()
    }

    /// True when the sweep has no runs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The run with this index: `(eps, gamma, frequencies, x0)`.
    fn run_parameters(&self, index: usize) -> (f64, f64, &FrequencyChoice, &SVector<f64, N>) {
        let s = self.grid.initial.len();
        let f = self.grid.frequencies.len();
        let g = self.grid.gamma.len();
        let (rest, si) = (index / s, index % s);
        let (rest, fi) = (rest / f, rest % f);
        let (ei, gi) = (rest / g, rest % g);
        (self.grid.eps[ei], self.grid.gamma[gi], &self.grid.frequencies[fi], &self.grid.initial[si])
    }

    fn run_one(&self, index: usize) -> SweepRow<N> {
        let (eps, gamma, freq, x0) = self.run_parameters(index);
        let mut row = SweepRow {
            index,
            eps,
            gamma,
            frequencies: freq.label(),
            x0: *x0,
            initial_error: (x0 - self.grid.target).norm(),
            final_error: f64::NAN,
            decay_rate: None,
            practical_radius: f64::NAN,
            steps: 0,
            outcome: RunOutcome::Invalid(String::new()),
        };
        let mut b = Controller::builder(self.grid.system.clone())
            .eps(eps)
            .gamma(gamma)
            .target(self.grid.target);
        if let Some(p) = &freq.pairs {
            b = b.pair_frequencies(p.iter().copied());
        }
        if let Some(t) = &freq.triples {
            b = b.triple_frequencies(t.iter().copied());
        }
        if let Some(factors) = self.grid.gain_factors {
            b = b.column_gains(factors.map(|f| gamma * f));
        }
        if self.grid.unchecked {
            b = b.unchecked_frequencies();
        }
        if let Some(bound) = self.grid.max_condition {
            b = b.max_condition(bound);
        }
        let controller = match b.build() {
            Ok(c) => c,
            Err(e) => {
                row.outcome = RunOutcome::Invalid(e.to_string());
                return row;
            }
        };
        let mut sim = controller
            .simulate(*x0, self.grid.t_end)
            .drift_term(Shared(&self.drift))
            .feedback(self.grid.feedback)
            .integrator(self.grid.integrator);
        if let Some(bound) = self.grid.norm_bound {
            sim = sim.norm_bound(bound);
        }
        if let Some(n) = self.grid.max_steps {
            sim = sim.max_steps(n);
        }
        let (tr, outcome): (Option<&Trajectory<N, M>>, RunOutcome);
        let result = sim.run();
        match &result {
            Ok(t) => {
                tr = Some(t);
                outcome = RunOutcome::Finished(t.verdict());
            }
            Err(e) => {
                tr = e.trajectory();
                outcome = match e.sim_error() {
                    Some(_) => RunOutcome::Stopped(e.to_string()),
                    None => RunOutcome::Invalid(e.to_string()),
                };
            }
        }
        if let Some(t) = tr {
            row.final_error = t.final_error();
            row.decay_rate = t.decay_rate();
            row.practical_radius = t.practical_radius();
            row.steps = t.steps;
        }
        row.outcome = outcome;
        row
    }

    /// Runs the sweep (this shard of it) in parallel; a failing run is a row, never an abort.
    ///
    /// # Errors
    /// [`SweepError::InvalidShard`] unless `0 <= k < n`.
    pub fn run(&self) -> Result<SweepTable<N>, SweepError> {
        let (k, n) = self.grid.shard;
        if n == 0 || k >= n {
            return Err(SweepError::InvalidShard { k, n });
        }
        let indices: Vec<usize> = (k..self.len()).step_by(n).collect();
        let total = indices.len();
        let done = AtomicUsize::new(0);
        let work = || -> Vec<SweepRow<N>> {
            indices
                .par_iter()
                .map(|&i| {
                    let row = self.run_one(i);
                    let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                    if let Some(report) = self.grid.progress {
                        report(d, total);
                    }
                    row
                })
                .collect()
        };
        let rows =
            match self.grid.threads.map(|t| rayon::ThreadPoolBuilder::new().num_threads(t).build())
            {
                Some(Ok(pool)) => pool.install(work),
                // No pool (or none requested): rayon's global one.
                _ => work(),
            };
        let state_names = S::STATE_NAMES.iter().map(|s| s.to_string()).collect();
        Ok(SweepTable { state_names, rows })
    }
}

/// Why a sweep could not run or its shards could not be merged.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SweepError {
    /// A shard `k` of `n` with `k >= n` or `n = 0`.
    #[error("shard {k} of {n} does not exist: shards are numbered 0 to n - 1")]
    InvalidShard {
        /// The shard asked for.
        k: usize,
        /// The number of shards.
        n: usize,
    },
    /// Two shards hold the same run (a shard was run twice, or the sweeps differ).
    #[error("run {index} appears in more than one shard")]
    DuplicateRun {
        /// The run's index.
        index: usize,
    },
    /// The shards name different states (they come from different systems).
    #[error("the shards name different states: {first:?} and {other:?}")]
    DifferentStates {
        /// The first shard's state names.
        first: Vec<String>,
        /// Another shard's.
        other: Vec<String>,
    },
}

/// The sweep's drift, shared by every run.
struct Shared<'a, G>(&'a G);

impl<G: Drift<N>, const N: usize> Drift<N> for Shared<'_, G> {
    #[inline]
    fn drift(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self.0.drift(t, x)
    }
}

/// Why a sweep CSV could not be read.
#[derive(Debug, thiserror::Error)]
pub enum SweepCsvError {
    /// The CSV layer failed (I/O or syntax).
    #[error(transparent)]
    Csv(#[from] csv::Error),
    /// A field does not parse.
    #[error("line {line}: cannot read column {column}: {value:?}")]
    Field {
        /// Line number (1 = header).
        line: usize,
        /// The column's name.
        column: String,
        /// The text found.
        value: String,
    },
    /// The header does not match the expected columns.
    #[error("the header has {found} columns, expected {expected}")]
    Header {
        /// Columns found.
        found: usize,
        /// Columns expected.
        expected: usize,
    },
}

impl<const N: usize> SweepTable<N> {
    /// The CSV header.
    fn header(&self) -> Vec<String> {
        let mut h: Vec<String> =
            ["index", "eps", "gamma", "frequencies"].iter().map(|s| s.to_string()).collect();
        h.extend(self.state_names.iter().map(|s| format!("{s}_0")));
        h.extend(
            [
                "initial_error",
                "final_error",
                "decay_rate",
                "practical_radius",
                "steps",
                "outcome",
                "message",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        h
    }

    /// Writes one row per run as CSV (shortest round-trip numbers, so that reading it back and
    /// writing it again gives the same text).
    pub fn write_csv(&self, w: impl Write) -> Result<(), csv::Error> {
        let mut out = csv::Writer::from_writer(w);
        out.write_record(self.header())?;
        for r in &self.rows {
            let mut rec = vec![
                r.index.to_string(),
                r.eps.to_string(),
                r.gamma.to_string(),
                r.frequencies.clone(),
            ];
            rec.extend(r.x0.iter().map(f64::to_string));
            let message = match &r.outcome {
                RunOutcome::Finished(v) => v.to_string(),
                RunOutcome::Stopped(m) | RunOutcome::Invalid(m) => m.clone(),
            };
            rec.extend([
                r.initial_error.to_string(),
                r.final_error.to_string(),
                r.decay_rate.map_or(String::new(), |d| d.to_string()),
                r.practical_radius.to_string(),
                r.steps.to_string(),
                r.outcome.kind().to_string(),
                message,
            ]);
            out.write_record(rec)?;
        }
        out.flush()?;
        Ok(())
    }

    /// Reads a table written by [`SweepTable::write_csv`].
    pub fn read_csv(r: impl Read) -> Result<Self, SweepCsvError> {
        let mut reader = csv::Reader::from_reader(r);
        let header: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
        let expected = 4 + N + 7;
        if header.len() != expected {
            return Err(SweepCsvError::Header { found: header.len(), expected });
        }
        let state_names = header[4..4 + N]
            .iter()
            .map(|h| h.strip_suffix("_0").unwrap_or(h).to_string())
            .collect();
        let mut rows = Vec::new();
        for (k, rec) in reader.records().enumerate() {
            let rec = rec?;
            let line = k + 2;
            let field = |c: usize| rec.get(c).unwrap_or("");
            let bad = |c: usize| SweepCsvError::Field {
                line,
                column: header[c].clone(),
                value: field(c).to_string(),
            };
            let num = |c: usize| field(c).parse::<f64>().map_err(|_| bad(c));
            let int = |c: usize| field(c).parse::<usize>().map_err(|_| bad(c));
            let mut x0 = SVector::<f64, N>::zeros();
            for i in 0..N {
                x0[i] = num(4 + i)?;
            }
            let c = 5 + N;
            let initial_error = num(c - 1)?;
            let decay_rate = if field(c + 1).is_empty() { None } else { Some(num(c + 1)?) };
            let final_error = num(c)?;
            let practical_radius = num(c + 2)?;
            let message = field(c + 5).to_string();
            let outcome = match field(c + 4) {
                "converged" => {
                    RunOutcome::Finished(Verdict::Converged { initial_error, final_error })
                }
                "settled" => RunOutcome::Finished(Verdict::Settled {
                    initial_error,
                    radius: practical_radius,
                }),
                "diverged" => {
                    RunOutcome::Finished(Verdict::Diverged { initial_error, final_error })
                }
                "stopped" => RunOutcome::Stopped(message),
                "invalid" => RunOutcome::Invalid(message),
                _ => return Err(bad(c + 4)),
            };
            rows.push(SweepRow {
                index: int(0)?,
                eps: num(1)?,
                gamma: num(2)?,
                frequencies: field(3).to_string(),
                x0,
                initial_error,
                final_error,
                decay_rate,
                practical_radius,
                steps: int(c + 3)?,
                outcome,
            });
        }
        Ok(SweepTable { state_names, rows })
    }

    /// Merges shard tables into the table of the whole sweep (rows ordered by index).
    ///
    /// # Errors
    /// [`SweepError::DuplicateRun`] when two shards hold the same run,
    /// [`SweepError::DifferentStates`] when they come from different systems.
    pub fn merge(shards: impl IntoIterator<Item = SweepTable<N>>) -> Result<Self, SweepError> {
        let mut state_names: Option<Vec<String>> = None;
        let mut rows = Vec::new();
        for s in shards {
            match &state_names {
                None => state_names = Some(s.state_names),
                Some(first) if *first != s.state_names => {
                    let (first, other) = (first.clone(), s.state_names);
                    return Err(SweepError::DifferentStates { first, other });
                }
                Some(_) => {}
            }
            rows.extend(s.rows);
        }
        rows.sort_by_key(|r| r.index);
        if let Some(w) = rows.windows(2).find(|w| w[0].index == w[1].index) {
            return Err(SweepError::DuplicateRun { index: w[0].index });
        }
        Ok(SweepTable { state_names: state_names.unwrap_or_default(), rows })
    }

    /// Summaries per `(eps, gamma, frequencies)` cell, in the sweep's order.
    pub fn cells(&self) -> Vec<CellSummary> {
        let mut cells: Vec<(f64, f64, String, Vec<&SweepRow<N>>)> = Vec::new();
        for r in &self.rows {
            match cells
                .iter_mut()
                .find(|(e, g, f, _)| *e == r.eps && *g == r.gamma && *f == r.frequencies)
            {
                Some(cell) => cell.3.push(r),
                None => cells.push((r.eps, r.gamma, r.frequencies.clone(), vec![r])),
            }
        }
        cells
            .into_iter()
            .map(|(eps, gamma, frequencies, rows)| {
                let finals: Vec<f64> = rows
                    .iter()
                    .map(|r| match r.outcome {
                        RunOutcome::Finished(_) => r.final_error,
                        _ => f64::INFINITY,
                    })
                    .collect();
                let rates: Vec<f64> = rows.iter().filter_map(|r| r.decay_rate).collect();
                let converged = rows
                    .iter()
                    .filter(|r| {
                        matches!(r.outcome, RunOutcome::Finished(Verdict::Converged { .. }))
                    })
                    .count();
                let failed = rows
                    .iter()
                    .filter(|r| {
                        !matches!(
                            r.outcome,
                            RunOutcome::Finished(
                                Verdict::Converged { .. } | Verdict::Settled { .. }
                            )
                        )
                    })
                    .count();
                CellSummary {
                    eps,
                    gamma,
                    frequencies,
                    runs: rows.len(),
                    median_final_error: median(&finals),
                    worst_final_error: finals.iter().copied().fold(f64::NEG_INFINITY, f64::max),
                    fraction_converged: converged as f64 / rows.len() as f64,
                    fraction_failed: failed as f64 / rows.len() as f64,
                    median_decay_rate: median(&rates),
                }
            })
            .collect()
    }
}

/// `count` points drawn uniformly from the unit ball with `seed`: a Gaussian direction and
/// the radius `U^(1/N)`, which works in any dimension (zeros when `N = 0`).
fn unit_ball<const N: usize>(count: usize, seed: u64) -> Vec<SVector<f64, N>> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let g = SVector::<f64, N>::from_fn(|_, _| rng.sample::<f64, _>(StandardNormal));
            let norm = g.norm();
            if N == 0 || norm == 0.0 {
                return SVector::zeros();
            }
            let r = rng.random::<f64>().powf(1.0 / N as f64);
            g * (r / norm)
        })
        .collect()
}

/// The median (NaN for no values; NaN values sort last).
fn median(values: &[f64]) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    let mut v = values.to_vec();
    v.sort_by(|a, b| a.total_cmp(b));
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}
