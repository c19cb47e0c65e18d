//! The fused closed loop: `FUSED`, `BLOCK_DETERMINANTS`, `solve_frame` and `fused_rhs`, the
//! specialised solve followed by the control law and `f(x) u` in one straight-line body.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::cse::{schedule, OpCounts};
use super::emitter::{fn_attributes, lit, sum, times, Emitter, NA};
use super::solve::{describe, solve_code, solve_outputs, BlockSolve};
use crate::expr::print::{formula, Names};
use crate::expr::{Graph, Id};
use crate::solve::SolvePlan;
use crate::system::System;

/// `BLOCK_DETERMINANTS`' text for a block that is factorised at run time rather than inverted.
const LU_BLOCK: &str = "(LU at run time)";

/// `FUSED`, `BLOCK_DETERMINANTS`, `solve_frame` and `fused_rhs` for a specialised solve, and
/// the operation count of the fused function's symbolic part.
pub(crate) fn emit_fused(
    g: &Graph,
    sys: &System,
    p: &SolvePlan,
    columns: &[Vec<Id>],
    field_out: &[(Id, usize, usize)],
) -> (TokenStream, OpCounts) {
    let names = Names { state: &sys.state, params: &sys.params };
    let dets = p.blocks.iter().map(|b| match &b.inverse {
        Some(inverse) => formula(g, inverse.det, names),
        None => LU_BLOCK.to_string(),
    });
    let blocks = describe(g, p, columns);
    let solve_out = solve_outputs(g, &blocks);
    let solve_sched = schedule(g, &solve_out);
    let fused_ids: Vec<Id> = field_out
        .iter()
        .map(|o| o.0)
        .filter(|&e| !g.is_zero(e))
        .chain(solve_out.iter().copied())
        .collect();
    let fused_sched = schedule(g, &fused_ids);
    let em = |s| Emitter { g, s, params: &sys.params, time: None };
    let solve_frame = solve_frame_fn(sys, &em(&solve_sched), &blocks);
    let fused_rhs = fused_rhs_fn(sys, &em(&fused_sched), &blocks);
    let tokens = quote! {
        const FUSED: bool = true;
        const BLOCK_DETERMINANTS: &'static [&'static str] = &[#(#dets),*];

        #solve_frame
        #fused_rhs
    };
    (tokens, fused_sched.ops)
}

/// `solve_frame(x, b)`: the solve of `F(x) a = b` and the pivot magnitudes, from the
/// schedule of the solve's outputs alone.
fn solve_frame_fn(sys: &System, em: &Emitter<'_>, blocks: &[BlockSolve<'_>]) -> TokenStream {
    let n = lit(sys.state.len());
    let attributes = fn_attributes(quote!(inline));
    let lets = em.lets();
    let solve = solve_code(em, blocks);
    let a_vector = solution(sys.state.len());
    quote! {
        #attributes
        fn solve_frame<T: ::liestab::Real>(
            &self,
            x: &#NA::SVector<T, #n>,
            b: &#NA::SVector<T, #n>,
        ) -> ::core::option::Option<(#NA::SVector<T, #n>, T, T)> {
            #lets
            #solve
            ::core::option::Option::Some((#a_vector, __hi, __lo))
        }
    }
}

/// `fused_rhs(x, b, law)`: the solve, the law's coefficients and inputs, and `f(x) u`, from
/// one schedule of the fields and the solve's outputs.
fn fused_rhs_fn(sys: &System, em: &Emitter<'_>, blocks: &[BlockSolve<'_>]) -> TokenStream {
    let n = lit(sys.state.len());
    // Small bodies inline into the integrator's stages; large ones stay one call each.
    let inline = if em.s.ops.total() <= 400 { quote!(inline(always)) } else { quote!(inline) };
    let attributes = fn_attributes(inline);
    let lets = em.lets();
    let solve = solve_code(em, blocks);
    let xdot = fields_times_inputs(em, &sys.fields, sys.state.len());
    let inputs = route_inputs(sys);
    let a_vector = solution(sys.state.len());
    quote! {
        #attributes
        fn fused_rhs<T: ::liestab::Real, L: ::liestab::ColumnLaw<T, #n>>(
            &self,
            x: &#NA::SVector<T, #n>,
            b: &#NA::SVector<T, #n>,
            law: &L,
        ) -> ::core::option::Option<::core::result::Result<#NA::SVector<T, #n>, L::Error>> {
            #lets
            #solve
            let __solved = #a_vector;
            let __ga = match law.coefficients(&__solved, __hi, __lo) {
                ::core::result::Result::Ok(a) => a,
                ::core::result::Result::Err(e) => {
                    return ::core::option::Option::Some(::core::result::Result::Err(e))
                }
            };
            #inputs
            ::core::option::Option::Some(::core::result::Result::Ok(#xdot))
        }
    }
}

/// The solution `a` as an `SVector` of the solve's `__a{c}`.
fn solution(n: usize) -> TokenStream {
    let a_vars = (0..n).map(|c| format_ident!("__a{}", c));
    let n = lit(n);
    quote!(#NA::SVector::<T, #n>::from([#(#a_vars),*]))
}

/// The inputs `__u{i}` from the scaled coefficients `__ga`: the law's `input_offset(i)`, then
/// each column's terms from the law (`degree1`, `degree2`, `degree3`, `degree4`, by the
/// column's degree) added to the inputs the column names in column order, as the runtime's
/// `inputs_from_coefficients` adds them: one term per letter up to degree 3, and for a bracket
/// of degree 4 (of two fields) one term for each of its two fields, `letters[0]` and
/// `letters[1]`.
fn route_inputs(sys: &System) -> TokenStream {
    let m = sys.fields.len();
    let mut code = TokenStream::new();
    let mut terms: Vec<Vec<TokenStream>> = vec![Vec::new(); m];
    for (j, c) in sys.columns.iter().enumerate() {
        let jl = lit(j);
        let v = |q: usize| format_ident!("__c{}_{}", j, q);
        let (law_call, letters) = match c.kind.letters() {
            l @ [_] => (quote!(law.degree1(#jl, __ga[#jl])), l),
            l @ [_, _] => (quote!(law.degree2(#jl, __ga[#jl])), l),
            l @ [_, _, _] => (quote!(law.degree3(#jl, __ga[#jl])), l),
            l => (quote!(law.degree4(#jl, __ga[#jl])), &l[..2]),
        };
        let vs: Vec<proc_macro2::Ident> = (0..letters.len()).map(v).collect();
        let ty = vs.iter().map(|_| quote!(T));
        code.extend(if letters.len() == 1 {
            quote!(let #(#vs)*: T = #law_call;)
        } else {
            quote!(let (#(#vs),*): (#(#ty),*) = #law_call;)
        });
        for (&i, v) in letters.iter().zip(&vs) {
            terms[i].push(quote!(#v));
        }
    }
    for (i, t) in terms.into_iter().enumerate() {
        let u = format_ident!("__u{}", i);
        let il = lit(i);
        let mut t = t;
        t.insert(0, quote!(law.input_offset(#il)));
        let e = sum(t);
        code.extend(quote!(let #u: T = #e;));
    }
    code
}

/// `f(x) u` as the entries of an `SVector` (terms with a zero field entry dropped); the inputs
/// are `__u{i}`.
pub(super) fn fields_times_inputs(em: &Emitter<'_>, fields: &[Vec<Id>], n: usize) -> TokenStream {
    let rows: Vec<TokenStream> = (0..n)
        .map(|k| {
            let terms: Vec<TokenStream> = fields
                .iter()
                .enumerate()
                .filter_map(|(i, f)| {
                    let u = format_ident!("__u{}", i);
                    times(em, f[k], quote!(#u))
                })
                .collect();
            sum(terms)
        })
        .collect();
    let n = lit(n);
    quote!(::liestab::nalgebra::SVector::<T, #n>::from([#(#rows),*]))
}
