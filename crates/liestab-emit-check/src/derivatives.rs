//! The oracle's fields with their first and second derivatives from nested duals, and the
//! brackets of degree 2 and 3 by the product rule written out.

use liestab::FrameColumn;
use num_dual::Dual;

use crate::oracle::Oracle;

/// Second-order nested dual numbers: `re.re` is the value, `re.eps` and `eps.re` are
/// derivatives along two directions and `eps.eps` the mixed second derivative.
pub type Dual2 = Dual<Dual<f64>>;

/// The oracle's fields at one state with their first and second derivatives.
#[derive(Clone, Debug)]
pub struct Derivatives<const N: usize, const M: usize> {
    /// `f[i][r]`: entry `r` of field `i`.
    pub f: [[f64; N]; M],
    /// `jac[i][r][k] = d f_i[r] / d x_k`.
    pub jac: [[[f64; N]; N]; M],
    /// `hess[i][r][k][l] = d^2 f_i[r] / (d x_k d x_l)`.
    pub hess: [[[[f64; N]; N]; N]; M],
}

/// The fields, Jacobians and Hessians of the oracle at `x`, by evaluating it once per pair of
/// directions `k <= l` on nested duals (`x_i + eps1 [i = l] + eps2 [i = k]`).
pub fn derivatives<O: Oracle<N, M>, const N: usize, const M: usize>(
    o: &O,
    x: &[f64; N],
) -> Derivatives<N, M> {
    let mut d =
        Derivatives { f: [[0.0; N]; M], jac: [[[0.0; N]; N]; M], hess: [[[[0.0; N]; N]; N]; M] };
    for k in 0..N {
        for l in k..N {
            let lifted: [Dual2; N] = std::array::from_fn(|i| {
                let along = |j: usize| if i == j { 1.0 } else { 0.0 };
                Dual::new(Dual::new(x[i], along(l)), Dual::new(along(k), 0.0))
            });
            let v = o.oracle_fields(&lifted);
            for (i, vi) in v.iter().enumerate() {
                for (r, y) in vi.iter().enumerate() {
                    d.f[i][r] = y.re.re;
                    d.jac[i][r][l] = y.re.eps;
                    d.jac[i][r][k] = y.eps.re;
                    d.hess[i][r][k][l] = y.eps.eps;
                    d.hess[i][r][l][k] = y.eps.eps;
                }
            }
        }
    }
    d
}

/// `J v`.
fn apply<const N: usize>(j: &[[f64; N]; N], v: &[f64; N]) -> [f64; N] {
    j.map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum())
}

impl<const N: usize, const M: usize> Derivatives<N, M> {
    /// `[f_a, f_b] = Jac(f_b) f_a - Jac(f_a) f_b`.
    pub fn degree2(&self, a: usize, b: usize) -> [f64; N] {
        let (jb_fa, ja_fb) = (apply(&self.jac[b], &self.f[a]), apply(&self.jac[a], &self.f[b]));
        std::array::from_fn(|r| jb_fa[r] - ja_fb[r])
    }

    /// The Jacobian of `[f_a, f_b]`, differentiating the product rule by hand:
    /// `d_l [f_a, f_b]_r = sum_k (d_l Jb_rk) fa_k + Jb_rk Ja_kl - (d_l Ja_rk) fb_k - Ja_rk Jb_kl`.
    pub fn degree2_jacobian(&self, a: usize, b: usize) -> [[f64; N]; N] {
        let (fa, fb, ja, jb) = (&self.f[a], &self.f[b], &self.jac[a], &self.jac[b]);
        let (ha, hb) = (&self.hess[a], &self.hess[b]);
        std::array::from_fn(|r| {
            std::array::from_fn(|l| {
                (0..N)
                    .map(|k| {
                        hb[r][k][l] * fa[k] + jb[r][k] * ja[k][l]
                            - ha[r][k][l] * fb[k]
                            - ja[r][k] * jb[k][l]
                    })
                    .sum()
            })
        })
    }

    /// `[[f_a, f_b], f_c] = Jac(f_c) g - Jac(g) f_c` with `g = [f_a, f_b]`.
    pub fn degree3(&self, a: usize, b: usize, c: usize) -> [f64; N] {
        let g = self.degree2(a, b);
        let jg = self.degree2_jacobian(a, b);
        let (jc_g, jg_fc) = (apply(&self.jac[c], &g), apply(&jg, &self.f[c]));
        std::array::from_fn(|r| jc_g[r] - jg_fc[r])
    }

    /// The frame's columns.
    pub fn frame(&self, columns: &[FrameColumn; N]) -> [[f64; N]; N] {
        columns.map(|c| match *c.letters() {
            [i] => self.f[i],
            [a, b] => self.degree2(a, b),
            [a, b, c] => self.degree3(a, b, c),
            _ => panic!("no second-order oracle for {c:?} (check_system_degree4 has one)"),
        })
    }
}
