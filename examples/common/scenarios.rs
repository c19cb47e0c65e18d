//! The paper's scenarios, shared by the examples and by `tests/it/examples.rs` (which runs each on
//! a short horizon and checks what the example claims).

#![allow(dead_code)]

use std::f64::consts::PI;

use liestab::models::{FrontWheelCar, ThreeInputNilpotent, UnderwaterVehicle, Unicycle};
use liestab::nalgebra::SVector;
use liestab::{BuildError, ControlAffine, Controller, ControllerBuilder, GainShaping, Trajectory};

/// Initial state of Fig. 1: `(5, 10, 10, 3 pi / 2, pi / 4, -pi)`.
pub fn underwater_x0() -> SVector<f64, 6> {
    SVector::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI])
}

/// The vehicle's domain `|x5| < pi / 2`, where `F(x)` is regular.
pub fn underwater_domain(x: &SVector<f64, 6>) -> bool {
    x[4].abs() < PI / 2.0
}

/// Fig. 1a: bounded drift `g = (0, 2, 5 sin t, 0, 0, 0)`.
pub fn underwater_drift_1a(t: f64, _x: &SVector<f64, 6>) -> SVector<f64, 6> {
    SVector::from([0.0, 2.0, 5.0 * t.sin(), 0.0, 0.0, 0.0])
}

/// Fig. 1b: drift `g = (0, x1^3, x2^3 sin t, 0, 0, 0)`, vanishing at the origin (Corollary 1).
pub fn underwater_drift_1b(t: f64, x: &SVector<f64, 6>) -> SVector<f64, 6> {
    SVector::from([0.0, x[0].powi(3), x[1].powi(3) * t.sin(), 0.0, 0.0, 0.0])
}

/// A drift of the vehicle as a function pointer.
pub type VehicleDrift = fn(f64, &SVector<f64, 6>) -> SVector<f64, 6>;

/// The vehicle's domain as a function pointer.
pub type VehicleDomain = fn(&SVector<f64, 6>) -> bool;

/// Fig. 1's closed loop as the paper runs it: from its initial state over 10 s under `drift`,
/// continuous feedback, inside the domain `|x5| < pi/2`.
pub fn underwater_fig1(
    c: &Controller<UnderwaterVehicle, 6, 4>,
    drift: VehicleDrift,
) -> liestab::Simulation<'_, UnderwaterVehicle, VehicleDrift, VehicleDomain, 6, 4> {
    c.simulate(underwater_x0(), 10.0)
        .drift(drift)
        .domain(underwater_domain as VehicleDomain)
        .feedback(liestab::Feedback::Continuous)
}

/// The vehicle's controller with the paper's `kappa13 = 1`, `kappa14 = 2`.
pub fn underwater_controller(
    gamma: f64,
    eps: f64,
) -> Result<Controller<UnderwaterVehicle, 6, 4>, BuildError> {
    Controller::builder(UnderwaterVehicle).gamma(gamma).eps(eps).degree2_frequencies([1, 2]).build()
}

/// Initial state of Fig. 2: `(5, 3, -pi / 2, pi / 4)`.
pub fn car_x0() -> SVector<f64, 4> {
    SVector::from([5.0, 3.0, -PI / 2.0, PI / 4.0])
}

/// Fig. 2's control errors `n1 = 2 cos(10 pi t)`, `n2 = sin(20 pi t)` as the drift
/// `g = f1 n1 + f2 n2`.
pub fn car_drift(t: f64, x: &SVector<f64, 4>) -> SVector<f64, 4> {
    FrontWheelCar.fields(x)
        * SVector::<f64, 2>::new(2.0 * (10.0 * PI * t).cos(), (20.0 * PI * t).sin())
}

/// The paper's car frequencies `k12 = 7`, `k1121 = 3`, `k2121 = 1`, through the unchecked path:
/// `kappa4 = 1 - 3 < 0` breaks Assumption 3.
pub fn car_controller_paper(
    gamma: f64,
    eps: f64,
) -> Result<Controller<FrontWheelCar, 4, 2>, BuildError> {
    car_controller([gamma; 4], eps, (3, 1), true)
}

/// Valid car frequencies: `kappa = 7`, `(kappa1, kappa2) = (1, 4)`.
pub fn car_controller_valid(
    gamma: f64,
    eps: f64,
) -> Result<Controller<FrontWheelCar, 4, 2>, BuildError> {
    car_controller([gamma; 4], eps, (1, 4), false)
}

/// Fig. 2 as published: the printed `cont_car` is the general law with the paper's frequencies
/// and the bracket columns' gains divided by `kappa = 7` and `kappa3 = 4`.
pub fn car_controller_published(
    gamma: f64,
    eps: f64,
) -> Result<Controller<FrontWheelCar, 4, 2>, BuildError> {
    car_controller([gamma, gamma, gamma / 7.0, gamma / 4.0], eps, (3, 1), true)
}

/// Valid frequencies with bracket gains below `2 / eps`: `(gamma, gamma, gamma / 7, 3)`.
pub fn car_controller_valid_gains(
    gamma: f64,
    eps: f64,
) -> Result<Controller<FrontWheelCar, 4, 2>, BuildError> {
    car_controller([gamma, gamma, gamma / 7.0, 3.0], eps, (1, 4), false)
}

fn car_controller(
    gains: [f64; 4],
    eps: f64,
    degree3: (u32, u32),
    unchecked: bool,
) -> Result<Controller<FrontWheelCar, 4, 2>, BuildError> {
    let b = Controller::builder(FrontWheelCar)
        .column_gains(gains)
        .eps(eps)
        .degree2_frequencies([7])
        .degree3_frequencies([degree3]);
    if unchecked { b.unchecked_frequencies() } else { b }.build()
}

/// Why the paper's car frequencies are rejected by the checked path.
pub fn car_paper_rejection() -> String {
    match Controller::builder(FrontWheelCar)
        .degree2_frequencies([7])
        .degree3_frequencies([(3, 1)])
        .build()
    {
        Err(e) => e.to_string(),
        Ok(_) => "accepted".into(),
    }
}

/// The unicycle of the README.
pub fn unicycle() -> Unicycle {
    Unicycle { r: 0.5 }
}

/// A start for the unicycle: 1 m to the side, heading away.
pub fn unicycle_x0() -> SVector<f64, 3> {
    SVector::from([1.0, -1.0, 2.0])
}

/// Start of the three-input system.
pub fn three_input_x0() -> SVector<f64, 5> {
    SVector::from([1.0, -0.5, 0.8, 0.6, -1.0])
}

/// The three-input system's controller (automatic frequencies).
pub fn three_input_controller(
    gamma: f64,
    eps: f64,
) -> Result<Controller<ThreeInputNilpotent, 5, 3>, BuildError> {
    Controller::builder(ThreeInputNilpotent).gamma(gamma).eps(eps).build()
}

/// A TurtleBot3 Burger's limits: forward speed (m/s) and turn rate (rad/s).
pub const BURGER_LIMITS: [f64; 2] = [0.22, 2.84];

/// The Burger's starts: half a metre behind and to the side, beside and turned, ahead and
/// rotated (trailer angles, when there is a trailer, last).
pub const BURGER_STARTS: [[f64; 4]; 3] =
    [[-0.5, -0.5, 0.0, 0.0], [0.5, 0.0, 1.5, 1.2], [0.0, 0.5, -0.5, -0.3]];

/// The shaped designs' `delta` (m and rad): `h = delta / sqrt(|x|^2 + delta^2)`, the thesis
/// code's default.
pub const BURGER_DELTA: f64 = 0.02;

/// The Burger's limits on a builder, with the amplitudes shared in proportion to them.
pub fn burger_limited<S: ControlAffine<N, 2>, const N: usize>(
    b: ControllerBuilder<S, N, 2>,
) -> ControllerBuilder<S, N, 2> {
    b.input_limits(BURGER_LIMITS).amplitude_weights(BURGER_LIMITS)
}

/// The Burger's designs that README's table compares, at `gamma` and `eps`: name, builder and
/// whether the plant clips at the limits.
pub fn burger_designs(
    gamma: f64,
    eps: f64,
) -> [(&'static str, ControllerBuilder<Unicycle, 3, 2>, bool); 6] {
    let base = || Controller::builder(Unicycle { r: 1.0 }).gamma(gamma).eps(eps);
    // The hardware's shape, with the same gain at the target.
    let shaped = || base().gain_shaping(GainShaping::InverseNorm { delta: BURGER_DELTA });
    [
        ("limited", burger_limited(base()), false),
        ("limited, equal weights", base().input_limits(BURGER_LIMITS), false),
        ("shaped h (hardware's), clipped", shaped(), true),
        ("shaped h and limited", burger_limited(shaped()), false),
        ("unlimited, clipped by the plant", base(), true),
        ("unlimited (not executable)", base(), false),
    ]
}

/// The first recorded time after which `|position| < 1 cm` and every angle is below 1 degree for
/// good (`None` if that never holds at the end, or holds from the start).
pub fn parked<const N: usize, const M: usize>(tr: &Trajectory<N, M>) -> Option<f64> {
    let ok = |x: &SVector<f64, N>| {
        x[0].hypot(x[1]) < 0.01 && (2..N).all(|k| x[k].abs() < 1f64.to_radians())
    };
    let last_bad = tr.states.iter().rposition(|x| !ok(x))?;
    tr.times.get(last_bad + 1).copied()
}
