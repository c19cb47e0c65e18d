//! What a run did: converged, settled in a neighbourhood, or diverged.

/// What a run did, judged from its recorded errors `e(t) = |x(t) - x*|`.
///
/// With `e0` the first and `e_end` the last error, `m3` and `m4` the largest errors over the
/// third and the last quarter of the run:
/// - diverged if `e_end > e0 > 0`, or if the error grows over the last half: `m4 > 2 m3`, or
///   the largest errors of the second, third and last quarter rise steadily
///   (`m2 < m3 < m4` and `m4 > 1.25 m2`). A start inside the neighbourhood that a drift
///   allows therefore counts as diverged, so judge practical stability from starts farther
///   out;
/// - converged if `e_end <= 1e-9 e0`, or if `m4 < m3 / 2` (still falling) and
///   `e_end < 1e-2 e0`;
/// - settled in the practical neighbourhood of radius `max(m3, m4)` otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// The error fell by orders of magnitude and is still falling.
    Converged {
        /// `|x(0) - x*|`.
        initial_error: f64,
        /// `|x(t_end) - x*|`.
        final_error: f64,
    },
    /// The error stays in a neighbourhood of the target over the last half.
    Settled {
        /// `|x(0) - x*|`.
        initial_error: f64,
        /// The largest `|x - x*|` over the last half of the run.
        radius: f64,
    },
    /// The error ends above its start, or grows over the last half.
    Diverged {
        /// `|x(0) - x*|`.
        initial_error: f64,
        /// `|x(t_end) - x*|`.
        final_error: f64,
    },
}

impl Verdict {
    /// True for [`Verdict::Converged`].
    pub fn converged(&self) -> bool {
        matches!(self, Verdict::Converged { .. })
    }

    /// True for [`Verdict::Diverged`].
    pub fn diverged(&self) -> bool {
        matches!(self, Verdict::Diverged { .. })
    }

    /// A few words for a table: `converged`, `settled, r = 1.18`, `diverged`.
    pub fn short(&self) -> String {
        match self {
            Verdict::Converged { .. } => "converged".to_string(),
            Verdict::Settled { radius, .. } => format!("settled, r = {radius:.3}"),
            Verdict::Diverged { .. } => "diverged".to_string(),
        }
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Verdict::Converged { initial_error, final_error } => write!(
                f,
                "converged: |x - x*| fell from {initial_error:.3e} to {final_error:.3e} and is \
                 still falling"
            ),
            Verdict::Settled { initial_error, radius } => write!(
                f,
                "settled: |x - x*| stays within {radius:.3e} over the last half (it started at \
                 {initial_error:.3e})"
            ),
            Verdict::Diverged { initial_error, final_error } => write!(
                f,
                "diverged: |x - x*| went from {initial_error:.3e} to {final_error:.3e} and ends \
                 above its start or grows over the last half"
            ),
        }
    }
}
