//! A unicycle written by hand (the runtime has no macro), frame `[roll, turn, [roll, turn]]`,
//! shared by the runtime's integration tests.

use liestab_runtime::{ControlAffine, FrameColumn, Real};
use nalgebra::{SMatrix, SVector};

/// `xdot = roll (cos theta, sin theta, 0) + turn (0, 0, 1)`.
#[derive(Clone, Copy, Debug)]
pub struct Unicycle;

impl ControlAffine<3, 2> for Unicycle {
    const STATE_NAMES: [&'static str; 3] = ["x", "y", "theta"];
    const PARAM_NAMES: &'static [&'static str] = &[];
    const FIELD_NAMES: [&'static str; 2] = ["roll", "turn"];
    const FRAME: [FrameColumn; 3] =
        [FrameColumn::field(0), FrameColumn::field(1), FrameColumn::bracket(0, 1)];
    const COLUMN_NAMES: [&'static str; 3] = ["roll", "turn", "[roll, turn]"];
    const FIELD_FORMULAS: [[&'static str; 3]; 2] =
        [["cos(theta)", "sin(theta)", "0"], ["0", "0", "1"]];
    const FRAME_FORMULAS: [[&'static str; 3]; 3] =
        [["cos(theta)", "sin(theta)", "0"], ["0", "0", "1"], ["sin(theta)", "-cos(theta)", "0"]];

    fn fields<T: Real>(&self, x: &SVector<T, 3>) -> SMatrix<T, 3, 2> {
        let (s, c) = x[2].sin_cos();
        SMatrix::<T, 3, 2>::new(c, T::zero(), s, T::zero(), T::zero(), T::one())
    }

    fn frame<T: Real>(&self, x: &SVector<T, 3>) -> SMatrix<T, 3, 3> {
        let (s, c) = x[2].sin_cos();
        SMatrix::<T, 3, 3>::new(c, T::zero(), s, s, T::zero(), -c, T::zero(), T::one(), T::zero())
    }
}
