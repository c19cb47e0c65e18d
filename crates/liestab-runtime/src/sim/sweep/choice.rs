//! The frequencies of one sweep cell.

/// The frequencies of one sweep cell: `None` for a kind means "chosen automatically".
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FrequencyChoice {
    /// `kappa` per first-order bracket column, in frame order.
    pub pairs: Option<Vec<u32>>,
    /// `(kappa1, kappa2)` per second-order bracket column, in frame order.
    pub triples: Option<Vec<(u32, u32)>>,
}

impl FrequencyChoice {
    /// All frequencies chosen automatically.
    pub fn automatic() -> Self {
        Self::default()
    }

    /// A label for tables: `auto`, or e.g. `7; 1-4` (pairs; triples).
    pub fn label(&self) -> String {
        if self.pairs.is_none() && self.triples.is_none() {
            return "auto".to_string();
        }
        let pairs = self.pairs.as_ref().map_or("auto".to_string(), |p| {
            p.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")
        });
        let triples = self.triples.as_ref().map_or("auto".to_string(), |t| {
            t.iter().map(|(a, b)| format!("{a}-{b}")).collect::<Vec<_>>().join(" ")
        });
        format!("{pairs}; {triples}")
    }
}
