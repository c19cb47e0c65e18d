//! Why a sweep could not run or its shards could not be merged.

use super::shard::Shard;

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
    /// One of the lists the sweep crosses is empty, so it has no runs.
    #[error("the sweep has no runs: {list}")]
    NoRuns {
        /// Which list is empty, and how to fill it.
        list: &'static str,
    },
    /// A swept `eps` or `gamma` (or the template's, when that one is not swept) is NaN: a cell
    /// is found by its parameters, and NaN equals nothing.
    #[error("{parameter} = NaN {}: a cell is named by its parameters; give numbers", at(.position))]
    NotANumber {
        /// `eps` or `gamma`.
        parameter: &'static str,
        /// Its position in the swept values (from 0), `None` for the template's value.
        position: Option<usize>,
    },
    /// Two tables hold the same run (a shard was merged twice, or the sweeps differ).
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
    /// The tables come from splits into different numbers of shards, or from sweeps of
    /// different sizes.
    #[error("the tables do not come from one split of one sweep: {first} and {other}")]
    DifferentSplits {
        /// The first table's shard.
        first: Shard,
        /// Another table's.
        other: Shard,
    },
    /// A table holds a run that its shard does not (it was edited, or mislabelled).
    #[error("run {index} does not belong to {shard}")]
    ForeignRun {
        /// The run's index.
        index: usize,
        /// The shard of the table that holds it.
        shard: Shard,
    },
    /// A table with rows does not say which shard it is (`SweepTable::shard` is `None`).
    #[error("a table of {rows} rows does not say which shard of which sweep it is")]
    UnknownShard {
        /// Its number of rows.
        rows: usize,
    },
    /// Runs of the sweep are in none of the tables: shards were not merged (or lost rows).
    #[error(
        "{missing} of the sweep's {runs} runs are missing (the first is run {first}), from \
         shards {shards:?} of {count}: merge every shard"
    )]
    MissingRuns {
        /// How many runs are missing.
        missing: usize,
        /// The runs of the whole sweep.
        runs: usize,
        /// The first missing run.
        first: usize,
        /// The shards that the missing runs belong to.
        shards: Vec<usize>,
        /// The number of shards.
        count: usize,
    },
    /// The settling tolerance is not positive and finite.
    #[error("settling tolerance {value}: it must be positive and finite")]
    InvalidSettlingTolerance {
        /// The value given, as text.
        value: String,
    },
    /// A ranking by settling time of a table with a row run without a settling tolerance.
    #[error(
        "run {index} has no settling time: give the sweep a tolerance with \
         Sweep::settling_tolerance"
    )]
    NoSettlingTolerance {
        /// The row's run.
        index: usize,
    },
    /// A ranking by settling time of rows run with different tolerances.
    #[error("runs {first} and {other} measured their settling times at different tolerances")]
    DifferentTolerances {
        /// A run with one tolerance.
        first: usize,
        /// A run with another.
        other: usize,
    },
}

/// Where a NaN parameter was given.
fn at(position: &Option<usize>) -> String {
    match position {
        Some(k) => format!("at position {k} of the swept values"),
        None => "in the template (not swept)".to_string(),
    }
}
