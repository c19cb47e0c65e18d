//! Shard tables merged into the table of the whole sweep, refusing gaps and overlaps.

use super::error::SweepError;
use super::shard::Shard;
use super::table::SweepTable;

impl<const N: usize> SweepTable<N> {
    /// Merges shard tables into the table of the whole sweep (rows ordered by index), which is
    /// shard 0 of 1. Every shard must be there: tables without rows and without a
    /// [`Shard`] (a CSV file of an empty shard) are skipped, the others must come from one
    /// split of one sweep and hold every run of it once. Merging no tables, or only empty
    /// ones of unknown shards, gives an empty table of unknown shard.
    ///
    /// # Errors
    /// [`SweepError::DifferentStates`] when the tables come from different systems,
    /// [`SweepError::DifferentSplits`] when from different numbers of shards or sweeps of
    /// different sizes, [`SweepError::UnknownShard`] for a table with rows but no shard,
    /// [`SweepError::ForeignRun`] for a row that its table's shard does not hold,
    /// [`SweepError::DuplicateRun`] when two tables hold the same run, and
    /// [`SweepError::MissingRuns`] when runs of the sweep are in no table (a shard is
    /// missing), with the shards they belong to.
    pub fn merge(shards: impl IntoIterator<Item = SweepTable<N>>) -> Result<Self, SweepError> {
        let mut state_names: Option<Vec<String>> = None;
        let mut split: Option<Shard> = None;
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
            let Some(shard) = s.shard else {
                if s.rows.is_empty() {
                    continue;
                }
                return Err(SweepError::UnknownShard { rows: s.rows.len() });
            };
            match split {
                None => split = Some(shard),
                Some(first) if (first.count, first.runs) != (shard.count, shard.runs) => {
                    return Err(SweepError::DifferentSplits { first, other: shard });
                }
                Some(_) => {}
            }
            if let Some(r) = s.rows.iter().find(|r| !shard.holds(r.index)) {
                return Err(SweepError::ForeignRun { index: r.index, shard });
            }
            rows.extend(s.rows);
        }
        rows.sort_by_key(|r| r.index);
        if let Some(w) = rows.windows(2).find(|w| w[0].index == w[1].index) {
            return Err(SweepError::DuplicateRun { index: w[0].index });
        }
        let state_names = state_names.unwrap_or_default();
        let Some(split) = split else {
            return Ok(SweepTable { state_names, rows, shard: None });
        };
        // Every row is a distinct run below `split.runs`: the missing ones are the gaps.
        if rows.len() < split.runs {
            let mut held = vec![false; split.runs];
            for r in &rows {
                held[r.index] = true;
            }
            let missing: Vec<usize> = (0..split.runs).filter(|&i| !held[i]).collect();
            let mut shards: Vec<usize> = missing.iter().map(|i| i % split.count).collect();
            shards.sort_unstable();
            shards.dedup();
            return Err(SweepError::MissingRuns {
                missing: missing.len(),
                runs: split.runs,
                first: missing[0],
                shards,
                count: split.count,
            });
        }
        let whole = Shard { index: 0, count: 1, runs: split.runs };
        Ok(SweepTable { state_names, rows, shard: Some(whole) })
    }
}
