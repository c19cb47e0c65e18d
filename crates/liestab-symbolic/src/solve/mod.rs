//! The solve of `F(x) a = b`, planned at compile time: [`plan()`] finds the frame's
//! block-triangular structure and inverts small diagonal blocks symbolically (`inverse`, over
//! the polynomials of `poly`) where the inverse stays small; the others are LU blocks.

pub mod plan;

mod inverse;
mod poly;

pub use plan::{block_structure, plan, Block, Inverse, SolvePlan, Unsupported, MAX_SYMBOLIC_BLOCK};
pub use poly::MAX_TERMS;
