//! What frequencies a frame column takes, by its word.

use liestab_core::FrameColumn;

use super::column::ColumnFrequency;

/// The kind of a frame column, as the law sees it: a field, one of the four bracket words
/// the law has terms for, or a bracket without a law (a degree-4 word of three or more
/// fields, which the builder refuses).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ColumnKind {
    /// A field (degree 1): no oscillation.
    Field,
    /// `[f_a, f_b]`.
    Degree2,
    /// `[[f_a, f_b], f_c]`.
    Degree3,
    /// `[[[f_a, f_b], f_a], f_a]` or `[[[f_a, f_b], f_b], f_b]`.
    Degree4Thrice,
    /// `[[[f_a, f_b], f_a], f_b]` or `[[[f_a, f_b], f_b], f_a]`.
    Degree4Twice,
    /// Any other bracket: no law.
    NoLaw,
}

impl ColumnKind {
    /// The kind of `column`, by its word.
    pub(crate) fn of(column: &FrameColumn) -> ColumnKind {
        match *column.letters() {
            [_] => ColumnKind::Field,
            [_, _] => ColumnKind::Degree2,
            [_, _, _] => ColumnKind::Degree3,
            [a, b, c, d] if a != b && c == d && (c == a || c == b) => ColumnKind::Degree4Thrice,
            [a, b, c, d] if a != b && ((c == a && d == b) || (c == b && d == a)) => {
                ColumnKind::Degree4Twice
            }
            _ => ColumnKind::NoLaw,
        }
    }

    /// The kind's name, as errors give it.
    pub(crate) fn name(self) -> &'static str {
        match self {
            ColumnKind::Field => "no frequencies (a field)",
            ColumnKind::Degree2 => "Degree2(kappa)",
            ColumnKind::Degree3 => "Degree3(kappa1, kappa2)",
            ColumnKind::Degree4Thrice => {
                "Degree4Thrice(kappa) (a degree-4 word with a field thrice)"
            }
            ColumnKind::Degree4Twice => {
                "Degree4Twice(kappa1, kappa2) (a degree-4 word with both fields twice)"
            }
            ColumnKind::NoLaw => "no law (a degree-4 word of three or more fields)",
        }
    }

    /// The frequencies of this kind with the free integers `a` (`kappa` or `kappa1`) and `b`
    /// (`kappa2`, ignored by one-integer kinds); [`ColumnFrequency::None`] for a field or a
    /// word without law.
    pub(crate) fn with_values(self, a: u32, b: u32) -> ColumnFrequency {
        match self {
            ColumnKind::Field | ColumnKind::NoLaw => ColumnFrequency::None,
            ColumnKind::Degree2 => ColumnFrequency::Degree2(a),
            ColumnKind::Degree3 => ColumnFrequency::Degree3(a, b),
            ColumnKind::Degree4Thrice => ColumnFrequency::Degree4Thrice(a),
            ColumnKind::Degree4Twice => ColumnFrequency::Degree4Twice(a, b),
        }
    }
}

impl ColumnFrequency {
    /// The frequencies `column`'s word takes with the free integers `a` (`kappa` or `kappa1`)
    /// and `b` (`kappa2`, ignored by one-integer kinds); [`ColumnFrequency::None`] for a field
    /// or a degree-4 word without law.
    pub fn for_column(column: &FrameColumn, a: u32, b: u32) -> ColumnFrequency {
        ColumnKind::of(column).with_values(a, b)
    }

    /// The kind of column these frequencies are for ([`ColumnKind::Field`] for
    /// [`ColumnFrequency::None`]).
    pub(crate) fn kind(&self) -> ColumnKind {
        match self {
            ColumnFrequency::None => ColumnKind::Field,
            ColumnFrequency::Degree2(_) => ColumnKind::Degree2,
            ColumnFrequency::Degree3(..) => ColumnKind::Degree3,
            ColumnFrequency::Degree4Thrice(_) => ColumnKind::Degree4Thrice,
            ColumnFrequency::Degree4Twice(..) => ColumnKind::Degree4Twice,
        }
    }

    /// True if these frequencies fit a column of kind `kind` ([`ColumnFrequency::None`] fits
    /// a field and a word without law).
    pub(crate) fn fits(&self, kind: ColumnKind) -> bool {
        self.kind() == kind || (*self == ColumnFrequency::None && kind == ColumnKind::NoLaw)
    }

    /// What the variant is for, as errors name it.
    pub fn kind_name(&self) -> &'static str {
        self.kind().name()
    }

    /// The same variant with other values (the second ignored by one-value variants).
    pub(crate) fn with_values(self, a: u32, b: u32) -> ColumnFrequency {
        self.kind().with_values(a, b)
    }
}
