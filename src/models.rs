//! Ready-made systems: the paper's examples and a few classical nonholonomic systems.

use crate as liestab;

/// The paper's autonomous underwater vehicle (section 4.1): position `x1..x3`, Euler angles
/// `x4..x6`; `u1` is the forward speed and `u2..u4` the angular velocities.
/// The frame is regular where `|x5| < pi/2` (`det F = 1 / cos x5`).
#[liestab::system(
    state = [x1, x2, x3, x4, x5, x6],
    fields = {
        f1: [cos(x5) * cos(x6), cos(x5) * sin(x6), -sin(x5), 0, 0, 0],
        f2: [0, 0, 0, 1, 0, 0],
        f3: [0, 0, 0, sin(x4) * tan(x5), cos(x4), sin(x4) * sec(x5)],
        f4: [0, 0, 0, cos(x4) * tan(x5), -sin(x4), cos(x4) * sec(x5)],
    },
    frame = [f1, f2, f3, f4, [f1, f3], [f1, f4]],
)]
#[derive(Clone, Copy, Debug, Default)]
pub struct UnderwaterVehicle;

/// Kinematic car with front-wheel drive (the paper's section 4.2): rear-axle position
/// `(x, y)`, heading `theta`, steering angle `phi`; `det F = -1` everywhere.
#[liestab::system(
    state = [x, y, theta, phi],
    fields = {
        drive: [cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi), 0],
        steer: [0, 0, 0, 1],
    },
    frame = [drive, steer, [drive, steer], [[drive, steer], drive]],
)]
#[derive(Clone, Copy, Debug, Default)]
pub struct FrontWheelCar;

/// A unicycle (differential-drive robot) whose wheel radius `r` is a parameter.
#[liestab::system(
    state = [x, y, theta],
    fields = { roll: [r * cos(theta), r * sin(theta), 0], turn: [0, 0, 1] },
    frame = [roll, turn, [roll, turn]],
)]
#[derive(Clone, Copy, Debug)]
pub struct Unicycle {
    /// Wheel radius.
    pub r: f64,
}

/// The two-input chained form of order 4: `f1 = (1, 0, x2, x3)`, `f2 = (0, 1, 0, 0)`.
#[liestab::system(
    state = [x1, x2, x3, x4],
    fields = { f1: [1, 0, x2, x3], f2: [0, 1, 0, 0] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1]],
)]
#[derive(Clone, Copy, Debug, Default)]
pub struct ChainedForm;

/// A nilpotent three-input system whose frame needs `[[f1, f2], f3]` of three distinct fields:
/// `f1 = e1`, `f2 = e2 + x1 e3`, `f3 = e4 + x3 e5`.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = {
        f1: [1, 0, 0, 0, 0],
        f2: [0, 1, x1, 0, 0],
        f3: [0, 0, 0, 1, x3],
    },
    frame = [f1, f2, f3, [f1, f2], [[f1, f2], f3]],
)]
#[derive(Clone, Copy, Debug, Default)]
pub struct ThreeInputNilpotent;

/// A rolling penny (a disc rolling upright on the plane): contact point `(x, y)`, rolling
/// angle `theta`, heading `phi`, radius `r`. Its frame needs the degree-3 bracket
/// `[[roll, steer], steer] = (-r cos phi, -r sin phi, 0, 0)`.
#[liestab::system(
    state = [x, y, theta, phi],
    fields = { roll: [r * cos(phi), r * sin(phi), 1, 0], steer: [0, 0, 0, 1] },
    frame = [roll, steer, [roll, steer], [[roll, steer], steer]],
)]
#[derive(Clone, Copy, Debug)]
pub struct RollingPenny {
    /// Radius of the disc.
    pub r: f64,
}

/// A hovercraft that drives along its heading and turns on the spot: position `(x, y)`,
/// heading `theta`.
#[liestab::system(
    state = [x, y, theta],
    fields = { thrust: [cos(theta), sin(theta), 0], turn: [0, 0, 1] },
    frame = [thrust, turn, [thrust, turn]],
)]
#[derive(Clone, Copy, Debug, Default)]
pub struct Hovercraft;

/// The chained form of order 5: `f1 = (1, 0, x2, x3, x4)`, `f2 = e2`. Its frame is
/// `(f1, e2, -e3, -e4, -e5)`.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, x2, x3, x4], f2: [0, 1, 0, 0, 0] },
    frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]],
)]
#[derive(Clone, Copy, Debug)]
pub struct Chained5;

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
    /// Offset of the first hitch behind the robot's axle.
    pub d0: f64,
    /// Offset of the second hitch behind the first trailer's axle.
    pub d1: f64,
    /// Length of the first trailer (hitch to axle).
    pub l1: f64,
    /// Length of the second trailer.
    pub l2: f64,
}

impl TwoTrailers {
    /// The paper's parameters: `d0 = d1 = 0.1`, `l1 = l2 = 1` (`det F(0) = 1.331`).
    pub const PAPER: TwoTrailers = TwoTrailers { d0: 0.1, d1: 0.1, l1: 1.0, l2: 1.0 };
    /// Every length 1 (`det F(0) = 8`).
    pub const UNIT: TwoTrailers = TwoTrailers { d0: 1.0, d1: 1.0, l1: 1.0, l2: 1.0 };
}

/// `det F(0)` of [`TwoTrailers`] in closed form: `(d0 + l1)(d0 + l2)(d1 + l2) / (l1^4 l2^4)`.
pub fn two_trailers_det_at_origin(p: &TwoTrailers) -> f64 {
    let (l1, l2) = (p.l1 * p.l1, p.l2 * p.l2);
    // No powi: the facade builds without std.
    (p.d0 + p.l1) * (p.d0 + p.l2) * (p.d1 + p.l2) / (l1 * l1 * l2 * l2)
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
    /// Offset of the hitch behind the robot's axle.
    pub d0: f64,
    /// Length of the trailer (hitch to axle).
    pub l1: f64,
}
