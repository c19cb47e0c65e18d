//! The rules that say which resonances among the frequencies are rejected.

use super::list::Freq;

/// Which resonances `sum c_i kappa_i = 0` (integers `c_i`, relatively prime) are rejected.
///
/// The order of a relation is `|c_1| + ... + |c_k|`: a relation of order 2 is a coincidence
/// of two frequencies (`kappa_a = kappa_b`), one of order 3 is `2 kappa_a = kappa_b` or
/// `kappa_a + kappa_b = kappa_c`. Over one period, a relation of order `r` among input
/// frequencies leaves a non-zero mean in an iterated integral of `r` inputs, of size `eps^p`
/// with `p = r - (1/2 per frequency of a degree-2 column) - (2/3 per frequency of a degree-3
/// column)`: the inputs of a degree-2 column scale as `eps^{-1/2}`, those of a degree-3 column
/// as `eps^{-2/3}`. The designed displacement `eps F(x) a` is of order `eps`, so a relation
/// spoils it when `p <= 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum ResonanceRule {
    /// The default: reject exactly the relations with `p <= 1`, which are every coincidence
    /// of two frequencies (order 2, across all columns) and every order-3 relation among the
    /// frequencies of degree-3 columns (within one column, like `2 kappa1 = kappa4`, or across
    /// columns). Order-3 relations that involve a frequency of a degree-2 column only add
    /// `o(eps)` terms and are accepted.
    #[default]
    CoincidencesAndDegree3Order3,
    /// Reject every resonance of order 3 or less among all frequencies (stricter).
    Order3,
    /// Reject every resonance of order 4 or less among all frequencies (strictest).
    Order4,
}

impl ResonanceRule {
    pub(super) fn max_order(self) -> i64 {
        match self {
            ResonanceRule::CoincidencesAndDegree3Order3 | ResonanceRule::Order3 => 3,
            ResonanceRule::Order4 => 4,
        }
    }

    /// True if a relation with these coefficients over these frequencies is rejected.
    pub(super) fn rejects(self, terms: &[(i64, &Freq)]) -> bool {
        match self {
            ResonanceRule::Order3 | ResonanceRule::Order4 => true,
            ResonanceRule::CoincidencesAndDegree3Order3 => {
                // 6 p = 6 order - 3 (per degree-2 frequency) - 4 (per degree-3 one) <= 6.
                let six_p: i64 = terms
                    .iter()
                    .map(|(c, f)| c.abs() * if f.name() == "kappa" { 3 } else { 2 })
                    .sum();
                six_p <= 6
            }
        }
    }
}
