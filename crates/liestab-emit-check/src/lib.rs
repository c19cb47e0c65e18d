//! A differential test of the code that `#[liestab::system]` emits.
//!
//! The crate's build script writes a few hundred machine-generated systems (and the systems of
//! the repository's DSL data files) twice: once as `#[liestab::system(...)]` invocations, whose
//! expansion is compiled like any user's, and once as plain Rust over num-dual's
//! [`DualNum`](num_dual::DualNum), the [`Oracle`]. [`check_system`] then evaluates the compiled
//! `fields`, `frame` and `fields_and_frame` at random states and compares every entry with
//! what num-dual derives from the oracle: the fields themselves, degree-2 brackets from
//! forward-mode Jacobians and degree-3 brackets from the Hessians that nested duals
//! (`Dual<Dual<f64>>`) give. Systems with a bracket of degree 4 are checked by
//! [`check_system_degree4`] instead, whose oracle has the third derivatives of hyper-hyper-dual
//! numbers and brackets every column as a [`Jet`]. Nothing here uses `liestab-symbolic`, so a mistake in the symbolic engine or in
//! its code emission shows up as a disagreement.
//!
//! The tests live in `tests/emitted_code.rs`; this library holds the oracle machinery
//! ([`oracle`], [`derivatives`](mod@derivatives), [`jet`], the [`Report`], the checks and the
//! states' generator, [`rng`]). Each system's
//! oracle is evaluated on one number type only, [`Dual2`] or [`HyperHyperDual64`]: one
//! instantiation per system keeps the crate's compile time (which is dominated by the
//! generated code) down.
//!
//! [`HyperHyperDual64`]: num_dual::HyperHyperDual64

#![warn(missing_docs)]

pub mod check;
pub mod derivatives;
pub mod jet;
pub mod oracle;
pub mod report;
pub mod rng;

pub use check::{check_system, check_system_degree4, PATH_TOLERANCE, WELL_CONDITIONED};
pub use derivatives::{derivatives, Derivatives, Dual2};
pub use jet::{jets, Jet};
pub use num_dual;
pub use oracle::{ops, Oracle, Scalar};
pub use report::{Report, JOINT_TOLERANCE, TOLERANCE};
pub use rng::SplitMix64;
