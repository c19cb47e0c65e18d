//! The simulation side: integrators, closed-loop runs, trajectories and sweeps. Needs `std`
//! (threads, files, growing records); the control law it drives does not.

mod error;
pub mod integrate;
mod simulate;
mod sweep;
mod trajectory;

use nalgebra::SVector;

pub use error::SimError;
pub use simulate::{
    Domain, Drift, Everywhere, Integrator, NoDrift, RunError, Simulation, DEFAULT_ATOL,
    DEFAULT_RTOL, MAX_RECORDS, MAX_STEPS, RECORDS_PER_OSCILLATION, RK4_STEPS_PER_OSCILLATION,
};
pub use sweep::{
    CellSummary, FrequencyChoice, RunOutcome, Sweep, SweepCsvError, SweepError, SweepRow,
    SweepTable,
};
pub use trajectory::{Diagnostic, ErrorEstimate, Trajectory, Verdict};

/// A state written as `(0, 1, 0.5)`, as in the runtime's messages.
pub fn format_state<const N: usize>(x: &SVector<f64, N>) -> String {
    crate::error::StateFmt(x.as_slice()).to_string()
}
