//! Emission of the `ControlAffine` implementation: the constants that describe the system and
//! `fields`, `fields_times`, `frame` and `fields_and_frame` as straight-line, allocation-free
//! Rust.

use proc_macro2::TokenStream;
use quote::quote;

use super::cse::{schedule, OpCounts};
use super::emitter::{lit, Emitter};
use super::fused::{emit_fused, fields_times_inputs};
use crate::expr::print::{formula, Names};
use crate::expr::Id;
use crate::solve::{plan, Unsupported};
use crate::system::System;

/// Operation counts of the three emitted evaluation functions.
#[derive(Clone, Debug)]
pub struct EmitStats {
    /// `fields(x)`.
    pub fields: OpCounts,
    /// `frame(x)`.
    pub frame: OpCounts,
    /// `fields_and_frame(x)`, one CSE pass over both.
    pub joint: OpCounts,
    /// The symbolic part of `fused_rhs(x, b, law)` (fields, coupling entries, determinants,
    /// cofactors), if the solve was specialised.
    pub fused: Option<OpCounts>,
    /// Why the solve was not specialised, if it was not.
    pub solve: Option<Unsupported>,
}

/// The `impl ::liestab::ControlAffine<N, M>` block for `item`.
///
/// Fails when an emitted entry would hold a number that is not a finite `f64` (`System::build`
/// rejects such columns at their tokens first, so this is the last guard against emitting a
/// silent NaN).
pub fn emit_impl(sys: &System, item: &syn::ItemStruct) -> syn::Result<(TokenStream, EmitStats)> {
    let origin_suggestion = match sys.origin_suggestion() {
        Some(line) => quote!(::core::option::Option::Some(#line)),
        None => quote!(::core::option::Option::None),
    };
    let n = lit(sys.state.len());
    let m = lit(sys.fields.len());
    let name = &item.ident;
    let (impl_generics, ty_generics, where_clause) = item.generics.split_for_impl();
    let names = Names { state: &sys.state, params: &sys.params };
    // The solve's determinants and cofactors are added to a copy of the graph; every id of
    // the system's graph stays valid in it.
    let mut graph = sys.graph.clone();
    let columns: Vec<Vec<Id>> = sys.columns.iter().map(|c| c.entries.clone()).collect();
    let solve_plan = plan(&mut graph, &columns);
    let g = &graph;

    let state_names = &sys.state;
    let param_names = &sys.params;
    let field_names = &sys.field_names;
    let column_names: Vec<&String> = sys.columns.iter().map(|c| &c.name).collect();
    let frame_desc = sys.columns.iter().map(|c| {
        let letters = c.kind.letters().iter().map(|&i| lit(i));
        quote!(::liestab::FrameColumn::word([#(#letters),*]))
    });
    let field_formulas = sys.fields.iter().map(|f| {
        let s = f.iter().map(|&e| formula(g, e, names));
        quote!([#(#s),*])
    });
    let pattern = (0..sys.state.len()).map(|i| {
        let row = sys.columns.iter().map(|c| !g.is_zero(c.entries[i]));
        quote!([#(#row),*])
    });
    let frame_formulas = sys.columns.iter().map(|c| {
        let s = c.entries.iter().map(|&e| formula(g, e, names));
        quote!([#(#s),*])
    });

    let field_out: Vec<(Id, usize, usize)> = sys
        .fields
        .iter()
        .enumerate()
        .flat_map(|(j, f)| f.iter().enumerate().map(move |(i, &e)| (e, i, j)))
        .collect();
    let frame_out: Vec<(Id, usize, usize)> = sys
        .columns
        .iter()
        .enumerate()
        .flat_map(|(j, c)| c.entries.iter().enumerate().map(move |(i, &e)| (e, i, j)))
        .collect();

    let fields_sched = schedule(g, &ids(&field_out));
    let frame_sched = schedule(g, &ids(&frame_out));
    let joint_ids: Vec<Id> = ids(&field_out).into_iter().chain(ids(&frame_out)).collect();
    let joint_sched = schedule(g, &joint_ids);

    let ctx = |s| Emitter { g, s, params: &sys.params, time: None };
    let (fe, fr, jo) = (ctx(&fields_sched), ctx(&frame_sched), ctx(&joint_sched));
    let fields_body = fe.lets();
    let fields_fill = fe.fill(&quote!(__fields), &field_out);
    // `f(x) u` needs only the nonzero entries (the zero ones are in the schedule, unused).
    let applied = fields_times_inputs(&fe, &sys.fields, sys.state.len());
    let input_vars = (0..sys.fields.len()).map(|i| {
        let (v, il) = (quote::format_ident!("__u{}", i), lit(i));
        quote!(let #v: T = u[#il];)
    });
    let frame_body = fr.lets();
    let frame_fill = fr.fill(&quote!(__frame), &frame_out);
    let joint_body = jo.lets();
    let joint_fields = jo.fill(&quote!(__fields), &field_out);
    let joint_frame = jo.fill(&quote!(__frame), &frame_out);

    let na = quote!(::liestab::nalgebra);
    if g.has_non_finite(&ids(&field_out)) || g.has_non_finite(&ids(&frame_out)) {
        return Err(syn::Error::new(
            proc_macro2::Span::call_site(),
            "the fields or the frame have a coefficient that is not a finite `f64`; scale the fields or the state variables so that their coefficients are smaller",
        ));
    }
    let (fused, fused_ops) = match &solve_plan {
        Ok(p) => {
            let (tokens, ops) = emit_fused(g, sys, p, &columns, &field_out);
            (tokens, Some(ops))
        }
        Err(_) => (TokenStream::new(), None),
    };
    let tokens = quote! {
        #[automatically_derived]
        impl #impl_generics ::liestab::ControlAffine<#n, #m> for #name #ty_generics #where_clause {
            const STATE_NAMES: [&'static str; #n] = [#(#state_names),*];
            const PARAM_NAMES: &'static [&'static str] = &[#(#param_names),*];
            const FIELD_NAMES: [&'static str; #m] = [#(#field_names),*];
            const FRAME: [::liestab::FrameColumn; #n] = [#(#frame_desc),*];
            const COLUMN_NAMES: [&'static str; #n] = [#(#column_names),*];
            const FIELD_FORMULAS: [[&'static str; #n]; #m] = [#(#field_formulas),*];
            const FRAME_FORMULAS: [[&'static str; #n]; #n] = [#(#frame_formulas),*];
            const FRAME_PATTERN: [[bool; #n]; #n] = [#(#pattern),*];
            const ORIGIN_SUGGESTION: ::core::option::Option<&'static str> = #origin_suggestion;

            #[inline]
            #[allow(unused_variables, unused_parens, clippy::all, clippy::pedantic)]
            fn fields<T: ::liestab::Real>(&self, x: &#na::SVector<T, #n>) -> #na::SMatrix<T, #n, #m> {
                #fields_body
                let mut __fields = #na::SMatrix::<T, #n, #m>::zeros();
                #fields_fill
                __fields
            }

            #[inline]
            #[allow(unused_variables, unused_parens, clippy::all, clippy::pedantic)]
            fn fields_times<T: ::liestab::Real>(
                &self,
                x: &#na::SVector<T, #n>,
                u: &#na::SVector<T, #m>,
            ) -> #na::SVector<T, #n> {
                #fields_body
                #(#input_vars)*
                #applied
            }

            #[inline]
            #[allow(unused_variables, unused_parens, clippy::all, clippy::pedantic)]
            fn frame<T: ::liestab::Real>(&self, x: &#na::SVector<T, #n>) -> #na::SMatrix<T, #n, #n> {
                #frame_body
                let mut __frame = #na::SMatrix::<T, #n, #n>::zeros();
                #frame_fill
                __frame
            }

            #[inline]
            #[allow(unused_variables, unused_parens, clippy::all, clippy::pedantic)]
            fn fields_and_frame<T: ::liestab::Real>(
                &self,
                x: &#na::SVector<T, #n>,
            ) -> (#na::SMatrix<T, #n, #m>, #na::SMatrix<T, #n, #n>) {
                #joint_body
                let mut __fields = #na::SMatrix::<T, #n, #m>::zeros();
                #joint_fields
                let mut __frame = #na::SMatrix::<T, #n, #n>::zeros();
                #joint_frame
                (__fields, __frame)
            }

            #fused
        }
    };
    let stats = EmitStats {
        fields: fields_sched.ops,
        frame: frame_sched.ops,
        joint: joint_sched.ops,
        fused: fused_ops,
        solve: solve_plan.err(),
    };
    Ok((tokens, stats))
}

fn ids(out: &[(Id, usize, usize)]) -> Vec<Id> {
    out.iter().map(|o| o.0).collect()
}
