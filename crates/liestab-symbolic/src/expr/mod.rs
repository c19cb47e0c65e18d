//! Expressions: a hash-consed DAG of formulas in a canonical sum-of-products form.
//!
//! * [`graph`]: the term store ([`Graph`], [`Node`], [`Id`]), interning and reading nodes;
//! * `rewrite`: the builders (`Graph::sum`, `Graph::product`, `Graph::func`, ...) and the
//!   rewrites that keep every node canonical;
//! * `diff`: exact derivatives ([`Graph::diff`]), memoised in the graph;
//! * [`eval`]: numeric evaluation in `f64`;
//! * [`print`](mod@print): formulas as text in the DSL's syntax.
//!
//! The store knows neither its builders nor its derivative: `rewrite` and `diff` add
//! `impl Graph` blocks over it, and `diff` builds with `rewrite`'s builders, never the other
//! way round.

pub mod eval;
pub mod graph;
pub mod print;

mod diff;
mod rewrite;

pub use graph::{Func, Graph, Id, Node, Real};
