//! The rules that say which resonances among the frequencies are rejected.

use super::list::Freq;

/// Which resonances `sum c_i kappa_i = 0` (integers `c_i`, relatively prime) are rejected.
///
/// The order of a relation is `|c_1| + ... + |c_k|`: a relation of order 2 is a coincidence
/// of two frequencies (`kappa_a = kappa_b`), one of order 3 is `2 kappa_a = kappa_b` or
/// `kappa_a + kappa_b = kappa_c`. Over one period, a relation among input frequencies leaves a
/// non-zero mean in an iterated integral of the inputs, of size `eps^p` with
/// `p = sum |c_i| / d_i`, where `d_i` is the degree of the bracket column that frequency `i`
/// belongs to: the inputs of a degree-`d` column scale as `eps^(1/d - 1)`. The designed
/// displacement `eps F(x) a` is of order `eps`, so a relation spoils it when `p <= 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ResonanceRule {
    /// The default: reject exactly the relations with `p <= 1`: every coincidence of two
    /// frequencies (order 2, across all columns); every order-3 relation among the frequencies
    /// of degree-3 and degree-4 columns, and those with one frequency of a degree-2 column and
    /// two of degree-4 columns; every order-4 relation among frequencies of degree-4 columns.
    /// Relations that the definitions impose (such as `kappa3 = kappa1 + kappa2`) are the
    /// designed ones and never count. The rest only add `o(eps)` terms and are accepted.
    #[default]
    SpoilsDisplacement,
    /// Reject every resonance of order 3 or less among all frequencies, and those that
    /// [`ResonanceRule::SpoilsDisplacement`] rejects (stricter).
    Order3,
    /// Reject every resonance of order 4 or less among all frequencies (strictest).
    Order4,
}

/// Twelve times the exponent `1 / d` of one unit of a coefficient on a frequency of a
/// degree-`d` column (`12 p` is an integer for degrees 2 to 4).
pub(super) const fn twelve_over_degree(degree: u8) -> i64 {
    match degree {
        2 => 6,
        3 => 4,
        _ => 3,
    }
}

/// The least cost of one unit of a coefficient (on a frequency of a degree-4 column).
pub(super) const MIN_WEIGHT: i64 = twelve_over_degree(4);

impl ResonanceRule {
    /// The largest cost `12 p` of a relation of this order that the rule can reject
    /// (`i64::MAX` where the order alone decides).
    pub(super) fn budget(self, order: i64) -> i64 {
        match self {
            ResonanceRule::SpoilsDisplacement => 12,
            ResonanceRule::Order3 if order > 3 => 12,
            ResonanceRule::Order3 | ResonanceRule::Order4 => i64::MAX,
        }
    }

    /// The largest order of a relation the rule can reject among `all`: relations with
    /// `p <= 1` have order at most `max d_i`.
    pub(super) fn max_order(self, all: &[Freq]) -> i64 {
        let spoiling = all.iter().map(|f| f.degree as i64).max().unwrap_or(2).max(3);
        match self {
            ResonanceRule::SpoilsDisplacement | ResonanceRule::Order3 => spoiling,
            ResonanceRule::Order4 => 4,
        }
    }

    /// True if a relation with these coefficients over these frequencies is rejected.
    pub(super) fn rejects(self, terms: &[(i64, &Freq)]) -> bool {
        let order: i64 = terms.iter().map(|(c, _)| c.abs()).sum();
        let twelve_p: i64 = terms.iter().map(|(c, f)| c.abs() * twelve_over_degree(f.degree)).sum();
        let spoils = twelve_p <= 12;
        match self {
            ResonanceRule::SpoilsDisplacement => spoils,
            ResonanceRule::Order3 => spoils || order <= 3,
            ResonanceRule::Order4 => true,
        }
    }
}
