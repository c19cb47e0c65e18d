//! The frequencies of one sweep cell.

use crate::frequency::column::ColumnFrequency;

/// The frequencies of one sweep cell: `None` for a degree means "chosen automatically".
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FrequencyChoice {
    /// `kappa` per degree-2 column, in frame order.
    pub degree2: Option<Vec<u32>>,
    /// `(kappa1, kappa2)` per degree-3 column, in frame order.
    pub degree3: Option<Vec<(u32, u32)>>,
    /// The frequencies of each degree-4 column, in frame order (see
    /// [`crate::ControllerBuilder::degree4_frequencies`]).
    pub degree4: Option<Vec<ColumnFrequency>>,
}

impl FrequencyChoice {
    /// All frequencies chosen automatically.
    pub fn automatic() -> Self {
        Self::default()
    }

    /// A label for tables: `auto`, or e.g. `7; 1-4` (degree 2; degree 3), and with degree-4
    /// frequencies e.g. `2; 5-6; 1 5-2` (a field thrice: `kappa`; both twice: `kappa1-kappa2`).
    pub fn label(&self) -> String {
        if self.degree2.is_none() && self.degree3.is_none() && self.degree4.is_none() {
            return "auto".to_string();
        }
        let degree2 = self.degree2.as_ref().map_or("auto".to_string(), |p| {
            p.iter().map(u32::to_string).collect::<Vec<_>>().join(" ")
        });
        let degree3 = self.degree3.as_ref().map_or("auto".to_string(), |t| {
            t.iter().map(|(a, b)| format!("{a}-{b}")).collect::<Vec<_>>().join(" ")
        });
        match &self.degree4 {
            None => format!("{degree2}; {degree3}"),
            Some(f) => {
                let degree4: Vec<String> = f
                    .iter()
                    .map(|f| match *f {
                        ColumnFrequency::Degree4Thrice(k) => k.to_string(),
                        ColumnFrequency::Degree4Twice(a, b) => format!("{a}-{b}"),
                        // `build` refuses other kinds for a degree-4 column.
                        other => format!("{other:?}"),
                    })
                    .collect();
                format!("{degree2}; {degree3}; {}", degree4.join(" "))
            }
        }
    }
}
