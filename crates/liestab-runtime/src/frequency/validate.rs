//! Checking a choice of frequencies: ranges, positivity, distinctness and the search for
//! rejected resonances.

use liestab_core::MAX_STATES;

use super::column::{ColumnFrequency, KAPPA4, MAX_KAPPA, NAMES, TWICE_PRIME};
use super::error::{FrequencyError, Hint, Relation};
use super::list::{list_frequencies, push_frequencies, Freq, Frequencies};
use super::resonance::{by_value, ByValue, Search};
use super::rule::ResonanceRule;

/// Checks the frequencies of a frame (one entry per column, `None` for field columns;
/// `columns` names them).
pub fn validate(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Result<(), FrequencyError> {
    check_ranges(freqs, columns)?;
    let all = list_frequencies(freqs);
    if let Some(f) = all.iter().find(|f| f.value <= 0) {
        return Err(FrequencyError::NotPositive {
            column: columns[f.column as usize],
            name: f.name(),
            value: f.value,
            hint: Hint {
                kappa4_not_positive: f.name == KAPPA4,
                prime_not_positive: f.name == TWICE_PRIME,
                ..Hint::default()
            },
        });
    }
    for (i, a) in all.iter().enumerate() {
        if let Some(b) = all[..i].iter().find(|b| b.value == a.value) {
            let relation = Relation::new(&[(1, b), (-1, a)], columns);
            let hint = relation.definitions();
            return Err(FrequencyError::NotDistinct { relation, hint });
        }
    }
    let search = Search::new(&all, columns, rule);
    for k in 3..=rule.max_order(&all) {
        if let Some(relation) = search.first_among(k, all.len()) {
            let hint = relation.definitions();
            return Err(FrequencyError::Resonance { order: k, relation, hint });
        }
    }
    Ok(())
}

/// Places for a candidate's frequencies (at most four) before the other columns'.
const SLOTS: usize = 4;

/// Frequencies known to be valid together, to which candidates for one more column are
/// added one at a time: only what involves the candidate's frequencies is checked, about
/// `F^2` steps for `F` frequencies instead of the `F^4` of [`validate`].
pub(crate) struct Extension {
    column: u8,
    /// [`SLOTS`] places for the candidate's frequencies, then the other columns'.
    all: Frequencies,
    /// Indices into the other columns' frequencies (`all[SLOTS..]`), by increasing value.
    by_value: ByValue,
    columns: &'static [&'static str],
    rule: ResonanceRule,
    /// The largest order of a relation the rule can reject among the other columns.
    base_order: i64,
    /// False if no candidate can make the frame valid: the number of columns or names, or a
    /// frequency of another column, is out of range.
    possible: bool,
}

impl Extension {
    /// The frequencies of `freqs` but column `column`'s, which must be valid together.
    pub(crate) fn new(
        freqs: &[ColumnFrequency],
        column: usize,
        columns: &'static [&'static str],
        rule: ResonanceRule,
    ) -> Self {
        let slot = Freq { column: column as u8, name: 0, value: 0, degree: 1, form: [0, 0] };
        let mut all: Frequencies = core::iter::repeat_n(slot, SLOTS).collect();
        push_frequencies(&mut all, freqs, Some(column));
        let others_in_range = all[SLOTS..].iter().all(|f| f.value <= MAX_KAPPA as i64);
        let possible =
            check_counts(freqs, columns).is_ok() && column < freqs.len() && others_in_range;
        let by_value = by_value(&all[SLOTS..]);
        let base_order = rule.max_order(&all[SLOTS..]);
        Extension { column: column as u8, all, by_value, columns, rule, base_order, possible }
    }

    /// `validate(freqs, ..).is_ok()` for `freqs` with `candidate` in the column.
    pub(crate) fn admits(&mut self, candidate: ColumnFrequency) -> bool {
        self.admits_part(candidate, |_| true)
    }

    /// False where `candidate`'s largest frequency alone breaks the rules with the other
    /// columns; then so does every candidate that has it. (A relation found so has that
    /// frequency as its one term from this column, so the definitions cannot impose it, and
    /// it is a relation of the whole candidate too.)
    pub(crate) fn admits_largest(&mut self, candidate: ColumnFrequency) -> bool {
        let top = i64::from(candidate.largest());
        // One frequency only, even where the candidate repeats the value.
        let mut taken = false;
        self.admits_part(candidate, |value| {
            let keep = !taken && value == top;
            taken |= keep;
            keep
        })
    }

    /// Like [`Extension::admits`] with only the candidate's frequencies whose value `keep`s.
    fn admits_part(&mut self, candidate: ColumnFrequency, keep: impl FnMut(i64) -> bool) -> bool {
        let mut fresh: heapless::Vec<Freq, SLOTS> = heapless::Vec::new();
        let mut keep = keep;
        for (name, value, form) in candidate.values().filter(|v| keep(v.1)) {
            let degree = candidate.degree();
            let _ = fresh.push(Freq { column: self.column, name, value, degree, form });
        }
        if !self.possible || fresh.iter().any(|f| f.value <= 0 || f.value > MAX_KAPPA as i64) {
            return false;
        }
        let new = fresh.len();
        self.all[SLOTS - new..SLOTS].clone_from_slice(&fresh);
        let all = &self.all[SLOTS - new..];
        let Some(by_value) = self.merged(all, new) else { return false };
        // The largest order over all frequencies: over the base's and the candidate's.
        let max_order = self.base_order.max(self.rule.max_order(&fresh));
        let search = Search::with_sorted(all, by_value, self.columns, self.rule);
        (3..=max_order).all(|k| search.first_among(k, new).is_none())
    }

    /// Indices into `all` (the candidate's `new` frequencies, then the base) by increasing
    /// value; `None` if two values are equal.
    fn merged(&self, all: &[Freq], new: usize) -> Option<ByValue> {
        let value = |i: u8| all[i as usize].value;
        let mut fresh: heapless::Vec<u8, 4> = (0..new.min(4) as u8).collect();
        fresh.sort_unstable_by_key(|&i| value(i));
        let mut out = ByValue::new();
        let mut old = self.by_value.iter().map(|&i| i + new as u8).peekable();
        for i in fresh {
            while let Some(j) = old.next_if(|&j| value(j) < value(i)) {
                out.push(j).ok()?;
            }
            out.push(i).ok()?;
        }
        for j in old {
            out.push(j).ok()?;
        }
        out.windows(2).all(|w| value(w[0]) != value(w[1])).then_some(out)
    }
}

/// At most [`MAX_STATES`] columns, every frequency at most [`MAX_KAPPA`] (checked even for
/// unchecked frequencies).
pub(crate) fn check_ranges(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
) -> Result<(), FrequencyError> {
    check_counts(freqs, columns)?;
    for (column, f) in freqs.iter().enumerate() {
        if let Some((name, value, _)) = f.values().find(|v| v.1 > MAX_KAPPA as i64) {
            return Err(FrequencyError::TooLarge {
                column: columns[column],
                name: NAMES[name as usize],
                value,
                max: MAX_KAPPA,
                hint: Hint::default(),
            });
        }
    }
    Ok(())
}

/// As many names as columns, and at most [`MAX_STATES`] of them.
fn check_counts(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
) -> Result<(), FrequencyError> {
    if freqs.len() != columns.len() {
        return Err(FrequencyError::MismatchedNames {
            frequencies: freqs.len(),
            names: columns.len(),
        });
    }
    if freqs.len() > MAX_STATES {
        return Err(FrequencyError::TooManyColumns { columns: freqs.len(), max: MAX_STATES });
    }
    Ok(())
}
