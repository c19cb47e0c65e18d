//! The control law of Grushkovskaya and Zuyev: `a(x) = -Gamma F(x)^{-1} (x - x*)` with
//! `Gamma = gamma I` (the paper's) or a gain per column, and the oscillating inputs of
//! equations (3) to (5), with the corrections listed in the notes.
//!
//! - `builder.rs`: the parameters ([`ControllerBuilder`]) and [`ControllerBuilder::build_in`];
//! - `build.rs`: the steps of the build (validation, frequencies, constants, conversion, the
//!   frame at the target);
//! - `controller.rs`: the controller, its accessors and the coefficients `a(x)`;
//! - `descent.rs`: the direction the law descends, `x* - x` or `-grad P`, and its limit;
//! - `checks.rs`: what the law refuses (time, state, singular frame, overflow), checked
//!   where it can fail;
//! - `feedback.rs`: sampled or continuous feedback ([`Feedback`]);
//! - `law.rs`: the oscillating inputs for given coefficients;
//! - `limits.rs`: the peak of each input and the scaling of `a(x)` to the input limits;
//! - `excursion.rs`: how far each input's integral and each state move within one period;
//! - `terms.rs`: each column's terms as data (input, size, wave), for the closed forms;
//! - `shaping.rs`: the state-dependent gain factor of the hardware experiments;
//! - `weights.rs`: how a bracket's oscillations are shared among its fields;
//! - `sample.rs`: the sampled feedback as a control task runs it;
//! - `rhs.rs`: the closed-loop right-hand side in one (fused) evaluation;
//! - `lean.rs`: the lean RK4 loop that returns only the final state;
//! - `phase.rs`: the oscillators' phase arithmetic (period reduction, split, harmonics);
//! - `solve.rs`: what the emitted solve's result means, as the general LU gives it;
//! - `convert.rs`: the working float type as `f64`, for messages and checks.

pub(crate) mod build;
pub(crate) mod builder;
pub(crate) mod checks;
pub(crate) mod controller;
pub(crate) mod convert;
mod descent;
mod excursion;
pub(crate) mod feedback;
pub(crate) mod law;
mod lean;
pub(crate) mod limits;
mod phase;
mod rhs;
pub(crate) mod sample;
mod shaping;
mod solve;
mod terms;
mod weights;

pub use build::DEFAULT_MAX_CONDITION;
pub use builder::ControllerBuilder;
pub use controller::{Controller, BRACKET_GAIN_LIMIT};
pub use feedback::Feedback;
pub use sample::Sample;
pub use shaping::GainShaping;
