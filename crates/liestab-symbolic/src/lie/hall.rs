//! The Hall basis of brackets up to degree 4, and the columns that `frame = auto` may choose
//! among them.
//!
//! Among all brackets of the fields, a Hall basis keeps one representative of every
//! independent direction of the free Lie algebra: antisymmetry (`[a, b] = -[b, a]`,
//! `[a, a] = 0`) removes `[f_j, f_i]` for `j >= i`, and the Jacobi identity
//! (`[[a, b], c] + [[b, c], a] + [[c, a], b] = 0`) removes `[[f_i, f_j], f_k]` for `k < i` and
//! `[[[f_i, f_j], f_k], f_l]` for `l < k` (with `[[[a, b], b], a] = [[[a, b], a], b]` among
//! them). Relations particular to the system (a bracket that vanishes or lies in the span of
//! others) are found numerically afterwards.
//!
//! The control law covers every column of degree 1 to 3 and the brackets of degree 4 of two
//! fields ([`law_covers`]): those are the [`frame_candidates`].

use liestab_core::FrameColumn;

/// The highest degree of a frame column: 4, the bracket `[[[f_a, f_b], f_c], f_d]` (of two
/// fields, [`law_covers`]); equal to [`liestab_core::MAX_DEGREE`].
pub const MAX_FRAME_DEGREE: usize = liestab_core::MAX_DEGREE;

/// The left-normed Hall basis elements of degree `d` (1 to 4) over `m` fields, in Hall order:
/// `f_i` by index; `[f_i, f_j]` with `i < j`, lexicographically; `[[f_i, f_j], f_k]` with
/// `i < j` and `k >= i`, lexicographically in `(i, j, k)`; `[[[f_i, f_j], f_k], f_l]` with
/// `i < j` and `i <= k <= l`, lexicographically in `(i, j, k, l)`. In degree 4 the basis also
/// has the brackets of two brackets `[[f_i, f_j], [f_k, f_l]]`, `(i, j) < (k, l)`, which are
/// not left-normed words and are not frame columns.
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
        4 => {
            for i in 0..m {
                for j in i + 1..m {
                    for k in i..m {
                        out.extend((k..m).map(|l| FrameColumn::word([i, j, k, l])));
                    }
                }
            }
        }
        _ => {}
    }
    out
}

/// How many different fields a column brackets: 2 for `[[[f_a, f_b], f_a], f_b]`.
pub fn distinct_fields(c: FrameColumn) -> usize {
    let letters = c.letters();
    (0..letters.len()).filter(|&k| !letters[..k].contains(&letters[k])).count()
}

/// True for the columns that the control law covers: every column of degree 1 to 3, and the
/// brackets of degree 4 of two fields (`[[[a, b], a], a]`, `[[[a, b], a], b]`,
/// `[[[a, b], b], a]`, `[[[a, b], b], b]`).
pub fn law_covers(c: FrameColumn) -> bool {
    c.degree() < 4 || (c.degree() == 4 && distinct_fields(c) <= 2)
}

/// The candidates of degree `d` of `frame = auto`: the [`hall_basis`] elements that the law
/// covers. In degree 4 these are `[[[f_i, f_j], f_i], f_i]`, `[[[f_i, f_j], f_i], f_j]` and
/// `[[[f_i, f_j], f_j], f_j]` for every `i < j`.
pub fn frame_candidates(m: usize, d: usize) -> Vec<FrameColumn> {
    hall_basis(m, d).into_iter().filter(|&c| law_covers(c)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Witt's formula: the free Lie algebra on `m` generators has `(m^2 - m) / 2` independent
    /// brackets of degree 2, `(m^3 - m) / 3` of degree 3 and `(m^4 - m^2) / 4` of degree 4
    /// (the left-normed elements and the brackets of two brackets).
    #[test]
    fn sizes_follow_witts_formula() {
        for m in 1..6 {
            assert_eq!(hall_basis(m, 1).len(), m);
            assert_eq!(hall_basis(m, 2).len(), (m * m - m) / 2);
            assert_eq!(hall_basis(m, 3).len(), (m * m * m - m) / 3);
            let pairs = (m * m - m) / 2;
            let two_brackets = pairs * pairs.saturating_sub(1) / 2;
            assert_eq!(hall_basis(m, 4).len() + two_brackets, (m.pow(4) - m * m) / 4);
            assert_eq!(frame_candidates(m, 4).len(), 3 * pairs);
        }
        assert!(hall_basis(3, 5).is_empty());
        assert_eq!(frame_candidates(3, 3), hall_basis(3, 3));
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

    #[test]
    fn degree_four_offers_the_two_field_words_in_hall_order() {
        let words = |c: &[FrameColumn]| c.iter().map(|c| c.letters().to_vec()).collect::<Vec<_>>();
        assert_eq!(words(&frame_candidates(2, 4)), [[0, 1, 0, 0], [0, 1, 0, 1], [0, 1, 1, 1]]);
        // [[[f1, f2], f2], f1] = [[[f1, f2], f1], f2]: only the second is in the basis.
        assert!(!hall_basis(2, 4).contains(&FrameColumn::word([0, 1, 1, 0])));
        let three = frame_candidates(3, 4);
        assert_eq!(three[3..6], [[0, 2, 0, 0], [0, 2, 0, 2], [0, 2, 2, 2]].map(FrameColumn::word));
        assert!(hall_basis(3, 4).contains(&FrameColumn::word([0, 1, 1, 2])));
        assert!(!three.contains(&FrameColumn::word([0, 1, 1, 2])));
        assert_eq!(distinct_fields(FrameColumn::word([0, 1, 1, 2])), 3);
        assert_eq!(distinct_fields(FrameColumn::word([2, 1, 3, 0])), 4);
        assert_eq!(distinct_fields(FrameColumn::word([1, 0, 0, 1])), 2);
        assert!(law_covers(FrameColumn::word([1, 0, 0, 1])));
        assert!(law_covers(FrameColumn::word([0, 1, 2])));
        assert!(!law_covers(FrameColumn::word([0, 1, 0, 2])));
    }
}
