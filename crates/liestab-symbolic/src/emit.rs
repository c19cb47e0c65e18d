//! Emission of the trait implementation as straight-line, allocation-free Rust.

use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

use crate::cse::{schedule, OpCounts, Schedule, Step};
use crate::emit_solve::{fields_times_inputs, route_inputs, solve_code, solve_outputs};
use crate::expr::{Graph, Id, Node};
use crate::print::{formula, Names};
use crate::solve::{plan, SolvePlan, Unsupported};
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

/// `FUSED`, `BLOCK_DETERMINANTS`, `solve_frame` and `fused_rhs` for a specialised solve, and
/// the operation count of the fused function's symbolic part.
fn emit_fused(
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
    let em = |s| Emitter { g, s, params: &sys.params };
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

/// The `impl ::liestab::ControlAffine<N, M>` block for `item`.
pub fn emit_impl(sys: &System, item: &syn::ItemStruct) -> (TokenStream, EmitStats) {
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

    let ctx = |s| Emitter { g, s, params: &sys.params };
    let (fe, fr, jo) = (ctx(&fields_sched), ctx(&frame_sched), ctx(&joint_sched));
    let fields_body = fe.lets();
    let fields_fill = fe.fill(&quote!(__fields), &field_out);
    let frame_body = fr.lets();
    let frame_fill = fr.fill(&quote!(__frame), &frame_out);
    let joint_body = jo.lets();
    let joint_fields = jo.fill(&quote!(__fields), &field_out);
    let joint_frame = jo.fill(&quote!(__frame), &frame_out);

    let na = quote!(::liestab::nalgebra);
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
    (tokens, stats)
}

fn ids(out: &[(Id, usize, usize)]) -> Vec<Id> {
    out.iter().map(|o| o.0).collect()
}

pub(crate) struct Emitter<'a> {
    pub(crate) g: &'a Graph,
    pub(crate) s: &'a Schedule,
    pub(crate) params: &'a [String],
}

const CF: &str = "ComplexField";

impl Emitter<'_> {
    /// The struct field behind parameter `k`.
    fn param(&self, k: u32) -> proc_macro2::Ident {
        format_ident!("{}", self.params[k as usize])
    }

    pub(crate) fn lets(&self) -> TokenStream {
        let mut out = TokenStream::new();
        for step in &self.s.steps {
            out.extend(match *step {
                Step::Var(k) => {
                    let v = format_ident!("__x{}", k);
                    let k = lit(k as usize);
                    quote!(let #v: T = x[#k];)
                }
                Step::Param(k) => {
                    let v = format_ident!("__p{}", k);
                    let field = self.param(k);
                    quote!(let #v: T = ::liestab::__private::c::<T>(self.#field);)
                }
                Step::Let(id) => {
                    let v = temp(id);
                    let e = self.node(id);
                    quote!(let #v: T = #e;)
                }
                Step::Recip(b, e) => {
                    let v = recip(b, e);
                    let be = self.expr(b);
                    let one = constant(1.0);
                    let den = if e == 1 {
                        be
                    } else {
                        let e = Literal::i32_unsuffixed(e);
                        quote!(<T as ::liestab::__private::ComplexField>::powi(#be, #e))
                    };
                    quote!(let #v: T = #one / #den;)
                }
                Step::SinCos(s, c) => {
                    let (vs, vc) = (temp(s), temp(c));
                    let Node::Func(_, u) = *self.g.node(s) else { continue };
                    let u = self.expr(u);
                    quote!(let (#vs, #vc): (T, T) = <T as ::liestab::__private::ComplexField>::sin_cos(#u);)
                }
            });
        }
        out
    }

    fn fill(&self, matrix: &TokenStream, out: &[(Id, usize, usize)]) -> TokenStream {
        let mut ts = TokenStream::new();
        for &(id, i, j) in out {
            if self.g.is_zero(id) {
                continue;
            }
            let e = self.expr(id);
            let (i, j) = (lit(i), lit(j));
            ts.extend(quote!(#matrix[(#i, #j)] = #e;));
        }
        ts
    }

    /// The expression for `id`: its temporary if bound, else its node inline.
    pub(crate) fn expr(&self, id: Id) -> TokenStream {
        if self.s.bound[id.index()] {
            match self.g.node(id) {
                Node::Var(k) => {
                    let v = format_ident!("__x{}", *k);
                    quote!(#v)
                }
                Node::Param(k) => {
                    let v = format_ident!("__p{}", *k);
                    quote!(#v)
                }
                _ => {
                    let v = temp(id);
                    quote!(#v)
                }
            }
        } else {
            self.node(id)
        }
    }

    fn node(&self, id: Id) -> TokenStream {
        let cf = format_ident!("{}", CF);
        match self.g.node(id) {
            Node::Const(c) => constant(c.get()),
            Node::Pi => quote!(<T as ::liestab::__private::RealField>::pi()),
            Node::Var(k) => {
                let k = lit(*k as usize);
                quote!(x[#k])
            }
            Node::Param(k) => {
                let field = self.param(*k);
                quote!(::liestab::__private::c::<T>(self.#field))
            }
            Node::Sum(k, ts) => {
                let mut out = TokenStream::new();
                let mut first = true;
                if k.get() != 0.0 {
                    out.extend(constant(k.get()));
                    first = false;
                }
                for &(t, c) in ts {
                    let c = c.get();
                    let e = self.expr(t);
                    let mag = c.abs();
                    let term = if mag == 1.0 {
                        e
                    } else {
                        let k = constant(mag);
                        quote!(#k * #e)
                    };
                    out.extend(match (first, c < 0.0) {
                        (true, false) => term,
                        (true, true) => quote!(-#term),
                        (false, false) => quote!(+ #term),
                        (false, true) => quote!(- #term),
                    });
                    first = false;
                }
                quote!((#out))
            }
            Node::Product(fs) => {
                let pow = |b: Id, e: i32| {
                    let be = self.expr(b);
                    if e == 1 {
                        be
                    } else {
                        let e = Literal::i32_unsuffixed(e);
                        quote!(<T as ::liestab::__private::#cf>::powi(#be, #e))
                    }
                };
                let shared = |b: Id, e: i32| e < 0 && self.s.recips.contains(&(b, -e));
                let mut num: Vec<TokenStream> =
                    fs.iter().filter(|f| f.1 > 0).map(|&(b, e)| pow(b, e)).collect();
                for &(b, e) in fs.iter().filter(|f| shared(f.0, f.1)) {
                    let v = recip(b, -e);
                    num.push(quote!(#v));
                }
                let den: Vec<TokenStream> = fs
                    .iter()
                    .filter(|f| f.1 < 0 && !shared(f.0, f.1))
                    .map(|&(b, e)| pow(b, -e))
                    .collect();
                let num = if num.is_empty() { constant(1.0) } else { join_mul(num) };
                if den.is_empty() {
                    quote!((#num))
                } else {
                    let den = join_mul(den);
                    quote!((#num / (#den)))
                }
            }
            Node::Powf(b, e) => {
                let (b, e) = (self.expr(*b), self.expr(*e));
                quote!(<T as ::liestab::__private::#cf>::powf(#b, #e))
            }
            Node::Func(f, a) => {
                let a = self.expr(*a);
                // The DSL names are those of nalgebra's `ComplexField` methods.
                let name = format_ident!("{}", f.name());
                quote!(<T as ::liestab::__private::#cf>::#name(#a))
            }
            Node::Atan2(y, x) => {
                let (y, x) = (self.expr(*y), self.expr(*x));
                quote!(<T as ::liestab::__private::RealField>::atan2(#y, #x))
            }
        }
    }
}

/// An unsuffixed integer literal.
pub(crate) fn lit(v: usize) -> Literal {
    Literal::usize_unsuffixed(v)
}

/// `a * b * c`.
fn join_mul(parts: Vec<TokenStream>) -> TokenStream {
    let mut out = TokenStream::new();
    for (i, p) in parts.into_iter().enumerate() {
        if i > 0 {
            out.extend(quote!(*));
        }
        out.extend(p);
    }
    out
}

/// The temporary holding `1 / base^e`.
fn recip(base: Id, e: i32) -> proc_macro2::Ident {
    format_ident!("__r{}_{}", base.index(), e.unsigned_abs() as usize)
}

fn temp(id: Id) -> proc_macro2::Ident {
    format_ident!("__t{}", id.index())
}

/// `c::<T>(v)` with `v` as an `f64` literal; negative values are negated outside.
pub(crate) fn constant(v: f64) -> TokenStream {
    let v = if v.is_finite() { v } else { f64::NAN };
    if v.is_nan() {
        return quote!(::liestab::__private::c::<T>(::core::f64::NAN));
    }
    let lit = Literal::f64_suffixed(v.abs());
    if v < 0.0 {
        quote!((-::liestab::__private::c::<T>(#lit)))
    } else {
        quote!(::liestab::__private::c::<T>(#lit))
    }
}
