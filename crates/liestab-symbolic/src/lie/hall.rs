//! The Hall basis of brackets up to degree 3: the columns that `frame = auto` may choose.
//!
//! Among all brackets of the fields, a Hall basis keeps one representative of every
//! independent direction of the free Lie algebra: antisymmetry (`[a, b] = -[b, a]`,
//! `[a, a] = 0`) removes `[f_j, f_i]` for `j >= i`, and the Jacobi identity
//! (`[[a, b], c] + [[b, c], a] + [[c, a], b] = 0`) removes `[[f_i, f_j], f_k]` for `k < i`.
//! Relations particular to the system (a bracket that vanishes or lies in the span of others)
//! are found numerically afterwards.

use liestab_core::FrameColumn;

/// The highest degree of a frame column that the paper's control law supports: 3, the bracket
/// `[[f_a, f_b], f_c]` (a [`FrameColumn`] can hold up to [`liestab_core::MAX_DEGREE`]).
pub const MAX_FRAME_DEGREE: usize = 3;

/// The Hall basis elements of degree `d` (1 to 3) over `m` fields, in Hall order: `f_i` by
/// index; `[f_i, f_j]` with `i < j`, lexicographically; `[[f_i, f_j], f_k]` with `i < j` and
/// `k >= i`, lexicographically in `(i, j, k)`.
pub fn hall_basis(m: usize, d: usize) -> Vec<FrameColumn> {
    let mut out = Vec::new();
    match d {
        1 => out.extend((0..m).map(FrameColumn::field)),
        2 => {
            for i in 0..m {
                out.extend((i + 1..m).map(|j| FrameColumn::bracket(i, j)));
            }
        }
        3 => {
            for i in 0..m {
                for j in i + 1..m {
                    out.extend((i..m).map(|k| FrameColumn::word([i, j, k])));
                }
            }
        }
        _ => {}
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Witt's formula: the free Lie algebra on `m` generators has `(m^2 - m) / 2` independent
    /// brackets of degree 2 and `(m^3 - m) / 3` of degree 3.
    #[test]
    fn sizes_follow_witts_formula() {
        for m in 1..6 {
            assert_eq!(hall_basis(m, 1).len(), m);
            assert_eq!(hall_basis(m, 2).len(), (m * m - m) / 2);
            assert_eq!(hall_basis(m, 3).len(), (m * m * m - m) / 3);
        }
        assert!(hall_basis(3, 4).is_empty());
    }

    #[test]
    fn jacobi_keeps_one_of_each_cyclic_rotation() {
        let b = hall_basis(3, 3);
        assert!(b.contains(&FrameColumn::word([0, 1, 2])));
        assert!(b.contains(&FrameColumn::word([0, 2, 1])));
        // [[f2, f3], f1] = [[f1, f3], f2] - [[f1, f2], f3].
        assert!(!b.contains(&FrameColumn::word([1, 2, 0])));
        assert_eq!(b[0], FrameColumn::word([0, 1, 0]));
    }
}
