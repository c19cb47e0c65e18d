//! Systems whose frames need a bracket of degree 4 (growth vector (2, 3, 4, 5)), declared
//! with `#[liestab::system]`, written and chosen by `frame = auto`: the chained form of order
//! 5, a robot with two off-hooked trailers, and a car towing a trailer. Shared by the root
//! tests (`#[path = "common/degree4.rs"] mod degree4;`).

#![allow(dead_code)]

/// The chained form of order 5: `f1 = (1, 0, x2, x3, x4)`, `f2 = e2`. Its frame is
/// `(f1, e2, -e3, -e4, -e5)`.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]],
)]
#[derive(Clone, Copy, Debug)]
pub struct Chained5;

/// [`Chained5`] with `frame = auto`.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0] },
    frame = auto,
)]
#[derive(Clone, Copy, Debug)]
pub struct Chained5Auto;

/// A differential-drive robot pulling two off-hooked trailers (Zuyev and Grushkovskaya,
/// arXiv:2403.03341): position `(x1, x2)`, heading `x3`, trailer headings `x4`, `x5`; hitch
/// offsets `d0`, `d1`, trailer lengths `l1`, `l2`. `f1` drives, `f2` turns. The paper's frame
/// `(f1, f2, [f1, f2], [f1, [f1, f2]], [f1, [f1, [f1, f2]]])`, left-normed; with it
/// `det F(0) = (d0 + l1)(d0 + l2)(d1 + l2) / (l1^4 l2^4)` ([`two_trailers_det_at_origin`]; the
/// paper's right-normed fourth column has the opposite sign, and so its determinant).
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
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]],
)]
#[derive(Clone, Copy, Debug)]
pub struct TwoTrailers {
    pub d0: f64,
    pub d1: f64,
    pub l1: f64,
    pub l2: f64,
}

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

impl TwoTrailers {
    /// The paper's parameters: `d0 = d1 = 0.1`, `l1 = l2 = 1` (`det F(0) = 1.331`).
    pub const PAPER: TwoTrailers = TwoTrailers { d0: 0.1, d1: 0.1, l1: 1.0, l2: 1.0 };
    /// Every length 1 (`det F(0) = 8`).
    pub const UNIT: TwoTrailers = TwoTrailers { d0: 1.0, d1: 1.0, l1: 1.0, l2: 1.0 };

    /// The same robot with `frame = auto`.
    pub fn auto(self) -> TwoTrailersAuto {
        TwoTrailersAuto { d0: self.d0, d1: self.d1, l1: self.l1, l2: self.l2 }
    }
}

/// `det F(0)` of [`TwoTrailers`] in closed form: `(d0 + l1)(d0 + l2)(d1 + l2) / (l1^4 l2^4)`.
pub fn two_trailers_det_at_origin(p: &TwoTrailers) -> f64 {
    (p.d0 + p.l1) * (p.d0 + p.l2) * (p.d1 + p.l2) / (p.l1.powi(4) * p.l2.powi(4))
}

/// The robot with one off-hooked trailer (hitch offset `d0`, length `l1`): its frame needs
/// brackets of degree 3 only, `(f1, f2, [f1, f2], [[f1, f2], f1])`.
#[liestab::system(
    state = [x1, x2, x3, x4],
    fields = {
        f1: [cos(x3), sin(x3), 0, sin(x3 - x4) / l1],
        f2: [0, 0, 1, -d0 * cos(x3 - x4) / l1],
    },
    frame = auto,
)]
#[derive(Clone, Copy, Debug)]
pub struct OneTrailer {
    pub d0: f64,
    pub l1: f64,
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
