//! Runtime of liestab: the trait implemented by `#[liestab::system]`, the oscillating control
//! law of Grushkovskaya and Zuyev, feedback modes, integrators and trajectories.
//!
//! The control law (the system trait, the frequency rules, [`Controller`] and [`Sample`])
//! and the RK4 step ([`integrate`]) are `no_std` and allocation-free, in any float type
//! ([`Real`]: `f32` or `f64`). Simulation, trajectories and sweeps need the default `std`
//! feature.
//!
//! The modules follow the pipeline: `system.rs` (what the macro implements), `frequency/`
//! (the frequency rules), `linalg/` (the block LU of `F(x) a = b`), `control/` (builder,
//! controller, law, sample, the fused right-hand side and the lean loop), `integrate/` (RK4
//! on a time grid, Dormand-Prince), `sim/` (settings, runs, trajectories, verdicts, sweeps);
//! `math/` holds the elementary functions that the law and the generated code call (`f32`'s
//! own kernels in `f32`).

// Unit tests use std even without the feature.
#![cfg_attr(not(any(feature = "std", test)), no_std)]
// Unsafe only for the FPU's square root on Arm (`math/fpu.rs`, which allows it).
#![deny(unsafe_code)]
#![warn(missing_docs)]

mod control;
mod error;
pub mod frequency;
pub mod integrate;
mod linalg;
mod math;
mod potential;
mod real;
mod system;

/// The simulation side (`std` only).
#[cfg(feature = "std")]
mod sim;
#[cfg(feature = "std")]
pub use sim::{
    CellSummary, Diagnostic, Domain, Drift, ErrorEstimate, Everywhere, FrequencyChoice, Integrator,
    NoDrift, RunError, RunOutcome, Shard, SimError, SimSettings, Simulation, Sweep, SweepCsvError,
    SweepError, SweepRow, SweepTable, Trajectory, Verdict, DEFAULT_ATOL, DEFAULT_RTOL, MAX_RECORDS,
    RECORDS_PER_OSCILLATION, RK4_STEPS_PER_OSCILLATION,
};

pub use control::{
    Controller, ControllerBuilder, Feedback, GainShaping, Sample, BRACKET_GAIN_LIMIT,
    DEFAULT_MAX_CONDITION,
};
pub use error::{BuildError, ControlError, SettingsError};
pub use frequency::{ColumnFrequency, FrequencyError, ResonanceRule, MAX_KAPPA};
pub use integrate::MAX_STEPS;
pub use potential::{Potential, WithPotential};
pub use real::Real;
pub use system::{ColumnLaw, ControlAffine, FrameColumn, MAX_STATES};

/// The names a program that declares a system and runs a controller needs:
/// `use liestab::prelude::*;`.
pub mod prelude {
    #[cfg(feature = "std")]
    pub use crate::sim::{FrequencyChoice, Integrator, SimSettings, Sweep, Trajectory};
    pub use crate::{
        ColumnFrequency, ControlAffine, Controller, ControllerBuilder, Feedback, Potential, Real,
        ResonanceRule,
    };
}

/// Items the generated code refers to; not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use crate::linalg::solve_block;
    pub use crate::math::{cos, powi, sin, sin_cos, sqrt};
    pub use liestab_core::pivot_replaces;
    pub use nalgebra::{ComplexField, RealField};

    /// Converts an `f64` constant or parameter into the working float type.
    #[inline(always)]
    pub fn c<T: crate::real::Real>(v: f64) -> T {
        nalgebra::convert(v)
    }
}
