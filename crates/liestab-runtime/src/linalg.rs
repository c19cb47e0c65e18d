//! LU factorisation with partial pivoting for `N x N` frames.
//!
//! nalgebra's `lu()` is only callable for a generic `const N` under the bound
//! `Const<N>: DimMin<Const<N>, Output = Const<N>>`, which would then leak into every generic
//! signature of the controller and the simulation; this is the same algorithm, on the stack.

use nalgebra::{SMatrix, SVector};

/// A factorised frame: `P F = L U`, stored in place.
pub(crate) struct Lu<const N: usize> {
    lu: SMatrix<f64, N, N>,
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factorises `f`; `None` if a pivot is exactly zero or not finite.
    pub(crate) fn new(f: &SMatrix<f64, N, N>) -> Option<Self> {
        let mut lu = *f;
        let mut perm: [usize; N] = std::array::from_fn(|i| i);
        for k in 0..N {
            let (p, pivot) = (k..N).map(|i| (i, lu[(i, k)].abs())).fold((k, -1.0), |best, c| {
                if c.1 > best.1 {
                    c
                } else {
                    best
                }
            });
            if !(pivot > 0.0 && pivot.is_finite()) {
                return None;
            }
            if p != k {
                lu.swap_rows(p, k);
                perm.swap(p, k);
            }
            let d = lu[(k, k)];
            for i in k + 1..N {
                let l = lu[(i, k)] / d;
                lu[(i, k)] = l;
                for j in k + 1..N {
                    lu[(i, j)] -= l * lu[(k, j)];
                }
            }
        }
        Some(Lu { lu, perm })
    }

    /// Ratio of the largest to the smallest pivot: a cheap estimate of the condition number.
    pub(crate) fn pivot_ratio(&self) -> f64 {
        let (lo, hi) = (0..N)
            .map(|i| self.lu[(i, i)].abs())
            .fold((f64::INFINITY, 0.0f64), |(lo, hi), d| (lo.min(d), hi.max(d)));
        if N == 0 {
            1.0
        } else {
            hi / lo
        }
    }

    /// Solves `F y = b`.
    pub(crate) fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let mut y: SVector<f64, N> = SVector::from_fn(|i, _| b[self.perm[i]]);
        for i in 0..N {
            for j in 0..i {
                y[i] -= self.lu[(i, j)] * y[j];
            }
        }
        for i in (0..N).rev() {
            for j in i + 1..N {
                y[i] -= self.lu[(i, j)] * y[j];
            }
            y[i] /= self.lu[(i, i)];
        }
        y
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_against_nalgebra() {
        let f = SMatrix::<f64, 4, 4>::from_fn(|i, j| {
            ((i * 7 + j * 3) % 5) as f64 - 1.5 + (i == j) as u8 as f64
        });
        let b = SVector::<f64, 4>::new(1.0, -2.0, 0.5, 3.0);
        let lu = Lu::new(&f).unwrap();
        let ours = lu.solve(&b);
        let theirs = f.lu().solve(&b).unwrap();
        assert!((ours - theirs).norm() < 1e-12, "{ours} vs {theirs}");
        assert!((f * ours - b).norm() < 1e-12);
        let singular = SMatrix::<f64, 2, 2>::new(1.0, 2.0, 2.0, 4.0);
        assert!(Lu::new(&singular).is_none_or(|lu| lu.pivot_ratio() > 1e15));
    }
}
