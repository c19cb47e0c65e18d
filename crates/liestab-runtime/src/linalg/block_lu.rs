//! Solving `F a = b` block by block, using the frame's structural zeros.
//!
//! The blocks come from [`BlockStructure`] (shared with the macro's symbolic solve); each
//! diagonal block is factorised with partial pivoting. A 6 x 6 pivoted LU is bound by its chain
//! of dependent divisions; independent small blocks are several times faster.

use liestab_core::{pivot_replaces, BlockStructure};
use nalgebra::{SMatrix, SVector};

use super::fixed_lu::{lu_fixed, MAX_FIXED_BLOCK};
use crate::real::Real;

/// The block structure of a frame, computed once when the controller is built.
#[derive(Clone, Copy, Debug)]
pub(crate) struct BlockPlan<const N: usize> {
    /// Rows and columns in solving order; block `k` is positions `ends[k-1]..ends[k]`.
    rows: [usize; N],
    cols: [usize; N],
    ends: [usize; N],
    blocks: usize,
}

impl<const N: usize> BlockPlan<N> {
    /// The plan for a structure (`pattern[i][j]`: entry `(i, j)` may be non-zero). A
    /// structurally singular pattern gets one dense block, which the solve then reports.
    pub(crate) fn new(pattern: &[[bool; N]; N]) -> Self {
        let dense = BlockPlan {
            rows: core::array::from_fn(|i| i),
            cols: core::array::from_fn(|i| i),
            ends: core::array::from_fn(|_| N),
            blocks: usize::from(N > 0),
        };
        let Ok(structure) = BlockStructure::new(N, |i, j| pattern[i][j]) else { return dense };
        let mut plan =
            BlockPlan { rows: [0; N], cols: [0; N], ends: [N; N], blocks: structure.len() };
        let mut p = 0;
        for (k, (rows, cols)) in structure.blocks().enumerate() {
            for (&r, &c) in rows.iter().zip(cols) {
                plan.rows[p] = r;
                plan.cols[p] = c;
                p += 1;
            }
            plan.ends[k] = p;
        }
        plan
    }

    /// Solves `F a = b`; `None` if a block is singular or the solution is not finite. Also
    /// returns the ratio of the largest to the smallest pivot over all blocks, the condition
    /// estimate. Blocks of up to [`MAX_FIXED_BLOCK`] rows go through the unrolled LU of their
    /// size, whose results are those of [`BlockPlan::solve_general`] bit for bit.
    #[inline]
    pub(crate) fn solve<T: Real>(
        &self,
        f: &SMatrix<T, N, N>,
        b: &SVector<T, N>,
    ) -> Option<(SVector<T, N>, T)> {
        self.solve_blocks::<T, true>(f, b)
    }

    /// [`BlockPlan::solve`] through the general LU alone (one loop for every block size): the
    /// smaller code, for what runs once per controller.
    #[inline]
    pub(crate) fn solve_general<T: Real>(
        &self,
        f: &SMatrix<T, N, N>,
        b: &SVector<T, N>,
    ) -> Option<(SVector<T, N>, T)> {
        self.solve_blocks::<T, false>(f, b)
    }

    #[inline(always)]
    fn solve_blocks<T: Real, const FIXED: bool>(
        &self,
        f: &SMatrix<T, N, N>,
        b: &SVector<T, N>,
    ) -> Option<(SVector<T, N>, T)> {
        let mut a = SVector::<T, N>::zeros();
        let max = T::max_value()?;
        let (mut lo, mut hi) = (max, T::zero());
        let mut start = 0;
        // Reused by every block of the general LU: only the top-left `s x s` is read, after
        // it is written.
        let mut m = [[T::zero(); N]; N];
        let mut y = [T::zero(); N];
        for &end in &self.ends[..self.blocks] {
            let s = end - start;
            let (lo_b, hi_b) = match s {
                1..=MAX_FIXED_BLOCK if FIXED => self.fixed_block(f, b, &mut a, start, s, max),
                _ => {
                    let lu = |m: &mut [[T; N]; N], y: &mut [T; N]| lu_solve(m, y, s, max);
                    self.block(f, b, &mut a, start, s, (&mut m, &mut y), lu)
                }
            }?;
            if lo_b < lo {
                lo = lo_b;
            }
            if hi_b > hi {
                hi = hi_b;
            }
            start = end;
        }
        let condition = if N == 0 { T::one() } else { hi / lo };
        Some((a, condition))
    }

    /// The block of `s` rows at `start` through the unrolled LU of its size. Not inlined, so
    /// that the general LU's loop keeps its own code (inlined where it was).
    #[inline(never)]
    fn fixed_block<T: Real>(
        &self,
        f: &SMatrix<T, N, N>,
        b: &SVector<T, N>,
        a: &mut SVector<T, N>,
        start: usize,
        s: usize,
        max: T,
    ) -> Option<(T, T)> {
        macro_rules! sizes {
            ($($s:literal)*) => {
                match s {
                    $($s if $s <= N => {
                        let (mut m, mut y) = ([[T::zero(); $s]; $s], [T::zero(); $s]);
                        let lu = |m: &mut _, y: &mut _| lu_fixed::<T, $s>(m, y, max);
                        self.block(f, b, a, start, $s, (&mut m, &mut y), lu)
                    })*
                    // Not reached: `solve_blocks` sends only these sizes.
                    _ => None,
                }
            };
        }
        sizes!(1 2 3 4 5 6 7 8)
    }

    /// Solves the block of `s` rows at `start` into `a`: its entries and right-hand side
    /// (less the columns solved before) gathered into the top-left of `scratch`, factorised by
    /// `lu`; `None` if `lu` refuses or the block's solution is not finite.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn block<T: Real, const W: usize>(
        &self,
        f: &SMatrix<T, N, N>,
        b: &SVector<T, N>,
        a: &mut SVector<T, N>,
        start: usize,
        s: usize,
        (m, y): (&mut [[T; W]; W], &mut [T; W]),
        lu: impl FnOnce(&mut [[T; W]; W], &mut [T; W]) -> Option<(T, T)>,
    ) -> Option<(T, T)> {
        for i in 0..s {
            let r = self.rows[start + i];
            for j in 0..s {
                m[i][j] = f[(r, self.cols[start + j])];
            }
            let mut acc = b[r];
            for q in 0..start {
                let c = self.cols[q];
                acc -= f[(r, c)] * a[c];
            }
            y[i] = acc;
        }
        let pivots = lu(m, y)?;
        for j in 0..s {
            if !y[j].is_finite() {
                return None;
            }
            a[self.cols[start + j]] = y[j];
        }
        Some(pivots)
    }

    /// Rows and columns in solving order.
    #[cfg(test)]
    pub(crate) fn order(&self) -> (&[usize; N], &[usize; N]) {
        (&self.rows, &self.cols)
    }

    /// Sizes of the diagonal blocks, in solving order.
    #[cfg(test)]
    pub(crate) fn block_sizes(&self) -> Vec<usize> {
        let mut start = 0;
        self.ends[..self.blocks]
            .iter()
            .map(|&e| {
                let s = e - start;
                start = e;
                s
            })
            .collect()
    }
}

/// In-place LU with partial pivoting of the top-left `s x s` of `m`, solving `m y = rhs`;
/// returns the smallest and largest pivot magnitude (`max` starts the smallest). Rows are
/// exchanged through an index rather than moved: moving rows that were just written element by
/// element stalls on store forwarding and cost more than the arithmetic.
#[inline(always)]
fn lu_solve<T: Real, const N: usize>(
    m: &mut [[T; N]; N],
    y: &mut [T; N],
    s: usize,
    max: T,
) -> Option<(T, T)> {
    let (mut lo, mut hi) = (max, T::zero());
    let mut order: [usize; N] = core::array::from_fn(|i| i);
    for k in 0..s {
        let mut p = k;
        for i in k + 1..s {
            if pivot_replaces(m[order[i]][k].abs(), m[order[p]][k].abs()) {
                p = i;
            }
        }
        order.swap(p, k);
        let pk = order[k];
        let pivot = m[pk][k];
        if !(pivot != T::zero() && pivot.is_finite()) {
            return None;
        }
        // The pivot is finite and non-zero here, so plain comparisons suffice.
        let magnitude = pivot.abs();
        if magnitude < lo {
            lo = magnitude;
        }
        if magnitude > hi {
            hi = magnitude;
        }
        let inv = T::one() / pivot;
        let yk = y[pk];
        for &r in &order[k + 1..s] {
            let l = m[r][k] * inv;
            // Indexes two rows of `m` at once, which an iterator cannot borrow.
            #[allow(clippy::needless_range_loop)]
            for j in k + 1..s {
                let v = m[pk][j];
                m[r][j] -= l * v;
            }
            y[r] -= l * yk;
        }
        m[pk][k] = inv;
    }
    let mut out = [T::zero(); N];
    for i in (0..s).rev() {
        let r = order[i];
        let mut acc = y[r];
        for j in i + 1..s {
            acc -= m[r][j] * out[j];
        }
        out[i] = acc * m[r][i];
    }
    y[..s].copy_from_slice(&out[..s]);
    Some((lo, hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xorshift(s: &mut u64) -> f64 {
        *s ^= *s << 13;
        *s ^= *s >> 7;
        *s ^= *s << 17;
        (*s >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn block_solve_matches_nalgebra_on_random_sparse_matrices() {
        let mut s = 0x1234_5678_9abc_def1u64;
        let mut blocky = 0;
        for _ in 0..2000 {
            let density = 0.15 + 0.6 * xorshift(&mut s);
            let pattern: [[bool; 6]; 6] = core::array::from_fn(|i| {
                core::array::from_fn(|j| i == j || xorshift(&mut s) < density)
            });
            // Scramble rows and columns so that the structure is not already triangular.
            let f = SMatrix::<f64, 6, 6>::from_fn(|i, j| {
                let (r, c) = ((i * 5 + 1) % 6, (j * 5 + 3) % 6);
                if pattern[r][c] {
                    4.0 * xorshift(&mut s) - 2.0
                } else {
                    0.0
                }
            });
            let pat: [[bool; 6]; 6] =
                core::array::from_fn(|i| core::array::from_fn(|j| f[(i, j)] != 0.0));
            let plan = BlockPlan::new(&pat);
            blocky += usize::from(plan.blocks > 1);
            let b = SVector::<f64, 6>::from_fn(|_, _| xorshift(&mut s) - 0.5);
            match (plan.solve(&f, &b), f.lu().solve(&b)) {
                (Some((a, _)), Some(reference)) => {
                    let scale = 1.0 + reference.norm();
                    assert!(
                        (a - reference).norm() < 1e-8 * scale * (1.0 + f.norm() * reference.norm()),
                        "{f} {a} {reference}"
                    );
                }
                (None, Some(reference)) => {
                    // Only an (almost) singular matrix may be refused.
                    assert!(
                        f.determinant().abs() < 1e-12 || reference.iter().any(|v| !v.is_finite()),
                        "{f}"
                    );
                }
                _ => {}
            }
        }
        assert!(blocky > 200, "only {blocky} matrices had several blocks");
    }

    #[test]
    fn underwater_frame_splits_into_three_blocks() {
        // Columns f1, f2, f3, f4, [f1, f3], [f1, f4]; rows x1..x6.
        let t = true;
        let f = false;
        let pattern = [
            [t, f, f, f, t, t],
            [t, f, f, f, t, t],
            [t, f, f, f, t, t],
            [f, t, t, t, f, f],
            [f, f, t, t, f, f],
            [f, f, t, t, f, f],
        ];
        let mut sizes = BlockPlan::new(&pattern).block_sizes();
        sizes.sort();
        assert_eq!(sizes, [1, 2, 3]);
    }
}
