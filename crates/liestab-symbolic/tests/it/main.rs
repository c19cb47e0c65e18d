//! The symbolic core's integration tests, one module per subject, in one binary.

mod degree4;
mod never_panics;
