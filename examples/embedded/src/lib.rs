//! liestab's controllers as firmware runs them: `no_std`, no allocator, in `f32` (or `f64`).
//!
//! The closed loops here are shared by the Cortex-M4 firmware (`src/main.rs`, run in QEMU) and
//! the host test `tests/it/firmware.rs` of the liestab repository, which runs the same code in
//! `f32` and `f64` on the host and compares it with the firmware's printed result.
//!
//! The loop is the theorem's pi_eps feedback as a control task runs it: at each `t_j = j eps`
//! the task measures `x` and calls `Controller::sample` (frame and solve, once per period);
//! between samples it only evaluates `Sample::inputs` (the oscillators) at the actuator rate.
//! The plant is integrated on the device with RK4.

#![no_std]

use core::convert::Infallible;
use core::f64::consts::PI;

use liestab::integrate::{rk4_step, TimeGrid};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, ControlError, Controller, Real, Sample};

/// A front-wheel car with wheelbase `l`, declared here as a downstream crate declares its
/// system: the macro derives the brackets and chooses the frame (`frame = auto`) at compile
/// time. With `l = 1` it is the paper's car.
#[liestab::system(
    state = [x, y, theta, phi],
    fields = {
        drive: [cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi) / l, 0],
        steer: [0, 0, 0, 1],
    },
    frame = auto,
)]
#[derive(Clone, Copy, Debug)]
pub struct Car {
    /// Wheelbase.
    pub l: f64,
}

/// The paper's underwater vehicle.
type Vehicle = liestab::models::UnderwaterVehicle;

/// The car's start.
pub const CAR_START: [f64; 4] = [1.0, -0.8, 0.5, 0.3];
/// The underwater vehicle's start (Fig. 1 of the paper): `(5, 10, 10, 3 pi / 2, pi / 4, -pi)`.
pub const VEHICLE_START: [f64; 6] = [5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI];
/// `eps` of both loops.
pub const EPS: f64 = 0.1;
/// Periods to run: 10 s.
pub const PERIODS: u32 = 100;
/// RK4 steps per period and per unit of the largest `kappa`.
pub const STEPS_PER_KAPPA: u32 = 32;

/// The car's controller: `gamma = 1`, `eps = 0.1`, automatic frequencies.
pub fn car_controller<T: Real>() -> Result<Controller<Car, 4, 2, T>, liestab::BuildError> {
    car_controller_with_eps(EPS)
}

/// The car's controller with another period.
pub fn car_controller_with_eps<T: Real>(
    eps: f64,
) -> Result<Controller<Car, 4, 2, T>, liestab::BuildError> {
    Controller::builder(Car { l: 1.0 }).gamma(1.0).eps(eps).build_in()
}

/// The underwater vehicle's controller: `gamma = 1`, `eps = 0.1`, the paper's frequencies.
pub fn vehicle_controller<T: Real>() -> Result<Controller<Vehicle, 6, 4, T>, liestab::BuildError> {
    vehicle_controller_with_eps(EPS)
}

/// The underwater vehicle's controller with another period.
pub fn vehicle_controller_with_eps<T: Real>(
    eps: f64,
) -> Result<Controller<Vehicle, 6, 4, T>, liestab::BuildError> {
    Controller::builder(liestab::models::UnderwaterVehicle)
        .gamma(1.0)
        .eps(eps)
        .degree2_frequencies([1, 2])
        .build_in()
}

/// The sampling task: `Controller::sample`, once per period.
pub type SampleFn<S, T, const N: usize, const M: usize> =
    for<'c> fn(
        &'c Controller<S, N, M, T>,
        T,
        &SVector<T, N>,
    ) -> Result<Sample<'c, S, N, M, T>, ControlError<N>>;

/// The actuator task: `Sample::inputs`, at every RK4 stage.
pub type InputsFn<S, T, const N: usize, const M: usize> =
    fn(&Sample<'_, S, N, M, T>, T) -> SVector<T, M>;

/// Runs the sampled closed loop `xdot = sum_i f_i(x) u_i` for `periods` periods from `x0`,
/// with `steps` RK4 steps per period, and returns the final state.
///
/// # Errors
/// The control law's error (a singular frame or a non-finite state) where it occurred.
pub fn closed_loop<S: ControlAffine<N, M>, T: Real, const N: usize, const M: usize>(
    c: &Controller<S, N, M, T>,
    x0: SVector<T, N>,
    periods: u32,
    steps: u32,
    sample: SampleFn<S, T, N, M>,
    inputs: InputsFn<S, T, N, M>,
) -> Result<SVector<T, N>, ControlError<N>> {
    // One period's grid of `steps` RK4 steps, the time counted from the period's start: the
    // law is eps-periodic in t, so the task counts periods and passes the time since the
    // current one began, exact in f32 however long it runs (an absolute f32 time loses the
    // phase after about 2^12 periods). The grid and the step are liestab's own, those of its
    // simulation.
    let Some(grid) = TimeGrid::with_steps(T::zero(), c.eps(), steps as usize) else {
        return Ok(x0);
    };
    let mut x = x0;
    for _ in 0..periods {
        let held = sample(c, T::zero(), &x)?;
        let mut plant = |tau: T, y: &SVector<T, N>| -> Result<SVector<T, N>, Infallible> {
            Ok(c.system().fields(y) * inputs(&held, tau))
        };
        for k in 0..grid.steps() {
            let (tau, h) = grid.step(k);
            let Ok(next) = rk4_step(&mut plant, tau, &x, h);
            x = next;
        }
    }
    Ok(x)
}

/// RK4 steps per period for a controller.
pub fn steps_per_period<S: ControlAffine<N, M>, T: Real, const N: usize, const M: usize>(
    c: &Controller<S, N, M, T>,
) -> u32 {
    STEPS_PER_KAPPA * c.max_kappa()
}

/// The car's sampling step, kept out of line so that its code size can be read from the ELF.
#[inline(never)]
pub fn car_sample<'c, T: Real>(
    c: &'c Controller<Car, 4, 2, T>,
    t: T,
    x: &SVector<T, 4>,
) -> Result<Sample<'c, Car, 4, 2, T>, ControlError<4>> {
    c.sample(t, x)
}

/// The car's actuator step (oscillators only), out of line.
#[inline(never)]
pub fn car_inputs<T: Real>(s: &Sample<'_, Car, 4, 2, T>, t: T) -> SVector<T, 2> {
    s.inputs(t)
}

/// The vehicle's sampling step, out of line.
#[inline(never)]
pub fn vehicle_sample<'c, T: Real>(
    c: &'c Controller<Vehicle, 6, 4, T>,
    t: T,
    x: &SVector<T, 6>,
) -> Result<Sample<'c, Vehicle, 6, 4, T>, ControlError<6>> {
    c.sample(t, x)
}

/// The vehicle's actuator step, out of line.
#[inline(never)]
pub fn vehicle_inputs<T: Real>(s: &Sample<'_, Vehicle, 6, 4, T>, t: T) -> SVector<T, 4> {
    s.inputs(t)
}

/// The car's closed loop from [`CAR_START`] for [`PERIODS`] periods: the final state.
///
/// # Errors
/// The control law's error.
pub fn run_car<T: Real>(c: &Controller<Car, 4, 2, T>) -> Result<SVector<T, 4>, ControlError<4>> {
    let x0 = SVector::<f64, 4>::from(CAR_START).map(|v| T::from_subset(&v));
    closed_loop(c, x0, PERIODS, steps_per_period(c), car_sample, car_inputs)
}

/// The vehicle's closed loop from [`VEHICLE_START`] for [`PERIODS`] periods: the final state.
///
/// # Errors
/// The control law's error.
pub fn run_vehicle<T: Real>(
    c: &Controller<Vehicle, 6, 4, T>,
) -> Result<SVector<T, 6>, ControlError<6>> {
    let x0 = SVector::<f64, 6>::from(VEHICLE_START).map(|v| T::from_subset(&v));
    closed_loop(c, x0, PERIODS, steps_per_period(c), vehicle_sample, vehicle_inputs)
}
