//! The runtime's integration tests, one module per subject, in one binary (one link, one copy
//! of the hand-written unicycle in `common.rs`).

mod common;

mod amplitudes;
mod decay_rate;
mod degree4;
mod dense_output;
mod edges;
mod excursion;
mod frames;
mod robustness;
mod sweep_checks;
mod sweep_ranking;
