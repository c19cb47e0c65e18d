//! Systems whose frames need a bracket of degree 4 (growth vector (2, 3, 4, 5)), declared
//! with `#[liestab::system]`, written and chosen by `frame = auto`: the chained form of order
//! 5, a robot with two off-hooked trailers, and a car towing a trailer. Shared by the root
//! tests (`liestab_tests::degree4`).

#![allow(dead_code)]

#[allow(unused_imports)]
pub use liestab::models::{two_trailers_det_at_origin, Chained5, OneTrailer, TwoTrailers};

/// [`Chained5`] with `frame = auto`.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0] },
    frame = auto,
)]
#[derive(Clone, Copy, Debug)]
pub struct Chained5Auto;

/// [`TwoTrailers`] with `frame = auto` (which chooses the paper's frame).
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = {
        f1: [
            cos(x3),
            sin(x3),
            0,
            sin(x3 - x4) / l1,
            sin(x3 - x5) / l2 - (d1 + l1) * sin(x3 - x4) * cos(x4 - x5) / (l1 * l2),
        ],
        f2: [
            0,
            0,
            1,
            -d0 * cos(x3 - x4) / l1,
            d0 * (d1 + l1) * cos(x3 - x4) * cos(x4 - x5) / (l1 * l2) - d0 * cos(x3 - x5) / l2,
        ],
    },
    frame = auto,
)]
#[derive(Clone, Copy, Debug)]
pub struct TwoTrailersAuto {
    pub d0: f64,
    pub d1: f64,
    pub l1: f64,
    pub l2: f64,
}

/// A kinematic car (rear-wheel drive, wheelbase 1) towing a trailer hitched at its rear axle
/// (hitch length 1): steering angle `phi`, trailer heading `theta1`. Like the chained form of
/// order 5 it needs a bracket of degree 4; `frame = auto` chooses
/// `[drive, steer, [drive, steer], [[drive, steer], drive], [[[drive, steer], drive], drive]]`.
#[liestab::system(
    state = [x, y, theta, phi, theta1],
    fields = {
        drive: [cos(theta), sin(theta), tan(phi), 0, sin(theta - theta1)],
        steer: [0, 0, 0, 1, 0],
    },
    frame = auto,
)]
#[derive(Clone, Copy, Debug)]
pub struct CarWithTrailer;

/// The same robot with `frame = auto`.
pub fn auto(p: TwoTrailers) -> TwoTrailersAuto {
    TwoTrailersAuto { d0: p.d0, d1: p.d1, l1: p.l1, l2: p.l2 }
}
