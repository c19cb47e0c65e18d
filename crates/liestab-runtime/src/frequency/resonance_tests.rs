//! The pruned search and the column-by-column check against a search of every relation.

use core::cell::Cell;

use liestab_core::FrameColumn;

use proptest::prelude::*;
use proptest::test_runner::{RngSeed, TestRunner};

use super::choose::{candidates, complete, complete_unchecked};
use super::column::{ColumnFrequency, MAX_KAPPA};
use super::error::{FrequencyError, Relation};
use super::list::{list_frequencies, Freq};
use super::rule::{twelve_over_degree, ResonanceRule, MIN_WEIGHT};
use super::validate::{check_ranges, validate, Extension};

const RULES: [ResonanceRule; 3] =
    [ResonanceRule::SpoilsDisplacement, ResonanceRule::Order3, ResonanceRule::Order4];

/// The checks written plainly: every relation of every order, in the order the search
/// promises (by term index, then magnitude, then sign), tested term by term. `None` where
/// the values are not distinct and positive: then `validate` stops before any search.
fn reference_validate(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Option<Result<(), FrequencyError>> {
    if let Err(e) = check_ranges(freqs, columns) {
        return Some(Err(e));
    }
    let all = list_frequencies(freqs);
    let positive_and_distinct = all
        .iter()
        .enumerate()
        .all(|(i, a)| a.value > 0 && all[..i].iter().all(|b| b.value != a.value));
    if !positive_and_distinct {
        return None;
    }
    for order in 3..=rule.max_order(&all) {
        if let Some(relation) = every_relation(&all, order, 0, &mut Vec::new(), columns, rule) {
            let hint = relation.definitions();
            return Some(Err(FrequencyError::Resonance { order, relation, hint }));
        }
    }
    Some(Ok(()))
}

/// Valid by the plain checks (by `validate` where they hand back).
fn reference_valid(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> bool {
    reference_validate(freqs, columns, rule)
        .unwrap_or_else(|| validate(freqs, columns, rule))
        .is_ok()
}

fn every_relation(
    all: &[Freq],
    remaining: i64,
    start: usize,
    chosen: &mut Vec<(i64, usize)>,
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Option<Relation> {
    if remaining == 0 {
        return counts(all, chosen, rule).then(|| {
            let terms: Vec<(i64, &Freq)> = chosen.iter().map(|&(c, i)| (c, &all[i])).collect();
            Relation::new(&terms, columns)
        });
    }
    for i in start..all.len() {
        for mag in 1..=remaining {
            for sign in [1, -1] {
                if chosen.is_empty() && sign < 0 {
                    continue;
                }
                chosen.push((sign * mag, i));
                let found = every_relation(all, remaining - mag, i + 1, chosen, columns, rule);
                chosen.pop();
                if found.is_some() {
                    return found;
                }
            }
        }
    }
    None
}

/// A zero sum, relatively prime coefficients, not zero in every column's free integers, and
/// rejected by the rule.
fn counts(all: &[Freq], chosen: &[(i64, usize)], rule: ResonanceRule) -> bool {
    let gcd = |mut a: i64, mut b: i64| {
        while b != 0 {
            (a, b) = (b, a % b);
        }
        a
    };
    let sum: i64 = chosen.iter().map(|&(c, i)| c * all[i].value).sum();
    let g = chosen.iter().fold(0, |g, &(c, _)| gcd(g, c.abs()));
    let imposed = (0..=32u8).all(|column| {
        let form = |k: usize| -> i64 {
            let on = chosen.iter().filter(|&&(_, i)| all[i].column == column);
            on.map(|&(c, i)| c * i64::from(all[i].form[k])).sum()
        };
        form(0) == 0 && form(1) == 0
    });
    let terms: Vec<(i64, &Freq)> = chosen.iter().map(|&(c, i)| (c, &all[i])).collect();
    sum == 0 && g == 1 && !imposed && rule.rejects(&terms)
}

/// A column's frequencies from two integers, of any kind, with the order the kind's
/// candidates have (`kappa1 < kappa2` for a degree-3 column, `kappa2 < kappa1` for
/// `Degree4Twice`).
fn column(kind: u8, a: u32, b: u32) -> ColumnFrequency {
    match kind % 5 {
        0 => ColumnFrequency::None,
        1 => ColumnFrequency::Degree2(a),
        2 => ColumnFrequency::Degree3(a.min(b), a.max(b) + 1),
        3 => ColumnFrequency::Degree4Thrice(a),
        _ => ColumnFrequency::Degree4Twice(a.max(b) + 1, a.min(b)),
    }
}

/// The same with the integers as they come: zeros, either order, equal values.
fn raw_column(kind: u8, a: u32, b: u32) -> ColumnFrequency {
    match kind % 5 {
        0 => ColumnFrequency::None,
        1 => ColumnFrequency::Degree2(a),
        2 => ColumnFrequency::Degree3(a, b),
        3 => ColumnFrequency::Degree4Thrice(a),
        _ => ColumnFrequency::Degree4Twice(a, b),
    }
}

/// Frames of small values (many resonances), of raw values (zeros, duplicates, negative
/// derived frequencies) and of more columns with values up to `MAX_KAPPA`'s order.
fn frame() -> impl Strategy<Value = Vec<ColumnFrequency>> {
    let small = prop::collection::vec((0..5u8, 1..30u32, 1..30u32), 1..=6)
        .prop_map(|cols| cols.into_iter().map(|(k, a, b)| column(k, a, b)).collect());
    let raw = prop::collection::vec((0..5u8, 0..12u32, 0..12u32), 1..=6)
        .prop_map(|cols| cols.into_iter().map(|(k, a, b)| raw_column(k, a, b)).collect());
    let wide = prop::collection::vec((1..5u8, 1..3000u32, 1..3000u32), 7..=10)
        .prop_map(|cols| cols.into_iter().map(|(k, a, b)| column(k, a, b)).collect());
    prop_oneof![4 => small, 2 => raw, 1 => wide]
}

/// Column names for up to ten columns.
const NAMES: [&str; 10] = ["a", "b", "c", "d", "e", "f", "g", "h", "i", "j"];

/// A runner of `cases` random cases with a fixed seed, as the project's other properties.
fn runner(cases: u32) -> TestRunner {
    TestRunner::new(ProptestConfig {
        cases,
        rng_seed: RngSeed::Fixed(0x0f4e_9c11),
        failure_persistence: None,
        ..ProptestConfig::default()
    })
}

#[test]
fn validate_names_the_relation_a_search_of_every_relation_finds_first() {
    // Per rule, the plain search's verdicts: valid, a resonance of order 3, of order 4.
    let seen = Cell::new([[0usize; 3]; 3]);
    let result = runner(3000).run(&frame(), |freqs| {
        for (r, rule) in RULES.into_iter().enumerate() {
            let names = &NAMES[..freqs.len()];
            let Some(expected) = reference_validate(&freqs, names, rule) else { continue };
            let mut counts = seen.get();
            match &expected {
                Ok(()) => counts[r][0] += 1,
                Err(FrequencyError::Resonance { order, .. }) => counts[r][*order as usize - 2] += 1,
                Err(_) => {}
            }
            seen.set(counts);
            prop_assert_eq!(validate(&freqs, names, rule), expected);
        }
        Ok(())
    });
    result.unwrap();
    let seen = seen.get();
    assert!(seen.iter().flatten().all(|&n| n >= 50), "too few of a kind: {seen:?}");
}

/// The candidates of `candidate`'s kind that share its largest frequency (none above 100:
/// the groups grow as its square).
fn group_of(candidate: ColumnFrequency) -> Vec<ColumnFrequency> {
    if candidate.largest() > 100 {
        return Vec::new();
    }
    let word = match candidate {
        ColumnFrequency::Degree3(..) => FrameColumn::word([0, 1, 0]),
        ColumnFrequency::Degree4Twice(..) => FrameColumn::word([0, 1, 0, 1]),
        _ => return Vec::new(),
    };
    let top = candidate.largest();
    candidates(&word).take_while(|c| c.largest() <= top).filter(|c| c.largest() == top).collect()
}

#[test]
fn a_column_added_to_valid_ones_is_admitted_exactly_when_the_whole_is_valid() {
    // Small values, and values about MAX_KAPPA (derived ones beyond it).
    let value = || prop_oneof![4 => 0..30u32, 1 => MAX_KAPPA - 10..MAX_KAPPA + 10];
    let candidate = (0..5u8, value(), value()).prop_map(|(k, a, b)| raw_column(k, a, b));
    // Admitted, refused, and refused by the largest frequency alone.
    let seen = Cell::new([0usize; 3]);
    let result = runner(2000).run(&(frame(), 0..10usize, candidate), |(freqs, at, candidate)| {
        let at = at % freqs.len();
        let names = &NAMES[..freqs.len()];
        let mut without = freqs.clone();
        without[at] = ColumnFrequency::None;
        let mut with = without.clone();
        with[at] = candidate;
        for rule in RULES.into_iter().filter(|&r| validate(&without, names, r).is_ok()) {
            let mut extension = Extension::new(&without, at, names, rule);
            let valid = reference_valid(&with, names, rule);
            prop_assert_eq!(extension.admits(candidate), valid, "{:?} {:?}", without, candidate);
            let largest_alone = extension.admits_largest(candidate);
            // Refused alone, the largest frequency refuses every candidate that has it.
            for member in group_of(candidate).into_iter().filter(|_| !largest_alone) {
                with[at] = member;
                prop_assert!(!reference_valid(&with, names, rule), "{:?} {:?}", without, member);
            }
            with[at] = candidate;
            let mut counts = seen.get();
            counts[if valid {
                0
            } else if largest_alone {
                1
            } else {
                2
            }] += 1;
            seen.set(counts);
        }
        Ok(())
    });
    result.unwrap();
    assert!(seen.get().iter().all(|&n| n > 200), "too few of a kind: {:?}", seen.get());
}

/// The cost of every relation a rule rejects is within the budget the search prunes with.
#[test]
fn every_rejected_relation_is_within_the_budget() {
    let freq = |degree| Freq { column: 0, name: 0, value: 1, degree, form: [1, 0] };
    let degrees = [freq(2), freq(3), freq(4)];
    assert_eq!(degrees.iter().map(|f| twelve_over_degree(f.degree)).min(), Some(MIN_WEIGHT));
    let mut checked = 0;
    for rule in RULES {
        for code in 0..(3 * 4usize).pow(4) {
            // Up to four terms: a degree and a coefficient 1 to 4 each (0 ends the list).
            let mut terms = Vec::new();
            let mut c = code;
            for _ in 0..4 {
                let (d, m) = (c % 3, (c / 3) % 4);
                c /= 12;
                terms.push((m as i64 + 1, &degrees[d]));
            }
            for len in 1..=4 {
                let terms = &terms[..len];
                let order: i64 = terms.iter().map(|t| t.0).sum();
                let cost: i64 = terms.iter().map(|t| t.0 * twelve_over_degree(t.1.degree)).sum();
                if order <= 4 && rule.rejects(terms) {
                    assert!(cost <= rule.budget(order), "{rule:?} {order} {cost}");
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 1000, "{checked}");
}

/// Frames of `k` two-trailer robots (fields, then brackets of degree 2, 3 and 4) and
/// front-wheel cars, as the scaling benchmark's families.
fn robots<const N: usize>(per: usize) -> [FrameColumn; N] {
    core::array::from_fn(|j| {
        let (a, b) = (2 * (j / per), 2 * (j / per) + 1);
        match j % per {
            0 => FrameColumn::field(a),
            1 => FrameColumn::field(b),
            2 => FrameColumn::bracket(a, b),
            3 => FrameColumn::word([a, b, a]),
            _ => FrameColumn::word([a, b, a, b]),
        }
    })
}

/// The smallest valid candidate of each automatic column in turn, each checked with every
/// relation: the given values kept; with `unchecked`, only the automatic columns checked
/// together, none equal to a given frequency.
fn reference_choice<const N: usize>(
    frame: &[FrameColumn; N],
    given: &[Option<ColumnFrequency>; N],
    rule: ResonanceRule,
    unchecked: bool,
) -> [ColumnFrequency; N] {
    let names: &'static [&'static str; N] = &["c"; N];
    let given_values = given.map(|g| g.unwrap_or(ColumnFrequency::None));
    let fixed = list_frequencies(&given_values);
    let mut freqs = if unchecked { [ColumnFrequency::None; N] } else { given_values };
    for j in (0..N).filter(|&j| given[j].is_none() && !frame[j].is_field()) {
        let found = candidates(&frame[j]).find(|&f| {
            freqs[j] = f;
            let clash = unchecked
                && list_frequencies(&[f])
                    .iter()
                    .any(|e| fixed.iter().any(|g| g.value.abs() == e.value));
            !clash && reference_valid(&freqs, names, rule)
        });
        freqs[j] = found.unwrap_or(ColumnFrequency::None);
    }
    core::array::from_fn(|j| given[j].unwrap_or(freqs[j]))
}

#[test]
fn the_choice_is_the_smallest_valid_candidate_of_each_column_in_turn() {
    // Two two-trailer robots and three cars; the strict rules on fewer columns (the plain
    // search of every relation takes long under them).
    let mut given = [None; 10];
    given[2] = Some(ColumnFrequency::Degree2(5));
    given[8] = Some(ColumnFrequency::Degree3(2, 16));
    let [spoils, order3, order4] = RULES;
    same_choice(&robots::<10>(5), &[None; 10], spoils);
    same_choice(&robots::<12>(4), &[None; 12], spoils);
    same_choice(&robots::<10>(5), &given, spoils);
    same_choice(&robots::<8>(4), &[None; 8], order3);
    same_choice(&robots::<10>(5), &given, order3);
    same_choice(&robots::<8>(4), &[None; 8], order4);
}

/// `complete` and `complete_unchecked` choose as [`reference_choice`] around valid `given`.
fn same_choice<const N: usize>(
    frame: &[FrameColumn; N],
    given: &[Option<ColumnFrequency>; N],
    rule: ResonanceRule,
) {
    let names = &["c"; N];
    let given_values = given.map(|g| g.unwrap_or(ColumnFrequency::None));
    assert!(validate(&given_values, names, rule).is_ok(), "{rule:?}");
    let chosen = complete(frame, given, names, rule).unwrap();
    assert_eq!(chosen, reference_choice(frame, given, rule, false), "{rule:?}");
    let chosen = complete_unchecked(frame, given, names, rule);
    assert_eq!(chosen, reference_choice(frame, given, rule, true), "{rule:?}");
}
