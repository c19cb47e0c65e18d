//! The frequencies of one frame column, and the largest one accepted.

use core::fmt;

/// Frequencies of one column of the frame, by the column's degree (the number of fields in
/// its bracket).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnFrequency {
    /// A field column (degree 1): no oscillation.
    None,
    /// A degree-2 column `[f_a, f_b]`: `kappa`.
    Degree2(u32),
    /// A degree-3 column `[[f_a, f_b], f_c]`: `(kappa1, kappa2)`; `kappa3 = kappa1 + kappa2` and
    /// `kappa4 = kappa2 - kappa1` follow.
    Degree3(u32, u32),
    /// A degree-4 column in which one field occurs three times, `[[[f_a, f_b], f_a], f_a]`
    /// (or `[[[f_a, f_b], f_b], f_b]`): `kappa`, and `kappa' = 3 kappa` follows.
    Degree4Thrice(u32),
    /// A degree-4 column in which each of its two fields occurs twice,
    /// `[[[f_a, f_b], f_a], f_b]` (equal to `[[[f_a, f_b], f_b], f_a]`): `(kappa1, kappa2)`,
    /// and `kappa' = 2 kappa1 - kappa2` follows.
    Degree4Twice(u32, u32),
}

impl ColumnFrequency {
    /// The kind of frequencies a bracket column takes, by its word: [`ColumnFrequency::None`]
    /// for a field, else the variant with zeros (`None` as well for a degree-4 word of three or
    /// more fields, which has no law).
    pub fn kind_of(column: &liestab_core::FrameColumn) -> ColumnFrequency {
        match *column.letters() {
            [_, _] => ColumnFrequency::Degree2(0),
            [_, _, _] => ColumnFrequency::Degree3(0, 0),
            [a, b, c, d] if a != b && c == a && d == a => ColumnFrequency::Degree4Thrice(0),
            [a, b, c, d] if a != b && c == b && d == b => ColumnFrequency::Degree4Thrice(0),
            [a, b, c, d] if a != b && ((c == a && d == b) || (c == b && d == a)) => {
                ColumnFrequency::Degree4Twice(0, 0)
            }
            _ => ColumnFrequency::None,
        }
    }

    /// The same variant with other values (the second ignored by one-value variants).
    pub(crate) fn with_values(self, a: u32, b: u32) -> ColumnFrequency {
        match self {
            ColumnFrequency::None => ColumnFrequency::None,
            ColumnFrequency::Degree2(_) => ColumnFrequency::Degree2(a),
            ColumnFrequency::Degree3(..) => ColumnFrequency::Degree3(a, b),
            ColumnFrequency::Degree4Thrice(_) => ColumnFrequency::Degree4Thrice(a),
            ColumnFrequency::Degree4Twice(..) => ColumnFrequency::Degree4Twice(a, b),
        }
    }

    /// What the variant is for, as errors name it.
    pub fn kind_name(&self) -> &'static str {
        match self {
            ColumnFrequency::None => "no frequencies (a field, or a degree-4 word of three fields)",
            ColumnFrequency::Degree2(_) => "Degree2(kappa)",
            ColumnFrequency::Degree3(..) => "Degree3(kappa1, kappa2)",
            ColumnFrequency::Degree4Thrice(_) => {
                "Degree4Thrice(kappa) (a degree-4 word with a field thrice)"
            }
            ColumnFrequency::Degree4Twice(..) => {
                "Degree4Twice(kappa1, kappa2) (a degree-4 word with both fields twice)"
            }
        }
    }

    /// True if both are the same variant (whatever the values).
    pub fn same_kind(&self, other: &ColumnFrequency) -> bool {
        core::mem::discriminant(self) == core::mem::discriminant(other)
    }
}

/// The largest frequency accepted (for a degree-3 column `kappa3 = kappa1 + kappa2`, for a
/// degree-4 one `kappa'`). The inputs oscillate at up
/// to `2 pi kappa / eps`, so larger values need more than `10^4` integrator steps per period.
pub const MAX_KAPPA: u32 = 10_000;

impl fmt::Display for ColumnFrequency {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ColumnFrequency::None => write!(f, "-"),
            ColumnFrequency::Degree2(k) => write!(f, "kappa = {k}"),
            ColumnFrequency::Degree3(a, b) | ColumnFrequency::Degree4Twice(a, b) => {
                write!(f, "kappa1 = {a}, kappa2 = {b}")
            }
            ColumnFrequency::Degree4Thrice(k) => write!(f, "kappa = {k}"),
        }
    }
}
