//! A differential test of the code that `#[liestab::system]` emits.
//!
//! The crate's build script writes a few hundred machine-generated systems (and the systems of
//! the repository's DSL data files) twice: once as `#[liestab::system(...)]` invocations, whose
//! expansion is compiled like any user's, and once as plain Rust over num-dual's [`DualNum`],
//! the [`Oracle`]. [`check_system`] then evaluates the compiled `fields`, `frame` and
//! `fields_and_frame` at random states and compares every entry with what num-dual derives
//! from the oracle: the fields themselves, degree-2 brackets from forward-mode Jacobians and
//! degree-3 brackets from the Hessians that nested duals (`Dual<Dual<f64>>`) give. Systems
//! with a bracket of degree 4 are checked by [`check_system_degree4`] instead, whose oracle
//! has the third derivatives of hyper-hyper-dual numbers and brackets every column as a
//! [`Jet`]. Nothing here uses `liestab-symbolic`, so a mistake in the symbolic engine or in
//! its code emission shows up as a disagreement.
//!
//! The tests live in `tests/emitted_code.rs`; this library holds the oracle machinery
//! ([`derivatives`](mod@derivatives), [`jet`], the [`Report`] and the checks). Each system's
//! oracle is evaluated on one number type only, [`Dual2`] or [`HyperHyperDual64`]: one
//! instantiation per system keeps the crate's compile time (which is dominated by the
//! generated code) down.
//!
//! [`HyperHyperDual64`]: num_dual::HyperHyperDual64

#![warn(missing_docs)]

pub mod check;
pub mod derivatives;
pub mod jet;
pub mod report;

use liestab::FrameColumn;
use num_dual::DualNum;

pub use check::{check_system, check_system_degree4, PATH_TOLERANCE, WELL_CONDITIONED};
pub use derivatives::{derivatives, Derivatives, Dual2};
pub use jet::{jets, Jet};
pub use num_dual;
pub use report::{Report, JOINT_TOLERANCE, TOLERANCE};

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
    use super::Scalar;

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

/// A small deterministic generator (splitmix64) for the evaluation states.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// Starts from `seed`.
    pub fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        let u = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * u
    }
}
