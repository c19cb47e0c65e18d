//! liestab: exponential stabilization of nonholonomic control-affine systems
//! `xdot = g(t, x) + sum_i f_i(x) u_i`.
//!
//! Write the vector fields once with [`system`]; liestab derives the Lie brackets and the frame
//! `F(x)` symbolically at compile time. A [`Controller`] then runs the oscillating feedback of
//! Grushkovskaya and Zuyev, `a(x) = -gamma F(x)^{-1} (x - x*)` turned into periodic inputs, and
//! [`Controller::simulate`] integrates the closed loop under a drift and judges it.
//!
//! # Quick start
//!
//! Declare the system, build a controller, simulate, read the verdict:
//!
//! ```
//! use liestab::prelude::*;
//!
//! /// A unicycle with wheel radius `r`: it rolls along its heading and turns on the spot.
//! #[liestab::system(
//!     state = [x, y, theta],
//!     fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, 1] },
//!     frame = auto, // liestab chooses [roll, turn, [roll, turn]] at compile time
//! )]
//! struct Unicycle {
//!     r: f64,
//! }
//!
//! fn main() -> Result<(), Box<dyn std::error::Error>> {
//!     let controller = Controller::builder(Unicycle { r: 0.5 }).gamma(1.0).eps(0.1).build()?;
//!     let run = controller.simulate(SVector::from([1.0, -1.0, 2.0]), 10.0).run()?;
//!     println!("{}", run.verdict()); // converged: |x - x*| fell from 2.449e0 to ...
//!     assert!(run.verdict().converged());
//!     Ok(())
//! }
//! ```
//!
//! The defaults are the safe ones: sampled feedback ([`Feedback::Sampled`], the theorem's
//! mode), adaptive Dormand-Prince at `rtol = 1e-10` ([`Integrator`]), the smallest valid
//! frequencies, and a [`Verdict`] on every run. Build programs that simulate with `--release`.
//!
//! # Where to go next
//!
//! The guide (an mdBook in `docs/guide`, `mdbook build docs/guide`) has a chapter per task,
//! each starting with a tested program:
//!
//! | task | guide | the API |
//! |---|---|---|
//! | declare a system, choose its frame, degree 4 | [Declaring systems](https://github.com/liestab/liestab/blob/main/docs/guide/src/declaring-systems.md) | [`system`], [`ControlAffine`], [`models`] |
//! | sampled or continuous feedback, frequencies, gains | [Controllers and the law](https://github.com/liestab/liestab/blob/main/docs/guide/src/controllers.md) | [`ControllerBuilder`], [`Feedback`], [`Sample`], [`GainShaping`] |
//! | integrators, error estimates, verdicts | [Accuracy and verdicts](https://github.com/liestab/liestab/blob/main/docs/guide/src/accuracy.md) | [`SimSettings`], [`Integrator`], [`Trajectory`], [`Diagnostic`] |
//! | limit a robot's inputs | [Input limits](https://github.com/liestab/liestab/blob/main/docs/guide/src/input-limits.md) | [`ControllerBuilder::input_limits`], [`ControllerBuilder::amplitude_weights`] |
//! | obstacles, moving targets, trailers | [Potentials](https://github.com/liestab/liestab/blob/main/docs/guide/src/potentials.md) | [`potential`], [`ControllerBuilder::potential`] |
//! | run a sweep, choose `eps` and `gamma` | [Sweeps and design](https://github.com/liestab/liestab/blob/main/docs/guide/src/sweeps.md) | [`Sweep`], [`SweepTable`] |
//! | build for `f32`, `no_std` | [Microcontrollers](https://github.com/liestab/liestab/blob/main/docs/guide/src/microcontrollers.md) | [`ControllerBuilder::build_in`], [`Controller::sample`] |
//! | how fast | [Performance](https://github.com/liestab/liestab/blob/main/docs/guide/src/performance.md) | [`Controller::rk4_final_state`] |
//! | what is proved, the paper's typos | [The paper](https://github.com/liestab/liestab/blob/main/docs/guide/src/paper.md) | |
//!
//! # Without `std`
//!
//! With `default-features = false` the crate is `no_std` and allocation-free: the macro,
//! [`ControlAffine`], the frequency rules, [`Controller`] and [`Sample`], in `f32` or `f64`
//! (in `f32` the elementary functions are liestab's own `f32` kernels, in `f64` the libm
//! crate's). Simulation, trajectories and sweeps need the default `std` feature.
//! `examples/embedded` runs a closed loop on a Cortex-M4 in QEMU.

#![cfg_attr(not(feature = "std"), no_std)]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

// Lets the generated `::liestab::...` paths resolve inside this crate (models, doctests).
extern crate self as liestab;

// The public API, by name and grouped as a user meets it; `tests/it/api.rs` keeps it from
// changing unnoticed (`tests/api/*.txt`).

// Declaring a system and a cost.
pub use liestab_macros::{export_c, potential, system};
pub use liestab_runtime::{ColumnLaw, ControlAffine, FrameColumn, Potential, WithPotential};

// The controller and the law.
pub use liestab_runtime::{
    BuildError, ControlError, Controller, ControllerBuilder, Feedback, GainShaping, Sample,
    BRACKET_GAIN_LIMIT, DEFAULT_MAX_CONDITION, MAX_STATES,
};

// The frequencies of the oscillating inputs.
pub use liestab_runtime::frequency;
pub use liestab_runtime::{ColumnFrequency, FrequencyError, ResonanceRule, MAX_KAPPA};

// The float types and the fixed-step integrators, usable without `std`.
pub use liestab_runtime::integrate;
pub use liestab_runtime::{Real, MAX_STEPS};

// Simulation: settings, runs, trajectories and what they did.
#[cfg(feature = "std")]
pub use liestab_runtime::{
    Diagnostic, Domain, Drift, ErrorEstimate, Everywhere, Integrator, NoDrift, RunError,
    SettingsError, SimError, SimSettings, Simulation, Trajectory, Verdict, DEFAULT_ATOL,
    DEFAULT_RTOL, MAX_RECORDS, RECORDS_PER_OSCILLATION, RK4_STEPS_PER_OSCILLATION,
};

// Sweeps: grids of runs from one template, their tables and CSV files.
#[cfg(feature = "std")]
pub use liestab_runtime::{
    CellSummary, FrequencyChoice, RunOutcome, Shard, Sweep, SweepCsvError, SweepError, SweepRow,
    SweepTable,
};

// The linear-algebra crate of the state and frame types (`SVector`, `SMatrix`).
pub use nalgebra;

// The paths the generated code refers to; not part of the public API.
#[doc(hidden)]
pub use liestab_runtime::__private;

pub mod models;

/// The names a program needs to declare a system, build a controller and simulate it:
/// `use liestab::prelude::*;` brings the attribute [`system`], [`ControlAffine`] (for
/// `describe()`, `fields`, `frame`), [`Controller`], [`Feedback`], `SVector` and, with `std`,
/// [`SimSettings`], [`Integrator`], [`Sweep`] and [`Trajectory`].
pub mod prelude {
    pub use crate::{
        potential, system, ColumnFrequency, ControlAffine, Controller, ControllerBuilder, Feedback,
        Potential, Real, ResonanceRule,
    };
    #[cfg(feature = "std")]
    pub use crate::{FrequencyChoice, Integrator, SimSettings, Sweep, Trajectory};
    pub use nalgebra::{SMatrix, SVector};
}

// README.md and the guide's chapters, compiled and run as doctests.
#[cfg(doctest)]
mod guide;
