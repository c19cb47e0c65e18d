//! Symbolic core of liestab: the DSL's parser, a hash-consed expression DAG with exact
//! derivatives, the Lie bracket, common-subexpression elimination and emission of the
//! straight-line Rust that `#[liestab::system]` expands to.
//!
//! The proc-macro crate is a thin wrapper around [`expand()`]; everything here is an ordinary
//! library, so it is unit-tested and benchmarked directly. The folders follow the pipeline:
//!
//! 1. [`front`]: the attribute and the struct parsed, validated and lowered into the graph;
//! 2. [`expr`]: the expression graph (term store, rewrites, derivatives, evaluation, printing);
//! 3. [`lie`]: brackets, the Hall basis, the automatic frame and rank;
//! 4. [`system`]: the validated [`System`], built from the parsed attribute phase by phase;
//! 5. [`solve`]: the solve of `F(x) a = b` planned at compile time;
//! 6. [`emit`]: common subexpressions and the emitted Rust.
//!
//! [`expand`](mod@expand) runs them in order; [`rng`] is the generator of the sample states
//! that the checks of `lie`, `system` and `solve` evaluate at. No file imports one that imports
//! it back (the workspace's layout test, `tests/it/layout/`, checks).

#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod c_abi;
pub mod emit;
pub mod expand;
pub mod expr;
pub mod front;
pub mod lie;
pub mod rng;
pub mod solve;
pub mod system;

pub use expand::{
    expand, expand_potential, expand_potential_system, expand_str, expand_system, Expansion,
};
pub use expr::{Func, Graph, Id, Node};
pub use lie::bracket::lie_bracket;
pub use system::{FrameColumn, System};

// The paths that the property tests (`tests/derivative_props.rs`) use.
pub use expr::eval;
pub use front::lower;

#[cfg(test)]
mod tests;
