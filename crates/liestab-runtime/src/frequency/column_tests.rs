//! The formulas of one column against values written out by hand.

use core::f64::consts::PI;

use super::column::ColumnFrequency::{self, Degree2, Degree3, Degree4Thrice, Degree4Twice};
use super::column::NAMES;
use super::kind::ColumnKind;

/// Every frequency of a column by name.
fn named(f: ColumnFrequency) -> Vec<(&'static str, i64)> {
    f.values().map(|(name, v, _)| (NAMES[name as usize], v)).collect()
}

#[test]
fn derived_frequencies_follow_their_definitions() {
    assert_eq!(named(ColumnFrequency::None), []);
    assert_eq!(named(Degree2(7)), [("kappa", 7)]);
    assert_eq!(named(Degree3(2, 5)), [("kappa1", 2), ("kappa2", 5), ("kappa3", 7), ("kappa4", 3)]);
    // kappa4 is negative for an unchecked kappa2 < kappa1.
    assert_eq!(named(Degree3(5, 2))[3], ("kappa4", -3));
    assert_eq!(named(Degree4Thrice(4)), [("kappa", 4), ("kappa'", 12)]);
    assert_eq!(named(Degree4Twice(5, 3)), [("kappa1", 5), ("kappa2", 3), ("kappa'", 7)]);
    assert_eq!(named(Degree4Twice(2, 7))[2], ("kappa'", -3));
}

#[test]
fn the_law_uses_these_harmonics() {
    assert_eq!(ColumnFrequency::None.harmonics(), Some([0, 0, 0]));
    assert_eq!(Degree2(7).harmonics(), Some([7, 0, 0]));
    assert_eq!(Degree3(2, 5).harmonics(), Some([2, 5, 0]));
    assert_eq!(Degree4Thrice(4).harmonics(), Some([4, 12, 0]));
    assert_eq!(Degree4Twice(5, 3).harmonics(), Some([5, 3, 7]));
    // Not a u32: refused.
    assert_eq!(Degree4Twice(2, 7).harmonics(), None);
    assert_eq!(Degree4Thrice(u32::MAX / 2).harmonics(), None);
}

#[test]
fn amplitude_constants_are_the_closed_forms() {
    let eps = 0.3;
    let w = 2.0 * PI / eps;
    let close =
        |got: f64, want: f64| assert!((got - want).abs() <= 1e-13 * want.abs(), "{got} {want}");
    assert_eq!(ColumnFrequency::None.amplitude_constant(eps), 0.0);
    close(Degree2(7).amplitude_constant(eps), PI * 7.0 / eps);
    // 2 pi^2 kappa3 kappa4 / eps^2 with kappa3 = 7, kappa4 = 3.
    close(Degree3(2, 5).amplitude_constant(eps), 2.0 * PI * PI * 21.0 / (eps * eps));
    // (kappa w)^3.
    close(Degree4Thrice(4).amplitude_constant(eps), (4.0 * w).powi(3));
    // 8 kappa1 kappa2 kappa' w^3 with kappa' = 7.
    close(Degree4Twice(5, 3).amplitude_constant(eps), 8.0 * 105.0 * w.powi(3));
}

#[test]
fn the_largest_frequency_is_the_derived_one_where_it_is_larger() {
    assert_eq!(ColumnFrequency::None.largest(), 0);
    assert_eq!(Degree2(7).largest(), 7);
    assert_eq!(Degree3(2, 5).largest(), 7);
    assert_eq!(Degree4Thrice(4).largest(), 12);
    assert_eq!(Degree4Twice(5, 3).largest(), 7);
    // kappa' = 2 kappa1 - kappa2 below kappa1.
    assert_eq!(Degree4Twice(5, 8).largest(), 8);
    assert_eq!(Degree4Twice(6, 3).largest(), 9);
    assert_eq!(Degree3(u32::MAX, 1).largest(), u32::MAX);
}

#[test]
fn degenerate_choices_are_zero_negative_or_equal_harmonics() {
    for f in [Degree2(0), Degree3(0, 3), Degree3(4, 4), Degree4Thrice(0)] {
        assert!(f.is_degenerate(), "{f:?}");
    }
    for f in [Degree4Twice(0, 1), Degree4Twice(3, 3), Degree4Twice(2, 4), Degree4Twice(2, 5)] {
        assert!(f.is_degenerate(), "{f:?}");
    }
    for f in [Degree2(1), Degree3(5, 2), Degree4Thrice(1), Degree4Twice(3, 5), Degree4Twice(5, 3)] {
        assert!(!f.is_degenerate(), "{f:?}");
    }
    assert!(!ColumnFrequency::None.is_degenerate());
    // Too large is the ranges' to refuse, not degenerate.
    assert!(!Degree4Thrice(u32::MAX / 2).is_degenerate());
}

#[test]
fn kinds_tell_a_field_from_a_word_without_law() {
    use liestab_core::FrameColumn;
    let kind = |letters: &[usize]| ColumnKind::of(&FrameColumn::from_letters(letters).unwrap());
    assert_eq!(kind(&[0]), ColumnKind::Field);
    assert_eq!(kind(&[0, 1]), ColumnKind::Degree2);
    assert_eq!(kind(&[0, 1, 0]), ColumnKind::Degree3);
    assert_eq!(kind(&[0, 1, 0, 0]), ColumnKind::Degree4Thrice);
    assert_eq!(kind(&[0, 1, 1, 1]), ColumnKind::Degree4Thrice);
    assert_eq!(kind(&[0, 1, 0, 1]), ColumnKind::Degree4Twice);
    assert_eq!(kind(&[0, 1, 1, 0]), ColumnKind::Degree4Twice);
    assert_eq!(kind(&[0, 1, 2, 0]), ColumnKind::NoLaw);
    assert_eq!(kind(&[0, 1, 0, 2]), ColumnKind::NoLaw);
    // None fits both, every other value only its own kind.
    assert!(ColumnFrequency::None.fits(ColumnKind::Field));
    assert!(ColumnFrequency::None.fits(ColumnKind::NoLaw));
    assert!(!Degree2(1).fits(ColumnKind::Degree3));
    assert!(Degree4Twice(3, 2).fits(ColumnKind::Degree4Twice));
    assert!(!Degree4Twice(3, 2).fits(ColumnKind::Degree4Thrice));
    assert_eq!(ColumnKind::Degree4Twice.with_values(3, 2), Degree4Twice(3, 2));
    assert_eq!(ColumnKind::NoLaw.with_values(3, 2), ColumnFrequency::None);
}

#[test]
fn for_column_gives_each_word_its_variant() {
    use liestab_core::FrameColumn;
    let of = |letters: &[usize]| {
        ColumnFrequency::for_column(&FrameColumn::from_letters(letters).unwrap(), 5, 2)
    };
    assert_eq!(of(&[1]), ColumnFrequency::None);
    assert_eq!(of(&[0, 1]), Degree2(5));
    assert_eq!(of(&[0, 1, 1]), Degree3(5, 2));
    assert_eq!(of(&[0, 1, 1, 1]), Degree4Thrice(5));
    assert_eq!(of(&[0, 1, 1, 0]), Degree4Twice(5, 2));
    assert_eq!(of(&[0, 1, 2, 0]), ColumnFrequency::None);
}
