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
//! // Fitted at the period boundaries: the averaged map's -ln(1 - gamma eps) / eps = 1.05.
//! assert!(trajectory.decay_rate().unwrap() > 1.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Which `eps` and `gamma` work, and from how far? A [`Sweep`] runs a grid of parameters
//! crossed with initial states in parallel, each run built from a template (a
//! [`ControllerBuilder`] and [`SimSettings`]), one row per run (a failing run is a row with its
//! error), with per-cell summaries, CSV export and shards for batch schedulers. Every run
//! gets its own copy of the system, so it must be `Clone` (and `Sync`, to run on threads):
//!
//! ```
//! # use liestab::nalgebra::SVector;
//! #[liestab::system(
//!     state = [x, y, theta],
//!     fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, 1] },
//!     frame = [roll, turn, [roll, turn]],
//! )]
//! #[derive(Clone)] // Sweep clones the system for every run
//! struct Unicycle { r: f64 }
//!
//! use liestab::{Controller, SimSettings, Sweep};
//!
//! // The template: every builder and simulation setting applies to every run.
//! let template = Controller::builder(Unicycle { r: 0.5 });
//! let table = Sweep::new(template, 8.0)
//!     .settings(SimSettings::new().norm_bound(10.0))
//!     .eps([0.05, 0.1, 0.2])
//!     .gamma([0.5, 1.0, 10.0])
//!     .sample_ball(SVector::zeros(), 1.0, 8, 42) // 8 starts in the unit ball, seed 42
//!     .run()?;
//! assert_eq!(table.rows.len(), 3 * 3 * 8);
//! for cell in table.cells() {
//!     println!(
//!         "eps {} gamma {}: {:.0}% converged, worst final error {:.1e}",
//!         cell.eps, cell.gamma, 100.0 * cell.fraction_converged, cell.worst_final_error
//!     );
//! }
//! let mut csv = Vec::new();
//! table.write_csv(&mut csv)?; // shards (`.shard(k, n)`) merge with SweepTable::merge
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

//! # Input limits
//!
//! [`ControllerBuilder::input_limits`] makes the controller never command `|u_i| > u_max_i`,
//! at any instant and any state; [`ControllerBuilder::amplitude_weights`] shares each
//! bracket's oscillations among its fields (weights equal to the limits: a slow input and a
//! fast one reach them together); [`ControllerBuilder::gain_shaping`] gives the hardware
//! papers' state-dependent gains. `examples/turtlebot.rs` compares them.
//!
//! ```
//! use liestab::models::Unicycle;
//! use liestab::nalgebra::SVector;
//! use liestab::Controller;
//!
//! let limits = [0.22, 2.84]; // a TurtleBot3 Burger: m/s, rad/s
//! let burger = Controller::builder(Unicycle { r: 1.0 })
//!     .gamma(0.5)
//!     .eps(1.0)
//!     .input_limits(limits)
//!     .amplitude_weights(limits)
//!     .build()?;
//! let parked = burger.simulate(SVector::from([-0.5, -0.5, 0.0]), 60.0).run()?;
//! assert!(parked.final_error() < 1e-3);
//! assert!(parked.peak_inputs[0] <= limits[0] && parked.peak_inputs[1] <= limits[1]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! # Potentials and obstacles
//!
//! [`potential`] declares a cost `P(x, t)`, differentiated at compile time;
//! [`ControllerBuilder::potential`] makes the controller descend it,
//! `a(x, t) = -Gamma F(x)^{-1} grad P(x, t)` (Grushkovskaya and Zuyev's gradient-flow law), so
//! that barrier terms keep the robot out of obstacles:
//!
//! ```
//! use liestab::models::Unicycle;
//! use liestab::nalgebra::SVector;
//! use liestab::Controller;
//!
//! /// The distance to the origin, with a barrier at the edge of the disc `|p - c| = r`.
//! #[liestab::potential(
//!     state = [x, y, theta],
//!     value = ((x * x + y * y) * (1 + w / ((x - cx) * (x - cx) + (y - cy) * (y - cy) - r * r))
//!         + theta * theta) / 2,
//! )]
//! #[derive(Clone, Copy)]
//! struct AroundDisc { w: f64, cx: f64, cy: f64, r: f64 }
//!
//! let disc = AroundDisc { w: 0.2, cx: -1.0, cy: 0.0, r: 0.3 };
//! let controller = Controller::builder(Unicycle { r: 1.0 })
//!     .eps(0.5)
//!     .input_limits([0.5, 2.0])
//!     .potential(disc)
//!     .build()?;
//! let run = controller.simulate(SVector::from([-2.0, 0.3, 0.0]), 200.0).run()?;
//! assert!(run.final_error() < 1e-6);
//! let closest = run.states.iter().map(|s| (s[0] + 1.0).hypot(s[1])).fold(f64::MAX, f64::min);
//! assert!(closest > 0.3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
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

pub use liestab_macros::export_c;
pub use liestab_macros::{potential, system};
pub use liestab_runtime::*;
pub use nalgebra;

pub mod models;

/// The names a program needs to declare a system, build a controller and simulate it:
/// `use liestab::prelude::*;` brings the attribute [`system`], [`ControlAffine`] (for
/// `describe()`, `fields`, `frame`), [`Controller`], [`Feedback`], `SVector` and, with `std`,
/// [`SimSettings`], [`Integrator`], [`Sweep`] and [`Trajectory`].
pub mod prelude {
    pub use liestab_macros::{potential, system};
    pub use liestab_runtime::prelude::*;
    pub use nalgebra::{SMatrix, SVector};
}
