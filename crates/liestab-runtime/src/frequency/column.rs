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
}

/// The largest `kappa` accepted (for a degree-3 column: `kappa3 = kappa1 + kappa2`). The inputs oscillate at up
/// to `2 pi kappa / eps`, so larger values need more than `10^4` integrator steps per period.
pub const MAX_KAPPA: u32 = 10_000;

impl fmt::Display for ColumnFrequency {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ColumnFrequency::None => write!(f, "-"),
            ColumnFrequency::Degree2(k) => write!(f, "kappa = {k}"),
            ColumnFrequency::Degree3(a, b) => write!(f, "kappa1 = {a}, kappa2 = {b}"),
        }
    }
}
