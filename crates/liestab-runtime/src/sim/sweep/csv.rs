//! Sweep tables as CSV: one row per run, read back exactly.

use std::io::{Read, Write};

use nalgebra::SVector;

use super::outcome::{RowFigures, RunOutcome};
use super::shard::Shard;
use super::table::{SweepRow, SweepTable};

/// The columns before the initial state.
const LEADING: [&str; 7] = ["index", "shard", "shards", "runs", "eps", "gamma", "frequencies"];

/// The columns after the initial state.
const TRAILING: [&str; 10] = [
    "initial_error",
    "final_error",
    "decay_rate",
    "practical_radius",
    "peak_inputs",
    "steps",
    "outcome",
    "message",
    "settling_tolerance",
    "settling_time",
];

/// The trailing columns of files written before the settling time (read without it).
const OLD_TRAILING: usize = 8;

/// A number, with `-` for NaN (unknown: not recorded, or an invalid run).
fn number(v: f64) -> String {
    if v.is_nan() {
        "-".to_string()
    } else {
        v.to_string()
    }
}

/// Reads [`number`]'s text (and `NaN`, as older files wrote it).
fn parse_number(text: &str) -> Option<f64> {
    if text == "-" {
        Some(f64::NAN)
    } else {
        text.parse().ok()
    }
}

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
    /// The header has the wrong number of columns.
    #[error("the header has {found} columns, expected {expected}")]
    Header {
        /// Columns found.
        found: usize,
        /// Columns expected.
        expected: usize,
    },
    /// A column of the header is not the one expected there (swapped or renamed).
    #[error("column {position} of the header is {found:?}, expected {expected:?}")]
    Column {
        /// The column's position, from 1.
        position: usize,
        /// The name expected (`<state>_0` for an initial state's column).
        expected: String,
        /// The name found.
        found: String,
    },
    /// A row comes from another shard or sweep than the first row.
    #[error("line {line} is from {found}, line 2 from {first}")]
    MixedShards {
        /// Line number (1 = header).
        line: usize,
        /// The first row's shard.
        first: Shard,
        /// This row's.
        found: Shard,
    },
    /// A row's run does not belong to the shard that the row names.
    #[error("line {line}: run {index} does not belong to {shard}")]
    ForeignRun {
        /// Line number (1 = header).
        line: usize,
        /// The run's index.
        index: usize,
        /// The shard that the row names.
        shard: Shard,
    },
}

impl<const N: usize> SweepTable<N> {
    /// The CSV header.
    fn header(&self) -> Vec<String> {
        let mut h: Vec<String> = LEADING.iter().map(|s| s.to_string()).collect();
        h.extend(self.state_names.iter().map(|s| format!("{s}_0")));
        h.extend(TRAILING.iter().map(|s| s.to_string()));
        h
    }

    /// Writes one row per run as CSV (shortest round-trip numbers, so that reading it back and
    /// writing it again gives the same text; `-` for an unknown number, an empty field for
    /// none, e.g. no decay rate or no settling time). Every row names its [`Shard`] (columns `shard`,
    /// `shards` and `runs`; a table of unknown shard writes them empty).
    pub fn write_csv(&self, w: impl Write) -> Result<(), csv::Error> {
        let mut out = csv::Writer::from_writer(w);
        out.write_record(self.header())?;
        let shard = |f: fn(&Shard) -> usize| {
            self.shard.as_ref().map_or(String::new(), |s| f(s).to_string())
        };
        let (k, n, runs) = (shard(|s| s.index), shard(|s| s.count), shard(|s| s.runs));
        for r in &self.rows {
            let mut rec = vec![
                r.index.to_string(),
                k.clone(),
                n.clone(),
                runs.clone(),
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
                number(r.initial_error),
                number(r.final_error),
                r.decay_rate.map_or(String::new(), number),
                number(r.practical_radius),
                r.peak_inputs.iter().copied().map(number).collect::<Vec<_>>().join(" "),
                r.steps.to_string(),
                r.outcome.name().to_string(),
                message,
                r.settling_tolerance.map_or(String::new(), number),
                r.settling_time.map_or(String::new(), number),
            ]);
            out.write_record(rec)?;
        }
        out.flush()?;
        Ok(())
    }

    /// Reads a table written by [`SweepTable::write_csv`]: the header must name the columns
    /// in their order, and every row the same shard. The shard is `None` for a file without
    /// rows or with empty shard columns. A file without the last two columns
    /// (`settling_tolerance`, `settling_time`: written before they existed; the files have no
    /// version field) is read with neither.
    ///
    /// # Errors
    /// [`SweepCsvError::Header`] for a wrong number of columns, [`SweepCsvError::Column`] for
    /// a column that is not the expected one (e.g. `eps` and `gamma` swapped),
    /// [`SweepCsvError::Field`] for a field that does not parse, and
    /// [`SweepCsvError::MixedShards`] or [`SweepCsvError::ForeignRun`] for rows of different
    /// shards or of runs that their shard does not hold.
    pub fn read_csv(r: impl Read) -> Result<Self, SweepCsvError> {
        let mut reader = csv::Reader::from_reader(r);
        let header: Vec<String> = reader.headers()?.iter().map(str::to_string).collect();
        let (state_names, settling) = check_header(&header, N)?;
        let mut rows = Vec::new();
        // The first row's shard (`Some(None)`: unknown).
        let mut first: Option<Option<Shard>> = None;
        for (k, rec) in reader.records().enumerate() {
            let rec = rec?;
            let fields = Fields { header: &header, rec: &rec, line: k + 2, states: N };
            let index = fields.int("index")?;
            check_shard(&fields, &mut first, fields.shard()?, index)?;
            rows.push(fields.row(index, settling)?);
        }
        Ok(SweepTable { state_names, rows, shard: first.flatten() })
    }
}

/// The fields of one CSV record, found by their column's name in [`LEADING`] and
/// [`TRAILING`].
struct Fields<'a> {
    header: &'a [String],
    rec: &'a csv::StringRecord,
    /// Line number (1 = header).
    line: usize,
    states: usize,
}

impl Fields<'_> {
    /// The position of the column `name`, the states' columns lying between the leading and
    /// the trailing ones.
    fn position(&self, name: &str) -> usize {
        match LEADING.iter().position(|c| *c == name) {
            Some(k) => k,
            // Every name asked for is in one of the lists: past the end reads as empty.
            None => TRAILING
                .iter()
                .position(|c| *c == name)
                .map_or(usize::MAX, |k| LEADING.len() + self.states + k),
        }
    }

    fn at(&self, c: usize) -> &str {
        self.rec.get(c).unwrap_or("")
    }

    fn text(&self, name: &str) -> &str {
        self.at(self.position(name))
    }

    fn bad_at(&self, c: usize) -> SweepCsvError {
        SweepCsvError::Field {
            line: self.line,
            column: self.header.get(c).cloned().unwrap_or_default(),
            value: self.at(c).to_string(),
        }
    }

    fn bad(&self, name: &str) -> SweepCsvError {
        self.bad_at(self.position(name))
    }

    fn num_at(&self, c: usize) -> Result<f64, SweepCsvError> {
        parse_number(self.at(c)).ok_or_else(|| self.bad_at(c))
    }

    fn num(&self, name: &str) -> Result<f64, SweepCsvError> {
        self.num_at(self.position(name))
    }

    fn optional(&self, name: &str) -> Result<Option<f64>, SweepCsvError> {
        if self.text(name).is_empty() {
            Ok(None)
        } else {
            self.num(name).map(Some)
        }
    }

    fn int(&self, name: &str) -> Result<usize, SweepCsvError> {
        self.text(name).parse::<usize>().map_err(|_| self.bad(name))
    }

    /// The shard the row names; `None` for empty shard columns (a table of unknown shard).
    fn shard(&self) -> Result<Option<Shard>, SweepCsvError> {
        if ["shard", "shards", "runs"].iter().all(|c| self.text(c).is_empty()) {
            return Ok(None);
        }
        Ok(Some(Shard {
            index: self.int("shard")?,
            count: self.int("shards")?,
            runs: self.int("runs")?,
        }))
    }

    /// The row of run `index`; the settling columns only when the file has them.
    fn row<const N: usize>(
        &self,
        index: usize,
        settling: bool,
    ) -> Result<SweepRow<N>, SweepCsvError> {
        let mut x0 = SVector::<f64, N>::zeros();
        for i in 0..N {
            x0[i] = self.num_at(LEADING.len() + i)?;
        }
        let (initial_error, final_error) = (self.num("initial_error")?, self.num("final_error")?);
        let decay_rate = self.optional("decay_rate")?;
        let practical_radius = self.num("practical_radius")?;
        let peak_inputs = self
            .text("peak_inputs")
            .split_whitespace()
            .map(|v| parse_number(v).ok_or_else(|| self.bad("peak_inputs")))
            .collect::<Result<Vec<f64>, _>>()?;
        let figures = RowFigures {
            initial_error,
            final_error,
            practical_radius,
            message: self.text("message").to_string(),
        };
        let outcome = RunOutcome::from_name(self.text("outcome"), figures)
            .ok_or_else(|| self.bad("outcome"))?;
        let (settling_tolerance, settling_time) = if settling {
            (self.optional("settling_tolerance")?, self.optional("settling_time")?)
        } else {
            (None, None)
        };
        Ok(SweepRow {
            index,
            eps: self.num("eps")?,
            gamma: self.num("gamma")?,
            frequencies: self.text("frequencies").to_string(),
            x0,
            initial_error,
            final_error,
            decay_rate,
            practical_radius,
            peak_inputs,
            settling_tolerance,
            settling_time,
            steps: self.int("steps")?,
            outcome,
        })
    }
}

/// Every row names the first row's shard (or none, like it), and a run that shard holds.
fn check_shard(
    fields: &Fields<'_>,
    first: &mut Option<Option<Shard>>,
    this: Option<Shard>,
    index: usize,
) -> Result<(), SweepCsvError> {
    let line = fields.line;
    match (*first, this) {
        (None, _) => *first = Some(this),
        (Some(Some(first)), Some(found)) if first != found => {
            return Err(SweepCsvError::MixedShards { line, first, found });
        }
        (Some(known), _) if known.is_some() != this.is_some() => return Err(fields.bad("shard")),
        _ => {}
    }
    match this.filter(|s| !s.holds(index)) {
        Some(shard) => Err(SweepCsvError::ForeignRun { line, index, shard }),
        None => Ok(()),
    }
}

/// Checks every column's name and returns the state names (the initial state's columns
/// without their `_0`) and whether the file has the settling columns.
fn check_header(header: &[String], n: usize) -> Result<(Vec<String>, bool), SweepCsvError> {
    let expected = LEADING.len() + n + TRAILING.len();
    let settling = header.len() == expected;
    if !settling && header.len() != expected - (TRAILING.len() - OLD_TRAILING) {
        return Err(SweepCsvError::Header { found: header.len(), expected });
    }
    let trailing = if settling { &TRAILING[..] } else { &TRAILING[..OLD_TRAILING] };
    let wrong = |k: usize, expected: &str| SweepCsvError::Column {
        position: k + 1,
        expected: expected.to_string(),
        found: header[k].clone(),
    };
    let fixed = LEADING
        .iter()
        .enumerate()
        .chain(trailing.iter().enumerate().map(|(k, name)| (LEADING.len() + n + k, name)));
    for (k, name) in fixed {
        if header[k] != *name {
            return Err(wrong(k, name));
        }
    }
    let states = &header[LEADING.len()..LEADING.len() + n];
    states
        .iter()
        .enumerate()
        .map(|(i, h)| match h.strip_suffix("_0") {
            Some(name) if !name.is_empty() => Ok(name.to_string()),
            _ => Err(wrong(LEADING.len() + i, "<state>_0")),
        })
        .collect::<Result<_, _>>()
        .map(|names| (names, settling))
}
