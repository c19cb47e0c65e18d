//! Which frame columns `build` accepts: every field index below the number of
//! fields, and for degree 4 only the words with a law (a field thrice, or both fields
//! twice); a degree-4 word of three fields is refused. Hand-written systems with three fields
//! and the frame `F(x) = I` (the controller trusts the frame).

use liestab_runtime::frequency::ColumnFrequency;
use liestab_runtime::{BuildError, ControlAffine, Controller, FrameColumn, Real};
use nalgebra::{SMatrix, SVector};

/// Three fields and one more column `$w`.
macro_rules! system {
    ($name:ident, $w:expr) => {
        #[derive(Clone, Copy, Debug)]
        struct $name;

        impl ControlAffine<4, 3> for $name {
            const STATE_NAMES: [&'static str; 4] = ["x1", "x2", "x3", "x4"];
            const PARAM_NAMES: &'static [&'static str] = &[];
            const FIELD_NAMES: [&'static str; 3] = ["f1", "f2", "f3"];
            const FRAME: [FrameColumn; 4] =
                [FrameColumn::field(0), FrameColumn::field(1), FrameColumn::field(2), $w];
            const COLUMN_NAMES: [&'static str; 4] = ["f1", "f2", "f3", "w"];
            const FIELD_FORMULAS: [[&'static str; 4]; 3] = [[""; 4]; 3];
            const FRAME_FORMULAS: [[&'static str; 4]; 4] = [[""; 4]; 4];

            fn fields<T: Real>(&self, _: &SVector<T, 4>) -> SMatrix<T, 4, 3> {
                SMatrix::<T, 4, 3>::identity()
            }

            fn frame<T: Real>(&self, _: &SVector<T, 4>) -> SMatrix<T, 4, 4> {
                SMatrix::<T, 4, 4>::identity()
            }
        }
    };
}

system!(ThreeFieldsFirst, FrameColumn::word([0, 1, 2, 0]));
system!(ThreeFieldsLast, FrameColumn::word([0, 1, 0, 2]));
system!(ThreeFieldsTwice, FrameColumn::word([2, 1, 2, 0]));
system!(ThreeFieldsMid, FrameColumn::word([0, 1, 1, 2]));
system!(OutOfRange, FrameColumn::bracket(0, 3));
system!(OutOfRange4, FrameColumn::word([0, 3, 0, 0]));
system!(Thrice, FrameColumn::word([2, 0, 2, 2]));
system!(ThriceLast, FrameColumn::word([1, 2, 2, 2]));
system!(Twice, FrameColumn::word([1, 2, 2, 1]));

fn build<S: ControlAffine<4, 3>>(s: S) -> Result<[ColumnFrequency; 4], BuildError> {
    Controller::builder(s).build().map(|c| *c.frequencies())
}

#[test]
fn degree4_words_of_three_fields_and_unknown_fields_are_refused() {
    let refused = Err(BuildError::InvalidFrame { column: "w" });
    assert_eq!(build(ThreeFieldsFirst), refused);
    assert_eq!(build(ThreeFieldsLast), refused);
    assert_eq!(build(ThreeFieldsTwice), refused);
    assert_eq!(build(ThreeFieldsMid), refused);
    assert_eq!(build(OutOfRange), refused);
    assert_eq!(build(OutOfRange4), refused);
}

#[test]
fn degree4_words_with_a_law_get_their_kind() {
    let none = ColumnFrequency::None;
    // The smallest valid integers of each kind (no other oscillation to avoid): kappa = 1;
    // (2, 1), (3, 2) and (3, 1) break 1 + 2 = 3, 2 + 2 = 4 and 1 + 1 + 3 = 5 among
    // (kappa1, kappa2, kappa'), so both fields twice get (4, 3).
    assert_eq!(build(Thrice), Ok([none, none, none, ColumnFrequency::Degree4Thrice(1)]));
    assert_eq!(build(ThriceLast), Ok([none, none, none, ColumnFrequency::Degree4Thrice(1)]));
    assert_eq!(build(Twice), Ok([none, none, none, ColumnFrequency::Degree4Twice(4, 3)]));
}

#[test]
fn degree4_frequencies_are_listed_by_name() {
    let thrice = Controller::builder(Thrice)
        .unchecked_frequencies()
        .degree4_frequencies([ColumnFrequency::Degree4Thrice(7)])
        .build()
        .unwrap();
    assert_eq!(
        thrice.frequency_list().collect::<Vec<_>>(),
        Vec::from([("w", "kappa", 7), ("w", "kappa'", 21)])
    );
    assert_eq!(thrice.max_kappa(), 21);
    // kappa' = 2 kappa1 - kappa2 = 1, below both.
    let twice = Controller::builder(Twice)
        .unchecked_frequencies()
        .degree4_frequencies([ColumnFrequency::Degree4Twice(5, 9)])
        .build()
        .unwrap();
    assert_eq!(
        twice.frequency_list().collect::<Vec<_>>(),
        Vec::from([("w", "kappa1", 5), ("w", "kappa2", 9), ("w", "kappa'", 1)])
    );
    assert_eq!(twice.max_kappa(), 9);
    let checked = Controller::builder(Twice)
        .degree4_frequencies([ColumnFrequency::Degree4Twice(7, 3)])
        .build()
        .unwrap();
    assert_eq!(
        checked.frequency_list().collect::<Vec<_>>(),
        Vec::from([("w", "kappa1", 7), ("w", "kappa2", 3), ("w", "kappa'", 11)])
    );
    assert_eq!(checked.max_kappa(), 11);
}

/// Two fields and ten degree-3 columns `[[f1, f2], f1]` (`F(x) = I`): 40 frequencies.
#[derive(Clone, Copy, Debug)]
struct Many;

impl ControlAffine<12, 2> for Many {
    const STATE_NAMES: [&'static str; 12] = [""; 12];
    const PARAM_NAMES: &'static [&'static str] = &[];
    const FIELD_NAMES: [&'static str; 2] = ["f1", "f2"];
    const FRAME: [FrameColumn; 12] = {
        let mut f = [FrameColumn::word([0, 1, 0]); 12];
        f[0] = FrameColumn::field(0);
        f[1] = FrameColumn::field(1);
        f
    };
    const COLUMN_NAMES: [&'static str; 12] =
        ["f1", "f2", "c0", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9"];
    const FIELD_FORMULAS: [[&'static str; 12]; 2] = [[""; 12]; 2];
    const FRAME_FORMULAS: [[&'static str; 12]; 12] = [[""; 12]; 12];

    fn fields<T: Real>(&self, _: &SVector<T, 12>) -> SMatrix<T, 12, 2> {
        SMatrix::<T, 12, 2>::identity()
    }

    fn frame<T: Real>(&self, _: &SVector<T, 12>) -> SMatrix<T, 12, 12> {
        SMatrix::<T, 12, 12>::identity()
    }
}

#[test]
fn every_frequency_of_many_columns_is_listed() {
    // Four per degree-3 column: the list holds four per column (not 36 in all).
    let pairs: Vec<(u32, u32)> = (0..10).map(|k| (k + 1, 2 * k + 3)).collect();
    let c = Controller::builder(Many)
        .unchecked_frequencies()
        .degree3_frequencies(pairs.iter().copied())
        .build()
        .unwrap();
    let list: Vec<_> = c.frequency_list().collect();
    assert_eq!(list.len(), 40);
    let (k1, k2) = (10, 21);
    assert_eq!(
        list[36..],
        [
            ("c9", "kappa1", k1),
            ("c9", "kappa2", k2),
            ("c9", "kappa3", k1 + k2),
            ("c9", "kappa4", k2 - k1)
        ]
    );
}

#[test]
fn degree4_frequencies_display_their_free_integers() {
    assert_eq!(ColumnFrequency::Degree4Thrice(7).to_string(), "kappa = 7");
    assert_eq!(ColumnFrequency::Degree4Twice(4, 3).to_string(), "kappa1 = 4, kappa2 = 3");
    assert_eq!(ColumnFrequency::Degree2(5).to_string(), "kappa = 5");
    assert_eq!(ColumnFrequency::Degree3(2, 5).to_string(), "kappa1 = 2, kappa2 = 5");
    assert_eq!(ColumnFrequency::None.to_string(), "-");
}
