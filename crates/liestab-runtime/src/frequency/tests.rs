//! Unit tests of the frequency rules.

use liestab_core::{FrameColumn, MAX_STATES};

use super::choose::{choose, complete, neighbours};
use super::column::{ColumnFrequency, MAX_KAPPA};
use super::error::FrequencyError;
use super::rule::ResonanceRule;
use super::validate::validate;

const CAR: [FrameColumn; 4] = [
    FrameColumn::field(0),
    FrameColumn::field(1),
    FrameColumn::bracket(0, 1),
    FrameColumn::word([0, 1, 0]),
];
const CAR_NAMES: [&str; 4] = ["drive", "steer", "[drive, steer]", "[[drive, steer], drive]"];

fn car(k: u32, k1: u32, k2: u32) -> Result<(), FrequencyError> {
    let f = [
        ColumnFrequency::None,
        ColumnFrequency::None,
        ColumnFrequency::Degree2(k),
        ColumnFrequency::Degree3(k1, k2),
    ];
    validate(&f, &CAR_NAMES, ResonanceRule::SpoilsDisplacement)
}

#[test]
fn paper_car_values_are_rejected_for_kappa4() {
    let e = car(7, 3, 1).unwrap_err();
    assert_eq!(
        e.to_string(),
        "kappa4 = -2 is not positive for column [[drive, steer], drive]; kappa4 = kappa2 - \
         kappa1 must be positive, so choose kappa2 > kappa1"
    );
}

#[test]
fn one_three_is_resonant() {
    let e = car(7, 1, 3).unwrap_err();
    assert_eq!(
        e.to_string(),
        "resonance of order 3: 2*kappa1 = kappa4 for column [[drive, steer], drive] (2*1 = 2); \
         here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1"
    );
}

#[test]
fn one_four_is_accepted() {
    car(7, 1, 4).unwrap();
}

#[test]
fn strict_rules_reject_what_the_default_allows() {
    let f = [
        ColumnFrequency::None,
        ColumnFrequency::None,
        ColumnFrequency::Degree2(7),
        ColumnFrequency::Degree3(1, 4),
    ];
    // 7 = kappa2 + kappa4 = 4 + 3 adds only an o(eps) term, so only the strict rules object.
    let e = validate(&f, &CAR_NAMES, ResonanceRule::Order3).unwrap_err();
    assert_eq!(
        e.to_string(),
        "resonance of order 3: kappa of [drive, steer] = kappa2 of [[drive, steer], drive] + \
         kappa4 of [[drive, steer], drive] (7 = 4 + 3); here kappa3 = kappa1 + kappa2 and \
         kappa4 = kappa2 - kappa1"
    );
}

#[test]
fn at_most_max_states_columns() {
    let names: &[&str] = &["c"; MAX_STATES + 1];
    let none = [ColumnFrequency::None; MAX_STATES + 1];
    validate(&none[..MAX_STATES], &names[..MAX_STATES], ResonanceRule::SpoilsDisplacement).unwrap();
    let e = validate(&none, names, ResonanceRule::SpoilsDisplacement).unwrap_err();
    assert_eq!(e, FrequencyError::TooManyColumns { columns: 33, max: 32 });
    assert_eq!(e.to_string(), "the frame has 33 columns; at most 32 are supported");
    // complete() and choose() report it too (no overflow of the automatic columns' mask).
    let frame = [FrameColumn::bracket(0, 1); MAX_STATES + 1];
    let names: &'static [&str; MAX_STATES + 1] = &["c"; MAX_STATES + 1];
    let e = complete(&frame, &[None; MAX_STATES + 1], names, ResonanceRule::SpoilsDisplacement);
    assert_eq!(e, Err(FrequencyError::TooManyColumns { columns: 33, max: 32 }));
    assert_eq!(choose(&frame, ResonanceRule::SpoilsDisplacement), [ColumnFrequency::None; 33]);
}

#[test]
fn relations_without_kappa3_or_kappa4_do_not_define_them() {
    let auv = [
        ColumnFrequency::None,
        ColumnFrequency::None,
        ColumnFrequency::Degree2(2),
        ColumnFrequency::Degree2(2),
    ];
    let names: &[&str] = &["f1", "f2", "[f1, f3]", "[f1, f4]"];
    let e = validate(&auv, names, ResonanceRule::SpoilsDisplacement).unwrap_err();
    assert_eq!(
        e.to_string(),
        "frequencies must be pairwise distinct: kappa of [f1, f3] = kappa of [f1, f4] (2 = 2)"
    );
    // A pair and kappa1 under the strict rule: naming no kappa3 or kappa4.
    let f = [ColumnFrequency::Degree2(4), ColumnFrequency::Degree3(2, 7)];
    let e = validate(&f, &["p", "t"], ResonanceRule::Order3).unwrap_err();
    assert_eq!(e.to_string(), "resonance of order 3: kappa of p = 2*kappa1 of t (4 = 2*2)");
}

#[test]
fn cross_column_relations_are_found() {
    // kappa = 5 equals kappa3 = 1 + 4 of the triple.
    let e = car(5, 1, 4).unwrap_err();
    assert!(matches!(e, FrequencyError::NotDistinct { .. }), "{e}");
    assert_eq!(
        e.to_string(),
        "frequencies must be pairwise distinct: kappa of [drive, steer] = kappa3 of [[drive, \
         steer], drive] (5 = 5); here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1"
    );
    // Two triples: 2*kappa1 of one equals kappa4 of the other.
    let two = [
        ColumnFrequency::None,
        ColumnFrequency::None,
        ColumnFrequency::Degree3(1, 4),
        ColumnFrequency::Degree3(7, 9),
    ];
    let names: &[&str] = &["a", "b", "[[a, b], a]", "[[a, b], b]"];
    let e = validate(&two, names, ResonanceRule::SpoilsDisplacement).unwrap_err();
    assert_eq!(
        e.to_string(),
        "resonance of order 3: kappa1 of [[a, b], a] + kappa4 of [[a, b], b] = kappa4 of \
         [[a, b], a] (1 + 2 = 3); here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1"
    );
}

#[test]
fn automatic_choice_is_valid_and_small() {
    let f = choose(&CAR, ResonanceRule::SpoilsDisplacement);
    validate(&f, &CAR_NAMES, ResonanceRule::SpoilsDisplacement).unwrap();
    assert_eq!(f[2], ColumnFrequency::Degree2(1));
    let f4 = choose(&CAR, ResonanceRule::Order4);
    validate(&f4, &CAR_NAMES, ResonanceRule::Order4).unwrap();
    let auv = [
        FrameColumn::field(0),
        FrameColumn::field(1),
        FrameColumn::field(2),
        FrameColumn::field(3),
        FrameColumn::bracket(0, 2),
        FrameColumn::bracket(0, 3),
    ];
    // The paper's own values for the underwater vehicle.
    assert_eq!(
        choose(&auv, ResonanceRule::SpoilsDisplacement)[4..],
        [ColumnFrequency::Degree2(1), ColumnFrequency::Degree2(2)]
    );
    assert_eq!(
        choose(&auv, ResonanceRule::Order3)[4..],
        [ColumnFrequency::Degree2(1), ColumnFrequency::Degree2(3)]
    );
}

#[test]
fn automatic_choice_is_valid_for_many_columns() {
    let frame = [
        FrameColumn::field(0),
        FrameColumn::field(1),
        FrameColumn::bracket(0, 1),
        FrameColumn::bracket(0, 1),
        FrameColumn::bracket(0, 1),
        FrameColumn::word([0, 1, 0]),
        FrameColumn::word([0, 1, 0]),
        FrameColumn::word([0, 1, 0]),
    ];
    let names: &[&str] = &["c0", "c1", "c2", "c3", "c4", "c5", "c6", "c7"];
    for order in [ResonanceRule::SpoilsDisplacement, ResonanceRule::Order3, ResonanceRule::Order4] {
        let f = choose(&frame, order);
        assert!(f[2..].iter().all(|c| *c != ColumnFrequency::None));
        validate(&f, names, order).unwrap();
    }
}

#[test]
fn the_largest_kappa_is_accepted_and_one_more_is_not() {
    let names: &[&str] = &["c"];
    validate(&[ColumnFrequency::Degree2(MAX_KAPPA)], names, ResonanceRule::SpoilsDisplacement)
        .unwrap();
    let e = validate(
        &[ColumnFrequency::Degree2(MAX_KAPPA + 1)],
        names,
        ResonanceRule::SpoilsDisplacement,
    )
    .unwrap_err();
    assert!(matches!(e, FrequencyError::TooLarge { value: 10_001, max: 10_000, .. }), "{e}");
}

#[test]
fn neighbours_go_both_ways_smallest_first() {
    use ColumnFrequency::{Degree2, Degree3};
    assert_eq!(neighbours(Degree2(5), 1), [Degree2(4), Degree2(6)]);
    assert_eq!(neighbours(Degree2(5), 2), [Degree2(3), Degree2(7)]);
    assert_eq!(neighbours(Degree2(1), 1), [Degree2(2)]);
    assert_eq!(
        neighbours(Degree3(5, 7), 1),
        [Degree3(4, 7), Degree3(5, 6), Degree3(5, 8), Degree3(6, 7)]
    );
    assert_eq!(
        neighbours(Degree3(1, 10), 2),
        [Degree3(1, 8), Degree3(2, 9), Degree3(1, 12), Degree3(2, 11), Degree3(3, 10)]
    );
}
