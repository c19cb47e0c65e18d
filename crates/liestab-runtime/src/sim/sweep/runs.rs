//! Running a sweep: each run's controller and simulation from the template, in parallel.

use std::sync::atomic::{AtomicUsize, Ordering};

use nalgebra::SVector;
use rayon::prelude::*;

use super::choice::FrequencyChoice;
use super::error::SweepError;
use super::grid::{SharedDomain, Sweep};
use super::outcome::RunOutcome;
use super::shard::Shard;
use super::table::{SweepRow, SweepTable};
use crate::control::builder::ControllerBuilder;
use crate::frequency::column::ColumnFrequency;
use crate::sim::domain::Domain;
use crate::sim::drift::Drift;
use crate::sim::norm::norm;
use crate::system::ControlAffine;

/// Why a sweep without initial states has no runs, and what adds them.
const NO_INITIAL_STATES: &str =
    "no initial states (add them with initial_states, sample_box, sample_ball or sample_sphere)";

/// The sweep's drift, shared by every run.
struct Shared<'a, G>(&'a G);

impl<G: Drift<N>, const N: usize> Drift<N> for Shared<'_, G> {
    #[inline]
    fn drift(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        self.0.drift(t, x)
    }
}

/// The sweep's domain, shared by every run (the whole space without one).
struct Within<'a, const N: usize>(Option<SharedDomain<'a, N>>);

impl<const N: usize> Domain<N> for Within<'_, N> {
    #[inline]
    fn contains(&self, x: &SVector<f64, N>) -> bool {
        self.0.is_none_or(|d| d(x))
    }
}

impl<S, G, const N: usize, const M: usize> Sweep<'_, S, G, N, M>
where
    S: ControlAffine<N, M> + Clone + Sync,
    G: Drift<N> + Sync,
{
    /// The run with this index: `(eps, gamma, frequencies, x0)`; `eps` and `gamma` are the
    /// template's when they are not swept.
    fn run_parameters(&self, index: usize) -> (f64, f64, &FrequencyChoice, &SVector<f64, N>) {
        let grid = &self.grid;
        let (template_eps, template_gamma) = (grid.template.eps, grid.template.gamma);
        let eps = grid.eps.as_deref().unwrap_or(core::slice::from_ref(&template_eps));
        let gamma = grid.gamma.as_deref().unwrap_or(core::slice::from_ref(&template_gamma));
        let s = grid.initial.len();
        let f = grid.frequencies.len();
        let g = gamma.len();
        let (rest, si) = (index / s, index % s);
        let (rest, fi) = (rest / f, rest % f);
        let (ei, gi) = (rest / g, rest % g);
        let gamma = if grid.gamma_per_eps { gamma[gi] / eps[ei] } else { gamma[gi] };
        (eps[ei], gamma, &grid.frequencies[fi], &grid.initial[si])
    }

    /// Builds and runs the run with this index; a failure is the row's outcome.
    fn run_one(&self, index: usize) -> SweepRow<N> {
        let (eps, gamma, freq, x0) = self.run_parameters(index);
        let mut row = self.empty_row(index, eps, gamma, freq, x0);
        let controller = match self.builder(eps, gamma, freq).build() {
            Ok(c) => c,
            Err(e) => {
                row.outcome = RunOutcome::Invalid(e.to_string());
                return row;
            }
        };
        let grid = &self.grid;
        let mut sim = controller
            .simulate(*x0, grid.t_end)
            .drift_term(Shared(&self.drift))
            .domain_set(Within(grid.domain))
            .settings(grid.settings);
        if let Some(n) = grid.input_errors {
            sim = sim.input_errors(n);
        }
        let result = sim.run();
        let (trajectory, outcome) = match &result {
            Ok(t) => {
                row.settling_time = grid.settling_tolerance.and_then(|tol| t.settling_time(tol));
                (Some(t), RunOutcome::Finished(t.verdict()))
            }
            Err(e) => {
                let outcome = match e.sim_error() {
                    Some(_) => RunOutcome::Stopped(e.to_string()),
                    None => RunOutcome::Invalid(e.to_string()),
                };
                (e.trajectory(), outcome)
            }
        };
        if let Some(t) = trajectory {
            row.final_error = t.final_error();
            row.decay_rate = t.decay_rate();
            row.practical_radius = t.practical_radius();
            row.peak_inputs = t.peak_inputs.iter().copied().collect();
            row.steps = t.steps;
        }
        row.outcome = outcome;
        row
    }

    /// The template with this run's `eps`, `gamma` and frequencies.
    fn builder(&self, eps: f64, gamma: f64, freq: &FrequencyChoice) -> ControllerBuilder<S, N, M> {
        let grid = &self.grid;
        let mut b = grid.template.clone().eps(eps);
        if grid.gamma.is_some() {
            b = b.gamma(gamma);
        }
        if let Some(p) = &freq.degree2 {
            b = b.degree2_frequencies(p.iter().copied());
        }
        if let Some(t) = &freq.degree3 {
            b = b.degree3_frequencies(t.iter().copied());
        }
        if let Some(f) = &freq.degree4 {
            b = b.degree4_frequencies(f.iter().copied());
        }
        if let Some(factors) = grid.gain_factors {
            b = b.column_gains(factors.map(|f| gamma * f));
        }
        b
    }

    /// The row of a run before it runs: its parameters, the frequencies' label and unknown
    /// figures.
    fn empty_row(
        &self,
        index: usize,
        eps: f64,
        gamma: f64,
        freq: &FrequencyChoice,
        x0: &SVector<f64, N>,
    ) -> SweepRow<N> {
        let template = &self.grid.template;
        // The label names what the run used: the cell's choice, else the template's values.
        let label = FrequencyChoice {
            degree2: freq.degree2.clone().or_else(|| template.given_degree2().map(<[u32]>::to_vec)),
            degree3: freq
                .degree3
                .clone()
                .or_else(|| template.given_degree3().map(<[(u32, u32)]>::to_vec)),
            degree4: freq
                .degree4
                .clone()
                .or_else(|| template.given_degree4().map(<[ColumnFrequency]>::to_vec)),
        }
        .label();
        SweepRow {
            index,
            eps,
            gamma,
            frequencies: label,
            x0: *x0,
            initial_error: norm(&(x0 - template.target)),
            final_error: f64::NAN,
            decay_rate: None,
            practical_radius: f64::NAN,
            peak_inputs: Vec::new(),
            settling_tolerance: self.grid.settling_tolerance,
            settling_time: None,
            steps: 0,
            outcome: RunOutcome::Invalid(String::new()),
        }
    }

    /// Refuses a sweep without runs, or with a NaN `eps` or `gamma` (see [`Sweep::run`]).
    fn check(&self) -> Result<(), SweepError> {
        let grid = &self.grid;
        let empty = [
            (grid.initial.is_empty(), NO_INITIAL_STATES),
            (grid.eps.as_ref().is_some_and(Vec::is_empty), "the list of eps values is empty"),
            (grid.gamma.as_ref().is_some_and(Vec::is_empty), "the list of gamma values is empty"),
            (grid.frequencies.is_empty(), "the list of frequency choices is empty"),
        ];
        if let Some((_, list)) = empty.iter().find(|(e, _)| *e) {
            return Err(SweepError::NoRuns { list });
        }
        for (parameter, swept, template) in
            [("eps", &grid.eps, grid.template.eps), ("gamma", &grid.gamma, grid.template.gamma)]
        {
            let position = match swept {
                Some(values) => match values.iter().position(|v| v.is_nan()) {
                    Some(k) => Some(k),
                    None => continue,
                },
                None if template.is_nan() => None,
                None => continue,
            };
            return Err(SweepError::NotANumber { parameter, position });
        }
        if let Some(tol) = grid.settling_tolerance.filter(|t| !(*t > 0.0 && t.is_finite())) {
            return Err(SweepError::InvalidSettlingTolerance { value: tol.to_string() });
        }
        Ok(())
    }

    /// Runs the sweep (this shard of it) in parallel; a failing run is a row, never an abort.
    ///
    /// # Errors
    /// [`SweepError::InvalidShard`] unless `0 <= k < n`; [`SweepError::NoRuns`] when a list
    /// the sweep crosses is empty (no initial states, say); [`SweepError::NotANumber`] for a
    /// NaN `eps` or `gamma`; [`SweepError::InvalidSettlingTolerance`] for a settling
    /// tolerance that is not positive and finite. Other invalid values (a negative `eps`, say) are rows whose
    /// outcome is [`RunOutcome::Invalid`].
    pub fn run(&self) -> Result<SweepTable<N>, SweepError> {
        let (k, n) = self.grid.shard;
        if n == 0 || k >= n {
            return Err(SweepError::InvalidShard { k, n });
        }
        self.check()?;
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
        let shard = Some(Shard { index: k, count: n, runs: self.len() });
        Ok(SweepTable { state_names, rows, shard })
    }
}
