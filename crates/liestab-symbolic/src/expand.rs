//! The macro's whole job as an ordinary function: tokens in, tokens (or errors) out.
//!
//! The pipeline: parse the attribute and the struct ([`front`](crate::front)), build the
//! [`System`] (validation, lowering, the frame, its brackets and checks), then emit the
//! implementation ([`emit`](crate::emit)).

use proc_macro2::{Span, TokenStream};
use quote::quote;

use crate::emit::{emit_impl, emit_potential, EmitStats};
use crate::front::attr::parse_attr;
use crate::front::item::struct_info;
use crate::front::potential::potential_model;
use crate::system::System;

/// A successful expansion with its measurements.
pub struct Expansion {
    /// The struct followed by the generated `impl`.
    pub tokens: TokenStream,
    /// The validated system (graph, names, columns).
    pub system: System,
    /// Operation counts of the emitted functions.
    pub stats: EmitStats,
}

/// Parses, validates and expands `#[liestab::system(attr)] item`.
pub fn expand_system(attr: TokenStream, item: TokenStream) -> syn::Result<Expansion> {
    let strukt: syn::ItemStruct = syn::parse2(item.clone()).map_err(|e| {
        syn::Error::new(
            e.span(),
            "`#[liestab::system]` goes on a struct, such as `pub struct Car;`",
        )
    })?;
    let info = struct_info(&strukt);
    let attr = parse_attr(attr);
    let (info, attr) = match (info, attr) {
        (Ok(i), Ok(a)) => (i, a),
        (Err(mut a), Err(b)) => {
            a.combine(b);
            return Err(a);
        }
        (Err(e), _) | (_, Err(e)) => return Err(e),
    };
    let system = System::build(attr, &info, Span::call_site())?;
    let (imp, stats) = emit_impl(&system, &strukt)?;
    let mut strukt = strukt;
    if system.frame_chosen {
        // The choice shows in the struct's documentation, ready to paste into the attribute.
        let doc = format!(" Frame chosen by `frame = auto`: `{}`.", system.frame_line());
        if strukt.attrs.iter().any(|a| a.path().is_ident("doc")) {
            strukt.attrs.push(syn::parse_quote!(#[doc = ""]));
        }
        strukt.attrs.push(syn::parse_quote!(#[doc = #doc]));
    }
    Ok(Expansion { tokens: quote!(#strukt #imp), system, stats })
}

/// [`expand_system`] of the attribute's arguments and the item written as text (for tests,
/// benches and tools).
pub fn expand_str(attr: &str, item: &str) -> syn::Result<Expansion> {
    let tokens = |src: &str| {
        src.parse::<TokenStream>().map_err(|e| syn::Error::new(Span::call_site(), e.to_string()))
    };
    expand_system(tokens(attr)?, tokens(item)?)
}

/// The macro's output: the expansion, or the item unchanged followed by the compile errors
/// (so that one mistake does not also make the struct disappear).
pub fn expand(attr: TokenStream, item: TokenStream) -> TokenStream {
    match expand_system(attr, item.clone()) {
        Ok(e) => e.tokens,
        Err(e) => {
            let err = e.to_compile_error();
            quote!(#item #err)
        }
    }
}

/// Parses, validates and expands `#[liestab::potential(attr)] item`: the struct followed by
/// its `Potential` implementation.
pub fn expand_potential_system(attr: TokenStream, item: TokenStream) -> syn::Result<TokenStream> {
    let strukt: syn::ItemStruct = syn::parse2(item).map_err(|e| {
        syn::Error::new(
            e.span(),
            "`#[liestab::potential]` goes on a struct, such as `pub struct Obstacle { pub r: f64 }`",
        )
    })?;
    let info = struct_info(&strukt)?;
    let model = potential_model(attr, &info, Span::call_site())?;
    let imp = emit_potential(&model, &strukt);
    Ok(quote!(#strukt #imp))
}

/// The potential macro's output: the expansion, or the item unchanged followed by the compile
/// errors.
pub fn expand_potential(attr: TokenStream, item: TokenStream) -> TokenStream {
    match expand_potential_system(attr, item.clone()) {
        Ok(tokens) => tokens,
        Err(e) => {
            let err = e.to_compile_error();
            quote!(#item #err)
        }
    }
}
