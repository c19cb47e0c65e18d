//! Emission of the specialised solve of `F(x) a = b` (the numeric part of
//! `ControlAffine::solve_frame` and `ControlAffine::fused_rhs`).
//!
//! The symbolic part (frame entries that couple blocks, determinants, cofactors, `1 / det` and
//! the fields) is one CSE schedule with the rest of the frame; the numeric part is straight
//! line: per block in solving order, `y = b - (coupling) a`, then `a = inv_det * adj y` for a
//! block inverted symbolically, or the runtime's unrolled LU (`__private::solve_block`) on the
//! block's entries for an LU block (larger, or one whose inverse would swell or overflow),
//! which returns the solution and its pivots. An inverted block's pivots, those that the
//! runtime's LU with partial pivoting would find on it:
//!
//! * `1 x 1` block `[m]`: `|m|`;
//! * `2 x 2`: `p1 = max(|m00|, |m10|)`, `p2 = |det| / p1`;
//! * `3 x 3`: `p1 = |m_p0|`, the largest of column 0 (first on ties, as the runtime), `p2 =
//!   max |M(p, r)| / p1` over the two other rows `r`, where `M(p, r)` is the `2 x 2` minor of
//!   rows `p, r` and columns 0, 1 (the Schur complement's entry times `m_p0`; these minors are
//!   cofactors of column 2, already computed), and `p3 = |det| / (p1 p2)`.
//!
//! Their largest and smallest magnitudes over all blocks are the runtime's condition estimate.

use proc_macro2::{Ident, TokenStream};
use quote::{format_ident, quote};

use super::emitter::{constant, lit, sum, times, Emitter};
use crate::expr::{Graph, Id};
use crate::solve::{Block, Inverse, SolvePlan};

/// One block of the numeric solve: everything its code reads. The code ([`solve_code`]) and
/// the outputs that the schedule computes for it ([`solve_outputs`]) both come from here.
pub(crate) struct BlockSolve<'p> {
    /// Its place in solving order, which names its temporaries.
    k: usize,
    /// The block, with its inverse unless it is an LU block.
    block: &'p Block,
    /// For each of the block's rows, the nonzero entries `(column, entry)` of that row in the
    /// columns solved before.
    coupling: Vec<Vec<(usize, Id)>>,
    /// What its pivot magnitudes read.
    pivots: Pivots,
}

/// The entries that the pivot magnitudes of a block read, by block size.
enum Pivots {
    /// `1 x 1`: the entry.
    One { m: Id },
    /// `2 x 2`: column 0 and the determinant.
    Two { column0: [Id; 2], det: Id },
    /// `3 x 3`: column 0, the minors `M(1, 2)`, `M(0, 2)`, `M(0, 1)` (the cofactors `C_02`,
    /// `C_12`, `C_22` up to sign) and the determinant.
    Three { column0: [Id; 3], minors: [Id; 3], det: Id },
    /// A block factorised by the runtime's LU, which returns its smallest and largest pivot.
    Lu,
}

/// The numeric solve's blocks, in solving order.
pub(crate) fn describe<'p>(
    g: &Graph,
    plan: &'p SolvePlan,
    columns: &[Vec<Id>],
) -> Vec<BlockSolve<'p>> {
    let mut solved: Vec<usize> = Vec::new();
    let mut out = Vec::with_capacity(plan.blocks.len());
    for (k, block) in plan.blocks.iter().enumerate() {
        let coupling = block
            .rows
            .iter()
            .map(|&r| {
                let entries = solved.iter().map(|&c| (c, columns[c][r]));
                entries.filter(|&(_, e)| !g.is_zero(e)).collect()
            })
            .collect();
        out.push(BlockSolve { k, block, coupling, pivots: Pivots::of(block) });
        solved.extend(&block.cols);
    }
    out
}

impl Pivots {
    fn of(b: &Block) -> Self {
        let column0 = |i: usize| b.entries[i][0];
        let Some(Inverse { det, adj, .. }) = &b.inverse else { return Pivots::Lu };
        match b.rows.len() {
            1 => Pivots::One { m: column0(0) },
            2 => Pivots::Two { column0: [column0(0), column0(1)], det: *det },
            _ => Pivots::Three {
                column0: [column0(0), column0(1), column0(2)],
                minors: [adj[2][0], adj[2][1], adj[2][2]],
                det: *det,
            },
        }
    }

    /// The nodes read, once per reference.
    fn reads(&self) -> Vec<Id> {
        match *self {
            Pivots::One { m } => vec![m],
            Pivots::Two { column0: [m0, m1], det } => vec![m0, m1, det],
            Pivots::Three { column0, minors, det } => {
                column0.into_iter().chain([det]).chain(minors).collect()
            }
            Pivots::Lu => Vec::new(),
        }
    }
}

impl BlockSolve<'_> {
    /// The nodes the block's code reads, once per reference (a node read twice is bound to a
    /// temporary by the schedule).
    fn reads(&self, g: &Graph) -> Vec<Id> {
        let mut out: Vec<Id> = self.coupling.iter().flatten().map(|&(_, e)| e).collect();
        match &self.block.inverse {
            Some(inverse) => {
                out.extend(inverse.adj.iter().flatten().copied().filter(|&e| !g.is_zero(e)));
                out.push(inverse.inv_det);
            }
            None => out.extend(self.block.entries.iter().flatten().copied()),
        }
        out.extend(self.pivots.reads());
        out
    }

    /// `let __y{k}_{i}: T = b[r] - (coupling) a;` for every row `r` of the block.
    fn right_hand_sides(&self, em: &Emitter<'_>) -> TokenStream {
        let mut code = TokenStream::new();
        for (i, (&r, coupled)) in self.block.rows.iter().zip(&self.coupling).enumerate() {
            let rl = lit(r);
            let mut rhs = quote!(b[#rl]);
            for &(c, e) in coupled {
                let a = format_ident!("__a{}", c);
                if let Some(t) = times(em, e, quote!(#a)) {
                    rhs = quote!(#rhs - #t);
                }
            }
            let y = self.y(i);
            code.extend(quote!(let #y: T = #rhs;));
        }
        code
    }

    /// `let __a{c}: T = inv_det * (adj y)_j;` for every column `c` of the block, or for a
    /// block without an inverse the runtime's LU, which also binds its two pivots.
    fn unknowns(&self, em: &Emitter<'_>) -> TokenStream {
        let Some(inverse) = &self.block.inverse else { return self.unknowns_by_lu(em) };
        let mut code = TokenStream::new();
        for (j, &c) in self.block.cols.iter().enumerate() {
            let terms: Vec<TokenStream> = (0..self.block.rows.len())
                .filter_map(|i| {
                    let y = self.y(i);
                    times(em, inverse.adj[j][i], quote!(#y))
                })
                .collect();
            let a = format_ident!("__a{}", c);
            let v = times(em, inverse.inv_det, sum(terms)).unwrap_or_else(|| constant(0.0));
            code.extend(quote!(let #a: T = #v;));
        }
        code
    }

    /// `let ([__a{c}, ...], __pv{k}_0, __pv{k}_1) = solve_block([[entries]], [y])`: the
    /// unknowns and the smallest and largest pivot from the runtime's unrolled LU.
    fn unknowns_by_lu(&self, em: &Emitter<'_>) -> TokenStream {
        let s = lit(self.block.rows.len());
        let rows = self.block.entries.iter().map(|row| {
            let entries = row.iter().map(|&e| em.expr(e));
            quote!([#(#entries),*])
        });
        let ys = (0..self.block.rows.len()).map(|i| self.y(i));
        let unknowns = self.block.cols.iter().map(|c| format_ident!("__a{}", c));
        let (lo, hi) = (self.pivot(0), self.pivot(1));
        quote! {
            let ([#(#unknowns),*], #lo, #hi): ([T; #s], T, T) =
                ::liestab::__private::solve_block::<T, #s>([#(#rows),*], [#(#ys),*]);
        }
    }

    /// The temporary of row `i`'s right-hand side.
    fn y(&self, i: usize) -> Ident {
        format_ident!("__y{}_{}", self.k, i)
    }

    /// The temporary of pivot `q`.
    fn pivot(&self, q: usize) -> Ident {
        format_ident!("__pv{}_{}", self.k, q)
    }

    /// The `let`s of the block's pivot magnitudes, and their temporaries.
    fn pivot_code(&self, em: &Emitter<'_>) -> (TokenStream, Vec<Ident>) {
        let a = |id: Id| abs(em.expr(id));
        match self.pivots {
            Pivots::One { m } => {
                let (p0, m) = (self.pivot(0), a(m));
                (quote!(let #p0: T = #m;), vec![p0])
            }
            Pivots::Two { column0: [m0, m1], det } => {
                let (p0, p1) = (self.pivot(0), self.pivot(1));
                let (first, det) = (max(a(m0), a(m1)), a(det));
                let code = quote! {
                    let #p0: T = #first;
                    let #p1: T = #det / #p0;
                };
                (code, vec![p0, p1])
            }
            Pivots::Three { column0, minors, det } => {
                let p = [self.pivot(0), self.pivot(1), self.pivot(2)];
                (pivots_three(&p, column0.map(a), minors.map(a), a(det)), p.into())
            }
            // Bound by `unknowns_by_lu`.
            Pivots::Lu => (TokenStream::new(), vec![self.pivot(0), self.pivot(1)]),
        }
    }
}

/// The outputs the numeric solve refers to, once per reference.
pub(crate) fn solve_outputs(g: &Graph, blocks: &[BlockSolve<'_>]) -> Vec<Id> {
    blocks.iter().flat_map(|b| b.reads(g)).collect()
}

/// The numeric solve: binds `__a{c}` for every column `c`, and `__hi`, `__lo` (pivot
/// magnitudes).
pub(crate) fn solve_code(em: &Emitter<'_>, blocks: &[BlockSolve<'_>]) -> TokenStream {
    let mut code = TokenStream::new();
    let mut pivots: Vec<Ident> = Vec::new();
    for b in blocks {
        code.extend(b.right_hand_sides(em));
        code.extend(b.unknowns(em));
        let (pivot_code, p) = b.pivot_code(em);
        code.extend(pivot_code);
        pivots.extend(p);
    }
    code.extend(condition(&pivots));
    code
}

/// The pivots of a `3 x 3` block from `|column 0|`, `|M(1, 2)|, |M(0, 2)|, |M(0, 1)|` and
/// `|det|`: the runtime's pivot rule picks the row, and the largest minor through it gives the
/// second pivot.
fn pivots_three(
    p: &[Ident; 3],
    [v0, v1, v2]: [TokenStream; 3],
    [m12, m02, m01]: [TokenStream; 3],
    det: TokenStream,
) -> TokenStream {
    let [p0, p1, p2] = p;
    let (mx01_02, mx01_12, mx02_12) = (
        max(quote!(__m01), quote!(__m02)),
        max(quote!(__m01), quote!(__m12)),
        max(quote!(__m02), quote!(__m12)),
    );
    let one = constant(1.0);
    quote! {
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
    }
}

/// `__hi` and `__lo`: the largest and smallest pivot magnitude over all blocks.
fn condition(pivots: &[Ident]) -> TokenStream {
    let mut it = pivots.iter();
    let Some(first) = it.next() else { return TokenStream::new() };
    let (mut hi, mut lo) = (quote!(#first), quote!(#first));
    for p in it {
        hi = max(hi, quote!(#p));
        lo = min(lo, quote!(#p));
    }
    quote! {
        let __hi: T = #hi;
        let __lo: T = #lo;
    }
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
