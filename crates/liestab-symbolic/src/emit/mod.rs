//! Emission of the straight-line Rust that `#[liestab::system]` expands to.
//!
//! * [`cse`]: which nodes are computed, in which order, which are bound to a `let`;
//! * `emitter`: the Rust of one schedule's nodes, and the token helpers the others share;
//! * [`trait_impl`]: the `ControlAffine` implementation (constants, `fields`, `fields_times`, `frame`,
//!   `fields_and_frame`);
//! * `solve`: the numeric part of the specialised solve of `F(x) a = b`;
//! * `fused`: `solve_frame` and the fused closed loop `fused_rhs`;
//! * [`potential`]: the `Potential` implementation (the value and its gradient).
//!
//! `trait_impl` uses `fused`, which uses `solve`; all three use `emitter`.

pub mod cse;
pub mod potential;
pub mod trait_impl;

mod emitter;
mod fused;
mod solve;

pub use potential::emit_potential;
pub use trait_impl::{emit_impl, EmitStats};
