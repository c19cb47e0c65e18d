//! Unit tests of the frequency rules for degree-4 columns.

use liestab_core::FrameColumn;

use super::choose::{choose, neighbours};
use super::column::ColumnFrequency::{self, Degree2, Degree3, Degree4Thrice, Degree4Twice};
use super::rule::ResonanceRule;
use super::validate::validate;

/// The chained form of order 5, `(f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1])`.
const CHAINED: [FrameColumn; 5] = [
    FrameColumn::field(0),
    FrameColumn::field(1),
    FrameColumn::bracket(0, 1),
    FrameColumn::word([0, 1, 0]),
    FrameColumn::word([0, 1, 0, 0]),
];
const NAMES: [&str; 5] = ["f1", "f2", "c2", "c3", "c4"];

fn chained(
    f2: ColumnFrequency,
    f3: ColumnFrequency,
    f4: ColumnFrequency,
    rule: ResonanceRule,
) -> Result<(), String> {
    validate(&[ColumnFrequency::None, ColumnFrequency::None, f2, f3, f4], &NAMES, rule)
        .map_err(|e| e.to_string())
}

#[test]
fn the_chained_form_gets_the_smallest_valid_integers() {
    assert_eq!(
        choose(&CHAINED, ResonanceRule::SpoilsDisplacement)[2..],
        [Degree2(1), Degree3(2, 5), Degree4Thrice(11)]
    );
    // Every smaller kappa of the degree-4 column is refused, each for its own relation.
    let refused =
        |m| chained(Degree2(1), Degree3(2, 5), Degree4Thrice(m), ResonanceRule::SpoilsDisplacement);
    assert_eq!(
        refused(4).unwrap_err(),
        "resonance of order 3: 2*kappa1 of c3 = kappa of c4 (2*2 = 4)"
    );
    assert_eq!(
        refused(8).unwrap_err(),
        "resonance of order 3: kappa2 of c3 + kappa4 of c3 = kappa of c4 (5 + 3 = 8); here \
         kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1"
    );
    assert!((1..11).all(|m| refused(m).is_err()));
    assert_eq!(refused(11), Ok(()));
}

#[test]
fn kappa_prime_is_named_and_defined() {
    // kappa' = 3 kappa = 6 coincides with the degree-2 kappa.
    let e = chained(Degree2(6), Degree3(1, 4), Degree4Thrice(2), ResonanceRule::SpoilsDisplacement);
    assert_eq!(
        e.unwrap_err(),
        "frequencies must be pairwise distinct: kappa of c2 = kappa' of c4 (6 = 6); here \
         kappa' = 3 kappa of a degree-4 column with a field thrice"
    );
    let twice = |a, b| {
        validate(
            &[ColumnFrequency::None, Degree4Twice(a, b)],
            &["f", "w"],
            ResonanceRule::SpoilsDisplacement,
        )
        .map_err(|e| e.to_string())
    };
    assert_eq!(
        twice(2, 4).unwrap_err(),
        "kappa' = 0 is not positive for column w; kappa' = 2 kappa1 - kappa2 must be positive, \
         so choose kappa2 < 2 kappa1"
    );
    // (3; 1, 5): 3 = 1 + 1 + 1 would put a term on [[[a, b], b], b] at order eps.
    assert_eq!(
        twice(3, 1).unwrap_err(),
        "resonance of order 4: kappa1 + 2*kappa2 = kappa' for column w (3 + 2*1 = 5); here \
         kappa' = 2 kappa1 - kappa2 of a degree-4 column with both fields twice"
    );
    assert_eq!(
        twice(3, 2).unwrap_err(),
        "resonance of order 3: 2*kappa2 = kappa' for column w (2*2 = 4); here kappa' = 2 \
         kappa1 - kappa2 of a degree-4 column with both fields twice"
    );
    assert_eq!(
        twice(3, 3).unwrap_err(),
        "frequencies must be pairwise distinct: kappa1 = kappa2 for column w (3 = 3)"
    );
    assert_eq!(twice(4, 1), Ok(()));
    assert_eq!(twice(4, 3), Ok(()));
}

#[test]
fn the_exponents_weigh_each_frequency_by_its_degree() {
    // kappa of c2 + kappa1 of c3 = kappa4 of c3 (1 + 2 = 3) has p = 1/2 + 2/3 > 1: accepted by
    // default, refused by Order3; 2 kappa1 = kappa of c4 (p = 2/3 + 1/4 < 1) by both.
    let f = |m| [Degree2(1), Degree3(2, 5), Degree4Thrice(m)];
    let [a, b, c] = f(11);
    assert_eq!(chained(a, b, c, ResonanceRule::SpoilsDisplacement), Ok(()));
    assert!(chained(a, b, c, ResonanceRule::Order3).unwrap_err().contains("(1 + 2 = 3)"));
    let [a, b, c] = f(4);
    assert!(chained(a, b, c, ResonanceRule::Order3).is_err());
    // Relations of order 4 among degree-4 frequencies (p = 1) are refused: the automatic
    // choice of a second degree-4 column avoids them with the first.
    let two: [FrameColumn; 4] = [
        FrameColumn::field(0),
        FrameColumn::field(1),
        FrameColumn::word([0, 1, 0, 0]),
        FrameColumn::word([0, 1, 1, 1]),
    ];
    let chosen = choose(&two, ResonanceRule::SpoilsDisplacement);
    let (Degree4Thrice(p), Degree4Thrice(q)) = (chosen[2], chosen[3]) else { panic!("{chosen:?}") };
    assert_eq!((p, q), (1, 8), "{chosen:?}");
    // Each smaller q breaks a relation among {1, 3, q, 3 q}: 1 + 2 = 3, 3 = 3, 1 + 3 = 4,
    // 1 + 1 + 3 = 5 (order 4), 3 + 3 = 6, 1 + 3 + 3 = 7 (order 4).
    for q in 1..8 {
        let f = [ColumnFrequency::None, ColumnFrequency::None, Degree4Thrice(1), Degree4Thrice(q)];
        assert!(
            validate(&f, &["a", "b", "c", "d"], ResonanceRule::SpoilsDisplacement).is_err(),
            "{q}"
        );
    }
}

#[test]
fn degree4_neighbours_are_sorted_by_the_largest_frequency() {
    assert_eq!(neighbours(Degree4Thrice(5), 1), [Degree4Thrice(4), Degree4Thrice(6)]);
    assert_eq!(
        neighbours(Degree4Twice(5, 3), 1),
        [Degree4Twice(4, 3), Degree4Twice(5, 4), Degree4Twice(5, 2), Degree4Twice(6, 3)]
    );
}
