//! [`Sweep`]: a template controller and simulation, and what varies across its runs.

use nalgebra::SVector;
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;

use super::choice::FrequencyChoice;
use crate::control::builder::ControllerBuilder;
use crate::sim::drift::{Drift, NoDrift};
use crate::sim::settings::SimSettings;
use crate::system::ControlAffine;

/// The admissible domain shared by every run of a sweep.
pub(crate) type SharedDomain<'p, const N: usize> = &'p (dyn Fn(&SVector<f64, N>) -> bool + Sync);

/// Control errors on the inputs shared by every run of a sweep.
pub(crate) type SharedInputErrors<'p, const M: usize> = &'p (dyn Fn(f64) -> SVector<f64, M> + Sync);

/// A grid of closed-loop runs: `eps`, `gamma` and frequency choices crossed with initial
/// states, in parallel, each run built from one template.
///
/// The template is a [`ControllerBuilder`] (target, resonance rule, unchecked frequencies,
/// `max_condition`, gains, ...) and a [`SimSettings`] value (feedback, integrator, norm bound,
/// step limit, recording, error estimate, ...): every setting of either applies to every run,
/// and the sweep varies only what it sweeps. The drift, the domain and input errors are set
/// here, shared by every run. The crate documentation of `liestab` has a complete example.
pub struct Sweep<'p, S, G, const N: usize, const M: usize> {
    pub(super) grid: Grid<'p, S, N, M>,
    pub(super) drift: G,
}

/// Everything of a sweep but its drift (whose type changes with [`Sweep::drift`]).
pub(super) struct Grid<'p, S, const N: usize, const M: usize> {
    /// The controller of every run, before the swept parameters are applied.
    pub(super) template: ControllerBuilder<S, N, M>,
    /// The simulation settings of every run.
    pub(super) settings: SimSettings,
    pub(super) t_end: f64,
    /// `None`: the template's `eps` only.
    pub(super) eps: Option<Vec<f64>>,
    /// `None`: the template's gain only.
    pub(super) gamma: Option<Vec<f64>>,
    /// The `gamma` values are products `gamma * eps` ([`Sweep::gamma_times_eps`]).
    pub(super) gamma_per_eps: bool,
    /// Column gains `gamma * factor_j` instead of `gamma` for every column.
    pub(super) gain_factors: Option<[f64; N]>,
    pub(super) frequencies: Vec<FrequencyChoice>,
    pub(super) initial: Vec<SVector<f64, N>>,
    pub(super) domain: Option<SharedDomain<'p, N>>,
    pub(super) input_errors: Option<SharedInputErrors<'p, M>>,
    pub(super) threads: Option<usize>,
    pub(super) shard: (usize, usize),
    pub(super) progress: Option<&'p (dyn Fn(usize, usize) + Sync)>,
    /// The tolerance of every row's settling time ([`Sweep::settling_tolerance`]).
    pub(super) settling_tolerance: Option<f64>,
}

impl<'p, S, const N: usize, const M: usize> Sweep<'p, S, NoDrift, N, M>
where
    S: ControlAffine<N, M> + Clone + Sync,
{
    /// A sweep over `[0, t_end]` of the controller that `template` builds: by default one cell
    /// with the template's `eps`, gain and frequencies, the default [`SimSettings`], no drift
    /// and no initial states (add some: [`Sweep::run`] refuses a sweep without runs).
    pub fn new(template: ControllerBuilder<S, N, M>, t_end: f64) -> Self {
        let grid = Grid {
            template,
            settings: SimSettings::new(),
            t_end,
            eps: None,
            gamma: None,
            gamma_per_eps: false,
            gain_factors: None,
            frequencies: vec![FrequencyChoice::automatic()],
            initial: Vec::new(),
            domain: None,
            input_errors: None,
            threads: None,
            shard: (0, 1),
            progress: None,
            settling_tolerance: None,
        };
        Sweep { grid, drift: NoDrift }
    }
}

impl<'p, S, G, const N: usize, const M: usize> Sweep<'p, S, G, N, M>
where
    S: ControlAffine<N, M> + Clone + Sync,
    G: Drift<N> + Sync,
{
    /// Records in every row the first time after which `|x - x*|` stays below `tolerance`
    /// ([`crate::SweepRow::settling_time`]), for
    /// [`crate::SweepTable::ranked_cells_by_settling_time`]; [`Sweep::run`] refuses a
    /// tolerance that is not positive and finite.
    pub fn settling_tolerance(mut self, tolerance: f64) -> Self {
        self.grid.settling_tolerance = Some(tolerance);
        self
    }

    /// The simulation settings of every run (feedback, integrator, norm bound, step limit,
    /// recording, error estimate): the template of the runs' [`crate::Simulation`]s.
    pub fn settings(mut self, settings: SimSettings) -> Self {
        self.grid.settings = settings;
        self
    }

    /// The periods to try (by default the template's).
    pub fn eps(mut self, values: impl IntoIterator<Item = f64>) -> Self {
        self.grid.eps = Some(values.into_iter().collect());
        self
    }

    /// The gains to try (by default the template's), each as
    /// [`ControllerBuilder::gamma`] (which replaces the template's column gains).
    pub fn gamma(mut self, values: impl IntoIterator<Item = f64>) -> Self {
        self.grid.gamma = Some(values.into_iter().collect());
        self.grid.gamma_per_eps = false;
        self
    }

    /// The products `gamma * eps` to try, each cell's gain being `value / eps` (replaces
    /// [`Sweep::gamma`]): Theorem 1's sampling condition is `gamma * eps < 1`, so a design
    /// sweep over `eps` keeps the same products.
    pub fn gamma_times_eps(mut self, values: impl IntoIterator<Item = f64>) -> Self {
        self.grid.gamma = Some(values.into_iter().collect());
        self.grid.gamma_per_eps = true;
        self
    }

    /// A gain per frame column that scales with the cell's `gamma`: column `j` gets
    /// `gamma * factors[j]` (see [`ControllerBuilder::column_gains`]); e.g. the paper's
    /// printed car law is `[1, 1, 1/7, 1/4]`.
    pub fn column_gain_factors(mut self, factors: [f64; N]) -> Self {
        self.grid.gain_factors = Some(factors);
        self
    }

    /// The frequency choices to try (by default one: the template's).
    pub fn frequencies(mut self, choices: impl IntoIterator<Item = FrequencyChoice>) -> Self {
        self.grid.frequencies = choices.into_iter().collect();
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

    /// The admissible domain of every run (see [`crate::Simulation::domain`]).
    pub fn domain(mut self, domain: SharedDomain<'p, N>) -> Self {
        self.grid.domain = Some(domain);
        self
    }

    /// Control errors on the inputs of every run (see [`crate::Simulation::input_errors`]).
    pub fn input_errors(mut self, n: SharedInputErrors<'p, M>) -> Self {
        self.grid.input_errors = Some(n);
        self
    }

    /// Runs on `n` threads (by default rayon's, one per core).
    pub fn threads(mut self, n: usize) -> Self {
        self.grid.threads = Some(n.max(1));
        self
    }

    /// Runs only shard `k` of `n` (`0 <= k < n`, checked by [`Sweep::run`]): the runs whose
    /// index is `k` modulo `n`. The shards' tables (or CSV files) merge into the whole sweep's
    /// with [`crate::SweepTable::merge`], which refuses a missing shard or shards of
    /// different splits.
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
        let g = &self.grid;
        g.eps.as_ref().map_or(1, Vec::len)
            * g.gamma.as_ref().map_or(1, Vec::len)
            * g.frequencies.len()
            * g.initial.len()
    }

    /// True when the sweep has no runs.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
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
