//! Symbolic core of liestab: the DSL's parser, a hash-consed expression DAG with exact
//! derivatives, the Lie bracket, common-subexpression elimination and emission of the
//! straight-line Rust that `#[liestab::system]` expands to.
//!
//! The proc-macro crate is a thin wrapper around [`expand()`]; everything here is an ordinary
//! library, so it is unit-tested and benchmarked directly.

#![warn(missing_docs)]

pub mod auto_frame;
pub mod bracket;
pub mod cse;
mod diff;
pub mod emit;
mod emit_solve;
pub mod errors;
pub mod eval;
pub mod expand;
pub mod expr;
pub mod hall;
pub mod independence;
pub mod lower;
pub mod parse;
pub mod print;
pub mod sample;
mod simplify;
pub mod solve;
pub mod system;

pub use bracket::lie_bracket;
pub use expand::{expand, expand_str, expand_system, Expansion};
pub use expr::{Func, Graph, Id, Node};
pub use system::{FrameColumn, System};

#[cfg(test)]
mod tests;
