//! The search for a rejected resonance `sum c_i kappa_i = 0` among distinct frequencies.
//!
//! The search visits relations in one fixed order (by the index of each term, then its
//! magnitude, then its sign), so that an error always names the same relation. Two prunings
//! keep that order: a branch stops when no completion can be rejected by the rule (each unit
//! of a coefficient costs `12 / degree`), and the term that closes a relation is looked up by
//! value instead of tried at every index.

use super::error::Relation;
use super::list::{Freq, MAX_FREQUENCIES};
use super::rule::{twelve_over_degree, ResonanceRule, MIN_WEIGHT};

/// The coefficients of a relation being built: `(c_i, index into the frequencies)`.
type Terms = heapless::Vec<(i64, usize), 4>;

/// Indices into a list of frequencies, by increasing value.
pub(super) type ByValue = heapless::Vec<u8, MAX_FREQUENCIES>;

/// The indices of `list`'s first [`MAX_FREQUENCIES`] entries, by increasing value.
pub(super) fn by_value(list: &[Freq]) -> ByValue {
    let mut out: ByValue = (0..list.len().min(MAX_FREQUENCIES) as u8).collect();
    out.sort_unstable_by_key(|&i| list[i as usize].value);
    out
}

/// The search for relations among frequencies whose values are distinct.
pub(super) struct Search<'a> {
    all: &'a [Freq],
    /// Indices into `all`, by increasing value.
    by_value: ByValue,
    columns: &'static [&'static str],
    rule: ResonanceRule,
}

/// One relation's order and the largest cost (`12 p`) of a relation of that order that the
/// rule can reject.
#[derive(Clone, Copy)]
struct Bound {
    order: i64,
    budget: i64,
}

impl<'a> Search<'a> {
    /// The search for relations `sum c_i kappa_i = 0` among `all` (at most
    /// [`MAX_FREQUENCIES`], distinct values).
    pub(super) fn new(
        all: &'a [Freq],
        columns: &'static [&'static str],
        rule: ResonanceRule,
    ) -> Self {
        Self::with_sorted(all, by_value(all), columns, rule)
    }

    /// The same, given the indices of `all` by increasing value.
    pub(super) fn with_sorted(
        all: &'a [Freq],
        by_value: ByValue,
        columns: &'static [&'static str],
        rule: ResonanceRule,
    ) -> Self {
        Search { all, by_value, columns, rule }
    }

    /// The first rejected relation of this order (`sum |c_i| = order`, relatively prime
    /// coefficients, not identically true by the definitions of the derived frequencies)
    /// whose first term is one of `all[..first]`.
    pub(super) fn first_among(&self, order: i64, first: usize) -> Option<Relation> {
        let order = Bound { order, budget: self.rule.budget(order) };
        self.extend(order, order.order, (0, first.min(self.all.len())), 0, 0, &mut Terms::new())
    }

    /// Extends `chosen` (sum `partial`, cost `cost`) by terms of total magnitude `remaining`,
    /// the next at an index in `start..end`, later terms at any larger index.
    fn extend(
        &self,
        order: Bound,
        remaining: i64,
        (start, end): (usize, usize),
        partial: i64,
        cost: i64,
        chosen: &mut Terms,
    ) -> Option<Relation> {
        let closing = self.closing(partial, remaining);
        if remaining == 1 {
            // Only the closing term can end the relation here.
            return self.close_within(closing, (start, end), cost, order, chosen);
        }
        for i in start..end {
            let f = &self.all[i];
            for mag in 1..=remaining {
                let spent = cost + mag * twelve_over_degree(f.degree);
                let rest = remaining - mag;
                // A larger magnitude only costs more.
                if spent + rest * MIN_WEIGHT > order.budget {
                    break;
                }
                if rest == 0 {
                    match closing {
                        Some((j, sign)) if j == i => {
                            if let Some(found) = self.close(chosen, (sign * mag, i)) {
                                return Some(found);
                            }
                        }
                        _ => {}
                    }
                    continue;
                }
                for sign in [1, -1] {
                    // The first coefficient is positive: c and -c are the same relation.
                    if chosen.is_empty() && sign < 0 {
                        continue;
                    }
                    // At most four terms: every coefficient is at least 1 in size.
                    if chosen.push((sign * mag, i)).is_err() {
                        continue;
                    }
                    let next = partial + sign * mag * f.value;
                    let range = (i + 1, self.all.len());
                    let found = self.extend(order, rest, range, next, spent, chosen);
                    chosen.pop();
                    if found.is_some() {
                        return found;
                    }
                }
            }
        }
        None
    }

    /// The index and sign of the one term `c kappa` with `|c| = remaining` that makes the sum
    /// zero, if a frequency has that value.
    fn closing(&self, partial: i64, remaining: i64) -> Option<(usize, i64)> {
        if partial == 0 || partial % remaining != 0 {
            return None;
        }
        let value = partial.abs() / remaining;
        let at = self.by_value.binary_search_by_key(&value, |&i| self.all[i as usize].value);
        at.ok().map(|k| (self.by_value[k] as usize, -partial.signum()))
    }

    /// The relation closed by a unit term `closing` at an index in `start..end`, if that
    /// term keeps the cost within the budget and the rule rejects the relation.
    fn close_within(
        &self,
        closing: Option<(usize, i64)>,
        (start, end): (usize, usize),
        cost: i64,
        order: Bound,
        chosen: &mut Terms,
    ) -> Option<Relation> {
        let (i, sign) = closing.filter(|&(i, _)| (start..end).contains(&i))?;
        let spent = cost + twelve_over_degree(self.all[i].degree);
        (spent <= order.budget).then(|| self.close(chosen, (sign, i))).flatten()
    }

    /// The relation `chosen` closed by `last`, if the rule rejects it.
    fn close(&self, chosen: &mut Terms, last: (i64, usize)) -> Option<Relation> {
        chosen.push(last).ok()?;
        let found = rejected(self.all, chosen, self.columns, self.rule);
        chosen.pop();
        found
    }
}

/// The relation `chosen` (whose sum is zero) if it counts and the rule rejects it: relatively
/// prime coefficients, and not imposed by the definitions.
fn rejected(
    all: &[Freq],
    chosen: &[(i64, usize)],
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Option<Relation> {
    // Among distinct positive values no relation of order 4 or less has a common factor
    // (2 a = 2 b needs a = b); the test keeps the definition's word.
    let gcd = chosen.iter().fold(0, |g, &(c, _)| gcd(g, c.abs()));
    if gcd != 1 || is_imposed(all, chosen) {
        return None;
    }
    let mut terms: heapless::Vec<(i64, &Freq), 4> = heapless::Vec::new();
    for &(c, i) in chosen {
        let _ = terms.push((c, &all[i]));
    }
    rule.rejects(&terms).then(|| Relation::new(&terms, columns))
}

/// True if the relation vanishes for every choice of the free integers, i.e. it is zero as a
/// linear form in each column's free variables: the definitions impose it.
fn is_imposed(all: &[Freq], chosen: &[(i64, usize)]) -> bool {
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
    forms.iter().all(|(_, v)| *v == [0, 0])
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}
