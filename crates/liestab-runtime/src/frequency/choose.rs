//! The automatic choice of frequencies: the smallest valid integers, around the given ones,
//! and the nearest valid choice that an error suggests.

use liestab_core::{FrameColumn, MAX_STATES};

use super::column::{ColumnFrequency, MAX_KAPPA};
use super::error::FrequencyError;
use super::kind::ColumnKind;
use super::list::list_frequencies;
use super::rule::ResonanceRule;
use super::validate::{validate, Extension};

/// The smallest valid integers for a frame, chosen column by column in frame order: for a
/// degree-2 bracket the least `kappa`, for a degree-3 bracket the pair with the least
/// `kappa3 = kappa1 + kappa2` (then the least `kappa1`), for a degree-4 bracket with a field
/// thrice the least `kappa`, and with both fields twice the pair `kappa2 < kappa1` with the
/// least `kappa' = 2 kappa1 - kappa2` (then the least `kappa1`), that keeps all frequencies so
/// far valid (the tests' reference for the choice the builder makes).
#[cfg(test)]
pub(crate) fn choose<const N: usize>(
    frame: &[FrameColumn; N],
    rule: ResonanceRule,
) -> [ColumnFrequency; N] {
    complete(frame, &[None; N], &[""; N], rule).unwrap_or([ColumnFrequency::None; N])
}

/// Candidate values for a bracket column, smallest first (as [`complete`] tries them).
pub(super) fn candidates(column: &FrameColumn) -> impl Iterator<Item = ColumnFrequency> {
    let kind = ColumnKind::of(column);
    let degree2 =
        (kind == ColumnKind::Degree2).then(|| (1..=MAX_KAPPA).map(ColumnFrequency::Degree2));
    let degree3 = (kind == ColumnKind::Degree3).then(|| {
        (3..=MAX_KAPPA)
            .flat_map(|sum| (1..sum.div_ceil(2)).map(move |k1| (k1, sum - k1)))
            .map(|(k1, k2)| ColumnFrequency::Degree3(k1, k2))
    });
    let thrice = (kind == ColumnKind::Degree4Thrice)
        .then(|| (1..=MAX_KAPPA / 3).map(ColumnFrequency::Degree4Thrice));
    // kappa2 and kappa' = 2 kappa1 - kappa2 play the same part, so kappa2 < kappa1 < kappa':
    // by the largest, kappa', then kappa1.
    let twice = (kind == ColumnKind::Degree4Twice).then(|| {
        (3..=MAX_KAPPA)
            .flat_map(|top| ((top + 2) / 2..top).map(move |k1| (k1, 2 * k1 - top)))
            .filter(|&(k1, k2)| 0 < k2 && k2 < k1)
            .map(|(k1, k2)| ColumnFrequency::Degree4Twice(k1, k2))
    });
    degree2
        .into_iter()
        .flatten()
        .chain(degree3.into_iter().flatten())
        .chain(thrice.into_iter().flatten())
        .chain(twice.into_iter().flatten())
}

/// The first candidate for `column` (smallest first) that `also` and `extension` accept.
/// Two-integer candidates come grouped by their largest frequency (`kappa3` or `kappa'`),
/// which is checked alone once per group: most values are refused alone, and with them the
/// whole group.
fn first_admitted(
    column: &FrameColumn,
    extension: &mut Extension,
    also: &dyn Fn(ColumnFrequency) -> bool,
) -> Option<ColumnFrequency> {
    let grouped = matches!(ColumnKind::of(column), ColumnKind::Degree3 | ColumnKind::Degree4Twice);
    let mut group: Option<(u32, bool)> = None;
    candidates(column).find(|&f| {
        let top = f.largest();
        let admitted = match group {
            _ if !grouped => true,
            Some((value, admitted)) if value == top => admitted,
            _ => extension.admits_largest(f),
        };
        group = Some((top, admitted));
        admitted && also(f) && extension.admits(f)
    })
}

/// Completes the frequencies that the user gave (`Some`) with automatic ones chosen around
/// them: each missing column, in frame order, gets the smallest candidate that is valid with
/// everything given and chosen so far. Errors for invalid given values end with the nearest
/// valid choice and the names of the columns that were to be chosen automatically.
pub(crate) fn complete<const N: usize>(
    frame: &[FrameColumn; N],
    given: &[Option<ColumnFrequency>; N],
    columns: &'static [&'static str; N],
    rule: ResonanceRule,
) -> Result<[ColumnFrequency; N], FrequencyError> {
    let mut freqs = given.map(|g| g.unwrap_or(ColumnFrequency::None));
    let is_automatic = |j: usize| given[j].is_none() && !frame[j].is_field();
    if let Err(e) = validate(&freqs, columns, rule) {
        let nearest = nearest_valid(&freqs, given, columns, rule);
        // Columns beyond MAX_STATES = 32 (refused by validate() itself) have no bit.
        let mask =
            (0..N.min(MAX_STATES)).filter(|&j| is_automatic(j)).fold(0u32, |m, j| m | 1 << j);
        return Err(e.with_context(nearest, mask, columns));
    }
    for j in (0..N).filter(|&j| is_automatic(j)) {
        // Everything else was valid before this column.
        let mut extension = Extension::new(&freqs, j, columns, rule);
        if let Some(f) = first_admitted(&frame[j], &mut extension, &|_| true) {
            freqs[j] = f;
        }
    }
    Ok(freqs)
}

/// Like [`complete`] for unchecked frequencies: the given values are kept as they are (they
/// may break the rules), and each missing column gets the smallest candidate that is valid
/// with the other automatic ones and coincides with no given frequency.
pub(crate) fn complete_unchecked<const N: usize>(
    frame: &[FrameColumn; N],
    given: &[Option<ColumnFrequency>; N],
    columns: &'static [&'static str; N],
    rule: ResonanceRule,
) -> [ColumnFrequency; N] {
    let fixed = list_frequencies(&given.map(|g| g.unwrap_or(ColumnFrequency::None)));
    let mut auto = [ColumnFrequency::None; N];
    for j in 0..N {
        if given[j].is_some() {
            continue;
        }
        let mut extension = Extension::new(&auto, j, columns, rule);
        let found = first_admitted(&frame[j], &mut extension, &|f| {
            !list_frequencies(&[f]).iter().any(|e| fixed.iter().any(|g| g.value.abs() == e.value))
        });
        if let Some(f) = found {
            auto[j] = f;
        }
    }
    core::array::from_fn(|j| given[j].unwrap_or(auto[j]))
}

/// The smallest change of one given column that makes the given values valid: the column and
/// its new value, searching values within distance 30 (sum of absolute changes).
fn nearest_valid<const N: usize>(
    freqs: &[ColumnFrequency; N],
    given: &[Option<ColumnFrequency>; N],
    columns: &'static [&'static str; N],
    rule: ResonanceRule,
) -> Option<(usize, ColumnFrequency)> {
    let mut trial = *freqs;
    for d in 1..=NEAREST_DISTANCE {
        // Later columns first: the clash is reported at its later member.
        for j in (0..N).rev() {
            let Some(g) = given[j] else { continue };
            for &f in neighbours(g, d).iter() {
                trial[j] = f;
                if validate(&trial, columns, rule).is_ok() {
                    return Some((j, f));
                }
            }
            trial[j] = freqs[j];
        }
    }
    None
}

/// How far [`nearest_valid`] searches.
const NEAREST_DISTANCE: i64 = 30;

/// The values at distance `d <= NEAREST_DISTANCE` (sum of absolute changes of the free
/// integers) from `f`, with positive entries, smallest first.
pub(super) fn neighbours(f: ColumnFrequency, d: i64) -> heapless::Vec<ColumnFrequency, 128> {
    let pos = |v: i64| (1..=MAX_KAPPA as i64).contains(&v).then_some(v as u32);
    let mut out = heapless::Vec::new();
    match f {
        ColumnFrequency::None => {}
        ColumnFrequency::Degree2(k) | ColumnFrequency::Degree4Thrice(k) => {
            for v in [k as i64 - d, k as i64 + d] {
                if let Some(v) = pos(v) {
                    let _ = out.push(f.with_values(v, 0));
                }
            }
        }
        ColumnFrequency::Degree3(a, b) | ColumnFrequency::Degree4Twice(a, b) => {
            // At most 2 (2 d + 1) values: 122 for d = 30.
            for d1 in -d..=d {
                let r = d - d1.abs();
                for d2 in [-r, r].into_iter().take(if r == 0 { 1 } else { 2 }) {
                    if let (Some(x), Some(y)) = (pos(a as i64 + d1), pos(b as i64 + d2)) {
                        let _ = out.push(f.with_values(x, y));
                    }
                }
            }
            // By the largest frequency (kappa3 or kappa'), then the free integers: kappa2
            // breaks the ties (a degree-4 pair's largest frequency and kappa1 do not fix it),
            // so the keys are distinct and an unstable sort is exact.
            out.sort_unstable_by_key(|f| (f.largest(), f.free()));
        }
    }
    out
}
