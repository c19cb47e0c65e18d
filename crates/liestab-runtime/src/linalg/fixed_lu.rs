//! The LU of a diagonal block whose size is a constant `S`, unrolled.
//!
//! It performs the general LU's operations (`block_lu::lu_solve`) in the same order, with the
//! same pivots and the same refusals, so that its results are bit for bit the same; only the
//! bookkeeping differs. With `S` and every step's column known when it is compiled, each loop
//! has a constant trip count and LLVM unrolls the whole factorisation into straight-line code,
//! which keeps the matrix in registers where the general LU goes through an index of rows.

use liestab_core::pivot_replaces;
pub(super) use liestab_core::MAX_UNROLLED_BLOCK as MAX_FIXED_BLOCK;

use crate::real::Real;

/// The solve of one diagonal block `m y = rhs` for the macro's emitted solve: the solution
/// and the smallest and largest pivot magnitude, as the controller's block LU finds them (bit
/// for bit). A block that the controller's LU refuses (a zero or non-finite pivot, a
/// non-finite solution) gives NaN entries, a smallest pivot of zero and an infinite largest
/// one, which the law refuses as a singular frame, as it refuses the controller's: the NaN
/// entries alone decide it (every check of the law sees them), the pivots make the condition
/// estimate infinite as well.
#[inline(always)]
pub fn solve_block<T: Real, const S: usize>(mut m: [[T; S]; S], mut y: [T; S]) -> ([T; S], T, T) {
    let solved = T::max_value().and_then(|max| lu_fixed(&mut m, &mut y, max));
    match solved {
        Some((lo, hi)) if y.iter().all(|v| v.is_finite()) => (y, lo, hi),
        _ => {
            let nan = T::zero() / T::zero();
            ([nan; S], T::zero(), T::one() / T::zero())
        }
    }
}

/// In-place LU with partial pivoting of `m`, solving `m y = rhs` (`y` holds `rhs` on entry and
/// the solution on return); returns the smallest and largest pivot magnitude, or `None` on a
/// zero or non-finite pivot. `max` starts the smallest magnitude (the type's largest value).
#[inline(always)]
pub(super) fn lu_fixed<T: Real, const S: usize>(
    m: &mut [[T; S]; S],
    y: &mut [T; S],
    max: T,
) -> Option<(T, T)> {
    const { assert!(S <= MAX_FIXED_BLOCK, "the steps below cover 8 columns") };
    let (mut lo, mut hi) = (max, T::zero());
    // One call per column: with `k` a literal, each step's loops have constant bounds.
    macro_rules! steps {
        ($($k:literal)*) => { $( if $k < S { eliminate(m, y, $k, &mut lo, &mut hi)?; } )* };
    }
    steps!(0 1 2 3 4 5 6 7);
    macro_rules! back {
        ($($i:literal)*) => { $( if $i < S { substitute(m, y, $i); } )* };
    }
    back!(7 6 5 4 3 2 1 0);
    Some((lo, hi))
}

/// Step `k` of the elimination: the pivot among rows `k..S` of column `k` (the first of the
/// largest magnitudes, as the general LU's `order.swap(p, k)` chooses it), exchanged into row
/// `k`, and the rows below reduced by it. Row `k` then keeps `1 / pivot` in column `k`.
#[inline(always)]
fn eliminate<T: Real, const S: usize>(
    m: &mut [[T; S]; S],
    y: &mut [T; S],
    k: usize,
    lo: &mut T,
    hi: &mut T,
) -> Option<()> {
    let mut p = k;
    let mut best = m[k][k].abs();
    for (i, row) in m.iter().enumerate().skip(k + 1) {
        let candidate = row[k].abs();
        if pivot_replaces(candidate, best) {
            p = i;
            best = candidate;
        }
    }
    exchange(m, y, k, p);
    let pivot = m[k][k];
    if !(pivot != T::zero() && pivot.is_finite()) {
        return None;
    }
    // The pivot is finite and non-zero here, so plain comparisons suffice.
    let magnitude = pivot.abs();
    if magnitude < *lo {
        *lo = magnitude;
    }
    if magnitude > *hi {
        *hi = magnitude;
    }
    let inv = T::one() / pivot;
    let (top, below) = m.split_at_mut(k + 1);
    let pivot_row = &top[k];
    let yk = y[k];
    for (row, yr) in below.iter_mut().zip(&mut y[k + 1..]) {
        let l = row[k] * inv;
        for (v, &u) in row[k + 1..].iter_mut().zip(&pivot_row[k + 1..]) {
            *v -= l * u;
        }
        *yr -= l * yk;
    }
    top[k][k] = inv;
    Some(())
}

/// Exchanges rows `k` and `p >= k` from column `k` on (the columns before are no longer read)
/// and their right-hand sides. By selection on every candidate row rather than by a branch:
/// which row wins varies from call to call, and a mispredicted branch costs more than the
/// selections.
#[inline(always)]
fn exchange<T: Real, const S: usize>(m: &mut [[T; S]; S], y: &mut [T; S], k: usize, p: usize) {
    let (top, below) = m.split_at_mut(k + 1);
    let (yt, yb) = y.split_at_mut(k + 1);
    for (i, (row, yi)) in below.iter_mut().zip(yb).enumerate() {
        let chosen = p == k + 1 + i;
        for (a, b) in top[k][k..].iter_mut().zip(&mut row[k..]) {
            let (x, z) = (*a, *b);
            *a = if chosen { z } else { x };
            *b = if chosen { x } else { z };
        }
        let (x, z) = (yt[k], *yi);
        yt[k] = if chosen { z } else { x };
        *yi = if chosen { x } else { z };
    }
}

/// Row `i` of the back substitution, in the general LU's order of terms.
#[inline(always)]
fn substitute<T: Real, const S: usize>(m: &[[T; S]; S], y: &mut [T; S], i: usize) {
    let (head, tail) = y.split_at_mut(i + 1);
    let mut acc = head[i];
    for (&u, &v) in m[i][i + 1..].iter().zip(tail.iter()) {
        acc -= u * v;
    }
    head[i] = acc * m[i][i];
}
