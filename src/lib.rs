//! liestab: exponential stabilization of nonholonomic control-affine systems.
//!
//! Write the vector fields once with [`system`]; liestab derives the Lie brackets and the frame
//! `F(x)` symbolically at compile time.

// Lets the generated `::liestab::...` paths resolve inside this crate's own tests and docs.
extern crate self as liestab;

pub use liestab_macros::system;
pub use liestab_runtime::*;
pub use nalgebra;

pub mod models;
