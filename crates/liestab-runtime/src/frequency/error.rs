//! Why a choice of frequencies is invalid: the error, the relation it names and its hint.

use core::fmt;

use super::column::{ColumnFrequency, NAMES, THRICE_PRIME, TWICE_PRIME};
use super::list::Freq;

/// Why a choice of frequencies is invalid.
///
/// The frequencies of a degree-3 column `(kappa1, kappa2)` are
/// `kappa1, kappa2, kappa3 = kappa1 + kappa2, kappa4 = kappa2 - kappa1` (times `2 pi / eps`);
/// a degree-2 column has one, `kappa`; a degree-4 column `kappa` and `kappa' = 3 kappa` (one
/// field thrice) or `kappa1`, `kappa2` and `kappa' = 2 kappa1 - kappa2` (both fields twice). Messages end with a hint: the nearest valid
/// choice, and which values were not given (and are chosen automatically).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FrequencyError {
    /// The number of given frequencies does not match the bracket columns of the frame.
    #[error("{what}: the frame has {expected} such column(s) but {given} value(s) were given")]
    WrongCount {
        /// `degree-2 brackets`, `degree-3 brackets` or `degree-4 brackets`.
        what: &'static str,
        /// Columns of that degree in the frame.
        expected: usize,
        /// Values given.
        given: usize,
    },
    /// A given frequency does not fit its column's word.
    #[error("column {column} takes {expected}, but {given:?} was given")]
    WrongKind {
        /// The column.
        column: &'static str,
        /// What the column takes.
        expected: &'static str,
        /// What was given.
        given: ColumnFrequency,
    },
    /// The frequencies and the column names differ in number.
    #[error(
        "{frequencies} column frequencies but {names} column names were given: give one name \
         per frame column"
    )]
    MismatchedNames {
        /// Entries of the frequencies.
        frequencies: usize,
        /// Entries of the names.
        names: usize,
    },
    /// More columns than the fixed-size checks hold.
    #[error("the frame has {columns} columns; at most {max} are supported")]
    TooManyColumns {
        /// Columns given.
        columns: usize,
        /// [`crate::MAX_STATES`].
        max: usize,
    },
    /// A frequency is zero or negative (for degree-3 columns: `kappa4 = kappa2 - kappa1 <= 0`;
    /// for degree-4 ones `kappa' = 2 kappa1 - kappa2 <= 0`).
    #[error("{name} = {value} is not positive for column {column}{hint}")]
    NotPositive {
        /// The column, e.g. `[[drive, steer], drive]`.
        column: &'static str,
        /// `kappa`, `kappa1`, `kappa2`, `kappa4` or `kappa'`.
        name: &'static str,
        /// The offending value.
        value: i64,
        /// How to fix it.
        hint: Hint,
    },
    /// A frequency is larger than [`crate::MAX_KAPPA`].
    #[error("{name} = {value} of column {column} exceeds the largest accepted value {max}{hint}")]
    TooLarge {
        /// The column.
        column: &'static str,
        /// `kappa`, `kappa2` or `kappa3`.
        name: &'static str,
        /// The offending value.
        value: i64,
        /// [`crate::MAX_KAPPA`].
        max: u32,
        /// How to fix it.
        hint: Hint,
    },
    /// Two frequencies coincide.
    #[error("frequencies must be pairwise distinct: {relation}{hint}")]
    NotDistinct {
        /// E.g. `kappa of [f1, f3] = kappa1 of [[f1, f3], f2] (= 2)`.
        relation: Relation,
        /// How to fix it.
        hint: Hint,
    },
    /// A resonance of low order that the definitions do not impose.
    #[error("resonance of order {order}: {relation}{hint}")]
    Resonance {
        /// Its order `|c_1| + ... + |c_k|`.
        order: i64,
        /// E.g. `2*kappa1 = kappa4 for column [[drive, steer], drive] (2*1 = 2)`.
        relation: Relation,
        /// How to fix it.
        hint: Hint,
    },
}

/// The end of a [`FrequencyError`]'s message: what the names mean and how to fix the choice.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Hint {
    /// The offending value is `kappa4 = kappa2 - kappa1 <= 0`.
    pub(super) kappa4_not_positive: bool,
    /// The offending value is `kappa' = 2 kappa1 - kappa2 <= 0`.
    pub(super) prime_not_positive: bool,
    /// The message names `kappa3` or `kappa4`, so it defines them.
    pub(super) defines_kappa34: bool,
    /// The message names `kappa' = 3 kappa`, so it defines it.
    pub(super) defines_thrice_prime: bool,
    /// The message names `kappa' = 2 kappa1 - kappa2`, so it defines it.
    pub(super) defines_twice_prime: bool,
    /// The smallest change of one given column that makes the choice valid.
    pub(super) nearest_valid: Option<(u8, ColumnFrequency)>,
    /// Bit `j` set: column `j` was not given (chosen automatically around the given ones).
    pub(super) automatic: u32,
    /// The frame's column names.
    pub(super) columns: &'static [&'static str],
}

impl Hint {
    /// The smallest change of one given column that makes the choice valid: the column's name
    /// and its new value.
    pub fn nearest_valid(&self) -> Option<(&'static str, ColumnFrequency)> {
        self.nearest_valid.map(|(j, f)| (self.columns[j as usize], f))
    }

    /// The columns that were not given, chosen automatically around the given ones.
    pub fn automatic(&self) -> impl Iterator<Item = &'static str> + '_ {
        let mask = self.automatic;
        self.columns.iter().enumerate().filter(move |(j, _)| mask >> j & 1 == 1).map(|(_, n)| *n)
    }
}

impl fmt::Display for Hint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.kappa4_not_positive {
            write!(f, "; kappa4 = kappa2 - kappa1 must be positive, so choose kappa2 > kappa1")?;
        }
        if self.prime_not_positive {
            write!(
                f,
                "; kappa' = 2 kappa1 - kappa2 must be positive, so choose kappa2 < 2 kappa1"
            )?;
        }
        if self.defines_kappa34 {
            write!(f, "; here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1")?;
        }
        if self.defines_thrice_prime {
            write!(f, "; here kappa' = 3 kappa of a degree-4 column with a field thrice")?;
        }
        if self.defines_twice_prime {
            write!(
                f,
                "; here kappa' = 2 kappa1 - kappa2 of a degree-4 column with both fields twice"
            )?;
        }
        if let Some((column, choice)) = self.nearest_valid() {
            write!(f, "; nearest valid choice: {choice} for column {column}")?;
        }
        if self.automatic != 0 {
            write!(f, " (all other values were given; ")?;
            for (k, name) in self.automatic().enumerate() {
                write!(f, "{}{name}", if k > 0 { ", " } else { "" })?;
            }
            write!(f, " not given, chosen automatically around them)")?;
        }
        Ok(())
    }
}

/// A relation `sum c_i kappa_i = 0` among frequencies, shown as `lhs = rhs` with positive
/// coefficients on both sides, e.g. `2*kappa1 = kappa4 for column [[drive, steer], drive]
/// (2*1 = 2)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Relation {
    /// `(c_i, index into NAMES, column, value)`: at most four terms (the order is at most 4).
    terms: heapless::Vec<(i8, u8, u8, i32), 4, u8>,
    columns: &'static [&'static str],
}

impl Relation {
    pub(super) fn new(terms: &[(i64, &Freq)], columns: &'static [&'static str]) -> Self {
        let mut out = heapless::Vec::new();
        for &(c, f) in terms {
            // At most four terms, |c| <= 4, |values| <= 2 MAX_KAPPA.
            let _ = out.push((c as i8, f.name, f.column, f.value as i32));
        }
        Relation { terms: out, columns }
    }

    /// A hint that defines the derived frequencies the relation names.
    pub(super) fn definitions(&self) -> Hint {
        let names = |pred: fn(u8) -> bool| self.terms.iter().any(|t| pred(t.1));
        Hint {
            defines_kappa34: names(|n| n == 3 || n == 4),
            defines_thrice_prime: names(|n| n == THRICE_PRIME),
            defines_twice_prime: names(|n| n == TWICE_PRIME),
            ..Hint::default()
        }
    }
}

impl fmt::Display for Relation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let terms = &self.terms;
        let one_column = terms.iter().all(|t| t.2 == terms[0].2);
        let column = |j: u8| self.columns.get(j as usize).copied().unwrap_or("?");
        let side = |f: &mut fmt::Formatter<'_>, positive: bool, numbers: bool| {
            let mut first = true;
            for &(c, name, j, value) in terms.iter().filter(|t| (t.0 > 0) == positive) {
                f.write_str(if first { "" } else { " + " })?;
                first = false;
                if c.abs() != 1 {
                    write!(f, "{}*", c.abs())?;
                }
                let name = NAMES[name as usize];
                match (numbers, one_column) {
                    (true, _) => write!(f, "{value}")?,
                    (false, true) => f.write_str(name)?,
                    (false, false) => write!(f, "{name} of {}", column(j))?,
                }
            }
            Ok(())
        };
        side(f, true, false)?;
        f.write_str(" = ")?;
        side(f, false, false)?;
        if let (true, Some(t)) = (one_column, terms.first()) {
            write!(f, " for column {}", column(t.2))?;
        }
        f.write_str(" (")?;
        side(f, true, true)?;
        f.write_str(" = ")?;
        side(f, false, true)?;
        f.write_str(")")
    }
}

impl FrequencyError {
    /// The same error with the nearest valid choice and the automatic columns in its hint.
    pub(super) fn with_context(
        mut self,
        nearest: Option<(usize, ColumnFrequency)>,
        automatic: u32,
        columns: &'static [&'static str],
    ) -> Self {
        match &mut self {
            FrequencyError::NotPositive { hint, .. }
            | FrequencyError::TooLarge { hint, .. }
            | FrequencyError::NotDistinct { hint, .. }
            | FrequencyError::Resonance { hint, .. } => {
                // Columns are fewer than MAX_STATES = 32.
                hint.nearest_valid = nearest.map(|(j, f)| (j as u8, f));
                hint.automatic = automatic;
                hint.columns = columns;
            }
            FrequencyError::WrongCount { .. }
            | FrequencyError::WrongKind { .. }
            | FrequencyError::TooManyColumns { .. }
            | FrequencyError::MismatchedNames { .. } => {}
        }
        self
    }
}
