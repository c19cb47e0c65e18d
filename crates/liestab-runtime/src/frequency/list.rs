//! The frequency list: every frequency of a frame (`kappa` of a degree-2 column, `kappa1` to
//! `kappa4` of a degree-3 one, `kappa` or `kappa1`, `kappa2` and `kappa'` of a degree-4 one) as
//! a linear form in its column's free integers.

use liestab_core::MAX_STATES;

use super::column::ColumnFrequency;

/// At most four frequencies per column.
const MAX_FREQUENCIES: usize = 4 * MAX_STATES;

/// The names of the frequencies of a column: `kappa'` is `3 kappa` for a degree-4 column with a
/// field thrice (index 5) and `2 kappa1 - kappa2` for one with both fields twice (index 6).
pub(super) const NAMES: [&str; 7] =
    ["kappa", "kappa1", "kappa2", "kappa3", "kappa4", "kappa'", "kappa'"];

/// Index into [`NAMES`] of `kappa' = 3 kappa`.
pub(super) const THRICE_PRIME: u8 = 5;
/// Index into [`NAMES`] of `kappa' = 2 kappa1 - kappa2`.
pub(super) const TWICE_PRIME: u8 = 6;

/// One frequency of the controller as a linear form in the free integers of its column.
#[derive(Clone, Debug)]
pub(crate) struct Freq {
    /// The column (fewer than [`MAX_STATES`] = 32).
    pub(crate) column: u8,
    /// Index into [`NAMES`].
    pub(crate) name: u8,
    pub(crate) value: i64,
    /// The degree of the column's bracket (2 to 4): its inputs scale as `eps^(1/degree - 1)`.
    pub(crate) degree: u8,
    /// Coefficients of the column's free integers `(kappa or kappa1, kappa2)`.
    pub(crate) form: [i8; 2],
}

impl Freq {
    pub(crate) fn name(&self) -> &'static str {
        NAMES[self.name as usize]
    }
}

pub(crate) type Frequencies = heapless::Vec<Freq, MAX_FREQUENCIES>;

/// The frequencies of at most [`MAX_STATES`] columns (callers check the count).
pub(crate) fn list_frequencies(freqs: &[ColumnFrequency]) -> Frequencies {
    let mut out = Frequencies::new();
    let mut add = |column, name, degree, value, form| {
        let _ = out.push(Freq { column, name, value, degree, form });
    };
    for (column, f) in freqs.iter().take(MAX_STATES).enumerate() {
        let column = column as u8;
        match *f {
            ColumnFrequency::None => {}
            ColumnFrequency::Degree2(k) => add(column, 0, 2, k as i64, [1, 0]),
            ColumnFrequency::Degree3(k1, k2) => {
                let (a, b) = (k1 as i64, k2 as i64);
                add(column, 1, 3, a, [1, 0]);
                add(column, 2, 3, b, [0, 1]);
                add(column, 3, 3, a + b, [1, 1]);
                add(column, 4, 3, b - a, [-1, 1]);
            }
            ColumnFrequency::Degree4Thrice(k) => {
                add(column, 0, 4, k as i64, [1, 0]);
                add(column, THRICE_PRIME, 4, 3 * k as i64, [3, 0]);
            }
            ColumnFrequency::Degree4Twice(k1, k2) => {
                let (a, b) = (k1 as i64, k2 as i64);
                add(column, 1, 4, a, [1, 0]);
                add(column, 2, 4, b, [0, 1]);
                add(column, TWICE_PRIME, 4, 2 * a - b, [2, -1]);
            }
        }
    }
    out
}

/// Every frequency of `freqs` as `(column index, name, value)`: `kappa`; or `kappa1`,
/// `kappa2`, `kappa3 = kappa1 + kappa2` and `kappa4 = kappa2 - kappa1` (negative for some
/// unchecked choices); or `kappa` and `kappa' = 3 kappa`; or `kappa1`, `kappa2` and
/// `kappa' = 2 kappa1 - kappa2`.
pub(crate) fn named_frequencies(
    freqs: &[ColumnFrequency],
) -> impl Iterator<Item = (usize, &'static str, i64)> {
    list_frequencies(freqs).into_iter().map(|f| (f.column as usize, f.name(), f.value))
}
