//! The generated fields and frames against oracles independent of the symbolic code: the
//! closed forms of the paper's notes, and runtime automatic differentiation (num-dual) of
//! hand-written fields.

use liestab::models::{
    ChainedForm, FrontWheelCar, ThreeInputNilpotent, UnderwaterVehicle, Unicycle,
};
use liestab::nalgebra::{SMatrix, SVector};
use liestab::{ControlAffine, FrameColumn};
use num_dual::{Dual, DualNum};
use rand::{rngs::StdRng, Rng, SeedableRng};

/// Hand-written fields, generic over dual numbers.
trait Fields<const N: usize> {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; N]) -> [D; N];
}

fn k<D: DualNum<Primitive = f64>>(v: f64) -> D {
    D::from(v)
}

/// `Dv(x) w`: derivative of `v` at `x` along `w`, by one nested dual evaluation.
fn along<D, const N: usize>(
    v: impl Fn(&[Dual<D>; N]) -> [Dual<D>; N],
    x: &[D; N],
    w: &[D; N],
) -> [D; N]
where
    D: DualNum<Primitive = f64> + Copy,
{
    let lifted: [Dual<D>; N] = std::array::from_fn(|i| Dual::new(x[i], w[i]));
    v(&lifted).map(|y| y.eps)
}

/// `[f_a, f_b](x) = Df_b f_a - Df_a f_b`.
fn bracket1<S: Fields<N>, D: DualNum<Primitive = f64> + Copy, const N: usize>(
    s: &S,
    a: usize,
    b: usize,
    x: &[D; N],
) -> [D; N] {
    let (fa, fb) = (s.field(a, x), s.field(b, x));
    let dfb_fa = along(|y| s.field(b, y), x, &fa);
    let dfa_fb = along(|y| s.field(a, y), x, &fb);
    std::array::from_fn(|i| dfb_fa[i] - dfa_fb[i])
}

/// `[[f_a, f_b], f_c](x) = Df_c g - Dg f_c` with `g = [f_a, f_b]`, differentiating `g` with
/// nested duals.
fn bracket2<S: Fields<N>, const N: usize>(
    s: &S,
    a: usize,
    b: usize,
    c: usize,
    x: &[f64; N],
) -> [f64; N] {
    let g = bracket1(s, a, b, x);
    let fc = s.field(c, x);
    let dg_fc = along(|y| bracket1(s, a, b, y), x, &fc);
    let dfc_g = along(|y| s.field(c, y), x, &g);
    std::array::from_fn(|i| dfc_g[i] - dg_fc[i])
}

fn oracle_frame<S: Fields<N>, const N: usize>(
    s: &S,
    frame: &[FrameColumn; N],
    x: &[f64; N],
) -> SMatrix<f64, N, N> {
    let cols: Vec<[f64; N]> = frame
        .iter()
        .map(|c| match *c {
            FrameColumn::Field(i) => s.field(i, x),
            FrameColumn::Bracket(a, b) => bracket1(s, a, b, x),
            FrameColumn::Bracket2(a, b, c) => bracket2(s, a, b, c, x),
        })
        .collect();
    SMatrix::from_fn(|i, j| cols[j][i])
}

impl Fields<4> for FrontWheelCar {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; 4]) -> [D; 4] {
        let z = k(0.0);
        match i {
            0 => [x[2].cos() * x[3].cos(), x[2].sin() * x[3].cos(), x[3].sin(), z],
            _ => [z, z, z, k(1.0)],
        }
    }
}

impl Fields<6> for UnderwaterVehicle {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; 6]) -> [D; 6] {
        let z = k(0.0);
        match i {
            0 => [x[4].cos() * x[5].cos(), x[4].cos() * x[5].sin(), -x[4].sin(), z, z, z],
            1 => [z, z, z, k(1.0), z, z],
            2 => [z, z, z, x[3].sin() * x[4].tan(), x[3].cos(), x[3].sin() / x[4].cos()],
            _ => [z, z, z, x[3].cos() * x[4].tan(), -x[3].sin(), x[3].cos() / x[4].cos()],
        }
    }
}

impl Fields<3> for Unicycle {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; 3]) -> [D; 3] {
        let z = k(0.0);
        match i {
            0 => [x[2].cos() * self.r, x[2].sin() * self.r, z],
            _ => [z, z, k(1.0)],
        }
    }
}

impl Fields<4> for ChainedForm {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; 4]) -> [D; 4] {
        let z = k(0.0);
        match i {
            0 => [k(1.0), z, x[1], x[2]],
            _ => [z, k(1.0), z, z],
        }
    }
}

impl Fields<5> for ThreeInputNilpotent {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; 5]) -> [D; 5] {
        let z = k(0.0);
        match i {
            0 => [k(1.0), z, z, z, z],
            1 => [z, k(1.0), x[0], z, z],
            _ => [z, z, z, k(1.0), x[2]],
        }
    }
}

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
            FrameColumn::Field(0),
            FrameColumn::Field(1),
            FrameColumn::Bracket(0, 1),
            FrameColumn::Bracket2(0, 1, 0)
        ]
    );
    assert_eq!(FrontWheelCar::COLUMN_NAMES[3], "[[drive, steer], drive]");
    assert_eq!(FrontWheelCar::FRAME_FORMULAS[3], ["sin(theta)", "-cos(theta)", "0", "0"]);
    assert_eq!(Unicycle::PARAM_NAMES, ["r"]);
    assert_eq!(ThreeInputNilpotent::FRAME[4], FrameColumn::Bracket2(0, 1, 2));
    let text = FrontWheelCar.describe();
    assert!(
        text.contains(
            "F column 2: [drive, steer] = [cos(theta)*sin(phi), sin(theta)*sin(phi), -cos(phi), 0]"
        ),
        "{text}"
    );
}
