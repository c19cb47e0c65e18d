//! The trait that `#[liestab::system]` implements, and the description of a frame.

use nalgebra::{SMatrix, SVector};

use crate::Real;

/// The largest number of states `N` the controller accepts: its frequency checks and errors
/// use fixed-size storage, so that it runs without an allocator.
pub const MAX_STATES: usize = 32;

/// What a column of `F(x)` is, by field index: the paper's sets S1, S2 and S3.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FrameColumn {
    /// The field `f_i` (S1).
    Field(usize),
    /// The bracket `[f_a, f_b]` (S2).
    Bracket(usize, usize),
    /// The bracket `[[f_a, f_b], f_c]` (S3).
    Bracket2(usize, usize, usize),
}

/// A control-affine system `xdot = sum_i f_i(x) u_i` with `N` states and `M` inputs, and a
/// frame `F(x)` of `N` fields and Lie brackets.
///
/// Implemented by `#[liestab::system]`; the brackets are derived symbolically at compile time.
pub trait ControlAffine<const N: usize, const M: usize> {
    /// State variable names, in order.
    const STATE_NAMES: [&'static str; N];
    /// Parameter names (the struct's `f64` fields).
    const PARAM_NAMES: &'static [&'static str];
    /// Field (input) names, in order.
    const FIELD_NAMES: [&'static str; M];
    /// What each column of `F(x)` is.
    const FRAME: [FrameColumn; N];
    /// Each column as written, e.g. `[drive, steer]`.
    const COLUMN_NAMES: [&'static str; N];
    /// `FIELD_FORMULAS[i][k]`: entry `k` of field `i` as a formula.
    const FIELD_FORMULAS: [[&'static str; N]; M];
    /// `FRAME_FORMULAS[j][k]`: entry `k` of column `j` of `F(x)` as a formula.
    const FRAME_FORMULAS: [[&'static str; N]; N];
    /// `FRAME_PATTERN[i][j]`: false where entry `(i, j)` of `F(x)` is identically zero. The
    /// controller solves with `F(x)` block by block along this structure.
    const FRAME_PATTERN: [[bool; N]; N] = [[true; N]; N];
    /// For a written frame that is singular at the origin: the `frame = [...]` line that
    /// `frame = auto` would choose there (quoted by [`crate::BuildError::SingularAtTarget`]).
    const ORIGIN_SUGGESTION: Option<&'static str> = None;

    /// The input fields as the columns of an `N x M` matrix.
    fn fields<T: Real>(&self, x: &SVector<T, N>) -> SMatrix<T, N, M>;

    /// The frame `F(x)`, columns in declared order.
    fn frame<T: Real>(&self, x: &SVector<T, N>) -> SMatrix<T, N, N>;

    /// Both at once, sharing every common subexpression.
    fn fields_and_frame<T: Real>(&self, x: &SVector<T, N>) -> (SMatrix<T, N, M>, SMatrix<T, N, N>) {
        (self.fields(x), self.frame(x))
    }

    /// A readable listing of the state, the fields, the frame as the `frame = [...]` line of
    /// `#[liestab::system]` (to paste in place of `frame = auto`) and the derived columns.
    #[cfg(feature = "std")]
    fn describe(&self) -> String {
        use std::fmt::Write;
        let mut s = String::new();
        let _ = writeln!(s, "state: [{}]", Self::STATE_NAMES.join(", "));
        if !Self::PARAM_NAMES.is_empty() {
            let _ = writeln!(s, "parameters: {}", Self::PARAM_NAMES.join(", "));
        }
        for (name, f) in Self::FIELD_NAMES.iter().zip(Self::FIELD_FORMULAS.iter()) {
            let _ = writeln!(s, "field {name} = [{}]", f.join(", "));
        }
        let _ = writeln!(s, "frame = [{}]", Self::COLUMN_NAMES.join(", "));
        for (j, (name, f)) in Self::COLUMN_NAMES.iter().zip(Self::FRAME_FORMULAS.iter()).enumerate()
        {
            let _ = writeln!(s, "F column {j}: {name} = [{}]", f.join(", "));
        }
        s
    }
}
