//! The unrolled LU of small blocks against the general LU: the same solutions bit for bit, the
//! same condition estimates and the same refusals, on random and adversarial matrices (pivot
//! ties, exact and near singularity, NaN and infinite entries, overflow), dense and
//! block-triangular.

use nalgebra::{SMatrix, SVector};

use super::block_lu::BlockPlan;
use super::fixed_lu::solve_block;
use crate::real::Real;

/// A small deterministic generator (xorshift).
struct Gen(u64);

impl Gen {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n - 1)
    }

    /// An entry of kind `kind`: uniform, a small integer (ties and exact cancellations), a
    /// wide magnitude (overflow and underflow), or now and then NaN or infinite.
    fn entry(&mut self, kind: usize) -> f64 {
        match kind {
            0 => 4.0 * self.unit() - 2.0,
            1 => self.below(5) as f64 - 2.0,
            2 => (2.0 * self.unit() - 1.0) * 10f64.powi(self.below(601) as i32 - 300),
            _ => match self.below(40) {
                0 => f64::NAN,
                1 => f64::INFINITY,
                2 => f64::NEG_INFINITY,
                _ => 4.0 * self.unit() - 2.0,
            },
        }
    }
}

/// Both solves of `F a = b`, compared bit for bit; returns whether they refused.
fn agree<T: Real, const N: usize>(
    plan: &BlockPlan<N>,
    f: &SMatrix<T, N, N>,
    b: &SVector<T, N>,
) -> bool {
    let (fast, general) = (plan.solve(f, b), plan.solve_general(f, b));
    match (fast, general) {
        (Some((a, c)), Some((g, d))) => {
            let bits = |v: &T| format!("{v:?}");
            assert!(a.iter().map(bits).eq(g.iter().map(bits)), "{f} {b}: {a} vs {g}");
            assert_eq!(format!("{c:?}"), format!("{d:?}"), "{f}: condition");
            false
        }
        (None, None) => true,
        (a, g) => panic!("{f} {b}: unrolled {a:?}, general {g:?}"),
    }
}

/// Rank-deficient or nearly so: one row replaced by a multiple of another, perturbed by `tiny`.
fn degrade<const N: usize>(f: &mut SMatrix<f64, N, N>, g: &mut Gen, tiny: f64) {
    let (r, q) = (g.below(N), g.below(N));
    let scale = g.entry(1);
    for j in 0..N {
        f[(r, j)] = scale * f[(q, j)] + tiny * f[(r, j)];
    }
}

/// `count` matrices of every kind, with `pattern` (true: dense) zeroing the rest; returns how
/// many were refused.
fn sweep<const N: usize>(seed: u64, count: usize, sparse: bool) -> usize {
    let mut g = Gen(seed);
    let mut refused = 0;
    for case in 0..count {
        let kind = case % 4;
        let density = 0.1 + 0.5 * g.unit();
        let keep: [[bool; N]; N] = core::array::from_fn(|i| {
            core::array::from_fn(|j| !sparse || i == j || g.unit() < density)
        });
        let mut f =
            SMatrix::<f64, N, N>::from_fn(|i, j| if keep[i][j] { g.entry(kind) } else { 0.0 });
        match case % 7 {
            0 => degrade(&mut f, &mut g, 0.0),
            1 => degrade(&mut f, &mut g, 1e-14),
            _ => {}
        }
        let pattern = core::array::from_fn(|i| core::array::from_fn(|j| keep[i][j]));
        let plan = BlockPlan::new(&pattern);
        let b = SVector::<f64, N>::from_fn(|_, _| g.entry(kind.min(2)));
        refused += usize::from(agree(&plan, &f, &b));
        let (f32s, b32) = (f.map(|v| v as f32), b.map(|v| v as f32));
        agree(&plan, &f32s, &b32);
    }
    refused
}

#[test]
fn unrolled_blocks_match_the_general_lu_bit_for_bit_on_dense_matrices() {
    for refused in [
        sweep::<1>(1, 400, false),
        sweep::<2>(2, 2000, false),
        sweep::<3>(3, 2000, false),
        sweep::<4>(4, 2000, false),
        sweep::<5>(5, 2000, false),
        sweep::<6>(6, 2000, false),
        sweep::<7>(7, 2000, false),
        sweep::<8>(8, 2000, false),
    ] {
        // Both kinds of outcome occur, so that both are compared.
        assert!(refused > 50 && refused < 1500, "{refused} refused");
    }
}

/// `solve_block` (the emitted solve's entry point) on `count` dense matrices of every kind,
/// gathered in the plan's order as the emitted code gathers them, against the general LU:
/// the same solution and condition estimate bit for bit, and where the general LU refuses,
/// NaN with a zero smallest and an infinite largest pivot. Returns how many were refused.
fn emitted_sweep<const N: usize>(seed: u64, count: usize) -> usize {
    let mut g = Gen(seed);
    let plan = BlockPlan::new(&[[true; N]; N]);
    let (rows, cols) = plan.order();
    let bits = |v: f64| format!("{v:?}");
    let mut refused = 0;
    for case in 0..count {
        let kind = case % 4;
        let mut f = SMatrix::<f64, N, N>::from_fn(|_, _| g.entry(kind));
        match case % 7 {
            0 => degrade(&mut f, &mut g, 0.0),
            1 => degrade(&mut f, &mut g, 1e-14),
            _ => {}
        }
        let b = SVector::<f64, N>::from_fn(|_, _| g.entry(kind.min(2)));
        let m = core::array::from_fn(|i| core::array::from_fn(|j| f[(rows[i], cols[j])]));
        let (y, lo, hi) = solve_block::<f64, N>(m, core::array::from_fn(|i| b[rows[i]]));
        match plan.solve_general(&f, &b) {
            Some((a, condition)) => {
                for (j, &c) in cols.iter().enumerate() {
                    assert_eq!(bits(y[j]), bits(a[c]), "{f} {b}");
                }
                assert_eq!(bits(hi / lo), bits(condition), "{f}");
            }
            None => {
                assert!(y.iter().all(|v| v.is_nan()) && lo == 0.0 && hi == f64::INFINITY, "{f}");
                refused += 1;
            }
        }
    }
    refused
}

#[test]
fn the_emitted_solves_entry_point_is_the_general_lu_bit_for_bit() {
    for refused in [
        emitted_sweep::<1>(31, 400),
        emitted_sweep::<3>(33, 1000),
        emitted_sweep::<4>(34, 2000),
        emitted_sweep::<5>(35, 2000),
        emitted_sweep::<6>(36, 2000),
        emitted_sweep::<7>(37, 2000),
        emitted_sweep::<8>(38, 2000),
    ] {
        assert!(refused > 50 && refused < 1500, "{refused} refused");
    }
}

#[test]
fn unrolled_blocks_match_the_general_lu_bit_for_bit_on_block_triangular_matrices() {
    let mut sizes = [0usize; 13];
    let mut g = Gen(0x5eed);
    for _ in 0..300 {
        let density = 0.05 + 0.3 * g.unit();
        let pattern: [[bool; 12]; 12] =
            core::array::from_fn(|i| core::array::from_fn(|j| i == j || g.unit() < density));
        for s in BlockPlan::new(&pattern).block_sizes() {
            sizes[s] += 1;
        }
    }
    // Sizes from 1 to beyond the unrolled ones (the general LU's) all occur.
    assert!(sizes[1..=9].iter().all(|&c| c > 0), "{sizes:?}");
    for (n, refused) in [
        (6, sweep::<6>(16, 3000, true)),
        (9, sweep::<9>(19, 3000, true)),
        (12, sweep::<12>(22, 3000, true)),
    ] {
        assert!(refused > 50 && refused < 2500, "n = {n}: {refused} refused");
    }
}

#[test]
fn ties_take_the_first_row_as_the_general_lu() {
    // Column 0's pivot is row 2; in column 1 rows 0 and 1 then tie (both 2 after the
    // elimination): the first wins. The other choice rounds the solution's first entry
    // differently (-0.14444444444444446).
    let f = SMatrix::<f64, 3, 3>::from_row_slice(&[
        1.0, 1.0, 2.0, //
        -1.0, 2.0, -2.0, //
        -2.0, 2.0, -1.0,
    ]);
    let b = SVector::<f64, 3>::new(0.3, 0.1, 0.4);
    let plan = BlockPlan::new(&[[true; 3]; 3]);
    assert!(!agree(&plan, &f, &b));
    let (a, condition) = plan.solve(&f, &b).expect("regular");
    assert_eq!(a[0], -0.1444444444444445);
    assert_eq!(condition, 2.0);
    let reference = f.lu().solve(&b).expect("regular");
    assert!((a - reference).norm() < 1e-15, "{a} {reference}");
}
