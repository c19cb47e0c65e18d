//! The simulation side: closed-loop runs, trajectories and sweeps. Needs `std` (threads,
//! files, growing records); the control law it drives does not.
//!
//! - `settings.rs`: the plain settings of a run ([`SimSettings`]) and their checks;
//! - `plain_settings.rs`: their setters, written once for [`SimSettings`] and [`Simulation`];
//! - `integrator.rs`: which integrator ([`Integrator`]) and its defaults;
//! - `drift.rs`, `domain.rs`: the drift `g(t, x)` and the admissible domain;
//! - `simulation.rs`: [`Simulation`], a run as it is configured;
//! - `run.rs`: [`Simulation::run`]: the checks, the integration and its finer reference, the
//!   notes and the verdict;
//! - `integration.rs`: one integration's state and what each step does (right-hand side,
//!   recording, checks);
//! - `step_loops.rs`: the RK4 and the Dormand-Prince loops;
//! - `norm.rs`: the 2-norm of an error, without overflow at large scales;
//! - `trajectory.rs`: what a run recorded and its figures of merit;
//! - `verdict.rs`, `diagnostic.rs`: what a run did and notes about it;
//! - `estimate.rs`, `compare.rs`: the difference to a finer run;
//! - `error.rs`: why a run stopped ([`SimError`]) or did not run ([`RunError`]);
//! - `sweep/`: grids of runs from one template.

mod compare;
pub(crate) mod diagnostic;
pub(crate) mod domain;
pub(crate) mod drift;
mod error;
mod estimate;
mod integration;
pub(crate) mod integrator;
mod norm;
mod plain_settings;
mod run;
pub(crate) mod settings;
pub(crate) mod simulation;
mod step_loops;
mod sweep;
pub(crate) mod trajectory;
pub(crate) mod verdict;

pub use diagnostic::Diagnostic;
pub use domain::{Domain, Everywhere};
pub use drift::{Drift, NoDrift};
pub use error::{RunError, SimError};
pub use estimate::ErrorEstimate;
pub use integrator::{Integrator, DEFAULT_ATOL, DEFAULT_RTOL, RK4_STEPS_PER_OSCILLATION};
pub use settings::{SimSettings, MAX_RECORDS, RECORDS_PER_OSCILLATION};
pub use simulation::Simulation;
pub use sweep::{
    CellSummary, FrequencyChoice, RunOutcome, Shard, Sweep, SweepCsvError, SweepError, SweepRow,
    SweepTable,
};
pub use trajectory::Trajectory;
pub use verdict::Verdict;
