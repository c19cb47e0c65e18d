//! The results of a sweep: one row per run, shards merged, summaries per cell.

use nalgebra::SVector;

use super::shard::Shard;
use crate::sim::verdict::Verdict;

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
    /// The frequencies' label ([`crate::FrequencyChoice::label`]).
    pub frequencies: String,
    /// The initial state.
    pub x0: SVector<f64, N>,
    /// `|x0 - x*|`.
    pub initial_error: f64,
    /// `|x - x*|` at the end (of what was recorded, for a stopped run; NaN if invalid).
    pub final_error: f64,
    /// The decay rate fitted at the period boundaries ([`crate::Trajectory::decay_rate`]), if
    /// enough boundaries qualified.
    pub decay_rate: Option<f64>,
    /// The largest `|x - x*|` over the last half.
    pub practical_radius: f64,
    /// The largest `|u_i|` the controller commanded, per input (see
    /// [`crate::Trajectory::peak_inputs`]; empty when the run did not start).
    pub peak_inputs: Vec<f64>,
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
    /// Median decay rate (fitted at the period boundaries) over the runs that have one (NaN if
    /// none).
    pub median_decay_rate: f64,
    /// The largest `|u_i|` commanded over the cell's runs, per input (to tell which
    /// `(eps, gamma)` respect given limits).
    pub worst_peak_inputs: Vec<f64>,
}

/// The results of a sweep, one row per run, ordered by index.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepTable<const N: usize> {
    /// State names, for the CSV header.
    pub state_names: Vec<String>,
    /// The rows.
    pub rows: Vec<SweepRow<N>>,
    /// Which runs of the sweep the table holds ([`Shard`] 0 of 1 for a whole sweep); `None`
    /// when unknown (a CSV file without rows says not).
    pub shard: Option<Shard>,
}

impl<const N: usize> SweepTable<N> {
    /// Summaries per `(eps, gamma, frequencies)` cell, in the sweep's order. A sweep refuses a
    /// NaN `eps` or `gamma`, but a table read from a CSV file may have them: the NaN rows of a
    /// cell form one cell (NaN equals NaN here), and `0` equals `-0`.
    pub fn cells(&self) -> Vec<CellSummary> {
        let same = |a: f64, b: f64| a == b || (a.is_nan() && b.is_nan());
        let mut cells: Vec<(f64, f64, String, Vec<&SweepRow<N>>)> = Vec::new();
        for r in &self.rows {
            match cells
                .iter_mut()
                .find(|(e, g, f, _)| same(*e, r.eps) && same(*g, r.gamma) && *f == r.frequencies)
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
                    worst_peak_inputs: worst_peaks(&rows),
                }
            })
            .collect()
    }
}

impl<const N: usize> SweepTable<N> {
    /// The design helper's answer: the cells in which every run converged or settled (and,
    /// given `limits`, whose worst peak inputs are known, one per limit, and within them),
    /// best first: by the worst final error, then the median. With a limited template and a
    /// time budget as `t_end`, the first cell is the `(eps, gamma)` that ends closest to the
    /// target from every start.
    pub fn ranked_cells(&self, limits: Option<&[f64]>) -> Vec<CellSummary> {
        let within = |c: &CellSummary| match limits {
            None => true,
            Some(l) => {
                c.worst_peak_inputs.len() == l.len()
                    && c.worst_peak_inputs.iter().zip(l).all(|(p, l)| *p <= *l)
            }
        };
        let mut cells: Vec<CellSummary> =
            self.cells().into_iter().filter(|c| c.fraction_failed == 0.0 && within(c)).collect();
        cells.sort_by(|a, b| {
            a.worst_final_error
                .total_cmp(&b.worst_final_error)
                .then(a.median_final_error.total_cmp(&b.median_final_error))
        });
        cells
    }
}

/// The largest entry per input over the rows that have peaks.
fn worst_peaks<const N: usize>(rows: &[&SweepRow<N>]) -> Vec<f64> {
    let m = rows.iter().map(|r| r.peak_inputs.len()).max().unwrap_or(0);
    (0..m)
        .map(|i| rows.iter().filter_map(|r| r.peak_inputs.get(i)).fold(0.0, |a: f64, b| a.max(*b)))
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
