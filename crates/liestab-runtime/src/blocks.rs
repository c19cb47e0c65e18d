//! Solving `F a = b` block by block, using the frame's structural zeros.
//!
//! Frames of nonholonomic systems are sparse (the underwater vehicle's splits into a 3 x 3, a
//! 2 x 2 and a 1 x 1 block). Permuting `F` to block triangular form (a perfect matching of rows
//! to columns, then the strongly connected components of the dependency graph) is exact: it uses
//! only entries that are identically zero, which the macro knows. Each diagonal block is then
//! factorised with partial pivoting. A 6 x 6 pivoted LU is bound by its chain of dependent
//! divisions; independent small blocks are several times faster.

use nalgebra::{SMatrix, SVector};

use crate::Real;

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
        let Some(row_of_col) = perfect_matching(pattern) else { return dense };
        // Unknown `c` depends on unknown `d` if the row matched to `c` involves `d`.
        let deps: [[bool; N]; N] =
            core::array::from_fn(|c| core::array::from_fn(|d| d != c && pattern[row_of_col[c]][d]));
        let (cols, ends, blocks) = tarjan(&deps);
        BlockPlan { rows: core::array::from_fn(|p| row_of_col[cols[p]]), cols, ends, blocks }
    }

    /// Solves `F a = b`; `None` if a block is singular or the solution is not finite. Also
    /// returns the ratio of the largest
    /// to the smallest pivot over all blocks, the condition estimate.
    #[inline]
    pub(crate) fn solve<T: Real>(
        &self,
        f: &SMatrix<T, N, N>,
        b: &SVector<T, N>,
    ) -> Option<(SVector<T, N>, T)> {
        let mut a = SVector::<T, N>::zeros();
        let (mut lo, mut hi) = (T::max_value()?, T::zero());
        let mut start = 0;
        // Reused by every block: only the top-left `s x s` is read, after it is written.
        let mut m = [[T::zero(); N]; N];
        let mut y = [T::zero(); N];
        for &end in &self.ends[..self.blocks] {
            let s = end - start;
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
            let (lo_b, hi_b) = lu_solve(&mut m, &mut y, s)?;
            if lo_b < lo {
                lo = lo_b;
            }
            if hi_b > hi {
                hi = hi_b;
            }
            for j in 0..s {
                if !y[j].is_finite() {
                    return None;
                }
                a[self.cols[start + j]] = y[j];
            }
            start = end;
        }
        let condition = if N == 0 { T::one() } else { hi / lo };
        Some((a, condition))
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
/// returns the smallest and largest pivot magnitude. Rows are exchanged through an index
/// rather than moved: moving rows that were just written element by element stalls on store
/// forwarding and cost more than the arithmetic.
#[inline]
fn lu_solve<T: Real, const N: usize>(
    m: &mut [[T; N]; N],
    y: &mut [T; N],
    s: usize,
) -> Option<(T, T)> {
    let (mut lo, mut hi) = (T::max_value()?, T::zero());
    let mut order: [usize; N] = core::array::from_fn(|i| i);
    for k in 0..s {
        let mut p = k;
        for i in k + 1..s {
            if m[order[i]][k].abs() > m[order[p]][k].abs() {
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

/// `row_of_col[c]`: a row matched to each column with a structural non-zero (Kuhn's augmenting
/// paths), if a perfect matching exists.
fn perfect_matching<const N: usize>(pattern: &[[bool; N]; N]) -> Option<[usize; N]> {
    fn augment<const N: usize>(
        c: usize,
        pattern: &[[bool; N]; N],
        seen: &mut [bool; N],
        col_of_row: &mut [Option<usize>; N],
    ) -> bool {
        for r in 0..N {
            if pattern[r][c] && !seen[r] {
                seen[r] = true;
                if col_of_row[r].is_none_or(|c2| augment(c2, pattern, seen, col_of_row)) {
                    col_of_row[r] = Some(c);
                    return true;
                }
            }
        }
        false
    }
    let mut col_of_row: [Option<usize>; N] = [None; N];
    for c in 0..N {
        if !augment(c, pattern, &mut [false; N], &mut col_of_row) {
            return None;
        }
    }
    let mut row_of_col = [0; N];
    for (r, c) in col_of_row.iter().enumerate() {
        row_of_col[(*c)?] = r;
    }
    Some(row_of_col)
}

/// Strongly connected components of `deps` (`deps[c][d]`: `c` needs `d`), each component after
/// every component it needs (Tarjan's algorithm emits them in that order): the vertices in that
/// order, the end of each component in it, and the number of components.
fn tarjan<const N: usize>(deps: &[[bool; N]; N]) -> ([usize; N], [usize; N], usize) {
    struct State<const N: usize> {
        index: [Option<usize>; N],
        low: [usize; N],
        on_stack: [bool; N],
        stack: [usize; N],
        depth: usize,
        next: usize,
        order: [usize; N],
        placed: usize,
        ends: [usize; N],
        components: usize,
    }
    fn visit<const N: usize>(v: usize, deps: &[[bool; N]; N], st: &mut State<N>) {
        st.index[v] = Some(st.next);
        st.low[v] = st.next;
        st.next += 1;
        // Each vertex is pushed once, so the stack never holds more than N.
        st.stack[st.depth] = v;
        st.depth += 1;
        st.on_stack[v] = true;
        for w in 0..N {
            if !deps[v][w] {
                continue;
            }
            match st.index[w] {
                None => {
                    visit(w, deps, st);
                    st.low[v] = st.low[v].min(st.low[w]);
                }
                Some(iw) if st.on_stack[w] => st.low[v] = st.low[v].min(iw),
                Some(_) => {}
            }
        }
        if Some(st.low[v]) == st.index[v] {
            while st.depth > 0 {
                st.depth -= 1;
                let w = st.stack[st.depth];
                st.on_stack[w] = false;
                st.order[st.placed] = w;
                st.placed += 1;
                if w == v {
                    break;
                }
            }
            st.ends[st.components] = st.placed;
            st.components += 1;
        }
    }
    let mut st = State {
        index: [None; N],
        low: [0; N],
        on_stack: [false; N],
        stack: [0; N],
        depth: 0,
        next: 0,
        order: [0; N],
        placed: 0,
        ends: [N; N],
        components: 0,
    };
    for v in 0..N {
        if st.index[v].is_none() {
            visit(v, deps, &mut st);
        }
    }
    (st.order, st.ends, st.components)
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
