//! liestab: exponential stabilization of nonholonomic control-affine systems
//! `xdot = g(t, x) + sum_i f_i(x) u_i`.
//!
//! Write the vector fields once with [`system`]; liestab derives the Lie brackets and the frame
//! `F(x)` symbolically at compile time. A [`Controller`] then runs the oscillating feedback of
//! Grushkovskaya and Zuyev, `a(x) = -gamma F(x)^{-1} (x - x*)` turned into periodic inputs, and
//! [`Controller::simulate`] integrates the closed loop under a drift.
//!
//! ```
//! use liestab::nalgebra::SVector;
//! use liestab::{Controller, Feedback};
//!
//! #[liestab::system(
//!     state = [x, y, theta],
//!     fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, 1] },
//!     frame = [roll, turn, [roll, turn]],
//! )]
//! struct Unicycle { r: f64 }
//!
//! let controller = Controller::builder(Unicycle { r: 0.5 }).gamma(1.0).eps(0.1).build()?;
//! let trajectory = controller
//!     .simulate(SVector::from([1.0, -1.0, 2.0]), 10.0)
//!     .drift(|t: f64, _x: &SVector<f64, 3>| SVector::from([0.01 * t.sin(), 0.0, 0.0]))
//!     .feedback(Feedback::Sampled)
//!     .run()?;
//! assert!(trajectory.final_error() < 0.05);
//! assert!(trajectory.decay_rate().unwrap() > 0.3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

// Lets the generated `::liestab::...` paths resolve inside this crate (models, doctests).
extern crate self as liestab;

pub use liestab_macros::system;
pub use liestab_runtime::*;
pub use nalgebra;

pub mod models;
