//! `frame = auto`: the macro chooses the paper's frames for the paper's systems, fewer brackets
//! when fewer suffice, frames regular at the origin whose controllers stabilize, and explains
//! why there is no frame for systems outside the control law.

use liestab::models::{FrontWheelCar, ThreeInputNilpotent, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, FrameColumn};

#[liestab::system(
    state = [x1, x2, x3, x4, x5, x6],
    fields = {
        f1: [cos(x5) * cos(x6), cos(x5) * sin(x6), -sin(x5), 0, 0, 0],
        f2: [0, 0, 0, 1, 0, 0],
        f3: [0, 0, 0, sin(x4) * tan(x5), cos(x4), sin(x4) * sec(x5)],
        f4: [0, 0, 0, cos(x4) * tan(x5), -sin(x4), cos(x4) * sec(x5)],
    },
    frame = auto,
)]
struct Vehicle;

#[liestab::system(
    state = [x, y, theta, phi],
    fields = {
        drive: [cos(theta) * cos(phi), sin(theta) * cos(phi), sin(phi), 0],
        steer: [0, 0, 0, 1],
    },
    frame = auto,
)]
struct Car;

#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = {
        f1: [1, 0, 0, 0, 0],
        f2: [0, 1, x1, 0, 0],
        f3: [0, 0, 0, 1, x3],
    },
    frame = auto,
)]
struct Nilpotent;

/// Three fields in R^5 whose first-order brackets `[f1, f2] = e4` and `[f2, f3] = e5` span
/// what the fields do not.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = { f1: [1, 0, 0, 0, 0], f2: [0, 1, 0, x1, 0], f3: [0, 0, 1, 0, x2] },
    frame = auto,
)]
struct FirstOrderSuffices;

/// A frame chosen with parameters: the penny's radius.
#[liestab::system(
    state = [x, y, theta, phi],
    fields = { roll: [r * cos(phi), r * sin(phi), 1, 0], steer: [0, 0, 0, 1] },
    frame = auto,
)]
struct Penny {
    r: f64,
}

/// `|det F(0)|` relative to the product of the column norms: 1 for orthogonal columns, 0 for
/// a singular frame (Hadamard's inequality).
fn regularity_at_origin<S: ControlAffine<N, M>, const N: usize, const M: usize>(s: &S) -> f64 {
    let f = s.frame(&SVector::<f64, N>::zeros());
    // Gram-Schmidt: |det F| is the product of the columns' distances to the earlier columns.
    let mut basis: Vec<SVector<f64, N>> = Vec::new();
    let mut ratio = 1.0;
    for c in f.column_iter() {
        let mut v: SVector<f64, N> = c.into_owned();
        for b in &basis {
            v -= b * b.dot(&v);
        }
        ratio *= v.norm() / c.norm();
        basis.push(v.normalize());
    }
    ratio
}

/// Sampled feedback (the default), `gamma * eps = 0.05 < 1`, from `x0` for 12 s.
fn converges<S: ControlAffine<N, M>, const N: usize, const M: usize>(s: S, x0: [f64; N]) {
    let c = Controller::builder(s).gamma(1.0).eps(0.05).build().expect("controller");
    let tr = c.simulate(SVector::from(x0), 12.0).run().expect("simulation");
    assert!(tr.verdict().converged(), "{}", tr.verdict());
}

#[test]
fn the_underwater_vehicle_gets_the_papers_frame() {
    assert_eq!(Vehicle::FRAME, UnderwaterVehicle::FRAME);
    assert_eq!(Vehicle::COLUMN_NAMES, ["f1", "f2", "f3", "f4", "[f1, f3]", "[f1, f4]"]);
    assert_eq!(Vehicle::FRAME_FORMULAS, UnderwaterVehicle::FRAME_FORMULAS);
    // det F = 1 / cos x5: at the origin the columns are orthonormal.
    assert!((regularity_at_origin(&Vehicle) - 1.0).abs() < 1e-12);
    converges(Vehicle, [0.3, -0.2, 0.2, 0.1, -0.1, 0.2]);
}

#[test]
fn the_car_gets_the_papers_frame() {
    assert_eq!(Car::FRAME, FrontWheelCar::FRAME);
    assert_eq!(Car::COLUMN_NAMES[3], "[[drive, steer], drive]");
    assert!((regularity_at_origin(&Car) - 1.0).abs() < 1e-12);
    converges(Car, [0.3, -0.2, 0.2, 0.1]);
}

#[test]
fn the_three_input_system_gets_a_bracket_of_three_fields() {
    assert_eq!(Nilpotent::FRAME[4], FrameColumn::word([0, 1, 2]));
    assert_eq!(Nilpotent::FRAME, ThreeInputNilpotent::FRAME);
    // `[f2, f3] = x1 e5` is not chosen: it vanishes at the origin.
    assert!(!Nilpotent::FRAME.contains(&FrameColumn::bracket(1, 2)));
    assert!(regularity_at_origin(&Nilpotent) > 0.5);
    converges(Nilpotent, [0.2, -0.2, 0.1, 0.2, -0.1]);
}

#[test]
fn fewer_brackets_when_fewer_suffice() {
    assert_eq!(
        FirstOrderSuffices::FRAME,
        [
            FrameColumn::field(0),
            FrameColumn::field(1),
            FrameColumn::field(2),
            FrameColumn::bracket(0, 1),
            FrameColumn::bracket(1, 2)
        ]
    );
    assert!(regularity_at_origin(&FirstOrderSuffices) > 0.5);
    converges(FirstOrderSuffices, [0.2, -0.2, 0.1, 0.2, -0.1]);
    let penny = Penny { r: 0.5 };
    assert_eq!(Penny::COLUMN_NAMES[3], "[[roll, steer], steer]");
    assert!(regularity_at_origin(&penny) > 0.1);
    converges(penny, [0.2, -0.2, 0.2, 0.2]);
}

#[test]
fn describe_prints_the_chosen_frame_as_an_attribute_line() {
    let text = Car.describe();
    assert!(
        text.contains("\nframe = [drive, steer, [drive, steer], [[drive, steer], drive]]\n"),
        "{text}"
    );
}

/// The compile error of `#[liestab::system(attr)]`, through the symbolic core.
fn compile_error(attr: &str) -> String {
    match liestab_symbolic::expand_str(attr, "struct S;") {
        Ok(_) => panic!("expanded"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn systems_beyond_degree_four_are_explained() {
    // The chained form of order 6 needs a bracket of degree 5 (a car towing a trailer, which
    // needs one of degree 4, is in `tests/it/degree4_frames.rs`).
    let chained6 = compile_error(
        "state = [x1, x2, x3, x4, x5, x6], fields = { f1: [1, 0, x2, x3, x4, x5], \
         f2: [0, 1, 0, 0, 0, 0] }, frame = auto",
    );
    assert!(chained6.contains("span 5 of 6 directions at x = 0"), "{chained6}");
    assert!(chained6.contains("of degree 5 or more"), "{chained6}");
    let uncontrollable = compile_error(
        "state = [x, y, theta], fields = { roll: [cos(theta), sin(theta), 0], \
         slide: [-sin(theta), cos(theta), 0] }, frame = auto",
    );
    assert!(uncontrollable.contains("span 2 of 3 directions at x = 0"), "{uncontrollable}");
}
