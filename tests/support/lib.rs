//! What liestab's integration tests and benchmarks share: an oracle for the models' Lie
//! brackets by automatic differentiation ([`ad`]), the systems whose frames need degree-4
//! brackets ([`degree4`]), and the examples' scenarios and pictures, compiled once.

pub mod ad;
pub mod degree4;

/// The examples' scenarios (`examples/common/scenarios.rs`): settings the tests assert.
#[path = "../../examples/common/scenarios.rs"]
pub mod scenarios;

/// The examples' figures (`examples/common/pictures/mod.rs`), drawn by the picture tests.
#[path = "../../examples/common/pictures/mod.rs"]
pub mod pictures;
