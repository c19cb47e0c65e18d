//! Runtime of liestab: the trait implemented by `#[liestab::system]`, the oscillating control
//! law of Grushkovskaya and Zuyev, feedback modes, integrators and trajectories.
//!
//! The control law (the system trait, the frequency rules, [`Controller`] and [`Sample`])
//! is `no_std` and allocation-free, in any float type ([`Real`]: `f32` or `f64`). Simulation,
//! trajectories and sweeps need the default `std` feature.

// Unit tests use std even without the feature.
#![cfg_attr(not(any(feature = "std", test)), no_std)]
#![warn(missing_docs)]

mod blocks;
mod control;
mod error;
pub mod frequency;
mod fused;
mod system;

/// The simulation side (`std` only).
#[cfg(feature = "std")]
mod sim;

pub use control::{
    Controller, ControllerBuilder, Feedback, Sample, BRACKET_GAIN_LIMIT, DEFAULT_MAX_CONDITION,
};
pub use error::{BuildError, ControlError};
pub use frequency::{ColumnFrequency, FrequencyError, ResonanceRule, MAX_KAPPA};
#[cfg(feature = "std")]
pub use sim::*;
pub use system::{ColumnLaw, ControlAffine, FrameColumn, MAX_STATES};

/// The float types that generated code and the controller run on (`f32`, `f64`, and any
/// other nalgebra `RealField` that is `Copy`).
pub trait Real: nalgebra::RealField + Copy {}

impl<T: nalgebra::RealField + Copy> Real for T {}

/// Items the generated code refers to; not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use liestab_core::pivot_replaces;
    pub use nalgebra::{ComplexField, RealField};

    /// Converts an `f64` constant or parameter into the working float type.
    #[inline(always)]
    pub fn c<T: crate::Real>(v: f64) -> T {
        nalgebra::convert(v)
    }
}
