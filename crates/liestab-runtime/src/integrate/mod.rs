//! Explicit integrators on `SVector`: classical RK4 on a fixed time grid (`no_std`, any float
//! type: the simulation, [`crate::Controller::rk4_final_state`] and firmware share it) and
//! Dormand-Prince 5(4) with error control and dense output (`std`).
//!
//! Written here rather than taken from a crate: the closed loop needs steps that land exactly on
//! every sampling time `t_j` (where the control jumps), a right-hand side that can fail with a
//! typed error (a singular frame), and no allocation per step. The integrator crates on
//! crates.io that we looked at (`ode_solvers`, `diffsol`, `russell_ode`) either store the whole
//! solution in growing `Vec`s, take an infallible right-hand side, or work on heap vectors.

mod grid;
mod rk4;

pub use grid::{TimeGrid, MAX_STEPS};
#[cfg(feature = "std")]
pub(crate) use rk4::rk4_step_with;
pub use rk4::{rk4, rk4_over, rk4_step};

#[cfg(feature = "std")]
mod dormand_prince;
#[cfg(feature = "std")]
pub use dormand_prince::{DenseStep, DormandPrince, Step, Tolerances};
#[cfg(feature = "std")]
pub(crate) use dormand_prince::{Stages, StepWith};
