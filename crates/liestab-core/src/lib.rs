//! The ideas of liestab that the macro (at compile time) and the runtime (on a
//! microcontroller too) must agree on, in one place: what a column of the frame `F(x)` is
//! ([`FrameColumn`], a bracket word and its degree), the block-triangular structure of a
//! frame ([`BlockStructure`]) and the pivot rule of its LU ([`pivot_replaces`]).
//!
//! `no_std`, without dependencies or allocation.

#![no_std]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

mod blocks;
mod column;

pub use blocks::{pivot_replaces, BlockStructure, StructureError, MAX_STATES, MAX_UNROLLED_BLOCK};
pub use column::{FrameColumn, MAX_DEGREE};
