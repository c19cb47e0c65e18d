//! Emission of the specialised solve of `F(x) a = b` (the numeric part of
//! `ControlAffine::solve_frame` and `ControlAffine::fused_rhs`).
//!
//! The symbolic part (frame entries that couple blocks, determinants, cofactors, `1 / det` and
//! the fields) is one CSE schedule with the rest of the frame; the numeric part is straight
//! line: per block in solving order, `y = b - (coupling) a`, then `a = inv_det * adj y`, and the
//! pivots that the runtime's LU with partial pivoting would find on the block:
//!
//! * `1 x 1` block `[m]`: `|m|`;
//! * `2 x 2`: `p1 = max(|m00|, |m10|)`, `p2 = |det| / p1`;
//! * `3 x 3`: `p1 = |m_p0|`, the largest of column 0 (first on ties, as the runtime), `p2 =
//!   max |M(p, r)| / p1` over the two other rows `r`, where `M(p, r)` is the `2 x 2` minor of
//!   rows `p, r` and columns 0, 1 (the Schur complement's entry times `m_p0`; these minors are
//!   cofactors of column 2, already computed), and `p3 = |det| / (p1 p2)`.
//!
//! Their largest and smallest magnitudes over all blocks are the runtime's condition estimate.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::emitter::{constant, lit, sum, times, Emitter};
use crate::expr::{Graph, Id};
use crate::solve::SolvePlan;

/// The outputs the numeric solve refers to, once per reference (a node referred to twice is
/// bound to a temporary by the schedule).
pub(crate) fn solve_outputs(g: &Graph, plan: &SolvePlan, columns: &[Vec<Id>]) -> Vec<Id> {
    let mut out = Vec::new();
    let mut solved: Vec<usize> = Vec::new();
    for b in &plan.blocks {
        for &r in &b.rows {
            for &c in &solved {
                if !g.is_zero(columns[c][r]) {
                    out.push(columns[c][r]);
                }
            }
        }
        let s = b.rows.len();
        for row in &b.adj {
            out.extend(row.iter().copied().filter(|&e| !g.is_zero(e)));
        }
        out.push(b.inv_det);
        match s {
            1 => out.push(b.entries[0][0]),
            2 => out.extend([b.entries[0][0], b.entries[1][0], b.det]),
            _ => {
                out.extend([b.entries[0][0], b.entries[1][0], b.entries[2][0], b.det]);
                out.extend([b.adj[2][0], b.adj[2][1], b.adj[2][2]]);
            }
        }
        solved.extend(&b.cols);
    }
    out
}

fn abs(e: TokenStream) -> TokenStream {
    quote!(<T as ::liestab::__private::ComplexField>::abs(#e))
}

/// The larger of two pivot magnitudes as one comparison (`maxsd`), without `f64::max`'s NaN
/// handling: a NaN pivot comes from a NaN entry, which makes the block's solution NaN, and
/// the law refuses that whatever the estimate.
fn max(a: TokenStream, b: TokenStream) -> TokenStream {
    quote!({ let (__p, __q): (T, T) = (#a, #b); if __p > __q { __p } else { __q } })
}

/// The smaller of two pivot magnitudes, as [`max`].
fn min(a: TokenStream, b: TokenStream) -> TokenStream {
    quote!({ let (__p, __q): (T, T) = (#a, #b); if __p < __q { __p } else { __q } })
}

/// The numeric solve: binds `__a{c}` for every column `c`, and `__hi`, `__lo` (pivot
/// magnitudes).
pub(crate) fn solve_code(em: &Emitter<'_>, plan: &SolvePlan, columns: &[Vec<Id>]) -> TokenStream {
    let g = em.g;
    let mut code = TokenStream::new();
    let mut solved: Vec<usize> = Vec::new();
    let mut pivots: Vec<proc_macro2::Ident> = Vec::new();
    for (k, b) in plan.blocks.iter().enumerate() {
        let s = b.rows.len();
        let ys: Vec<proc_macro2::Ident> = (0..s).map(|i| format_ident!("__y{}_{}", k, i)).collect();
        for (i, &r) in b.rows.iter().enumerate() {
            let rl = lit(r);
            let mut rhs = quote!(b[#rl]);
            for &c in &solved {
                let e = columns[c][r];
                if g.is_zero(e) {
                    continue;
                }
                let a = format_ident!("__a{}", c);
                if let Some(t) = times(em, e, quote!(#a)) {
                    rhs = quote!(#rhs - #t);
                }
            }
            let y = &ys[i];
            code.extend(quote!(let #y: T = #rhs;));
        }
        for (j, &c) in b.cols.iter().enumerate() {
            let terms: Vec<TokenStream> = (0..s)
                .filter_map(|i| {
                    let y = &ys[i];
                    times(em, b.adj[j][i], quote!(#y))
                })
                .collect();
            let a = format_ident!("__a{}", c);
            let v = times(em, b.inv_det, sum(terms)).unwrap_or_else(|| constant(0.0));
            code.extend(quote!(let #a: T = #v;));
        }
        let p = |q: usize| format_ident!("__pv{}_{}", k, q);
        match s {
            1 => {
                let (p0, m) = (p(0), abs(em.expr(b.entries[0][0])));
                code.extend(quote!(let #p0: T = #m;));
                pivots.push(p0);
            }
            2 => {
                let (p0, p1) = (p(0), p(1));
                let v0 = abs(em.expr(b.entries[0][0]));
                let v1 = abs(em.expr(b.entries[1][0]));
                let det = abs(em.expr(b.det));
                let first = max(v0, v1);
                code.extend(quote! {
                    let #p0: T = #first;
                    let #p1: T = #det / #p0;
                });
                pivots.extend([p0, p1]);
            }
            _ => {
                let (p0, p1, p2) = (p(0), p(1), p(2));
                let v: Vec<TokenStream> = (0..3).map(|i| abs(em.expr(b.entries[i][0]))).collect();
                let (v0, v1, v2) = (&v[0], &v[1], &v[2]);
                // |M(1, 2)| = |C_02|, |M(0, 2)| = |C_12|, |M(0, 1)| = |C_22|.
                let m12 = abs(em.expr(b.adj[2][0]));
                let m02 = abs(em.expr(b.adj[2][1]));
                let m01 = abs(em.expr(b.adj[2][2]));
                let det = abs(em.expr(b.det));
                let (mx01_02, mx01_12, mx02_12) = (
                    max(quote!(__m01), quote!(__m02)),
                    max(quote!(__m01), quote!(__m12)),
                    max(quote!(__m02), quote!(__m12)),
                );
                let one = constant(1.0);
                code.extend(quote! {
                    let (#p0, #p1, #p2): (T, T, T) = {
                        let (__v0, __v1, __v2): (T, T, T) = (#v0, #v1, #v2);
                        let (__m01, __m02, __m12): (T, T, T) = (#m01, #m02, #m12);
                        // The runtime's pivot rule.
                        let (__p, __best) = if ::liestab::__private::pivot_replaces(__v1, __v0) {
                            (1u8, __v1)
                        } else {
                            (0u8, __v0)
                        };
                        let (__p, __best) = if ::liestab::__private::pivot_replaces(__v2, __best) {
                            (2u8, __v2)
                        } else {
                            (__p, __best)
                        };
                        let __minor: T = match __p {
                            0 => #mx01_02,
                            1 => #mx01_12,
                            _ => #mx02_12,
                        };
                        let __r: T = #one / (__best * __minor);
                        (__best, __minor * __minor * __r, #det * __best * __r)
                    };
                });
                pivots.extend([p0, p1, p2]);
            }
        }
        solved.extend(&b.cols);
    }
    let mut it = pivots.iter();
    if let Some(first) = it.next() {
        let (mut hi, mut lo) = (quote!(#first), quote!(#first));
        for p in it {
            hi = max(hi, quote!(#p));
            lo = min(lo, quote!(#p));
        }
        code.extend(quote! {
            let __hi: T = #hi;
            let __lo: T = #lo;
        });
    }
    code
}
