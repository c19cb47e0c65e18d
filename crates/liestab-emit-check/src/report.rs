//! What the checks compared and what disagreed.

use std::fmt;

/// How far a value may be from the oracle's: `TOLERANCE * (1 + |oracle|)`.
pub const TOLERANCE: f64 = 1e-9;

/// How far `fields_and_frame` may be from `fields` and `frame` (they share subexpressions, so
/// only the rounding may differ).
pub const JOINT_TOLERANCE: f64 = 1e-12;

/// Failure messages kept in a [`Report`]; later failures are only counted.
pub(crate) const MAX_MESSAGES: usize = 30;

/// What [`check_system`](crate::check_system) compared and what disagreed.
#[derive(Debug, Default)]
pub struct Report {
    /// Systems checked.
    pub systems: usize,
    /// States at which systems were evaluated.
    pub states: usize,
    /// Entries compared with the oracle (fields, frame, and both outputs of
    /// `fields_and_frame`).
    pub comparisons: usize,
    /// Entries of `fields_and_frame` compared with `fields` and `frame`.
    pub joint_comparisons: usize,
    /// Of those, the entries that were not bit-for-bit equal (still within
    /// [`JOINT_TOLERANCE`]).
    pub joint_inexact: usize,
    /// Entries that `FRAME_PATTERN` declares structurally zero, checked to be exactly zero.
    pub pattern_zeros: usize,
    /// Systems whose solve the macro specialised (`FUSED`).
    pub solve_systems: usize,
    /// Residual entries of `F a = b` checked for `solve_frame`, with `F` from num-dual.
    pub solve_comparisons: usize,
    /// States at which the controller's fused and general paths were compared.
    pub path_comparisons: usize,
    /// Of those, the states whose condition estimate is at most [`WELL_CONDITIONED`](crate::WELL_CONDITIONED), where
    /// the paths must agree to [`PATH_TOLERANCE`](crate::PATH_TOLERANCE).
    pub path_well_conditioned: usize,
    /// Largest relative difference between the paths at well-conditioned states.
    pub worst_path_difference: f64,
    /// Largest relative difference between the paths' condition estimates.
    pub worst_condition_difference: f64,
    /// Largest `|emitted - oracle| / (1 + |oracle|)` seen.
    pub worst_error: f64,
    /// All disagreements.
    pub failures: usize,
    /// The first disagreements, described.
    pub messages: Vec<String>,
}

impl Report {
    pub(crate) fn fail(&mut self, message: impl FnOnce() -> String) {
        self.failures += 1;
        if self.messages.len() < MAX_MESSAGES {
            self.messages.push(message());
        }
    }

    /// Compares `got` with `want` within `TOLERANCE * (1 + |want|)`; non-finite values fail.
    pub(crate) fn compare(&mut self, got: f64, want: f64, what: impl FnOnce() -> String) {
        self.comparisons += 1;
        let err = (got - want).abs() / (1.0 + want.abs());
        if got.is_finite() && want.is_finite() && err <= TOLERANCE {
            self.worst_error = self.worst_error.max(err);
        } else {
            self.fail(|| format!("{}: emitted {got:e}, num-dual {want:e}", what()));
        }
    }

    pub(crate) fn compare_joint(
        &mut self,
        joint: f64,
        separate: f64,
        what: impl FnOnce() -> String,
    ) {
        self.joint_comparisons += 1;
        if joint.to_bits() == separate.to_bits() {
            return;
        }
        self.joint_inexact += 1;
        let close = (joint - separate).abs() <= JOINT_TOLERANCE * (1.0 + separate.abs());
        if !close {
            self.fail(|| {
                format!("{}: fields_and_frame gives {joint:e}, separately {separate:e}", what())
            });
        }
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{} systems, {} states, {} comparisons with num-dual (worst relative error {:e}), \
             {} joint-vs-separate comparisons ({} not bit-identical), {} structural zeros, \
             {} specialised solves ({} residuals, fused vs general path at {} states, {} well \
             conditioned: worst difference {:e}, condition estimates {:e}); {} failures",
            self.systems,
            self.states,
            self.comparisons,
            self.worst_error,
            self.joint_comparisons,
            self.joint_inexact,
            self.pattern_zeros,
            self.solve_systems,
            self.solve_comparisons,
            self.path_comparisons,
            self.path_well_conditioned,
            self.worst_path_difference,
            self.worst_condition_difference,
            self.failures
        )?;
        for m in &self.messages {
            writeln!(f, "  {m}")?;
        }
        if self.failures > self.messages.len() {
            writeln!(f, "  ... and {} more", self.failures - self.messages.len())?;
        }
        Ok(())
    }
}
