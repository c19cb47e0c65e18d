//! How far a run may be off: its difference to a finer run of the same closed loop.

use super::integrator::Integrator;

/// How far a run may be off: the difference to a finer run of the same closed loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorEstimate {
    /// The finer integrator.
    pub reference: Integrator,
    /// The largest `|x(t) - x_ref(t)|` over the recorded times (infinite if the finer run
    /// stopped early).
    pub max_deviation: f64,
    /// `|x(t_end) - x_ref(t_end)|` (infinite if the finer run stopped early).
    pub final_deviation: f64,
    /// `|x_ref(t_end) - x*|` (NaN if the finer run stopped early).
    pub reference_final_error: f64,
}

impl ErrorEstimate {
    /// True when the deviation could change a conclusion: the final states differ by more
    /// than a tenth of the reference's final error (plus `1e-6 scale`), or the paths by more
    /// than 1% of `scale`, the largest `|x - x*|` of the run (its initial error when it
    /// decays).
    pub fn is_large(&self, scale: f64) -> bool {
        !(self.final_deviation <= 0.1 * self.reference_final_error + 1e-6 * scale
            && self.max_deviation <= 1e-2 * scale)
    }
}
