//! The frequency list: every frequency of a frame (`kappa` of a degree-2 column, `kappa1` to
//! `kappa4` of a degree-3 one, `kappa` or `kappa1`, `kappa2` and `kappa'` of a degree-4 one) as
//! a linear form in its column's free integers.

use liestab_core::MAX_STATES;

use super::column::{ColumnFrequency, NAMES};

/// At most four frequencies per column.
pub(crate) const MAX_FREQUENCIES: usize = 4 * MAX_STATES;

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
    push_frequencies(&mut out, freqs, None);
    out
}

/// Appends the frequencies of the first [`MAX_STATES`] columns but `except` to `out`, as far as
/// its capacity goes (it holds every column's when `out` starts empty).
pub(crate) fn push_frequencies(
    out: &mut Frequencies,
    freqs: &[ColumnFrequency],
    except: Option<usize>,
) {
    for (column, f) in freqs.iter().take(MAX_STATES).enumerate() {
        if Some(column) == except {
            continue;
        }
        for (name, value, form) in f.values() {
            let _ = out.push(Freq { column: column as u8, name, value, degree: f.degree(), form });
        }
    }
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
