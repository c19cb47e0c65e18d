//! The inverse of a small diagonal block, as adjugate over determinant, in the cheaper of two
//! forms: every minor multiplied out as a polynomial, so that the canonical sum folds what
//! cancels (the underwater vehicle's rotation block has determinant `-1`), or every minor as
//! products of the entries, as written (a block whose entries are long sums, such as the
//! degree-3 and degree-4 brackets of the two-trailer robot, swells when multiplied out).

use super::poly::{poly_to_id, Poly, MAX_TERMS};
use crate::emit::cse::schedule;
use crate::expr::{Graph, Id};

/// Determinant and adjugate (`adj[j][i]` = cofactor of `(i, j)`) of a block of size 1 to 3;
/// `None` when the multiplied-out form exceeds [`MAX_TERMS`]. Of the two forms, the one whose
/// straight-line code (with the block's entries) has fewer operations; the multiplied-out one
/// on a tie.
pub(super) fn invert(g: &mut Graph, m: &[Vec<Id>]) -> Option<(Id, Vec<Vec<Id>>)> {
    let mut expanded_graph = g.clone();
    let expanded = invert_expanded(&mut expanded_graph, m)?;
    if m.len() == 1 {
        *g = expanded_graph;
        return Some(expanded);
    }
    let mut plain_graph = g.clone();
    let plain = invert_plain(&mut plain_graph, m);
    if cost(&plain_graph, m, &plain) < cost(&expanded_graph, m, &expanded) {
        *g = plain_graph;
        Some(plain)
    } else {
        *g = expanded_graph;
        Some(expanded)
    }
}

/// Operations of the straight-line code computing the block's entries, determinant and
/// adjugate together.
pub(super) fn cost(g: &Graph, m: &[Vec<Id>], (det, adj): &(Id, Vec<Vec<Id>>)) -> usize {
    let outputs: Vec<Id> =
        m.iter().flatten().chain(adj.iter().flatten()).copied().chain([*det]).collect();
    schedule(g, &outputs).ops.total()
}

/// Determinant and adjugate with every minor `a d - b c` of the entries as written, and the
/// determinant `sum_j m[0][j] C[0][j]`.
fn invert_plain(g: &mut Graph, m: &[Vec<Id>]) -> (Id, Vec<Vec<Id>>) {
    let minor = |g: &mut Graph, a: Id, d: Id, b: Id, c: Id| {
        let (ad, bc) = (g.mul(a, d), g.mul(b, c));
        g.sub(ad, bc)
    };
    if m.len() == 2 {
        let det = minor(g, m[0][0], m[1][1], m[0][1], m[1][0]);
        let (b, c) = (g.neg(m[0][1]), g.neg(m[1][0]));
        return (det, vec![vec![m[1][1], b], vec![c, m[0][0]]]);
    }
    let mut cof = vec![vec![m[0][0]; 3]; 3];
    for (i, row) in cof.iter_mut().enumerate() {
        for (j, c) in row.iter_mut().enumerate() {
            let (r0, r1) = others(i);
            let (c0, c1) = others(j);
            let p = minor(g, m[r0][c0], m[r1][c1], m[r0][c1], m[r1][c0]);
            *c = if (i + j) % 2 == 1 { g.neg(p) } else { p };
        }
    }
    let terms: Vec<Id> = (0..3).map(|j| g.mul(m[0][j], cof[0][j])).collect();
    let det = g.sum(0.0, terms.into_iter().map(|t| (t, 1.0)));
    let adj = (0..3).map(|j| (0..3).map(|i| cof[i][j]).collect()).collect();
    (det, adj)
}

/// Determinant and adjugate with every minor multiplied out.
pub(super) fn invert_expanded(g: &mut Graph, m: &[Vec<Id>]) -> Option<(Id, Vec<Vec<Id>>)> {
    let s = m.len();
    let one = g.constant(1.0);
    match s {
        1 => Some((m[0][0], vec![vec![one]])),
        2 => {
            let det = minor(g, m[0][0], m[1][1], m[0][1], m[1][0])?;
            let det = poly_to_id(g, &det);
            let neg = |g: &mut Graph, v: Id| g.neg(v);
            let (b, c) = (neg(g, m[0][1]), neg(g, m[1][0]));
            Some((det, vec![vec![m[1][1], b], vec![c, m[0][0]]]))
        }
        3 => {
            // Cofactor (i, j): the signed 2 x 2 minor without row i and column j.
            let mut cof = vec![vec![None; 3]; 3];
            let mut cof_poly = vec![vec![Poly::default(); 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    let (r0, r1) = others(i);
                    let (c0, c1) = others(j);
                    let mut p = minor(g, m[r0][c0], m[r1][c1], m[r0][c1], m[r1][c0])?;
                    if (i + j) % 2 == 1 {
                        p.scale(-1.0);
                    }
                    cof[i][j] = Some(poly_to_id(g, &p));
                    cof_poly[i][j] = p;
                }
            }
            // det = sum_j m[0][j] C[0][j], multiplied out.
            let mut det = Poly::default();
            for (j, cp) in cof_poly[0].iter().enumerate() {
                let e = Poly::of(g, m[0][j])?;
                det.add(&Poly::mul(g, &e, cp)?);
                if det.terms.len() > MAX_TERMS {
                    return None;
                }
            }
            let det = poly_to_id(g, &det);
            let adj = (0..3).map(|j| (0..3).map(|i| cof[i][j].unwrap_or(one)).collect()).collect();
            Some((det, adj))
        }
        _ => None,
    }
}

/// The two indices of `0..3` other than `i`, in order.
fn others(i: usize) -> (usize, usize) {
    match i {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// `a d - b c`, multiplied out.
fn minor(g: &mut Graph, a: Id, d: Id, b: Id, c: Id) -> Option<Poly> {
    let (pa, pd, pb, pc) = (Poly::of(g, a)?, Poly::of(g, d)?, Poly::of(g, b)?, Poly::of(g, c)?);
    let mut out = Poly::mul(g, &pa, &pd)?;
    let mut bc = Poly::mul(g, &pb, &pc)?;
    bc.scale(-1.0);
    out.add(&bc);
    (out.terms.len() <= MAX_TERMS).then_some(out)
}
