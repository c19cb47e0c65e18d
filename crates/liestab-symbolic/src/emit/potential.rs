//! Emission of the `Potential` implementation: the value and its exact gradient as
//! straight-line, allocation-free Rust, generic over the float type.

use proc_macro2::TokenStream;
use quote::quote;

use super::cse::schedule;
use super::emitter::{fn_attributes, lit, Emitter, NA};
use crate::expr::print::{formula, Names};
use crate::front::potential::PotentialModel;

/// The `impl ::liestab::Potential<N>` block for `item`.
pub fn emit_potential(model: &PotentialModel, item: &syn::ItemStruct) -> TokenStream {
    let n = lit(model.state.len());
    let name = &item.ident;
    let (impl_generics, ty_generics, where_clause) = item.generics.split_for_impl();
    let g = &model.graph;
    let mut names_with_time = model.state.clone();
    names_with_time.extend(model.time.iter().cloned());
    let names = Names { state: &names_with_time, params: &model.params };
    let state_names = &model.state;
    let value_formula = formula(g, model.value, names);
    let gradient_formulas = model.gradient.iter().map(|&d| formula(g, d, names));
    let time = model.time.as_ref().map(|_| model.state.len() as u32);

    let value_sched = schedule(g, &[model.value]);
    let value_em = Emitter { g, s: &value_sched, params: &model.params, time };
    let value_lets = value_em.lets();
    let value_expr = value_em.expr(model.value);
    // The value too: the gradient is refused (NaN) wherever P is not finite, though the
    // derivative's own formula may be defined there (that of `ln(u)` is `u' / u` for u < 0).
    let mut grad_outputs = model.gradient.clone();
    grad_outputs.push(model.value);
    let grad_sched = schedule(g, &grad_outputs);
    let grad_em = Emitter { g, s: &grad_sched, params: &model.params, time };
    let grad_lets = grad_em.lets();
    let grad_exprs = model.gradient.iter().map(|&d| grad_em.expr(d));
    let grad_value = grad_em.expr(model.value);
    let attributes = fn_attributes(quote!(inline));
    quote! {
        #[automatically_derived]
        impl #impl_generics ::liestab::Potential<#n> for #name #ty_generics #where_clause {
            const STATE_NAMES: [&'static str; #n] = [#(#state_names),*];
            const VALUE_FORMULA: &'static str = #value_formula;
            const GRADIENT_FORMULAS: [&'static str; #n] = [#(#gradient_formulas),*];

            #attributes
            fn value<T: ::liestab::Real>(&self, t: T, x: &#NA::SVector<T, #n>) -> T {
                #value_lets
                #value_expr
            }

            #attributes
            fn gradient<T: ::liestab::Real>(&self, t: T, x: &#NA::SVector<T, #n>) -> #NA::SVector<T, #n> {
                #grad_lets
                let __value: T = #grad_value;
                let __gradient = #NA::SVector::<T, #n>::from([#(#grad_exprs),*]);
                if __value.is_finite() {
                    __gradient
                } else {
                    __gradient.map(|_| T::zero() / T::zero())
                }
            }
        }
    }
}
