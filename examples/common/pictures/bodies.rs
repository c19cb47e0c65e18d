//! The planar robots a top view draws: poses, outlines and the bodies of the models.

use liestab::nalgebra::SVector;

/// A pose in the plane: a position and a heading (radians from the x axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Position, first coordinate.
    pub x: f64,
    /// Position, second coordinate.
    pub y: f64,
    /// Heading.
    pub heading: f64,
}

impl Pose {
    /// A pose.
    pub fn new(x: f64, y: f64, heading: f64) -> Pose {
        Pose { x, y, heading }
    }

    /// A point given in this pose's frame (forward, left), in the plane.
    pub fn apply(&self, (u, v): (f64, f64)) -> (f64, f64) {
        let (s, c) = self.heading.sin_cos();
        (self.x + c * u - s * v, self.y + s * u + c * v)
    }

    /// A pose given in this pose's frame, in the plane (a wheel on a chassis, a hitch).
    pub fn then(&self, local: Pose) -> Pose {
        let (x, y) = self.apply((local.x, local.y));
        Pose::new(x, y, self.heading + local.heading)
    }
}

/// How an outline is painted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Paint {
    /// A body panel: filled with the run's colour, outlined.
    Body,
    /// A wheel or a mark: filled dark.
    Dark,
    /// An open line (a hitch bar, an axle).
    Line,
}

/// One outline of a rigid part, in the part's own frame (x forward, y to the left).
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// The corners, in order.
    pub points: Vec<(f64, f64)>,
    /// How it is painted.
    pub paint: Paint,
}

impl Outline {
    /// The rectangle `[x0, x1] x [y0, y1]`.
    pub fn rect(x0: f64, x1: f64, y0: f64, y1: f64, paint: Paint) -> Outline {
        Outline { points: vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)], paint }
    }

    /// A rectangle `length x width` centred at `(x, y)`.
    pub fn centred(x: f64, y: f64, length: f64, width: f64, paint: Paint) -> Outline {
        let (a, b) = (0.5 * length, 0.5 * width);
        Outline::rect(x - a, x + a, y - b, y + b, paint)
    }

    /// A polygon or, with [`Paint::Line`], an open line.
    pub fn polygon(points: Vec<(f64, f64)>, paint: Paint) -> Outline {
        Outline { points, paint }
    }
}

/// A rigid part of a body (a chassis, a wheel, a trailer): its outlines at its pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// Where the part is.
    pub pose: Pose,
    /// Its outlines in its own frame.
    pub outlines: Vec<Outline>,
}

impl Part {
    /// The outlines' corners in the plane.
    pub fn placed(&self) -> impl Iterator<Item = (Paint, Vec<(f64, f64)>)> + '_ {
        self.outlines
            .iter()
            .map(|o| (o.paint, o.points.iter().map(|p| self.pose.apply(*p)).collect()))
    }
}

/// A robot seen from above: the point whose path is drawn, and its parts at a state. A robot
/// with trailers returns one more part per trailer, at the pose its hitch angle gives, with
/// the hitch bar as a [`Paint::Line`] outline.
pub trait Planar<const N: usize> {
    /// The point whose path is drawn.
    fn position(&self, x: &SVector<f64, N>) -> (f64, f64);
    /// The parts at `x`.
    fn parts(&self, x: &SVector<f64, N>) -> Vec<Part>;
    /// The names of the plane's axes.
    fn axes(&self) -> [&'static str; 2] {
        ["x", "y"]
    }
    /// A line under the title saying what is drawn.
    fn note(&self) -> String {
        String::new()
    }
}

/// A heading triangle at the front of a body of half-width `w`, tip at `x1`.
pub(super) fn arrow(x0: f64, x1: f64, w: f64) -> Outline {
    Outline::polygon(vec![(x0, -w), (x1, 0.0), (x0, w)], Paint::Dark)
}

/// The front-wheel drive car: state `(x, y, theta, phi)`, `(x, y)` the middle of the rear
/// axle, wheelbase `wheelbase` (the model's `theta' = sin(phi)` per unit speed is wheelbase 1).
#[derive(Clone, Copy, Debug)]
pub struct Car {
    /// Distance between the axles.
    pub wheelbase: f64,
}

impl Planar<4> for Car {
    fn position(&self, x: &SVector<f64, 4>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 4>) -> Vec<Part> {
        let l = self.wheelbase;
        let (track, wheel, tyre) = (0.56 * l, 0.32 * l, 0.1 * l);
        let chassis = Pose::new(x[0], x[1], x[2]);
        let mut parts = vec![Part {
            pose: chassis,
            outlines: vec![
                Outline::rect(-0.25 * l, 1.25 * l, -0.36 * l, 0.36 * l, Paint::Body),
                Outline::centred(0.0, 0.5 * track, wheel, tyre, Paint::Dark),
                Outline::centred(0.0, -0.5 * track, wheel, tyre, Paint::Dark),
                arrow(0.55 * l, 0.95 * l, 0.12 * l),
            ],
        }];
        // The front wheels turn by the steering angle.
        for side in [0.5, -0.5] {
            parts.push(Part {
                pose: chassis.then(Pose::new(l, side * track, x[3])),
                outlines: vec![Outline::centred(0.0, 0.0, wheel, tyre, Paint::Dark)],
            });
        }
        parts
    }

    fn note(&self) -> String {
        "(x, y): the middle of the rear axle; the front wheels turned by the steering angle phi"
            .into()
    }
}

/// A disc rolling upright (the rolling penny): state `(x, y, theta, phi)` with the rolling
/// angle `theta` and the heading `phi`; from above it is a thin rectangle as long as its
/// diameter, and a mark on its rim shows `theta`.
#[derive(Clone, Copy, Debug)]
pub struct Disc {
    /// Radius.
    pub r: f64,
}

impl Planar<4> for Disc {
    fn position(&self, x: &SVector<f64, 4>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 4>) -> Vec<Part> {
        let r = self.r;
        // A point of the rim that touched the ground at theta = 0, seen from above.
        let mark = -r * x[2].sin();
        vec![Part {
            pose: Pose::new(x[0], x[1], x[3]),
            outlines: vec![
                Outline::centred(0.0, 0.0, 2.0 * r, 0.16 * r, Paint::Body),
                Outline::centred(mark, 0.0, 0.08 * r, 0.3 * r, Paint::Dark),
                arrow(r, 1.3 * r, 0.12 * r),
            ],
        }]
    }

    fn note(&self) -> String {
        "the disc from above, edge-on; the bar across it is a mark on its rim (theta)".into()
    }
}

/// A unicycle or differential-drive robot: state `(x, y, theta)`, drawn as a rectangle of the
/// given length with two wheels and its heading.
#[derive(Clone, Copy, Debug)]
pub struct Rover {
    /// Length of the drawn body.
    pub length: f64,
}

impl Planar<3> for Rover {
    fn position(&self, x: &SVector<f64, 3>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 3>) -> Vec<Part> {
        let l = self.length;
        vec![Part {
            pose: Pose::new(x[0], x[1], x[2]),
            outlines: vec![
                Outline::centred(0.0, 0.0, l, 0.7 * l, Paint::Body),
                Outline::centred(0.0, 0.4 * l, 0.45 * l, 0.12 * l, Paint::Dark),
                Outline::centred(0.0, -0.4 * l, 0.45 * l, 0.12 * l, Paint::Dark),
                arrow(0.1 * l, 0.45 * l, 0.15 * l),
            ],
        }]
    }
}

/// A differential-drive robot pulling off-hooked trailers: state `(x, y, theta, theta1, ...)`
/// with the robot's axle at `(x, y)`, its heading `theta` and each trailer's heading. Trailer
/// `k` is hitched `hitches[k].0` behind the axle in front of it and has its own axle
/// `hitches[k].1` behind the hitch (the models' `d` and `l`).
#[derive(Clone, Debug)]
pub struct Train {
    /// Length of the drawn robot.
    pub length: f64,
    /// `(hitch offset, trailer length)` per trailer, front to back.
    pub hitches: Vec<(f64, f64)>,
}

impl Train {
    fn parts_at(&self, x: &[f64]) -> Vec<Part> {
        let l = self.length;
        let robot = Pose::new(x[0], x[1], x[2]);
        let mut parts = Rover { length: l }.parts(&SVector::from([x[0], x[1], x[2]]));
        let mut front = robot;
        for (k, &(d, len)) in self.hitches.iter().enumerate() {
            let heading = x[3 + k];
            // The hitch, d behind the axle in front, on that body's axis.
            let hitch = front.apply((-d, 0.0));
            let (s, c) = heading.sin_cos();
            let axle = Pose::new(hitch.0 - len * c, hitch.1 - len * s, heading);
            parts.push(Part {
                pose: front,
                outlines: vec![Outline::polygon(vec![(0.0, 0.0), (-d, 0.0)], Paint::Line)],
            });
            let w = 0.6 * l;
            parts.push(Part {
                pose: axle,
                outlines: vec![
                    Outline::rect(
                        -0.3 * len.min(l),
                        0.3 * len.min(l),
                        -0.5 * w,
                        0.5 * w,
                        Paint::Body,
                    ),
                    Outline::centred(0.0, 0.55 * w, 0.3 * l, 0.1 * l, Paint::Dark),
                    Outline::centred(0.0, -0.55 * w, 0.3 * l, 0.1 * l, Paint::Dark),
                    // The drawbar, from the trailer's axle to its hitch.
                    Outline::polygon(vec![(0.0, 0.0), (len, 0.0)], Paint::Line),
                ],
            });
            front = axle;
        }
        parts
    }
}

impl Planar<4> for Train {
    fn position(&self, x: &SVector<f64, 4>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 4>) -> Vec<Part> {
        self.parts_at(x.as_slice())
    }

    fn note(&self) -> String {
        "(x, y): the robot's axle; the trailer on its drawbar, hitched behind the axle".into()
    }
}

impl Planar<5> for Train {
    fn position(&self, x: &SVector<f64, 5>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 5>) -> Vec<Part> {
        self.parts_at(x.as_slice())
    }

    fn note(&self) -> String {
        "(x, y): the robot's axle; each trailer on its drawbar, hitched behind the axle in front"
            .into()
    }
}

/// The underwater vehicle from above: position `(x1, x2)`, yaw `x6`; the hull is foreshortened
/// by the pitch `x5` (its length times `cos x5`), and the depth `x3` is not shown.
#[derive(Clone, Copy, Debug)]
pub struct Submarine {
    /// Hull length.
    pub length: f64,
}

impl Planar<6> for Submarine {
    fn position(&self, x: &SVector<f64, 6>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 6>) -> Vec<Part> {
        let a = 0.5 * self.length * x[4].cos().abs();
        let b = 0.14 * self.length;
        let hull = (0..16)
            .map(|k| {
                let s = std::f64::consts::TAU * k as f64 / 16.0;
                (a * s.cos(), b * s.sin())
            })
            .collect();
        vec![Part {
            pose: Pose::new(x[0], x[1], x[5]),
            outlines: vec![Outline::polygon(hull, Paint::Body), arrow(0.2 * a, 0.8 * a, 0.5 * b)],
        }]
    }

    fn axes(&self) -> [&'static str; 2] {
        ["x1", "x2"]
    }

    fn note(&self) -> String {
        "the (x1, x2) plane: heading x6, the hull shortened by cos(x5); depth x3 not shown".into()
    }
}
