//! The results of a sweep: one row per run, shards merged, summaries per cell.

use nalgebra::SVector;

use super::error::SweepError;
use super::outcome::RunOutcome;
use super::shard::Shard;
use crate::sim::verdict::Verdict;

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
    /// enough boundaries qualified. It fits only the boundaries whose error is above twice the
    /// largest boundary error over the last half, so for a run that is still far from the
    /// target at half time (one that drives at its input limits, say) it is the rate of the
    /// early approach, not of the final convergence.
    pub decay_rate: Option<f64>,
    /// The largest `|x - x*|` over the last half ([`crate::Trajectory::practical_radius`]): for
    /// a run that converges late it is about the error at half time, not a neighbourhood that
    /// the run settles in (NaN if invalid).
    pub practical_radius: f64,
    /// The largest `|u_i|` the controller commanded, per input (see
    /// [`crate::Trajectory::peak_inputs`]): NaN when not recorded (continuous feedback without
    /// `record_inputs`), empty when the run did not start.
    pub peak_inputs: Vec<f64>,
    /// The sweep's settling tolerance ([`crate::Sweep::settling_tolerance`]), if it had one.
    pub settling_tolerance: Option<f64>,
    /// The first recorded time after which `|x - x*|` stays below the settling tolerance at
    /// every recorded time ([`crate::Trajectory::settling_time`]); `None` without a tolerance,
    /// for a run that did not finish, or one whose last recorded error is not below it.
    pub settling_time: Option<f64>,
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
    /// `(eps, gamma)` respect given limits): NaN (unknown) when a run of the cell did not
    /// record it or has no peaks.
    pub worst_peak_inputs: Vec<f64>,
    /// The largest settling time over the cell's runs ([`SweepRow::settling_time`]); `None`
    /// when a run has none (it did not get within the tolerance, or there was none).
    pub worst_settling_time: Option<f64>,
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
                    worst_settling_time: rows
                        .iter()
                        .map(|r| r.settling_time)
                        .try_fold(f64::NEG_INFINITY, |w, t| t.map(|t| w.max(t))),
                }
            })
            .collect()
    }
}

impl<const N: usize> SweepTable<N> {
    /// The design helper's answer: the cells in which every run converged or settled (and,
    /// given `limits`, whose worst peak inputs are known, one per limit, and within them; a
    /// cell with an unknown peak is never within limits), best first: by the worst final
    /// error, then the median. With a limited template and a time budget as `t_end`, the
    /// first cell is the `(eps, gamma)` that ends closest to the target from every start.
    pub fn ranked_cells(&self, limits: Option<&[f64]>) -> Vec<CellSummary> {
        let mut cells = self.feasible_cells(limits);
        cells.sort_by(by_final_error);
        cells
    }

    /// The cells of [`SweepTable::ranked_cells`], best first by the worst settling time
    /// (the time from which every run stays within the sweep's settling tolerance; cells
    /// with a run that never does last), then by the worst and the median final error.
    ///
    /// # Errors
    /// [`SweepError::NoSettlingTolerance`] when a row was run without a tolerance
    /// ([`crate::Sweep::settling_tolerance`]), [`SweepError::DifferentTolerances`] when two
    /// rows were run with different ones.
    pub fn ranked_cells_by_settling_time(
        &self,
        limits: Option<&[f64]>,
    ) -> Result<Vec<CellSummary>, SweepError> {
        let mut first: Option<(usize, f64)> = None;
        for r in &self.rows {
            let Some(tol) = r.settling_tolerance else {
                return Err(SweepError::NoSettlingTolerance { index: r.index });
            };
            match first {
                None => first = Some((r.index, tol)),
                Some((i, t)) if t.to_bits() != tol.to_bits() => {
                    return Err(SweepError::DifferentTolerances { first: i, other: r.index });
                }
                Some(_) => {}
            }
        }
        let mut cells = self.feasible_cells(limits);
        let time = |c: &CellSummary| c.worst_settling_time.unwrap_or(f64::INFINITY);
        cells.sort_by(|a, b| time(a).total_cmp(&time(b)).then(by_final_error(a, b)));
        Ok(cells)
    }

    /// The cells without failed runs whose worst peaks are known and within `limits`.
    fn feasible_cells(&self, limits: Option<&[f64]>) -> Vec<CellSummary> {
        let within = |c: &CellSummary| match limits {
            None => true,
            // `p <= l` is false for an unknown (NaN) peak.
            Some(l) => {
                c.worst_peak_inputs.len() == l.len()
                    && c.worst_peak_inputs.iter().zip(l).all(|(p, l)| *p <= *l)
            }
        };
        self.cells().into_iter().filter(|c| c.fraction_failed == 0.0 && within(c)).collect()
    }
}

/// By the worst final error, then the median.
fn by_final_error(a: &CellSummary, b: &CellSummary) -> std::cmp::Ordering {
    a.worst_final_error
        .total_cmp(&b.worst_final_error)
        .then(a.median_final_error.total_cmp(&b.median_final_error))
}

/// The largest entry per input over the rows; NaN (unknown) for an input that a row did not
/// record (NaN) or lacks (a run that did not start).
fn worst_peaks<const N: usize>(rows: &[&SweepRow<N>]) -> Vec<f64> {
    let m = rows.iter().map(|r| r.peak_inputs.len()).max().unwrap_or(0);
    (0..m)
        .map(|i| {
            rows.iter()
                .map(|r| r.peak_inputs.get(i).copied().unwrap_or(f64::NAN))
                .fold(0.0, |a: f64, b| if a.is_nan() || b.is_nan() { f64::NAN } else { a.max(b) })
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
