//! Parallel sweeps: a grid over `eps`, `gamma` and frequencies crossed with a set of initial
//! states, every run built from one template (a controller builder and simulation settings);
//! a table of results with CSV export, per-cell summaries, and shards that merge into the
//! whole sweep.
//!
//! - `grid.rs`: [`Sweep`], its template and what varies;
//! - `choice.rs`: the frequencies of one cell;
//! - `runs.rs`: each run from the template, in parallel;
//! - `outcome.rs`: how a run ended ([`RunOutcome`]) and its name in a table;
//! - `table.rs`: rows and per-cell summaries;
//! - `shard.rs`, `merge.rs`: which runs a table holds, and shards merged into the whole;
//! - `csv.rs`: the table as CSV and back;
//! - `error.rs`: why a sweep could not run or its shards could not be merged.
//!
//! The crate documentation of `liestab` has a complete example.

mod choice;
mod csv;
mod error;
mod grid;
mod merge;
mod outcome;
mod runs;
mod shard;
mod table;

pub use self::csv::SweepCsvError;
pub use choice::FrequencyChoice;
pub use error::SweepError;
pub use grid::Sweep;
pub use outcome::RunOutcome;
pub use shard::Shard;
pub use table::{CellSummary, SweepRow, SweepTable};
