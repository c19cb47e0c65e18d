//! Linear algebra of the control law: the solve of `F(x) a = b` block by block.

mod block_lu;
mod fixed_lu;

pub(crate) use block_lu::BlockPlan;
pub use fixed_lu::solve_block;
#[cfg(test)]
mod fixed_lu_tests;
