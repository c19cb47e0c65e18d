//! Runtime of liestab: the trait implemented by `#[liestab::system]`, the oscillating control
//! law of Grushkovskaya and Zuyev, feedback modes, integrators and trajectories.

#![warn(missing_docs)]

mod blocks;
mod control;
mod error;
pub mod frequency;
pub mod integrate;
mod simulate;
mod sweep;
mod system;
mod trajectory;

pub use control::{
    Controller, ControllerBuilder, Feedback, Sample, BRACKET_GAIN_LIMIT, DEFAULT_MAX_CONDITION,
};
pub use error::{format_state, BuildError, ControlError, SimError};
pub use frequency::{ColumnFrequency, FrequencyError, ResonanceRule, MAX_KAPPA};
pub use simulate::{
    Domain, Drift, Everywhere, Integrator, NoDrift, RunError, Simulation, DEFAULT_ATOL,
    DEFAULT_RTOL, MAX_RECORDS, MAX_STEPS, RECORDS_PER_OSCILLATION, RK4_STEPS_PER_OSCILLATION,
};
pub use sweep::{
    CellSummary, FrequencyChoice, RunOutcome, Sweep, SweepCsvError, SweepError, SweepRow,
    SweepTable,
};
pub use system::{ControlAffine, FrameColumn};
pub use trajectory::{Diagnostic, ErrorEstimate, Trajectory, Verdict};

/// The float types that generated code runs on (`f32`, `f64`, and any other nalgebra
/// `RealField` that is `Copy`).
pub trait Real: nalgebra::RealField + Copy {}

impl<T: nalgebra::RealField + Copy> Real for T {}

/// Items the generated code refers to; not part of the public API.
#[doc(hidden)]
pub mod __private {
    pub use nalgebra::{ComplexField, RealField};

    /// Converts an `f64` constant or parameter into the working float type.
    #[inline(always)]
    pub fn c<T: crate::Real>(v: f64) -> T {
        nalgebra::convert(v)
    }
}
