//! Sweep tables as CSV: one row per run, read back exactly.

use std::io::{Read, Write};

use nalgebra::SVector;

use super::table::{RunOutcome, SweepRow, SweepTable};
use crate::sim::verdict::Verdict;

/// Why a sweep CSV could not be read.
#[derive(Debug, thiserror::Error)]
pub enum SweepCsvError {
    /// The CSV layer failed (I/O or syntax).
    #[error(transparent)]
    Csv(#[from] csv::Error),
    /// A field does not parse.
    #[error("line {line}: cannot read column {column}: {value:?}")]
    Field {
        /// Line number (1 = header).
        line: usize,
        /// The column's name.
        column: String,
        /// The text found.
        value: String,
    },
    /// The header does not match the expected columns.
    #[error("the header has {found} columns, expected {expected}")]
    Header {
        /// Columns found.
        found: usize,
        /// Columns expected.
        expected: usize,
    },
}

impl<const N: usize> SweepTable<N> {
    /// The CSV header.
    fn header(&self) -> Vec<String> {
        let mut h: Vec<String> =
            ["index", "eps", "gamma", "frequencies"].iter().map(|s| s.to_string()).collect();
        h.extend(self.state_names.iter().map(|s| format!("{s}_0")));
        h.extend(
            [
                "initial_error",
                "final_error",
                "decay_rate",
                "practical_radius",
                "steps",
                "outcome",
                "message",
            ]
            .iter()
            .map(|s| s.to_string()),
        );
        h
    }

    /// Writes one row per run as CSV (shortest round-trip numbers, so that reading it back and
    /// writing it again gives the same text).
    pub fn write_csv(&self, w: impl Write) -> Result<(), csv::Error> {
        let mut out = csv::Writer::from_writer(w);
        out.write_record(self.header())?;
        for r in &self.rows {
            let mut rec = vec![
                r.index.to_string(),
                r.eps.to_string(),
                r.gamma.to_string(),
                r.frequencies.clone(),
            ];
            rec.extend(r.x0.iter().map(f64::to_string));
            let message = match &r.outcome {
                RunOutcome::Finished(v) => v.to_string(),
                RunOutcome::Stopped(m) | RunOutcome::Invalid(m) => m.clone(),
            };
            rec.extend([
                r.initial_error.to_string(),
                r.final_error.to_string(),
                r.decay_rate.map_or(String::new(), |d| d.to_string()),
                r.practical_radius.to_string(),
                r.steps.to_string(),
                r.outcome.kind().to_string(),
                message,
            ]);
            out.write_record(rec)?;
        }
        out.flush()?;
        Ok(())
    }

    /// Reads a table written by [`SweepTable::write_csv`].
    pub fn read_csv(r: impl Read) -> Result<Self, SweepCsvError> {
        let mut reader = csv::Reader::from_reader(r);
        let header: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
        let expected = 4 + N + 7;
        if header.len() != expected {
            return Err(SweepCsvError::Header { found: header.len(), expected });
        }
        let state_names = header[4..4 + N]
            .iter()
            .map(|h| h.strip_suffix("_0").unwrap_or(h).to_string())
            .collect();
        let mut rows = Vec::new();
        for (k, rec) in reader.records().enumerate() {
            let rec = rec?;
            let line = k + 2;
            let field = |c: usize| rec.get(c).unwrap_or("");
            let bad = |c: usize| SweepCsvError::Field {
                line,
                column: header[c].clone(),
                value: field(c).to_string(),
            };
            let num = |c: usize| field(c).parse::<f64>().map_err(|_| bad(c));
            let int = |c: usize| field(c).parse::<usize>().map_err(|_| bad(c));
            let mut x0 = SVector::<f64, N>::zeros();
            for i in 0..N {
                x0[i] = num(4 + i)?;
            }
            let c = 5 + N;
            let initial_error = num(c - 1)?;
            let decay_rate = if field(c + 1).is_empty() { None } else { Some(num(c + 1)?) };
            let final_error = num(c)?;
            let practical_radius = num(c + 2)?;
            let message = field(c + 5).to_string();
            let outcome = match field(c + 4) {
                "converged" => {
                    RunOutcome::Finished(Verdict::Converged { initial_error, final_error })
                }
                "settled" => RunOutcome::Finished(Verdict::Settled {
                    initial_error,
                    radius: practical_radius,
                }),
                "diverged" => {
                    RunOutcome::Finished(Verdict::Diverged { initial_error, final_error })
                }
                "stopped" => RunOutcome::Stopped(message),
                "invalid" => RunOutcome::Invalid(message),
                _ => return Err(bad(c + 4)),
            };
            rows.push(SweepRow {
                index: int(0)?,
                eps: num(1)?,
                gamma: num(2)?,
                frequencies: field(3).to_string(),
                x0,
                initial_error,
                final_error,
                decay_rate,
                practical_radius,
                steps: int(c + 3)?,
                outcome,
            });
        }
        Ok(SweepTable { state_names, rows })
    }
}
