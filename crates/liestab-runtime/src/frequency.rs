//! The frequency rules of the controller (Assumption 3 of the paper, strengthened as in the
//! notes), in one place: validation, the error that names the offending relation, and the
//! automatic choice of the smallest valid integers.

use core::fmt;

use crate::system::{FrameColumn, MAX_STATES};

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

/// Which resonances `sum c_i kappa_i = 0` (integers `c_i`, relatively prime) are rejected.
///
/// Over one period, a relation of order `|c_1| + ... + |c_k|` among input frequencies leaves a
/// non-zero mean in an iterated integral of that many inputs, of size `eps^p` with
/// `p = order - (1/2 per first-order-bracket frequency) - (2/3 per second-order one)`: inputs of
/// an S2 column scale as `eps^{-1/2}`, those of an S3 column as `eps^{-2/3}`. The designed
/// displacement `eps F(x) a` is of order `eps`, so a relation spoils it when `p <= 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ResonanceRule {
    /// Reject the relations with `p <= 1`: every coincidence of two frequencies, across all
    /// columns, and every order-3 relation among the frequencies of second-order brackets
    /// (within one column, like `2 kappa1 = kappa4`, or across columns). Order-3 relations that
    /// involve a first-order-bracket frequency only add `o(eps)` terms.
    #[default]
    Expansion,
    /// Reject every resonance of order 3 or less among all frequencies (stricter).
    Order3,
    /// Reject every resonance of order 4 or less among all frequencies (strictest).
    Order4,
}

impl ResonanceRule {
    fn max_order(self) -> i64 {
        match self {
            ResonanceRule::Expansion | ResonanceRule::Order3 => 3,
            ResonanceRule::Order4 => 4,
        }
    }

    /// True if a relation with these coefficients over these frequencies is rejected.
    fn rejects(self, terms: &[(i64, &Freq)]) -> bool {
        match self {
            ResonanceRule::Order3 | ResonanceRule::Order4 => true,
            ResonanceRule::Expansion => {
                // 6 p = 6 order - 3 (per S2 frequency) - 4 (per S3 frequency) <= 6.
                let six_p: i64 = terms
                    .iter()
                    .map(|(c, f)| c.abs() * if f.name() == "kappa" { 3 } else { 2 })
                    .sum();
                six_p <= 6
            }
        }
    }
}

/// The largest `kappa` accepted (for triples: `kappa1 + kappa2`). The inputs oscillate at up
/// to `2 pi kappa / eps`, so larger values need more than `10^4` integrator steps per period.
pub const MAX_KAPPA: u32 = 10_000;

/// At most four frequencies per column.
const MAX_FREQUENCIES: usize = 4 * MAX_STATES;

/// Why a choice of frequencies is invalid.
///
/// The frequencies of a second-order bracket column `(kappa1, kappa2)` are
/// `kappa1, kappa2, kappa3 = kappa1 + kappa2, kappa4 = kappa2 - kappa1` (times `2 pi / eps`);
/// a first-order bracket column has one, `kappa`. Messages end with a hint: the nearest valid
/// choice, and which values were not given (and are chosen automatically).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FrequencyError {
    /// The number of given frequencies does not match the bracket columns of the frame.
    #[error("{what}: the frame has {expected} such column(s) but {given} value(s) were given")]
    WrongCount {
        /// `first-order brackets` or `second-order brackets`.
        what: &'static str,
        /// Columns of that kind in the frame.
        expected: usize,
        /// Values given.
        given: usize,
    },
    /// More columns than the fixed-size checks hold.
    #[error("the frame has {columns} columns; at most {max} are supported")]
    TooManyColumns {
        /// Columns given.
        columns: usize,
        /// [`MAX_STATES`].
        max: usize,
    },
    /// A frequency is zero or negative (for triples: `kappa4 = kappa2 - kappa1 <= 0`).
    #[error("{name} = {value} is not positive for column {column}{hint}")]
    NotPositive {
        /// The column, e.g. `[[drive, steer], drive]`.
        column: &'static str,
        /// `kappa`, `kappa1`, `kappa2` or `kappa4`.
        name: &'static str,
        /// The offending value.
        value: i64,
        /// How to fix it.
        hint: Hint,
    },
    /// A frequency is larger than [`MAX_KAPPA`].
    #[error("{name} = {value} of column {column} exceeds the largest accepted value {max}{hint}")]
    TooLarge {
        /// The column.
        column: &'static str,
        /// `kappa`, `kappa2` or `kappa3`.
        name: &'static str,
        /// The offending value.
        value: i64,
        /// [`MAX_KAPPA`].
        max: u32,
        /// How to fix it.
        hint: Hint,
    },
    /// Two frequencies coincide.
    #[error("frequencies must be pairwise distinct: {relation}{hint}")]
    NotDistinct {
        /// E.g. `kappa of [f1, f3] = kappa1 of [[f1, f3], f2] (= 2)`.
        relation: Relation,
        /// How to fix it.
        hint: Hint,
    },
    /// A resonance of low order that the definitions do not impose.
    #[error("resonance of order {order}: {relation}{hint}")]
    Resonance {
        /// Its order `|c_1| + ... + |c_k|`.
        order: i64,
        /// E.g. `2*kappa1 = kappa4 for column [[drive, steer], drive] (2*1 = 2)`.
        relation: Relation,
        /// How to fix it.
        hint: Hint,
    },
}

/// The end of a [`FrequencyError`]'s message: what the names mean and how to fix the choice.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Hint {
    /// The offending value is `kappa4 = kappa2 - kappa1 <= 0`.
    kappa4_not_positive: bool,
    /// The message names `kappa3` or `kappa4`, so it defines them.
    defines_kappa34: bool,
    /// The smallest change of one given column that makes the choice valid.
    nearest_valid: Option<(u8, ColumnFrequency)>,
    /// Bit `j` set: column `j` was not given (chosen automatically around the given ones).
    automatic: u32,
    /// The frame's column names.
    columns: &'static [&'static str],
}

impl Hint {
    /// The smallest change of one given column that makes the choice valid: the column's name
    /// and its new value.
    pub fn nearest_valid(&self) -> Option<(&'static str, ColumnFrequency)> {
        self.nearest_valid.map(|(j, f)| (self.columns[j as usize], f))
    }

    /// The columns that were not given, chosen automatically around the given ones.
    pub fn automatic(&self) -> impl Iterator<Item = &'static str> + '_ {
        let mask = self.automatic;
        self.columns.iter().enumerate().filter(move |(j, _)| mask >> j & 1 == 1).map(|(_, n)| *n)
    }
}

impl fmt::Display for Hint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.kappa4_not_positive {
            write!(f, "; kappa4 = kappa2 - kappa1 must be positive, so choose kappa2 > kappa1")?;
        }
        if self.defines_kappa34 {
            write!(f, "; here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1")?;
        }
        if let Some((column, choice)) = self.nearest_valid() {
            write!(f, "; nearest valid choice: {choice} for column {column}")?;
        }
        if self.automatic != 0 {
            write!(f, " (all other values were given; ")?;
            for (k, name) in self.automatic().enumerate() {
                write!(f, "{}{name}", if k > 0 { ", " } else { "" })?;
            }
            write!(f, " not given, chosen automatically around them)")?;
        }
        Ok(())
    }
}

/// The names of the frequencies of a column.
const NAMES: [&str; 5] = ["kappa", "kappa1", "kappa2", "kappa3", "kappa4"];

/// A relation `sum c_i kappa_i = 0` among frequencies, shown as `lhs = rhs` with positive
/// coefficients on both sides, e.g. `2*kappa1 = kappa4 for column [[drive, steer], drive]
/// (2*1 = 2)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Relation {
    /// `(c_i, index into NAMES, column, value)`: at most four terms (the order is at most 4).
    terms: heapless::Vec<(i8, u8, u8, i32), 4, u8>,
    columns: &'static [&'static str],
}

impl Relation {
    fn new(terms: &[(i64, &Freq)], columns: &'static [&'static str]) -> Self {
        let mut out = heapless::Vec::new();
        for &(c, f) in terms {
            // At most four terms, |c| <= 4, |values| <= 2 MAX_KAPPA.
            let _ = out.push((c as i8, f.name, f.column, f.value as i32));
        }
        Relation { terms: out, columns }
    }

    fn names_kappa34(&self) -> bool {
        self.terms.iter().any(|t| t.1 >= 3)
    }
}

impl fmt::Display for Relation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let terms = &self.terms;
        let one_column = terms.iter().all(|t| t.2 == terms[0].2);
        let column = |j: u8| self.columns.get(j as usize).copied().unwrap_or("?");
        let side = |f: &mut fmt::Formatter<'_>, positive: bool, numbers: bool| {
            let mut first = true;
            for &(c, name, j, value) in terms.iter().filter(|t| (t.0 > 0) == positive) {
                f.write_str(if first { "" } else { " + " })?;
                first = false;
                if c.abs() != 1 {
                    write!(f, "{}*", c.abs())?;
                }
                let name = NAMES[name as usize];
                match (numbers, one_column) {
                    (true, _) => write!(f, "{value}")?,
                    (false, true) => f.write_str(name)?,
                    (false, false) => write!(f, "{name} of {}", column(j))?,
                }
            }
            Ok(())
        };
        side(f, true, false)?;
        f.write_str(" = ")?;
        side(f, false, false)?;
        if let (true, Some(t)) = (one_column, terms.first()) {
            write!(f, " for column {}", column(t.2))?;
        }
        f.write_str(" (")?;
        side(f, true, true)?;
        f.write_str(" = ")?;
        side(f, false, true)?;
        f.write_str(")")
    }
}

impl FrequencyError {
    /// The same error with the nearest valid choice and the automatic columns in its hint.
    fn with_context(
        mut self,
        nearest: Option<(usize, ColumnFrequency)>,
        automatic: u32,
        columns: &'static [&'static str],
    ) -> Self {
        match &mut self {
            FrequencyError::NotPositive { hint, .. }
            | FrequencyError::TooLarge { hint, .. }
            | FrequencyError::NotDistinct { hint, .. }
            | FrequencyError::Resonance { hint, .. } => {
                // Columns are fewer than MAX_STATES = 32.
                hint.nearest_valid = nearest.map(|(j, f)| (j as u8, f));
                hint.automatic = automatic;
                hint.columns = columns;
            }
            FrequencyError::WrongCount { .. } | FrequencyError::TooManyColumns { .. } => {}
        }
        self
    }
}

/// One frequency of the controller as a linear form in the free integers of its column.
#[derive(Clone, Debug)]
struct Freq {
    /// The column (fewer than [`MAX_STATES`] = 32).
    column: u8,
    /// Index into [`NAMES`].
    name: u8,
    value: i64,
    /// Coefficients of the column's free integers `(kappa or kappa1, kappa2)`.
    form: [i8; 2],
}

impl Freq {
    fn name(&self) -> &'static str {
        NAMES[self.name as usize]
    }
}

type Frequencies = heapless::Vec<Freq, MAX_FREQUENCIES>;

/// The frequencies of at most [`MAX_STATES`] columns (callers check the count).
fn expand(freqs: &[ColumnFrequency]) -> Frequencies {
    let mut out = Frequencies::new();
    let mut add = |column, name, value, form| {
        let _ = out.push(Freq { column, name, value, form });
    };
    for (column, f) in freqs.iter().take(MAX_STATES).enumerate() {
        let column = column as u8;
        match *f {
            ColumnFrequency::None => {}
            ColumnFrequency::Pair(k) => add(column, 0, k as i64, [1, 0]),
            ColumnFrequency::Triple(k1, k2) => {
                let (a, b) = (k1 as i64, k2 as i64);
                add(column, 1, a, [1, 0]);
                add(column, 2, b, [0, 1]);
                add(column, 3, a + b, [1, 1]);
                add(column, 4, b - a, [-1, 1]);
            }
        }
    }
    out
}

/// Every frequency of `freqs` as `(column index, name, value)`: `kappa`, or `kappa1`,
/// `kappa2`, `kappa3 = kappa1 + kappa2` and `kappa4 = kappa2 - kappa1` (negative for some
/// unchecked choices).
pub(crate) fn named_frequencies(
    freqs: &[ColumnFrequency],
) -> impl Iterator<Item = (usize, &'static str, i64)> {
    expand(freqs).into_iter().map(|f| (f.column as usize, f.name(), f.value))
}

/// Checks the frequencies of a frame (one entry per column, `None` for field columns;
/// `columns` names them).
pub fn validate(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
    order: ResonanceRule,
) -> Result<(), FrequencyError> {
    check_ranges(freqs, columns)?;
    let all = expand(freqs);
    if let Some(f) = all.iter().find(|f| f.value <= 0) {
        return Err(FrequencyError::NotPositive {
            column: columns[f.column as usize],
            name: f.name(),
            value: f.value,
            hint: Hint { kappa4_not_positive: f.name() == "kappa4", ..Hint::default() },
        });
    }
    for (i, a) in all.iter().enumerate() {
        if let Some(b) = all[..i].iter().find(|b| b.value == a.value) {
            let relation = Relation::new(&[(1, b), (-1, a)], columns);
            let hint = Hint { defines_kappa34: relation.names_kappa34(), ..Hint::default() };
            return Err(FrequencyError::NotDistinct { relation, hint });
        }
    }
    for k in 3..=order.max_order() {
        if let Some(relation) = find_resonance(&all, k, columns, order) {
            let hint = Hint { defines_kappa34: relation.names_kappa34(), ..Hint::default() };
            return Err(FrequencyError::Resonance { order: k, relation, hint });
        }
    }
    Ok(())
}

/// At most [`MAX_STATES`] columns, every frequency at most [`MAX_KAPPA`] (checked even for
/// unchecked frequencies).
pub(crate) fn check_ranges(
    freqs: &[ColumnFrequency],
    columns: &'static [&'static str],
) -> Result<(), FrequencyError> {
    if freqs.len() > MAX_STATES {
        return Err(FrequencyError::TooManyColumns { columns: freqs.len(), max: MAX_STATES });
    }
    match expand(freqs).into_iter().find(|f| f.value > MAX_KAPPA as i64) {
        Some(f) => Err(FrequencyError::TooLarge {
            column: columns[f.column as usize],
            name: f.name(),
            value: f.value,
            max: MAX_KAPPA,
            hint: Hint::default(),
        }),
        None => Ok(()),
    }
}

/// The coefficients of a relation being built: `(c_i, index into the frequencies)`.
type Terms = heapless::Vec<(i64, usize), 4>;

/// The first relation `sum c_i kappa_i = 0` with `sum |c_i| = order`, relatively prime
/// coefficients, that is not identically true by the definitions of `kappa3` and `kappa4`.
fn find_resonance(
    all: &[Freq],
    order: i64,
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Option<Relation> {
    search(all, order, 0, &mut Terms::new(), &(columns, rule))
}

fn search(
    all: &[Freq],
    remaining: i64,
    start: usize,
    chosen: &mut Terms,
    ctx: &(&'static [&'static str], ResonanceRule),
) -> Option<Relation> {
    if remaining == 0 {
        return check(all, chosen, ctx.0, ctx.1);
    }
    for i in start..all.len() {
        for mag in 1..=remaining {
            for sign in [1, -1] {
                // The first coefficient is positive: c and -c are the same relation.
                if chosen.is_empty() && sign < 0 {
                    continue;
                }
                // Every coefficient is at least 1 in size, so an order <= 4 has <= 4 terms.
                if chosen.push((sign * mag, i)).is_err() {
                    continue;
                }
                let found = search(all, remaining - mag, i + 1, chosen, ctx);
                chosen.pop();
                if found.is_some() {
                    return found;
                }
            }
        }
    }
    None
}

fn check(
    all: &[Freq],
    chosen: &[(i64, usize)],
    columns: &'static [&'static str],
    rule: ResonanceRule,
) -> Option<Relation> {
    let gcd = chosen.iter().fold(0, |g, &(c, _)| gcd(g, c.abs()));
    if gcd != 1 || chosen.iter().map(|&(c, i)| c * all[i].value).sum::<i64>() != 0 {
        return None;
    }
    // Imposed by the definitions: the relation vanishes for every choice of the free integers,
    // i.e. it is zero as a linear form in each column's free variables.
    let mut forms: heapless::Vec<(u8, [i64; 2]), 4> = heapless::Vec::new();
    for &(c, i) in chosen {
        let f = &all[i];
        match forms.iter_mut().find(|(col, _)| *col == f.column) {
            Some((_, v)) => {
                v[0] += c * f.form[0] as i64;
                v[1] += c * f.form[1] as i64;
            }
            // At most one entry per term.
            None => {
                let _ = forms.push((f.column, [c * f.form[0] as i64, c * f.form[1] as i64]));
            }
        }
    }
    if forms.iter().all(|(_, v)| *v == [0, 0]) {
        return None;
    }
    let mut terms: heapless::Vec<(i64, &Freq), 4> = heapless::Vec::new();
    for &(c, i) in chosen {
        let _ = terms.push((c, &all[i]));
    }
    rule.rejects(&terms).then(|| Relation::new(&terms, columns))
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// The smallest valid integers for a frame, chosen column by column in frame order: for a
/// first-order bracket the least `kappa`, for a second-order bracket the pair with the least
/// `kappa3 = kappa1 + kappa2` (then the least `kappa1`) that keeps all frequencies so far valid.
pub fn choose<const N: usize>(
    frame: &[FrameColumn; N],
    order: ResonanceRule,
) -> [ColumnFrequency; N] {
    complete(frame, &[None; N], &[""; N], order).unwrap_or([ColumnFrequency::None; N])
}

/// Candidate values for a bracket column, smallest first (see [`choose`]).
fn candidates(column: &FrameColumn) -> impl Iterator<Item = ColumnFrequency> {
    let pairs = (column.degree() == 2).then(|| (1..=MAX_KAPPA).map(ColumnFrequency::Pair));
    let triples = (column.degree() == 3).then(|| {
        (3..=MAX_KAPPA)
            .flat_map(|sum| (1..sum.div_ceil(2)).map(move |k1| (k1, sum - k1)))
            .map(|(k1, k2)| ColumnFrequency::Triple(k1, k2))
    });
    pairs.into_iter().flatten().chain(triples.into_iter().flatten())
}

/// Completes the frequencies that the user gave (`Some`) with automatic ones chosen around
/// them: each missing column, in frame order, gets the smallest candidate that is valid with
/// everything given and chosen so far. Errors for invalid given values end with the nearest
/// valid choice and the names of the columns that were to be chosen automatically.
pub fn complete<const N: usize>(
    frame: &[FrameColumn; N],
    given: &[Option<ColumnFrequency>; N],
    columns: &'static [&'static str; N],
    order: ResonanceRule,
) -> Result<[ColumnFrequency; N], FrequencyError> {
    let mut freqs = given.map(|g| g.unwrap_or(ColumnFrequency::None));
    let is_automatic = |j: usize| given[j].is_none() && !frame[j].is_field();
    if let Err(e) = validate(&freqs, columns, order) {
        let nearest = nearest_valid(&freqs, given, columns, order);
        // Columns beyond MAX_STATES = 32 (refused by validate() itself) have no bit.
        let mask =
            (0..N.min(MAX_STATES)).filter(|&j| is_automatic(j)).fold(0u32, |m, j| m | 1 << j);
        return Err(e.with_context(nearest, mask, columns));
    }
    for j in (0..N).filter(|&j| is_automatic(j)) {
        let found = candidates(&frame[j]).find(|&f| {
            freqs[j] = f;
            validate(&freqs, columns, order).is_ok()
        });
        if found.is_none() {
            freqs[j] = ColumnFrequency::None;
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
    order: ResonanceRule,
) -> [ColumnFrequency; N] {
    let fixed = expand(&given.map(|g| g.unwrap_or(ColumnFrequency::None)));
    let mut auto = [ColumnFrequency::None; N];
    for j in 0..N {
        if given[j].is_some() {
            continue;
        }
        let found = candidates(&frame[j]).find(|&f| {
            auto[j] = f;
            let clash = expand(&[f]).iter().any(|e| fixed.iter().any(|g| g.value.abs() == e.value));
            !clash && validate(&auto, columns, order).is_ok()
        });
        if found.is_none() {
            auto[j] = ColumnFrequency::None;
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
    order: ResonanceRule,
) -> Option<(usize, ColumnFrequency)> {
    let mut trial = *freqs;
    for d in 1..=NEAREST_DISTANCE {
        // Later columns first: the clash is reported at its later member.
        for j in (0..N).rev() {
            let Some(g) = given[j] else { continue };
            for &f in neighbours(g, d).iter() {
                trial[j] = f;
                if validate(&trial, columns, order).is_ok() {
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
fn neighbours(f: ColumnFrequency, d: i64) -> heapless::Vec<ColumnFrequency, 128> {
    let pos = |v: i64| (1..=MAX_KAPPA as i64).contains(&v).then_some(v as u32);
    let mut out = heapless::Vec::new();
    match f {
        ColumnFrequency::None => {}
        ColumnFrequency::Pair(k) => {
            for v in [k as i64 - d, k as i64 + d] {
                if let Some(v) = pos(v) {
                    let _ = out.push(ColumnFrequency::Pair(v));
                }
            }
        }
        ColumnFrequency::Triple(a, b) => {
            // At most 2 (2 d + 1) values: 122 for d = 30.
            for d1 in -d..=d {
                let r = d - d1.abs();
                for d2 in [-r, r].into_iter().take(if r == 0 { 1 } else { 2 }) {
                    if let (Some(x), Some(y)) = (pos(a as i64 + d1), pos(b as i64 + d2)) {
                        let _ = out.push(ColumnFrequency::Triple(x, y));
                    }
                }
            }
            // Keys are distinct (the sum and kappa1 fix kappa2), so an unstable sort is exact.
            out.sort_unstable_by_key(|f| match f {
                ColumnFrequency::Triple(x, y) => (x + y, *x),
                _ => (0, 0),
            });
        }
    }
    out
}

impl fmt::Display for ColumnFrequency {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ColumnFrequency::None => write!(f, "-"),
            ColumnFrequency::Pair(k) => write!(f, "kappa = {k}"),
            ColumnFrequency::Triple(a, b) => write!(f, "kappa1 = {a}, kappa2 = {b}"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
            ColumnFrequency::Pair(k),
            ColumnFrequency::Triple(k1, k2),
        ];
        validate(&f, &CAR_NAMES, ResonanceRule::Expansion)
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
    fn strict_rules_reject_what_the_expansion_allows() {
        let f = [
            ColumnFrequency::None,
            ColumnFrequency::None,
            ColumnFrequency::Pair(7),
            ColumnFrequency::Triple(1, 4),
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
        validate(&none[..MAX_STATES], &names[..MAX_STATES], ResonanceRule::Expansion).unwrap();
        let e = validate(&none, names, ResonanceRule::Expansion).unwrap_err();
        assert_eq!(e, FrequencyError::TooManyColumns { columns: 33, max: 32 });
        assert_eq!(e.to_string(), "the frame has 33 columns; at most 32 are supported");
        // complete() and choose() report it too (no overflow of the automatic columns' mask).
        let frame = [FrameColumn::bracket(0, 1); MAX_STATES + 1];
        let names: &'static [&str; MAX_STATES + 1] = &["c"; MAX_STATES + 1];
        let e = complete(&frame, &[None; MAX_STATES + 1], names, ResonanceRule::Expansion);
        assert_eq!(e, Err(FrequencyError::TooManyColumns { columns: 33, max: 32 }));
        assert_eq!(choose(&frame, ResonanceRule::Expansion), [ColumnFrequency::None; 33]);
    }

    #[test]
    fn relations_without_kappa3_or_kappa4_do_not_define_them() {
        let auv = [
            ColumnFrequency::None,
            ColumnFrequency::None,
            ColumnFrequency::Pair(2),
            ColumnFrequency::Pair(2),
        ];
        let names: &[&str] = &["f1", "f2", "[f1, f3]", "[f1, f4]"];
        let e = validate(&auv, names, ResonanceRule::Expansion).unwrap_err();
        assert_eq!(
            e.to_string(),
            "frequencies must be pairwise distinct: kappa of [f1, f3] = kappa of [f1, f4] (2 = 2)"
        );
        // A pair and kappa1 under the strict rule: naming no kappa3 or kappa4.
        let f = [ColumnFrequency::Pair(4), ColumnFrequency::Triple(2, 7)];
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
            ColumnFrequency::Triple(1, 4),
            ColumnFrequency::Triple(7, 9),
        ];
        let names: &[&str] = &["a", "b", "[[a, b], a]", "[[a, b], b]"];
        let e = validate(&two, names, ResonanceRule::Expansion).unwrap_err();
        assert_eq!(
            e.to_string(),
            "resonance of order 3: kappa1 of [[a, b], a] + kappa4 of [[a, b], b] = kappa4 of \
             [[a, b], a] (1 + 2 = 3); here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1"
        );
    }

    #[test]
    fn automatic_choice_is_valid_and_small() {
        let f = choose(&CAR, ResonanceRule::Expansion);
        validate(&f, &CAR_NAMES, ResonanceRule::Expansion).unwrap();
        assert_eq!(f[2], ColumnFrequency::Pair(1));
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
            choose(&auv, ResonanceRule::Expansion)[4..],
            [ColumnFrequency::Pair(1), ColumnFrequency::Pair(2)]
        );
        assert_eq!(
            choose(&auv, ResonanceRule::Order3)[4..],
            [ColumnFrequency::Pair(1), ColumnFrequency::Pair(3)]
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
        for order in [ResonanceRule::Expansion, ResonanceRule::Order3, ResonanceRule::Order4] {
            let f = choose(&frame, order);
            assert!(f[2..].iter().all(|c| *c != ColumnFrequency::None));
            validate(&f, names, order).unwrap();
        }
    }

    #[test]
    fn the_largest_kappa_is_accepted_and_one_more_is_not() {
        let names: &[&str] = &["c"];
        validate(&[ColumnFrequency::Pair(MAX_KAPPA)], names, ResonanceRule::Expansion).unwrap();
        let e = validate(&[ColumnFrequency::Pair(MAX_KAPPA + 1)], names, ResonanceRule::Expansion)
            .unwrap_err();
        assert!(matches!(e, FrequencyError::TooLarge { value: 10_001, max: 10_000, .. }), "{e}");
    }

    #[test]
    fn neighbours_go_both_ways_smallest_first() {
        use ColumnFrequency::{Pair, Triple};
        assert_eq!(neighbours(Pair(5), 1), [Pair(4), Pair(6)]);
        assert_eq!(neighbours(Pair(5), 2), [Pair(3), Pair(7)]);
        assert_eq!(neighbours(Pair(1), 1), [Pair(2)]);
        assert_eq!(
            neighbours(Triple(5, 7), 1),
            [Triple(4, 7), Triple(5, 6), Triple(5, 8), Triple(6, 7)]
        );
        assert_eq!(
            neighbours(Triple(1, 10), 2),
            [Triple(1, 8), Triple(2, 9), Triple(1, 12), Triple(2, 11), Triple(3, 10)]
        );
    }
}
