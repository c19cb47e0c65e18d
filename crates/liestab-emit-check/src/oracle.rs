//! What the build script writes for each system: its fields as generic Rust over num-dual's
//! numbers.

use liestab::FrameColumn;
use num_dual::DualNum;

/// The number types an [`Oracle`] can be evaluated on: `f64` and num-dual's duals over it.
pub trait Scalar: DualNum<Primitive = f64> + Copy {}

impl<D: DualNum<Primitive = f64> + Copy> Scalar for D {}

/// The same fields as a macro-generated system, written as generic Rust by the build script.
pub trait Oracle<const N: usize, const M: usize> {
    /// The frame's columns, as the generator meant them.
    const COLUMNS: [FrameColumn; N];
    /// The `#[liestab::system(...)]` arguments, for failure messages.
    const SOURCE: &'static str;
    /// `fields[i][k]`: entry `k` of field `i` at `x`.
    fn oracle_fields<D: Scalar>(&self, x: &[D; N]) -> [[D; N]; M];
}

/// Functions of the DSL that num-dual spells differently.
pub mod ops {
    use crate::oracle::Scalar;

    /// `1 / cos(a)`.
    pub fn sec<D: Scalar>(a: D) -> D {
        a.cos().recip()
    }

    /// `1 / sin(a)`.
    pub fn csc<D: Scalar>(a: D) -> D {
        a.sin().recip()
    }

    /// `cos(a) / sin(a)`.
    pub fn cot<D: Scalar>(a: D) -> D {
        a.cos() / a.sin()
    }
}
