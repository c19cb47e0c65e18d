//! Emission of the `ControlAffine` implementation: the constants that describe the system and
//! `fields`, `fields_times`, `frame` and `fields_and_frame` as straight-line, allocation-free
//! Rust.

use proc_macro2::TokenStream;
use quote::quote;

use super::cse::{schedule, OpCounts};
use super::emitter::{fn_attributes, lit, Emitter, NA};
use super::fused::{emit_fused, fields_times_inputs};
use crate::expr::print::{formula, Names};
use crate::expr::{Graph, Id};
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
    /// cofactors, the LU blocks' entries), if the solve was specialised.
    pub fused: Option<OpCounts>,
    /// Why the solve was not specialised, if it was not.
    pub solve: Option<Unsupported>,
}

/// The entries of `fields` or `frame` as `(entry, row, column)`, column by column.
type Outputs = Vec<(Id, usize, usize)>;

/// The `impl ::liestab::ControlAffine<N, M>` block for `item`.
///
/// Fails when an emitted entry would hold a number that is not a finite `f64` (`System::build`
/// rejects such columns at their tokens first, so this is the last guard against emitting a
/// silent NaN).
pub fn emit_impl(sys: &System, item: &syn::ItemStruct) -> syn::Result<(TokenStream, EmitStats)> {
    // The solve's determinants and cofactors are added to a copy of the graph; every id of
    // the system's graph stays valid in it.
    let mut graph = sys.graph.clone();
    let columns: Vec<Vec<Id>> = sys.columns.iter().map(|c| c.entries.clone()).collect();
    let solve_plan = plan(&mut graph, &columns);
    let g = &graph;
    let field_out = outputs(&sys.fields);
    let frame_out = outputs(&columns);
    check_finite(g, &field_out, &frame_out)?;
    let fields_sched = schedule(g, &ids(&field_out));
    let frame_sched = schedule(g, &ids(&frame_out));
    let joint_ids: Vec<Id> = ids(&field_out).into_iter().chain(ids(&frame_out)).collect();
    let joint_sched = schedule(g, &joint_ids);
    let ctx = |s| Emitter { g, s, params: &sys.params, time: None };
    let (fe, fr, jo) = (ctx(&fields_sched), ctx(&frame_sched), ctx(&joint_sched));

    let constants = constants(sys, g);
    let fields = fields_fn(sys, &fe, &field_out);
    let fields_times = fields_times_fn(sys, &fe);
    let frame = frame_fn(sys, &fr, &frame_out);
    let joint = fields_and_frame_fn(sys, &jo, &field_out, &frame_out);
    let (fused, fused_ops) = match &solve_plan {
        Ok(p) => {
            let (tokens, ops) = emit_fused(g, sys, p, &columns, &field_out);
            (tokens, Some(ops))
        }
        Err(_) => (TokenStream::new(), None),
    };
    let (n, m) = (lit(sys.state.len()), lit(sys.fields.len()));
    let name = &item.ident;
    let (impl_generics, ty_generics, where_clause) = item.generics.split_for_impl();
    let tokens = quote! {
        #[automatically_derived]
        impl #impl_generics ::liestab::ControlAffine<#n, #m> for #name #ty_generics #where_clause {
            #constants
            #fields
            #fields_times
            #frame
            #joint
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

/// The last guard against emitting a silent NaN: every entry a finite `f64`.
fn check_finite(g: &Graph, field_out: &Outputs, frame_out: &Outputs) -> syn::Result<()> {
    if g.has_non_finite(&ids(field_out)) || g.has_non_finite(&ids(frame_out)) {
        return Err(syn::Error::new(
            proc_macro2::Span::call_site(),
            "the fields or the frame have a coefficient that is not a finite `f64`; scale the fields or the state variables so that their coefficients are smaller",
        ));
    }
    Ok(())
}

/// The constants that describe the system: names, the frame's words, formulas and sparsity
/// pattern, and the suggestion of a frame regular at the origin.
fn constants(sys: &System, g: &Graph) -> TokenStream {
    let (n, m) = (lit(sys.state.len()), lit(sys.fields.len()));
    let names = Names { state: &sys.state, params: &sys.params };
    let state_names = &sys.state;
    let param_names = &sys.params;
    let field_names = &sys.field_names;
    let column_names = sys.columns.iter().map(|c| &c.name);
    let frame_desc = sys.columns.iter().map(|c| {
        let letters = c.kind.letters().iter().map(|&i| lit(i));
        quote!(::liestab::FrameColumn::word([#(#letters),*]))
    });
    let formulas = |entries: &[Id]| {
        let s = entries.iter().map(|&e| formula(g, e, names));
        quote!([#(#s),*])
    };
    let field_formulas = sys.fields.iter().map(|f| formulas(f));
    let frame_formulas = sys.columns.iter().map(|c| formulas(&c.entries));
    let pattern = (0..sys.state.len()).map(|i| {
        let row = sys.columns.iter().map(|c| !g.is_zero(c.entries[i]));
        quote!([#(#row),*])
    });
    let origin_suggestion = match sys.origin_suggestion() {
        Some(line) => quote!(::core::option::Option::Some(#line)),
        None => quote!(::core::option::Option::None),
    };
    quote! {
        const STATE_NAMES: [&'static str; #n] = [#(#state_names),*];
        const PARAM_NAMES: &'static [&'static str] = &[#(#param_names),*];
        const FIELD_NAMES: [&'static str; #m] = [#(#field_names),*];
        const FRAME: [::liestab::FrameColumn; #n] = [#(#frame_desc),*];
        const COLUMN_NAMES: [&'static str; #n] = [#(#column_names),*];
        const FIELD_FORMULAS: [[&'static str; #n]; #m] = [#(#field_formulas),*];
        const FRAME_FORMULAS: [[&'static str; #n]; #n] = [#(#frame_formulas),*];
        const FRAME_PATTERN: [[bool; #n]; #n] = [#(#pattern),*];
        const ORIGIN_SUGGESTION: ::core::option::Option<&'static str> = #origin_suggestion;
    }
}

/// `fields(x)`: the matrix `f(x)`.
fn fields_fn(sys: &System, em: &Emitter<'_>, field_out: &Outputs) -> TokenStream {
    let (n, m) = (lit(sys.state.len()), lit(sys.fields.len()));
    let attributes = fn_attributes(quote!(inline));
    let body = em.lets();
    let fill = em.fill(&quote!(__fields), field_out);
    quote! {
        #attributes
        fn fields<T: ::liestab::Real>(&self, x: &#NA::SVector<T, #n>) -> #NA::SMatrix<T, #n, #m> {
            #body
            let mut __fields = #NA::SMatrix::<T, #n, #m>::zeros();
            #fill
            __fields
        }
    }
}

/// `fields_times(x, u)`: `f(x) u`, from the nonzero entries of `fields`' schedule only.
fn fields_times_fn(sys: &System, em: &Emitter<'_>) -> TokenStream {
    let (n, m) = (lit(sys.state.len()), lit(sys.fields.len()));
    let attributes = fn_attributes(quote!(inline));
    let body = em.lets();
    let input_vars = (0..sys.fields.len()).map(|i| {
        let (v, il) = (quote::format_ident!("__u{}", i), lit(i));
        quote!(let #v: T = u[#il];)
    });
    let applied = fields_times_inputs(em, &sys.fields, sys.state.len());
    quote! {
        #attributes
        fn fields_times<T: ::liestab::Real>(
            &self,
            x: &#NA::SVector<T, #n>,
            u: &#NA::SVector<T, #m>,
        ) -> #NA::SVector<T, #n> {
            #body
            #(#input_vars)*
            #applied
        }
    }
}

/// `frame(x)`: the matrix `F(x)`.
fn frame_fn(sys: &System, em: &Emitter<'_>, frame_out: &Outputs) -> TokenStream {
    let n = lit(sys.state.len());
    let attributes = fn_attributes(quote!(inline));
    let body = em.lets();
    let fill = em.fill(&quote!(__frame), frame_out);
    quote! {
        #attributes
        fn frame<T: ::liestab::Real>(&self, x: &#NA::SVector<T, #n>) -> #NA::SMatrix<T, #n, #n> {
            #body
            let mut __frame = #NA::SMatrix::<T, #n, #n>::zeros();
            #fill
            __frame
        }
    }
}

/// `fields_and_frame(x)`: both matrices from one schedule.
fn fields_and_frame_fn(
    sys: &System,
    em: &Emitter<'_>,
    field_out: &Outputs,
    frame_out: &Outputs,
) -> TokenStream {
    let (n, m) = (lit(sys.state.len()), lit(sys.fields.len()));
    let attributes = fn_attributes(quote!(inline));
    let body = em.lets();
    let fields = em.fill(&quote!(__fields), field_out);
    let frame = em.fill(&quote!(__frame), frame_out);
    quote! {
        #attributes
        fn fields_and_frame<T: ::liestab::Real>(
            &self,
            x: &#NA::SVector<T, #n>,
        ) -> (#NA::SMatrix<T, #n, #m>, #NA::SMatrix<T, #n, #n>) {
            #body
            let mut __fields = #NA::SMatrix::<T, #n, #m>::zeros();
            #fields
            let mut __frame = #NA::SMatrix::<T, #n, #n>::zeros();
            #frame
            (__fields, __frame)
        }
    }
}

/// Every entry of `vectors` (fields or columns) with its row and column.
fn outputs(vectors: &[Vec<Id>]) -> Outputs {
    vectors
        .iter()
        .enumerate()
        .flat_map(|(j, v)| v.iter().enumerate().map(move |(i, &e)| (e, i, j)))
        .collect()
}

fn ids(out: &[(Id, usize, usize)]) -> Vec<Id> {
    out.iter().map(|o| o.0).collect()
}
