//! The frequencies of one frame column ([`ColumnFrequency`]), the one home of their formulas:
//! the derived frequencies (`kappa3`, `kappa4`, `kappa'`), the law's harmonics, the amplitude
//! constants, the largest frequency and the degenerate choices; and [`MAX_KAPPA`].

use core::f64::consts::PI;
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

/// The largest frequency accepted (for a degree-3 column `kappa3 = kappa1 + kappa2`, for a
/// degree-4 one `kappa'`). The inputs oscillate at up
/// to `2 pi kappa / eps`, so larger values need more than `10^4` integrator steps per period.
pub const MAX_KAPPA: u32 = 10_000;

/// The names of the frequencies of a column: `kappa'` is `3 kappa` for a degree-4 column with a
/// field thrice (index 5) and `2 kappa1 - kappa2` for one with both fields twice (index 6).
pub(crate) const NAMES: [&str; 7] =
    ["kappa", "kappa1", "kappa2", "kappa3", "kappa4", "kappa'", "kappa'"];

/// Index into [`NAMES`] of `kappa4 = kappa2 - kappa1`.
pub(crate) const KAPPA4: u8 = 4;
/// Index into [`NAMES`] of `kappa' = 3 kappa`.
pub(crate) const THRICE_PRIME: u8 = 5;
/// Index into [`NAMES`] of `kappa' = 2 kappa1 - kappa2`.
pub(crate) const TWICE_PRIME: u8 = 6;

/// One frequency of a column as a linear form in the column's free integers
/// `(kappa or kappa1, kappa2)`: its name (index into [`NAMES`]) and coefficients.
pub(crate) type Form = (u8, [i8; 2]);

/// The definitions of the derived frequencies, every other formula is read from: the law's
/// harmonics come first (the first [`ColumnFrequency::harmonic_count`] forms).
const DEGREE2: [Form; 1] = [(0, [1, 0])];
const DEGREE3: [Form; 4] = [(1, [1, 0]), (2, [0, 1]), (3, [1, 1]), (KAPPA4, [-1, 1])];
const THRICE: [Form; 2] = [(0, [1, 0]), (THRICE_PRIME, [3, 0])];
const TWICE: [Form; 3] = [(1, [1, 0]), (2, [0, 1]), (TWICE_PRIME, [2, -1])];

impl ColumnFrequency {
    /// The degree of the column's bracket (1 for [`ColumnFrequency::None`]).
    pub(crate) fn degree(&self) -> u8 {
        match self {
            ColumnFrequency::None => 1,
            ColumnFrequency::Degree2(_) => 2,
            ColumnFrequency::Degree3(..) => 3,
            ColumnFrequency::Degree4Thrice(_) | ColumnFrequency::Degree4Twice(..) => 4,
        }
    }

    /// The free integers `(kappa or kappa1, kappa2)` (`kappa2 = 0` for one-integer variants).
    pub(crate) fn free(&self) -> [i64; 2] {
        match *self {
            ColumnFrequency::None => [0, 0],
            ColumnFrequency::Degree2(k) | ColumnFrequency::Degree4Thrice(k) => [k.into(), 0],
            ColumnFrequency::Degree3(a, b) | ColumnFrequency::Degree4Twice(a, b) => {
                [a.into(), b.into()]
            }
        }
    }

    /// Every frequency of the column as a linear form: `kappa`; `kappa1`, `kappa2`,
    /// `kappa3 = kappa1 + kappa2`, `kappa4 = kappa2 - kappa1`; `kappa`, `kappa' = 3 kappa`; or
    /// `kappa1`, `kappa2`, `kappa' = 2 kappa1 - kappa2`.
    pub(crate) fn forms(&self) -> &'static [Form] {
        match self {
            ColumnFrequency::None => &[],
            ColumnFrequency::Degree2(_) => &DEGREE2,
            ColumnFrequency::Degree3(..) => &DEGREE3,
            ColumnFrequency::Degree4Thrice(_) => &THRICE,
            ColumnFrequency::Degree4Twice(..) => &TWICE,
        }
    }

    /// How many of the [`ColumnFrequency::forms`] are harmonics of the inputs (a degree-3
    /// column's `kappa3` and `kappa4` only enter its amplitude).
    fn harmonic_count(&self) -> usize {
        match self {
            ColumnFrequency::Degree3(..) => 2,
            f => f.forms().len(),
        }
    }

    /// Every frequency of the column: its name (index into [`NAMES`]), its value (negative
    /// or above `u32::MAX` for some unchecked choices) and its form.
    pub(crate) fn values(&self) -> impl Iterator<Item = (u8, i64, [i8; 2])> {
        let [a, b] = self.free();
        self.forms()
            .iter()
            .map(move |&(name, [ca, cb])| (name, i64::from(ca) * a + i64::from(cb) * b, [ca, cb]))
    }

    /// The value of the frequency named `name` (index into [`NAMES`]; 0 if the column has none).
    fn value(&self, name: u8) -> i64 {
        self.values().find(|v| v.0 == name).map_or(0, |v| v.1)
    }

    /// The harmonic numbers of the inputs (the angular frequencies are `2 pi k / eps`):
    /// `[kappa]`, `[kappa1, kappa2]`, `[kappa, 3 kappa]` or `[kappa1, kappa2, 2 kappa1 - kappa2]`,
    /// zeros after them; `None` where one is negative or does not fit a `u32`.
    pub(crate) fn harmonics(&self) -> Option<[u32; 3]> {
        let mut out = [0; 3];
        for (slot, (_, v, _)) in out.iter_mut().zip(self.values().take(self.harmonic_count())) {
            *slot = u32::try_from(v).ok()?;
        }
        Some(out)
    }

    /// The constant of the column's amplitude, for the period `eps`: `pi kappa / eps`,
    /// `2 pi^2 kappa3 kappa4 / eps^2`, `(kappa w)^3` or `8 kappa1 kappa2 kappa' w^3` with
    /// `w = 2 pi / eps` (0 for a field).
    pub(crate) fn amplitude_constant(&self, eps: f64) -> f64 {
        // Every value is an integer below 2^34, exact in f64.
        let value = |name| self.value(name) as f64;
        match self {
            ColumnFrequency::None => 0.0,
            ColumnFrequency::Degree2(_) => PI * value(0) / eps,
            ColumnFrequency::Degree3(..) => 2.0 * PI * PI * value(3) * value(KAPPA4) / (eps * eps),
            ColumnFrequency::Degree4Thrice(_) => {
                let kw = 2.0 * PI * value(0) / eps;
                kw * kw * kw
            }
            ColumnFrequency::Degree4Twice(..) => {
                let w = 2.0 * PI / eps;
                8.0 * (value(1) * value(2) * value(TWICE_PRIME)) * w * w * w
            }
        }
    }

    /// The amplitude constant's name, as errors give it.
    pub(crate) fn amplitude_name(&self) -> &'static str {
        match self {
            ColumnFrequency::None => "the oscillation amplitude",
            ColumnFrequency::Degree2(_) => "the oscillation amplitude pi kappa / eps",
            ColumnFrequency::Degree3(..) => {
                "the oscillation amplitude 2 pi^2 kappa3 kappa4 / eps^2"
            }
            ColumnFrequency::Degree4Thrice(_) => "the oscillation amplitude (2 pi kappa / eps)^3",
            ColumnFrequency::Degree4Twice(..) => {
                "the oscillation amplitude 8 kappa1 kappa2 kappa' (2 pi / eps)^3"
            }
        }
    }

    /// The largest frequency of the column in size (`kappa3` of a degree-3 column, `kappa'`
    /// or `kappa1` of a degree-4 one), saturated to `u32`; 0 for a field.
    pub(crate) fn largest(&self) -> u32 {
        let top = self.values().map(|(_, v, _)| v.unsigned_abs()).max().unwrap_or(0);
        u32::try_from(top).unwrap_or(u32::MAX)
    }

    /// True for a choice the law has no amplitude for, even unchecked: a zero frequency, a
    /// negative harmonic, or two equal harmonics (`kappa1 = kappa2`). Values too large are
    /// the ranges' to refuse.
    pub(crate) fn is_degenerate(&self) -> bool {
        let mut harmonics = [0i64; 3];
        let count = self.harmonic_count();
        for (slot, (_, v, _)) in harmonics.iter_mut().zip(self.values()) {
            *slot = v;
        }
        let harmonics = &harmonics[..count];
        self.values().any(|(_, v, _)| v == 0)
            || harmonics.iter().any(|&h| h < 0)
            || harmonics.iter().enumerate().any(|(i, h)| harmonics[..i].contains(h))
    }
}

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
