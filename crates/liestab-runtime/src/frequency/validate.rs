//! Checking a choice of frequencies: ranges, positivity, distinctness and the search for
//! rejected resonances.

use liestab_core::MAX_STATES;

use super::column::{ColumnFrequency, KAPPA4, MAX_KAPPA, TWICE_PRIME};
use super::error::{FrequencyError, Hint, Relation};
use super::list::{list_frequencies, Freq};
use super::rule::ResonanceRule;

/// Checks the frequencies of a frame (one entry per column, `None` for field columns;
/// `columns` names them).
pub fn validate(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
    order: ResonanceRule,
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
    for k in 3..=order.max_order(&all) {
        if let Some(relation) = find_resonance(&all, k, columns, order) {
            let hint = relation.definitions();
            return Err(FrequencyError::Resonance { order: k, relation, hint });
        }
    }
    Ok(())
}

/// At most [`MAX_STATES`] columns, every frequency at most [`MAX_KAPPA`] (checked even for
/// unchecked frequencies).
pub(crate) fn check_ranges(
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
    match list_frequencies(freqs).into_iter().find(|f| f.value > MAX_KAPPA as i64) {
        Some(f) => Err(FrequencyError::TooLarge {
            column: columns[f.column as usize],
            name: f.name(),
            value: f.value,
            max: MAX_KAPPA,
            hint: Hint::default(),
        }),
        None => Ok(()),
    }
}

/// The coefficients of a relation being built: `(c_i, index into the frequencies)`.
type Terms = heapless::Vec<(i64, usize), 4>;

/// The first relation `sum c_i kappa_i = 0` with `sum |c_i| = order`, relatively prime
/// coefficients, that is not identically true by the definitions of `kappa3` and `kappa4`.
fn find_resonance(
    all: &[Freq],
    order: i64,
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Option<Relation> {
    search(all, order, 0, &mut Terms::new(), &(columns, rule))
}

fn search(
    all: &[Freq],
    remaining: i64,
    start: usize,
    chosen: &mut Terms,
    ctx: &(&'static [&'static str], ResonanceRule),
) -> Option<Relation> {
    if remaining == 0 {
        return check(all, chosen, ctx.0, ctx.1);
    }
    for i in start..all.len() {
        for mag in 1..=remaining {
            for sign in [1, -1] {
                // The first coefficient is positive: c and -c are the same relation.
                if chosen.is_empty() && sign < 0 {
                    continue;
                }
                // Every coefficient is at least 1 in size, so an order <= 4 has <= 4 terms.
                if chosen.push((sign * mag, i)).is_err() {
                    continue;
                }
                let found = search(all, remaining - mag, i + 1, chosen, ctx);
                chosen.pop();
                if found.is_some() {
                    return found;
                }
            }
        }
    }
    None
}

fn check(
    all: &[Freq],
    chosen: &[(i64, usize)],
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Option<Relation> {
    let gcd = chosen.iter().fold(0, |g, &(c, _)| gcd(g, c.abs()));
    if gcd != 1 || chosen.iter().map(|&(c, i)| c * all[i].value).sum::<i64>() != 0 {
        return None;
    }
    // Imposed by the definitions: the relation vanishes for every choice of the free integers,
    // i.e. it is zero as a linear form in each column's free variables.
    let mut forms: heapless::Vec<(u8, [i64; 2]), 4> = heapless::Vec::new();
    for &(c, i) in chosen {
        let f = &all[i];
        match forms.iter_mut().find(|(col, _)| *col == f.column) {
            Some((_, v)) => {
                v[0] += c * f.form[0] as i64;
                v[1] += c * f.form[1] as i64;
            }
            // At most one entry per term.
            None => {
                let _ = forms.push((f.column, [c * f.form[0] as i64, c * f.form[1] as i64]));
            }
        }
    }
    if forms.iter().all(|(_, v)| *v == [0, 0]) {
        return None;
    }
    let mut terms: heapless::Vec<(i64, &Freq), 4> = heapless::Vec::new();
    for &(c, i) in chosen {
        let _ = terms.push((c, &all[i]));
    }
    rule.rejects(&terms).then(|| Relation::new(&terms, columns))
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}
