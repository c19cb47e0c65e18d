//! The fused closed loop: `FUSED`, `BLOCK_DETERMINANTS`, `solve_frame` and `fused_rhs`, the
//! specialised solve followed by the control law and `f(x) u` in one straight-line body.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::cse::{schedule, OpCounts};
use super::emitter::{lit, sum, times, Emitter};
use super::solve::{solve_code, solve_outputs};
use crate::expr::print::{formula, Names};
use crate::expr::{Graph, Id};
use crate::solve::SolvePlan;
use crate::system::System;

/// `FUSED`, `BLOCK_DETERMINANTS`, `solve_frame` and `fused_rhs` for a specialised solve, and
/// the operation count of the fused function's symbolic part.
pub(crate) fn emit_fused(
    g: &Graph,
    sys: &System,
    p: &SolvePlan,
    columns: &[Vec<Id>],
    field_out: &[(Id, usize, usize)],
) -> (TokenStream, OpCounts) {
    let n = lit(sys.state.len());
    let names = Names { state: &sys.state, params: &sys.params };
    let dets = p.blocks.iter().map(|b| formula(g, b.det, names));
    let na = quote!(::liestab::nalgebra);
    let solve_out = solve_outputs(g, p, columns);
    let solve_sched = schedule(g, &solve_out);
    let fused_ids: Vec<Id> = field_out
        .iter()
        .map(|o| o.0)
        .filter(|&e| !g.is_zero(e))
        .chain(solve_out.iter().copied())
        .collect();
    let fused_sched = schedule(g, &fused_ids);
    let em = |s| Emitter { g, s, params: &sys.params, time: None };
    let (se, fe) = (em(&solve_sched), em(&fused_sched));
    let solve_lets = se.lets();
    let solve_body = solve_code(&se, p, columns);
    let fused_lets = fe.lets();
    let fused_solve = solve_code(&fe, p, columns);
    let xdot = fields_times_inputs(&fe, &sys.fields, sys.state.len());
    let inputs = route_inputs(sys);
    // Small bodies inline into the integrator's stages; large ones stay one call each.
    let inline =
        if fused_sched.ops.total() <= 400 { quote!(inline(always)) } else { quote!(inline) };
    let a_vars = (0..sys.state.len()).map(|c| format_ident!("__a{}", c));
    let a_vector = quote!(#na::SVector::<T, #n>::from([#(#a_vars),*]));
    let tokens = quote! {
        const FUSED: bool = true;
        const BLOCK_DETERMINANTS: &'static [&'static str] = &[#(#dets),*];

        #[inline]
        #[allow(unused_variables, unused_parens, clippy::all, clippy::pedantic)]
        fn solve_frame<T: ::liestab::Real>(
            &self,
            x: &#na::SVector<T, #n>,
            b: &#na::SVector<T, #n>,
        ) -> ::core::option::Option<(#na::SVector<T, #n>, T, T)> {
            #solve_lets
            #solve_body
            ::core::option::Option::Some((#a_vector, __hi, __lo))
        }

        #[#inline]
        #[allow(unused_variables, unused_parens, clippy::all, clippy::pedantic)]
        fn fused_rhs<T: ::liestab::Real, L: ::liestab::ColumnLaw<T, #n>>(
            &self,
            x: &#na::SVector<T, #n>,
            b: &#na::SVector<T, #n>,
            law: &L,
        ) -> ::core::option::Option<::core::result::Result<#na::SVector<T, #n>, L::Error>> {
            #fused_lets
            #fused_solve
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
    };
    (tokens, fused_sched.ops)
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
