//! The solve of `F(x) a = b` planned at compile time: the frame's block-triangular structure
//! and, for a small diagonal block, its inverse as adjugate over determinant, expanded and
//! simplified symbolically; every other block is left to the runtime's unrolled LU.
//!
//! The block structure is the runtime's ([`BlockStructure`], from `liestab-core`), so each
//! block's rows and columns are in the runtime's order and the pivots that the emitted code
//! reports are those the runtime's LU with partial pivoting finds.
//!
//! A block is inverted symbolically when it has at most [`MAX_SYMBOLIC_BLOCK`] rows, its
//! determinant and cofactors expand into at most [`MAX_TERMS`](crate::solve::MAX_TERMS) terms
//! each and every number in them is a finite `f64`; products of sums are multiplied out so that
//! the Pythagorean folding of [`Graph::sum`] applies (the underwater vehicle's rotation block has
//! determinant `-1`, its Euler-rate block `1 / cos x5`). Every other block of up to
//! [`MAX_UNROLLED_BLOCK`] rows is left to the runtime's unrolled LU, called on the emitted
//! entries, which forms no determinant. A frame with a larger block is not specialised: the
//! controller's general LU solves it.

use liestab_core::{BlockStructure, MAX_UNROLLED_BLOCK};

use super::inverse::invert;
use crate::expr::{Graph, Id};

/// Largest diagonal block that is inverted symbolically.
pub const MAX_SYMBOLIC_BLOCK: usize = 3;

/// One diagonal block of `F`.
#[derive(Clone, Debug)]
pub struct Block {
    /// Rows of `F`, in the runtime's order within the block.
    pub rows: Vec<usize>,
    /// Columns of `F` (unknowns), in the runtime's order within the block.
    pub cols: Vec<usize>,
    /// `entries[i][j] = F[rows[i], cols[j]]`.
    pub entries: Vec<Vec<Id>>,
    /// The inverse, for a block of at most [`MAX_SYMBOLIC_BLOCK`] rows whose inverse stays
    /// small and finite; `None` for any other, which the emitted code solves with the
    /// runtime's unrolled LU.
    pub inverse: Option<Inverse>,
}

/// A block's inverse as adjugate over determinant, simplified.
#[derive(Clone, Debug)]
pub struct Inverse {
    /// The block's determinant.
    pub det: Id,
    /// `1 / det`.
    pub inv_det: Id,
    /// `adj[j][i]`: the cofactor of entry `(i, j)`, so that `a_j = inv_det * sum_i adj[j][i] y_i`.
    pub adj: Vec<Vec<Id>>,
}

/// Why a frame's solve is left to the runtime.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Unsupported {
    /// The pattern has no perfect matching (structurally singular).
    StructurallySingular,
    /// A diagonal block with this many rows, more than [`MAX_UNROLLED_BLOCK`].
    TooLarge(usize),
}

/// The solve of `F a = b`: diagonal blocks in solving order (each block only needs unknowns
/// of earlier blocks).
#[derive(Clone, Debug)]
pub struct SolvePlan {
    /// The blocks, in solving order.
    pub blocks: Vec<Block>,
}

/// Plans the solve of the frame `columns[j][i] = F[i, j]`, adding determinants and cofactors
/// to `g`.
pub fn plan(g: &mut Graph, columns: &[Vec<Id>]) -> Result<SolvePlan, Unsupported> {
    let n = columns.len();
    let pattern: Vec<Vec<bool>> =
        (0..n).map(|i| (0..n).map(|j| !g.is_zero(columns[j][i])).collect()).collect();
    let structure = block_structure(&pattern).ok_or(Unsupported::StructurallySingular)?;
    let mut blocks = Vec::with_capacity(structure.len());
    for (rows, cols) in structure {
        let s = rows.len();
        if s > MAX_UNROLLED_BLOCK {
            return Err(Unsupported::TooLarge(s));
        }
        let entries: Vec<Vec<Id>> =
            rows.iter().map(|&r| cols.iter().map(|&c| columns[c][r]).collect()).collect();
        let inverse = if s <= MAX_SYMBOLIC_BLOCK { inverse_of(g, &entries) } else { None };
        blocks.push(Block { rows, cols, entries, inverse });
    }
    Ok(SolvePlan { blocks })
}

/// The inverse of a small block; `None` when its expansion blows up past
/// [`MAX_TERMS`](crate::solve::MAX_TERMS) or a number in it is not a finite `f64` (a product of
/// large entries overflowed, where the LU's divisions do not).
fn inverse_of(g: &mut Graph, entries: &[Vec<Id>]) -> Option<Inverse> {
    let (det, adj) = invert(g, entries)?;
    let inv_det = g.powi(det, -1);
    let formed: Vec<Id> = [det, inv_det].into_iter().chain(adj.iter().flatten().copied()).collect();
    (!g.has_non_finite(&formed)).then_some(Inverse { det, inv_det, adj })
}

/// The diagonal blocks `(rows, cols)` of a pattern in block-triangular solving order, as the
/// runtime finds them ([`BlockStructure`]); `None` without a perfect matching or beyond
/// [`liestab_core::MAX_STATES`] rows.
pub fn block_structure(pattern: &[Vec<bool>]) -> Option<Vec<(Vec<usize>, Vec<usize>)>> {
    let structure = BlockStructure::new(pattern.len(), |i, j| pattern[i][j]).ok()?;
    Some(structure.blocks().map(|(rows, cols)| (rows.to_vec(), cols.to_vec())).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expand_str;
    use crate::expr::eval::eval;
    use crate::rng::Sampler;
    use crate::solve::inverse;
    use crate::System;

    fn system(attr: &str) -> System {
        expand_str(attr, "struct S;").map(|e| e.system).expect("expands")
    }

    fn inverse(b: &Block) -> &Inverse {
        b.inverse.as_ref().expect("a block of at most 3 rows is inverted")
    }

    fn planned(sys: &System) -> (Graph, Result<SolvePlan, Unsupported>) {
        let mut g = sys.graph.clone();
        let cols: Vec<Vec<Id>> = sys.columns.iter().map(|c| c.entries.clone()).collect();
        let p = plan(&mut g, &cols);
        (g, p)
    }

    /// Every block's `inv_det * adj` times the block is the identity, and `det` is the
    /// determinant (Leibniz), at random states: catches a flipped sign or a swapped cofactor.
    fn check_inverses(sys: &System, g: &Graph, p: &SolvePlan) {
        let mut rng = Sampler::default();
        for _ in 0..20 {
            let x = rng.state(sys.state.len(), 1.0);
            let params = rng.params(sys.params.len());
            let val = |id: Id| eval(g, &[id], &x, &params)[0];
            for b in &p.blocks {
                let s = b.rows.len();
                let m: Vec<Vec<f64>> =
                    b.entries.iter().map(|r| r.iter().map(|&e| val(e)).collect()).collect();
                let det = match s {
                    1 => m[0][0],
                    2 => m[0][0] * m[1][1] - m[0][1] * m[1][0],
                    _ => {
                        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
                    }
                };
                assert!((val(inverse(b).det) - det).abs() < 1e-12 * (1.0 + det.abs()));
                assert!((val(inverse(b).inv_det) * det - 1.0).abs() < 1e-12);
                for (j, adj) in inverse(b).adj.iter().enumerate() {
                    for k in 0..s {
                        let v: f64 =
                            adj.iter().zip(&m).map(|(&c, row)| val(c) * row[k]).sum::<f64>()
                                * val(inverse(b).inv_det);
                        let want = if j == k { 1.0 } else { 0.0 };
                        assert!((v - want).abs() < 1e-12, "block {:?}: ({j}, {k}) = {v}", b.rows);
                    }
                }
            }
        }
    }

    #[test]
    fn underwater_blocks_have_the_closed_form_inverses() {
        let sys = system(include_str!("../../tests/data/underwater.txt"));
        let (g, p) = planned(&sys);
        let p = p.expect("specialised");
        let sizes: Vec<usize> = p.blocks.iter().map(|b| b.rows.len()).collect();
        assert_eq!(sizes, [3, 2, 1]);
        // The rotation block (rows x1..x3; columns [f1, f4], [f1, f3], f1 in the runtime's
        // order) has the constant determinant -1, and each cofactor is one entry of the
        // rotation with its sign: the inverse is (minus) the transpose, with no arithmetic.
        let rot = &p.blocks[0];
        assert_eq!(rot.rows, [0, 1, 2]);
        assert_eq!(rot.cols, [5, 4, 0]);
        assert_eq!(g.as_const(inverse(rot).det), Some(-1.0));
        for j in 0..3 {
            for i in 0..3 {
                let minus_entry = g.clone().neg(rot.entries[i][j]);
                assert_eq!(inverse(rot).adj[j][i], minus_entry, "cofactor ({i}, {j})");
            }
        }
        // The Euler-rate block (rows x5, x6; columns f4, f3): det = -1 / cos x5, so that
        // 1 / det = -cos x5 needs no division.
        let euler = &p.blocks[1];
        assert_eq!(euler.rows, [4, 5]);
        let mut g2 = g.clone();
        let x5 = g2.var(4);
        let c5 = g2.func(crate::Func::Cos, x5);
        assert_eq!(inverse(euler).inv_det, g2.neg(c5));
        // Row x4 with f2 = e4 last, det 1.
        assert_eq!(p.blocks[2].rows, [3]);
        assert_eq!(p.blocks[2].cols, [1]);
        assert_eq!(g.as_const(inverse(&p.blocks[2]).det), Some(1.0));
        check_inverses(&sys, &g, &p);
    }

    #[test]
    fn car_frame_is_triangular_with_unit_determinants() {
        let sys = system(include_str!("../../tests/data/car.txt"));
        let (g, p) = planned(&sys);
        let p = p.expect("specialised");
        // det F = -1 (the notes); the blocks' determinants multiply to it up to the sign of
        // the permutation, and every one is a constant.
        let product: f64 =
            p.blocks.iter().map(|b| g.as_const(inverse(b).det).expect("constant")).product();
        assert_eq!(product.abs(), 1.0);
        check_inverses(&sys, &g, &p);
    }

    #[test]
    fn dense_blocks_and_blow_ups_go_to_the_unrolled_lu_up_to_its_size() {
        // The stress system's dense frame: one 8 x 8 block, the largest the emitted solve
        // hands to the runtime's unrolled LU (no inverse formed).
        let stress = system(include_str!("../../tests/data/stress.txt"));
        let p = planned(&stress).1.expect("specialised");
        let sizes: Vec<(usize, bool)> =
            p.blocks.iter().map(|b| (b.rows.len(), b.inverse.is_some())).collect();
        assert_eq!(sizes, [(8, false)]);
        // Nine states, every entry of every field nonzero: one 9 x 9 block, too large.
        let fields: Vec<String> = (1..=9)
            .map(|i| {
                let entries: Vec<String> = (1..=9)
                    .map(|j| format!("{} + 0.1 * cos(x{j})", if i == j { 2 } else { 0 }))
                    .collect();
                format!("f{i}: [{}]", entries.join(", "))
            })
            .collect();
        let names: Vec<String> = (1..=9).map(|i| format!("f{i}")).collect();
        let states: Vec<String> = (1..=9).map(|j| format!("x{j}")).collect();
        let nine = system(&format!(
            "state = [{}], fields = {{ {} }}, frame = [{}]",
            states.join(", "),
            fields.join(", "),
            names.join(", ")
        ));
        assert_eq!(planned(&nine).1.err(), Some(Unsupported::TooLarge(9)));
        // A 3 x 3 block of sums of many products: the cofactors multiply out past the limit.
        let terms = |v: &str| {
            (1..12)
                .map(|k| format!("sin({k} * {v}) * cos(x2 + {k})"))
                .collect::<Vec<_>>()
                .join(" + ")
        };
        let attr = format!(
            "state = [x1, x2, x3], fields = {{ a: [1 + {}, {}, {}], b: [{}, 1 + {}, {}], c: [{}, {}, 1 + {}] }}, frame = [a, b, c]",
            terms("x1"), terms("x2"), terms("x3"), terms("x3"), terms("x1"), terms("x2"),
            terms("x2"), terms("x3"), terms("x1")
        );
        let sys = system(&attr);
        // The LU takes it instead.
        let p = planned(&sys).1.expect("specialised");
        assert_eq!(p.blocks.len(), 1);
        assert!(p.blocks[0].inverse.is_none());
    }

    #[test]
    fn blocks_of_long_sums_keep_their_minors_as_written() {
        // The two-trailer robot with the paper's constants: its blocks of degree-2 to degree-4
        // brackets multiply out into several times the operations of their minors as written,
        // which the plan therefore keeps.
        let sys = system(
            "state = [x1, x2, x3, x4, x5], fields = { f1: [cos(x3), sin(x3), 0, sin(x3 - x4), \
             sin(x3 - x5) - 1.1 * sin(x3 - x4) * cos(x4 - x5)], f2: [0, 0, 1, -0.1 * cos(x3 - x4), \
             0.11 * cos(x3 - x4) * cos(x4 - x5) - 0.1 * cos(x3 - x5)] }, \
             frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]]",
        );
        let (g, p) = planned(&sys);
        let p = p.expect("specialised");
        let (mut chosen, mut multiplied_out) = (0, 0);
        for b in p.blocks.iter().filter(|b| b.rows.len() > 1) {
            chosen += inverse::cost(&g, &b.entries, &(inverse(b).det, inverse(b).adj.clone()));
            let mut g2 = sys.graph.clone();
            let expanded = inverse::invert_expanded(&mut g2, &b.entries).expect("expands");
            multiplied_out += inverse::cost(&g2, &b.entries, &expanded);
        }
        assert!(2 * chosen < multiplied_out, "{chosen} against {multiplied_out} operations");
        check_inverses(&sys, &g, &p);
    }

    #[test]
    fn blocks_whose_inverse_overflows_go_to_the_unrolled_lu() {
        // det = 1e400 (cos^2 + sin^2) overflows: an inverse would divide by infinity, the LU
        // divides by entries of 1e200.
        let sys = system(
            "state = [x1, x2], fields = { a: [1e200 * cos(x2), 1e200 * sin(x2)], b: [-1e200 * sin(x2), 1e200 * cos(x2)] }, frame = [a, b]",
        );
        let p = planned(&sys).1.expect("specialised");
        let inverted: Vec<bool> = p.blocks.iter().map(|b| b.inverse.is_some()).collect();
        assert_eq!(inverted, [false]);
    }

    #[test]
    fn block_structure_orders_blocks_for_substitution() {
        // Lower triangular: x0 first, then x1 (needs x0), then x2 (needs both).
        let t = true;
        let f = false;
        let pattern = vec![vec![t, f, f], vec![t, t, f], vec![t, t, t]];
        let blocks = block_structure(&pattern).expect("matching");
        let cols: Vec<Vec<usize>> = blocks.iter().map(|b| b.1.clone()).collect();
        assert_eq!(cols, [vec![0], vec![1], vec![2]]);
        // No perfect matching: a zero column.
        let singular = vec![vec![t, f], vec![t, f]];
        assert!(block_structure(&singular).is_none());
    }
}
