//! Parallel sweeps: a grid over `eps`, `gamma` and frequencies crossed with a set of initial
//! states, every run built from one template (a controller builder and simulation settings);
//! a table of results with CSV export, per-cell summaries, and shards that merge into the
//! whole sweep.
//!
//! - `grid.rs`: [`Sweep`], its template and what varies;
//! - `choice.rs`: the frequencies of one cell;
//! - `runs.rs`: each run from the template, in parallel;
//! - `table.rs`: rows, shards merged, per-cell summaries;
//! - `csv.rs`: the table as CSV and back.
//!
//! The crate documentation of `liestab` has a complete example.

mod choice;
mod csv;
mod grid;
mod runs;
mod table;

pub use self::csv::SweepCsvError;
pub use choice::FrequencyChoice;
pub use grid::Sweep;
pub use table::{CellSummary, RunOutcome, SweepError, SweepRow, SweepTable};
