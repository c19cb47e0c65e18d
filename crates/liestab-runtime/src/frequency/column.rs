//! The frequencies of one frame column, and the largest one accepted.

use core::fmt;

/// Frequencies of one column of the frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColumnFrequency {
    /// A field column: no oscillation.
    None,
    /// A first-order bracket column: `kappa`.
    Pair(u32),
    /// A second-order bracket column: `(kappa1, kappa2)`; `kappa3 = kappa1 + kappa2` and
    /// `kappa4 = kappa2 - kappa1` follow.
    Triple(u32, u32),
}

/// The largest `kappa` accepted (for triples: `kappa1 + kappa2`). The inputs oscillate at up
/// to `2 pi kappa / eps`, so larger values need more than `10^4` integrator steps per period.
pub const MAX_KAPPA: u32 = 10_000;

impl fmt::Display for ColumnFrequency {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ColumnFrequency::None => write!(f, "-"),
            ColumnFrequency::Pair(k) => write!(f, "kappa = {k}"),
            ColumnFrequency::Triple(a, b) => write!(f, "kappa1 = {a}, kappa2 = {b}"),
        }
    }
}
