//! The frequency rules of the controller (Assumption 3 of the paper, strengthened as in the
//! notes), in one place: validation, the error that names the offending relation, and the
//! automatic choice of the smallest valid integers.

use std::fmt;

use crate::system::FrameColumn;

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
                    .map(|(c, f)| c.abs() * if f.name == "kappa" { 3 } else { 2 })
                    .sum();
                six_p <= 6
            }
        }
    }
}

/// The largest `kappa` accepted (for triples: `kappa1 + kappa2`). The inputs oscillate at up
/// to `2 pi kappa / eps`, so larger values need more than `10^4` integrator steps per period.
pub const MAX_KAPPA: u32 = 10_000;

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
    /// A frequency is zero or negative (for triples: `kappa4 = kappa2 - kappa1 <= 0`).
    #[error("{name} = {value} is not positive for column {column}{hint}")]
    NotPositive {
        /// The column, e.g. `[[drive, steer], drive]`.
        column: String,
        /// `kappa`, `kappa1`, `kappa2` or `kappa4`.
        name: &'static str,
        /// The offending value.
        value: i64,
        /// How to fix it.
        hint: String,
    },
    /// A frequency is larger than [`MAX_KAPPA`].
    #[error("{name} = {value} of column {column} exceeds the largest accepted value {max}{hint}")]
    TooLarge {
        /// The column.
        column: String,
        /// `kappa`, `kappa2` or `kappa3`.
        name: &'static str,
        /// The offending value.
        value: i64,
        /// [`MAX_KAPPA`].
        max: u32,
        /// How to fix it.
        hint: String,
    },
    /// Two frequencies coincide.
    #[error("frequencies must be pairwise distinct: {relation}{hint}")]
    NotDistinct {
        /// E.g. `kappa of [f1, f3] = kappa1 of [[f1, f3], f2] (= 2)`.
        relation: String,
        /// How to fix it.
        hint: String,
    },
    /// A resonance of low order that the definitions do not impose.
    #[error("resonance of order {order}: {relation}{hint}")]
    Resonance {
        /// Its order `|c_1| + ... + |c_k|`.
        order: i64,
        /// E.g. `2*kappa1 = kappa4 for column [[drive, steer], drive] (2*1 = 2)`.
        relation: String,
        /// How to fix it.
        hint: String,
    },
}

impl FrequencyError {
    /// The same error with `extra` appended to its hint.
    fn with_hint(mut self, extra: &str) -> Self {
        match &mut self {
            FrequencyError::NotPositive { hint, .. }
            | FrequencyError::TooLarge { hint, .. }
            | FrequencyError::NotDistinct { hint, .. }
            | FrequencyError::Resonance { hint, .. } => hint.push_str(extra),
            FrequencyError::WrongCount { .. } => {}
        }
        self
    }
}

/// One frequency of the controller as a linear form in the free integers of its column.
#[derive(Clone, Debug)]
struct Freq {
    column: usize,
    name: &'static str,
    value: i64,
    /// Coefficients of the column's free integers `(kappa or kappa1, kappa2)`.
    form: [i64; 2],
}

fn expand(freqs: &[ColumnFrequency]) -> Vec<Freq> {
    let mut out = Vec::new();
    for (column, f) in freqs.iter().enumerate() {
        match *f {
            ColumnFrequency::None => {}
            ColumnFrequency::Pair(k) => {
                out.push(Freq { column, name: "kappa", value: k as i64, form: [1, 0] })
            }
            ColumnFrequency::Triple(k1, k2) => {
                let (a, b) = (k1 as i64, k2 as i64);
                out.push(Freq { column, name: "kappa1", value: a, form: [1, 0] });
                out.push(Freq { column, name: "kappa2", value: b, form: [0, 1] });
                out.push(Freq { column, name: "kappa3", value: a + b, form: [1, 1] });
                out.push(Freq { column, name: "kappa4", value: b - a, form: [-1, 1] });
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
    expand(freqs).into_iter().map(|f| (f.column, f.name, f.value))
}

/// Checks the frequencies of a frame (one entry per column, `None` for field columns).
pub fn validate(
    freqs: &[ColumnFrequency],
    columns: &[&str],
    order: ResonanceRule,
) -> Result<(), FrequencyError> {
    check_ranges(freqs, columns)?;
    let all = expand(freqs);
    for f in &all {
        if f.value <= 0 {
            let hint = match f.name {
                "kappa4" => {
                    "; kappa4 = kappa2 - kappa1 must be positive, so choose kappa2 > kappa1"
                }
                _ => "",
            };
            return Err(FrequencyError::NotPositive {
                column: columns[f.column].to_string(),
                name: f.name,
                value: f.value,
                hint: hint.to_string(),
            });
        }
    }
    for (i, a) in all.iter().enumerate() {
        if let Some(b) = all[..i].iter().find(|b| b.value == a.value) {
            let relation = describe(&[(1, b), (-1, a)], columns);
            let hint = definitions(&relation);
            return Err(FrequencyError::NotDistinct { relation, hint });
        }
    }
    for k in 3..=order.max_order() {
        if let Some(relation) = find_resonance(&all, k, columns, order) {
            let hint = definitions(&relation);
            return Err(FrequencyError::Resonance { order: k, relation, hint });
        }
    }
    Ok(())
}

/// What `kappa3` and `kappa4` are, when a message names them.
fn definitions(relation: &str) -> String {
    if relation.contains("kappa3") || relation.contains("kappa4") {
        "; here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1".to_string()
    } else {
        String::new()
    }
}

/// Every frequency at most [`MAX_KAPPA`] (checked even for unchecked frequencies).
pub(crate) fn check_ranges(
    freqs: &[ColumnFrequency],
    columns: &[&str],
) -> Result<(), FrequencyError> {
    match expand(freqs).into_iter().find(|f| f.value > MAX_KAPPA as i64) {
        Some(f) => Err(FrequencyError::TooLarge {
            column: columns[f.column].to_string(),
            name: f.name,
            value: f.value,
            max: MAX_KAPPA,
            hint: String::new(),
        }),
        None => Ok(()),
    }
}

/// The first relation `sum c_i kappa_i = 0` with `sum |c_i| = order`, relatively prime
/// coefficients, that is not identically true by the definitions of `kappa3` and `kappa4`.
fn find_resonance(
    all: &[Freq],
    order: i64,
    columns: &[&str],
    rule: ResonanceRule,
) -> Option<String> {
    let mut chosen: Vec<(i64, usize)> = Vec::new();
    search(all, order, 0, &mut chosen, &(columns, rule))
}

fn search(
    all: &[Freq],
    remaining: i64,
    start: usize,
    chosen: &mut Vec<(i64, usize)>,
    ctx: &(&[&str], ResonanceRule),
) -> Option<String> {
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
                chosen.push((sign * mag, i));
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
    columns: &[&str],
    rule: ResonanceRule,
) -> Option<String> {
    let gcd = chosen.iter().fold(0, |g, &(c, _)| gcd(g, c.abs()));
    if gcd != 1 || chosen.iter().map(|&(c, i)| c * all[i].value).sum::<i64>() != 0 {
        return None;
    }
    // Imposed by the definitions: the relation vanishes for every choice of the free integers,
    // i.e. it is zero as a linear form in each column's free variables.
    let mut forms: Vec<(usize, [i64; 2])> = Vec::new();
    for &(c, i) in chosen {
        let f = &all[i];
        match forms.iter_mut().find(|(col, _)| *col == f.column) {
            Some((_, v)) => {
                v[0] += c * f.form[0];
                v[1] += c * f.form[1];
            }
            None => forms.push((f.column, [c * f.form[0], c * f.form[1]])),
        }
    }
    if forms.iter().all(|(_, v)| *v == [0, 0]) {
        return None;
    }
    let terms: Vec<(i64, &Freq)> = chosen.iter().map(|&(c, i)| (c, &all[i])).collect();
    rule.rejects(&terms).then(|| describe(&terms, columns))
}

fn gcd(a: i64, b: i64) -> i64 {
    if b == 0 {
        a
    } else {
        gcd(b, a % b)
    }
}

/// `lhs = rhs` with positive coefficients on both sides, naming the column once if all terms
/// share it, with the numbers in parentheses.
fn describe(terms: &[(i64, &Freq)], columns: &[&str]) -> String {
    let one_column = terms.iter().all(|(_, f)| f.column == terms[0].1.column);
    let label = |f: &Freq| {
        if one_column {
            f.name.to_string()
        } else {
            format!("{} of {}", f.name, columns[f.column])
        }
    };
    let side = |positive: bool, numbers: bool| {
        let parts: Vec<String> = terms
            .iter()
            .filter(|(c, _)| (*c > 0) == positive)
            .map(|&(c, f)| {
                let c = c.abs();
                let x = if numbers { f.value.to_string() } else { label(f) };
                if c == 1 {
                    x
                } else {
                    format!("{c}*{x}")
                }
            })
            .collect();
        parts.join(" + ")
    };
    let relation = format!("{} = {}", side(true, false), side(false, false));
    let numbers = format!("{} = {}", side(true, true), side(false, true));
    if one_column {
        format!("{relation} for column {} ({numbers})", columns[terms[0].1.column])
    } else {
        format!("{relation} ({numbers})")
    }
}

/// The smallest valid integers for a frame, chosen column by column in frame order: for a
/// first-order bracket the least `kappa`, for a second-order bracket the pair with the least
/// `kappa3 = kappa1 + kappa2` (then the least `kappa1`) that keeps all frequencies so far valid.
pub fn choose(frame: &[FrameColumn], order: ResonanceRule) -> Vec<ColumnFrequency> {
    let names: Vec<String> = (0..frame.len()).map(|j| format!("column {j}")).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let none = vec![None; frame.len()];
    complete(frame, &none, &names, order)
        .unwrap_or_else(|_| vec![ColumnFrequency::None; frame.len()])
}

/// Candidate values for a bracket column, smallest first (see [`choose`]).
fn candidates(column: &FrameColumn) -> Box<dyn Iterator<Item = ColumnFrequency>> {
    match column {
        FrameColumn::Field(_) => Box::new(std::iter::empty()),
        FrameColumn::Bracket(..) => Box::new((1..=MAX_KAPPA).map(ColumnFrequency::Pair)),
        FrameColumn::Bracket2(..) => Box::new(
            (3..=MAX_KAPPA)
                .flat_map(|sum| (1..sum.div_ceil(2)).map(move |k1| (k1, sum - k1)))
                .map(|(k1, k2)| ColumnFrequency::Triple(k1, k2)),
        ),
    }
}

/// Completes the frequencies that the user gave (`Some`) with automatic ones chosen around
/// them: each missing column, in frame order, gets the smallest candidate that is valid with
/// everything given and chosen so far. Errors for invalid given values end with the nearest
/// valid choice and the names of the columns that were to be chosen automatically.
pub fn complete(
    frame: &[FrameColumn],
    given: &[Option<ColumnFrequency>],
    columns: &[&str],
    order: ResonanceRule,
) -> Result<Vec<ColumnFrequency>, FrequencyError> {
    let mut freqs: Vec<ColumnFrequency> =
        given.iter().map(|g| g.unwrap_or(ColumnFrequency::None)).collect();
    let automatic: Vec<usize> = (0..frame.len())
        .filter(|&j| given[j].is_none() && !matches!(frame[j], FrameColumn::Field(_)))
        .collect();
    if let Err(e) = validate(&freqs, columns, order) {
        let mut hint = nearest_valid(&freqs, given, columns, order)
            .map(|(j, f)| format!("; nearest valid choice: {f} for column {}", columns[j]))
            .unwrap_or_default();
        if !automatic.is_empty() {
            let names: Vec<&str> = automatic.iter().map(|&j| columns[j]).collect();
            hint.push_str(&format!(
                " (all other values were given; {} not given, chosen automatically around them)",
                names.join(", ")
            ));
        }
        return Err(e.with_hint(&hint));
    }
    for &j in &automatic {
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
pub(crate) fn complete_unchecked(
    frame: &[FrameColumn],
    given: &[Option<ColumnFrequency>],
    columns: &[&str],
    order: ResonanceRule,
) -> Vec<ColumnFrequency> {
    let fixed: Vec<i64> =
        expand(&given.iter().map(|g| g.unwrap_or(ColumnFrequency::None)).collect::<Vec<_>>())
            .iter()
            .map(|f| f.value.abs())
            .collect();
    let mut auto = vec![ColumnFrequency::None; frame.len()];
    for j in 0..frame.len() {
        if given[j].is_some() {
            continue;
        }
        let found = candidates(&frame[j]).find(|&f| {
            auto[j] = f;
            let clash = expand(&[f]).iter().any(|e| fixed.contains(&e.value));
            !clash && validate(&auto, columns, order).is_ok()
        });
        if found.is_none() {
            auto[j] = ColumnFrequency::None;
        }
    }
    auto.iter().zip(given).map(|(a, g)| g.unwrap_or(*a)).collect()
}

/// The smallest change of one given column that makes the given values valid: the column and
/// its new value, searching values within distance 30 (sum of absolute changes).
fn nearest_valid(
    freqs: &[ColumnFrequency],
    given: &[Option<ColumnFrequency>],
    columns: &[&str],
    order: ResonanceRule,
) -> Option<(usize, ColumnFrequency)> {
    let mut trial = freqs.to_vec();
    for d in 1..=30i64 {
        // Later columns first: the clash is reported at its later member.
        for j in (0..freqs.len()).rev() {
            let Some(g) = given[j] else { continue };
            for f in neighbours(g, d) {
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

/// The values at distance `d` (sum of absolute changes of the free integers) from `f`, with
/// positive entries, smallest first.
fn neighbours(f: ColumnFrequency, d: i64) -> Vec<ColumnFrequency> {
    let pos = |v: i64| (1..=MAX_KAPPA as i64).contains(&v).then_some(v as u32);
    let mut out = Vec::new();
    match f {
        ColumnFrequency::None => {}
        ColumnFrequency::Pair(k) => {
            for v in [k as i64 - d, k as i64 + d] {
                out.extend(pos(v).map(ColumnFrequency::Pair));
            }
        }
        ColumnFrequency::Triple(a, b) => {
            for d1 in -d..=d {
                let r = d - d1.abs();
                for d2 in if r == 0 { vec![0] } else { vec![-r, r] } {
                    if let (Some(x), Some(y)) = (pos(a as i64 + d1), pos(b as i64 + d2)) {
                        out.push(ColumnFrequency::Triple(x, y));
                    }
                }
            }
            out.sort_by_key(|f| match f {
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
        FrameColumn::Field(0),
        FrameColumn::Field(1),
        FrameColumn::Bracket(0, 1),
        FrameColumn::Bracket2(0, 1, 0),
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
        let names = ["a", "b", "[[a, b], a]", "[[a, b], b]"];
        let e = validate(&two, &names, ResonanceRule::Expansion).unwrap_err();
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
            FrameColumn::Field(0),
            FrameColumn::Field(1),
            FrameColumn::Field(2),
            FrameColumn::Field(3),
            FrameColumn::Bracket(0, 2),
            FrameColumn::Bracket(0, 3),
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
        let mut frame = vec![FrameColumn::Field(0), FrameColumn::Field(1)];
        frame.extend([FrameColumn::Bracket(0, 1); 3]);
        frame.extend([FrameColumn::Bracket2(0, 1, 0); 3]);
        let names: Vec<String> = (0..frame.len()).map(|j| format!("c{j}")).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        for order in [ResonanceRule::Expansion, ResonanceRule::Order3, ResonanceRule::Order4] {
            let f = choose(&frame, order);
            assert!(f[2..].iter().all(|c| *c != ColumnFrequency::None));
            validate(&f, &names, order).unwrap();
        }
    }

    #[test]
    fn the_largest_kappa_is_accepted_and_one_more_is_not() {
        let names = ["c"];
        validate(&[ColumnFrequency::Pair(MAX_KAPPA)], &names, ResonanceRule::Expansion).unwrap();
        let e = validate(&[ColumnFrequency::Pair(MAX_KAPPA + 1)], &names, ResonanceRule::Expansion)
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
