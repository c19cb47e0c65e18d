//! The rules that say which resonances among the frequencies are rejected.

use super::list::Freq;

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
    pub(super) fn max_order(self) -> i64 {
        match self {
            ResonanceRule::Expansion | ResonanceRule::Order3 => 3,
            ResonanceRule::Order4 => 4,
        }
    }

    /// True if a relation with these coefficients over these frequencies is rejected.
    pub(super) fn rejects(self, terms: &[(i64, &Freq)]) -> bool {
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
