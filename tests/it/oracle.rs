//! The generated fields and frames against oracles independent of the symbolic code: the
//! closed forms of the paper's notes, and runtime automatic differentiation (num-dual) of
//! hand-written fields.

use liestab_tests::ad;

use ad::{oracle_frame, Fields};
use liestab::models::{
    Chained5, ChainedForm, FrontWheelCar, ThreeInputNilpotent, TwoTrailers, UnderwaterVehicle,
    Unicycle,
};
use liestab::nalgebra::{SMatrix, SVector};
use liestab::{ControlAffine, FrameColumn};
use rand::{rngs::StdRng, Rng, SeedableRng};

fn random_state<const N: usize>(rng: &mut StdRng, scale: f64) -> [f64; N] {
    std::array::from_fn(|_| rng.random_range(-scale..scale))
}

fn assert_close<const R: usize, const C: usize>(
    a: &SMatrix<f64, R, C>,
    b: &SMatrix<f64, R, C>,
    tol: f64,
    what: &str,
) {
    for (x, y) in a.iter().zip(b.iter()) {
        assert!((x - y).abs() <= tol * x.abs().max(y.abs()).max(1.0), "{what}: {a} vs {b}");
    }
}

fn check_against_ad<S, const N: usize, const M: usize>(s: &S, scale: f64, name: &str)
where
    S: ControlAffine<N, M> + Fields<N>,
{
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..100 {
        let x = random_state::<N>(&mut rng, scale);
        let generated = s.frame(&SVector::from(x));
        let oracle = oracle_frame(s, &S::FRAME, &x);
        assert_close(&generated, &oracle, 1e-12, name);
        let fields = s.fields(&SVector::from(x));
        let hand = SMatrix::<f64, N, M>::from_fn(|i, j| s.field(j, &x)[i]);
        assert_close(&fields, &hand, 1e-14, name);
    }
}

#[test]
fn every_bracket_agrees_with_automatic_differentiation() {
    check_against_ad(&FrontWheelCar, 3.0, "car");
    check_against_ad(&UnderwaterVehicle, 1.4, "underwater vehicle");
    check_against_ad(&Unicycle { r: 0.7 }, 3.0, "unicycle");
    check_against_ad(&ChainedForm, 3.0, "chained form");
    check_against_ad(&ThreeInputNilpotent, 3.0, "three-input nilpotent");
}

#[test]
fn fields_times_is_the_matrix_product_for_every_model() {
    fn check<S: ControlAffine<N, M>, const N: usize, const M: usize>(s: &S, name: &str) {
        let mut rng = StdRng::seed_from_u64(3);
        for k in 0..200 {
            let x = SVector::from(random_state::<N>(&mut rng, 3.0));
            let mut u = SVector::from(random_state::<M>(&mut rng, 5.0));
            if k % 10 == 0 {
                // Zeros of either sign among the inputs.
                u[k / 10 % M] = if k % 20 == 0 { 0.0 } else { -0.0 };
            }
            // `==`: equal nonzero floats are equal to the bit; zeros may differ in sign (the
            // product adds `0 * u_j` for the zero entries, and `+0 + -0` is `+0`).
            let (applied, product) = (s.fields_times(&x, &u), s.fields(&x) * u);
            assert_eq!(applied, product, "{name}");
            let x32 = x.map(|v| v as f32);
            let u32 = u.map(|v| v as f32);
            let (applied, product) = (s.fields_times(&x32, &u32), s.fields(&x32) * u32);
            assert_eq!(applied, product, "{name} in f32");
        }
    }
    check(&FrontWheelCar, "car");
    check(&UnderwaterVehicle, "underwater vehicle");
    check(&Unicycle { r: 0.7 }, "unicycle");
    check(&ChainedForm, "chained form");
    check(&ThreeInputNilpotent, "three-input nilpotent");
    check(&Chained5, "chained form of order 5");
    check(&TwoTrailers { d0: 0.1, d1: 0.05, l1: 0.3, l2: 0.25 }, "two trailers");
}

#[test]
fn car_matches_the_closed_forms_of_the_notes() {
    let mut rng = StdRng::seed_from_u64(11);
    for _ in 0..200 {
        let x = random_state::<4>(&mut rng, 4.0);
        let f = FrontWheelCar.frame(&SVector::from(x));
        let (s3, c3, s4, c4) = (x[2].sin(), x[2].cos(), x[3].sin(), x[3].cos());
        let expected = SMatrix::<f64, 4, 4>::from_columns(&[
            SVector::from([c3 * c4, s3 * c4, s4, 0.0]),
            SVector::from([0.0, 0.0, 0.0, 1.0]),
            SVector::from([s4 * c3, s3 * s4, -c4, 0.0]),
            SVector::from([s3, -c3, 0.0, 0.0]),
        ]);
        assert_close(&f, &expected, 1e-12, "car frame");
        assert!((f.determinant() + 1.0).abs() < 1e-12, "det F = {}", f.determinant());
    }
}

#[test]
fn underwater_vehicle_matches_the_closed_forms_of_the_notes() {
    let mut rng = StdRng::seed_from_u64(13);
    for _ in 0..200 {
        let x = random_state::<6>(&mut rng, 1.5);
        let f = UnderwaterVehicle.frame(&SVector::from(x));
        let (s4, c4, s5, c5, s6, c6) =
            (x[3].sin(), x[3].cos(), x[4].sin(), x[4].cos(), x[5].sin(), x[5].cos());
        let f13 = SVector::from([
            s4 * s6 + s5 * c4 * c6,
            -s4 * c6 + s5 * s6 * c4,
            c4 * c5,
            0.0,
            0.0,
            0.0,
        ]);
        let f14 = SVector::from([
            c4 * s6 - s4 * s5 * c6,
            -s4 * s5 * s6 - c4 * c6,
            -s4 * c5,
            0.0,
            0.0,
            0.0,
        ]);
        assert_close(&f.column(4).into_owned(), &f13, 1e-12, "[f1, f3]");
        assert_close(&f.column(5).into_owned(), &f14, 1e-12, "[f1, f4]");
        let det = f.determinant();
        assert!(
            (det - 1.0 / c5).abs() <= 1e-12 * (1.0 / c5).abs(),
            "det F = {det}, 1/cos x5 = {}",
            1.0 / c5
        );
    }
}

#[test]
fn f32_agrees_with_f64_to_f32_precision() {
    let mut rng = StdRng::seed_from_u64(17);
    for _ in 0..100 {
        let x = random_state::<6>(&mut rng, 1.2);
        let f64_frame = UnderwaterVehicle.frame(&SVector::from(x));
        let x32 = SVector::<f32, 6>::from(x.map(|v| v as f32));
        let f32_frame = UnderwaterVehicle.frame(&x32);
        let (fields32, frame32) = UnderwaterVehicle.fields_and_frame(&x32);
        assert_eq!(frame32, f32_frame, "joint and separate evaluation agree exactly");
        assert_eq!(fields32, UnderwaterVehicle.fields(&x32));
        for (a, b) in f64_frame.iter().zip(f32_frame.iter()) {
            assert!((a - *b as f64).abs() <= 2e-5 * a.abs().max(1.0), "{a} vs {b}");
        }
    }
}

#[test]
fn descriptions_name_the_columns_by_field_index() {
    assert_eq!(
        FrontWheelCar::FRAME,
        [
            FrameColumn::field(0),
            FrameColumn::field(1),
            FrameColumn::bracket(0, 1),
            FrameColumn::word([0, 1, 0])
        ]
    );
    assert_eq!(FrontWheelCar::COLUMN_NAMES[3], "[[drive, steer], drive]");
    assert_eq!(FrontWheelCar::FRAME_FORMULAS[3], ["sin(theta)", "-cos(theta)", "0", "0"]);
    assert_eq!(Unicycle::PARAM_NAMES, ["r"]);
    assert_eq!(ThreeInputNilpotent::FRAME[4], FrameColumn::word([0, 1, 2]));
    let text = FrontWheelCar.describe();
    assert!(
        text.contains(
            "F column 2: [drive, steer] = [cos(theta)*sin(phi), sin(theta)*sin(phi), -cos(phi), 0]"
        ),
        "{text}"
    );
}
