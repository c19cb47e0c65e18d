//! The trait that `#[liestab::system]` implements, and the description of a frame.

use nalgebra::{SMatrix, SVector};

pub use liestab_core::{FrameColumn, MAX_STATES};

use crate::real::Real;

/// The control law as [`ControlAffine::fused_rhs`] applies it, column by column: the
/// controller implements it (gains, checks, oscillator amplitudes and frequencies are defined
/// there once); the emitted code only routes each column's terms to the inputs its fields name.
pub trait ColumnLaw<T: Real, const N: usize> {
    /// Why the law refuses a solve.
    type Error;
    /// The coefficients `a` from the unscaled solution `F(x)^{-1} b` and the largest and
    /// smallest LU pivot magnitude (as [`ControlAffine::solve_frame`] gives them), or the
    /// refusal of a singular frame.
    fn coefficients(
        &self,
        solved: &SVector<T, N>,
        pivot_max: T,
        pivot_min: T,
    ) -> Result<SVector<T, N>, Self::Error>;
    /// The input term of column `j` of degree 1 (the field `f_i`) for its coefficient `a`.
    fn degree1(&self, j: usize, a: T) -> T;
    /// The terms of `(u_a, u_b)` of column `j` of degree 2, `[f_a, f_b]`.
    fn degree2(&self, j: usize, a: T) -> (T, T);
    /// The terms of `(u_a, u_b, u_c)` of column `j` of degree 3, `[[f_a, f_b], f_c]`.
    fn degree3(&self, j: usize, a: T) -> (T, T, T);
    /// The terms of `(u_a, u_b)` of column `j` of degree 4, a word in the two fields `f_a`
    /// and `f_b` named in this order (`[[[f_a, f_b], ..], ..]`).
    fn degree4(&self, j: usize, a: T) -> (T, T);
    /// What input `i` starts from before the columns' terms are added: a control error
    /// `n_i(t)` that enters through the field `f_i` like the input (zero by default).
    #[inline(always)]
    fn input_offset(&self, i: usize) -> T {
        let _ = i;
        T::zero()
    }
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
    /// True when the macro emitted the specialised solve ([`ControlAffine::solve_frame`]) and
    /// the fused right-hand side ([`ControlAffine::fused_rhs`]): every diagonal block of
    /// `F(x)` in block-triangular order has at most 8 rows. A block of up to 3 rows whose
    /// inverse (adjugate over determinant) stays small and finite is inverted symbolically,
    /// any other is factorised by the runtime's unrolled LU on the emitted entries. Otherwise
    /// the controller's general LU solves.
    /// `true` promises that both methods return `Some` (the controller then compiles only
    /// the emitted path, and would read a `None` as a singular frame).
    const FUSED: bool = false;
    /// The determinant of each diagonal block of `F(x)`, in solving order, as simplified at
    /// compile time; `"(LU at run time)"` for a block that the unrolled LU factorises (empty
    /// when `FUSED` is false).
    const BLOCK_DETERMINANTS: &'static [&'static str] = &[];
    /// The state names of the potential the controller descends (`None`: the distance to the
    /// target, the paper's law); see [`crate::ControllerBuilder::potential`]. Set by
    /// [`crate::WithPotential`] alone: keep the default elsewhere.
    #[doc(hidden)]
    const POTENTIAL_STATE_NAMES: Option<[&'static str; N]> = None;

    /// The input fields as the columns of an `N x M` matrix.
    fn fields<T: Real>(&self, x: &SVector<T, N>) -> SMatrix<T, N, M>;

    /// `f(x) u`, the fields applied to the inputs: without the matrix where the macro emits
    /// it (only the products with the fields' nonzero entries, in input order, so equal to
    /// `fields(x) * u` for finite `u`, to the bit but for the sign of a zero).
    #[inline]
    fn fields_times<T: Real>(&self, x: &SVector<T, N>, u: &SVector<T, M>) -> SVector<T, N> {
        self.fields(x) * u
    }

    /// The frame `F(x)`, columns in declared order.
    fn frame<T: Real>(&self, x: &SVector<T, N>) -> SMatrix<T, N, N>;

    /// Both at once, sharing every common subexpression.
    fn fields_and_frame<T: Real>(&self, x: &SVector<T, N>) -> (SMatrix<T, N, M>, SMatrix<T, N, N>) {
        (self.fields(x), self.frame(x))
    }

    /// `F(x)^{-1} b` as straight-line code (blocks in triangular order, each inverted
    /// symbolically or factorised by the unrolled LU), with the largest and smallest pivot
    /// magnitude that the runtime's LU with partial pivoting finds on the blocks (their ratio
    /// is the condition estimate); `None` when `FUSED` is false. The result is not checked: a
    /// singular block gives non-finite entries or a zero smallest pivot (an LU block that the
    /// runtime's LU refuses gives NaN entries and the pivots 0 and infinity).
    #[inline]
    fn solve_frame<T: Real>(
        &self,
        x: &SVector<T, N>,
        b: &SVector<T, N>,
    ) -> Option<(SVector<T, N>, T, T)> {
        let _ = (x, b);
        None
    }

    /// The control part `f(x) u` of the closed-loop right-hand side in one pass: the fields,
    /// the frame, the solve of `F(x) a = b` as in [`ControlAffine::solve_frame`], the
    /// controller's coefficients ([`ColumnLaw::coefficients`]: gains and the singular-frame
    /// check), each column's oscillating terms ([`ColumnLaw::degree1`], [`ColumnLaw::degree2`],
    /// [`ColumnLaw::degree3`]) added to the inputs the column names, then `f(x) u`, sharing
    /// every subexpression and without intermediate matrices. `None` when `FUSED` is false;
    /// `Some(Err(e))` when the law refuses.
    #[inline]
    fn fused_rhs<T: Real, L: ColumnLaw<T, N>>(
        &self,
        x: &SVector<T, N>,
        b: &SVector<T, N>,
        law: &L,
    ) -> Option<Result<SVector<T, N>, L::Error>> {
        let _ = (x, b, law);
        None
    }

    /// The right-hand side `b` of `F(x) a = b` that the law solves at `(t, x)`: `x* - x` (the
    /// paper's law, the gradient flow of `|x - x*|^2 / 2`), or `-grad P(x, t)` for a system
    /// paired with a potential ([`crate::WithPotential`]). Overridden by `WithPotential` alone
    /// (whose potential the controller's checks know): keep the default elsewhere.
    #[doc(hidden)]
    #[inline(always)]
    fn descent<T: Real>(&self, t: T, x: &SVector<T, N>, target: &SVector<T, N>) -> SVector<T, N> {
        let _ = t;
        target - x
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
