//! Hand-written fields of the models and their Lie brackets by runtime automatic
//! differentiation (num-dual, nested duals for brackets of degree 3 and 4): an oracle
//! independent of the symbolic code, shared by `tests/it/oracle.rs`, `tests/it/degree4_frames.rs` and
//! the benchmarks.

#![allow(dead_code)]

use liestab::models::{
    ChainedForm, FrontWheelCar, ThreeInputNilpotent, UnderwaterVehicle, Unicycle,
};
use liestab::nalgebra::SMatrix;
use liestab::FrameColumn;
use num_dual::{Dual, DualNum};

/// Hand-written fields, generic over dual numbers.
pub trait Fields<const N: usize> {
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
pub fn degree2<S: Fields<N>, D: DualNum<Primitive = f64> + Copy, const N: usize>(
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
pub fn degree3<S: Fields<N>, D: DualNum<Primitive = f64> + Copy, const N: usize>(
    s: &S,
    a: usize,
    b: usize,
    c: usize,
    x: &[D; N],
) -> [D; N] {
    let g = degree2(s, a, b, x);
    let fc = s.field(c, x);
    let dg_fc = along(|y| degree2(s, a, b, y), x, &fc);
    let dfc_g = along(|y| s.field(c, y), x, &g);
    std::array::from_fn(|i| dfc_g[i] - dg_fc[i])
}

/// `[[[f_a, f_b], f_c], f_d](x) = Df_d g - Dg f_d` with `g = [[f_a, f_b], f_c]`, differentiating
/// `g` with one more level of nested duals (the fields on `Dual<Dual<Dual<f64>>>`).
pub fn degree4<S: Fields<N>, const N: usize>(
    s: &S,
    [a, b, c, d]: [usize; 4],
    x: &[f64; N],
) -> [f64; N] {
    let g = degree3(s, a, b, c, x);
    let fd = s.field(d, x);
    let dg_fd = along(|y| degree3(s, a, b, c, y), x, &fd);
    let dfd_g = along(|y| s.field(d, y), x, &g);
    std::array::from_fn(|i| dfd_g[i] - dg_fd[i])
}

pub fn oracle_frame<S: Fields<N>, const N: usize>(
    s: &S,
    frame: &[FrameColumn; N],
    x: &[f64; N],
) -> SMatrix<f64, N, N> {
    let cols: Vec<[f64; N]> = frame
        .iter()
        .map(|c| match *c.letters() {
            [i] => s.field(i, x),
            [a, b] => degree2(s, a, b, x),
            [a, b, c] => degree3(s, a, b, c, x),
            [a, b, c, d] => degree4(s, [a, b, c, d], x),
            _ => panic!("no oracle for {c:?}"),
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

// The degree-4 models (liestab::models), written by hand like the others above.
impl Fields<5> for liestab::models::Chained5 {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; 5]) -> [D; 5] {
        let (z, one) = (D::from(0.0), D::from(1.0));
        match i {
            0 => [one, z, x[1], x[2], x[3]],
            _ => [z, one, z, z, z],
        }
    }
}

impl Fields<5> for liestab::models::TwoTrailers {
    fn field<D: DualNum<Primitive = f64> + Copy>(&self, i: usize, x: &[D; 5]) -> [D; 5] {
        let z = D::from(0.0);
        let (s34, c34) = (x[2] - x[3]).sin_cos();
        let (s35, c35) = (x[2] - x[4]).sin_cos();
        let c45 = (x[3] - x[4]).cos();
        let (d0, d1, l1, l2) = (self.d0, self.d1, self.l1, self.l2);
        match i {
            0 => [
                x[2].cos(),
                x[2].sin(),
                z,
                s34 / l1,
                s35 / l2 - s34 * c45 * ((d1 + l1) / (l1 * l2)),
            ],
            _ => [
                z,
                z,
                D::from(1.0),
                c34 * (-d0 / l1),
                c34 * c45 * (d0 * (d1 + l1) / (l1 * l2)) - c35 * (d0 / l2),
            ],
        }
    }
}
