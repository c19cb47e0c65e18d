//! The `#[liestab::system]` attribute. Depend on `liestab`, which re-exports it with its
//! documentation; this crate only hands the tokens to `liestab-symbolic`.

use proc_macro::TokenStream;

/// Turns a struct into a control-affine system; see `liestab::system` for the DSL.
#[proc_macro_attribute]
pub fn system(attr: TokenStream, item: TokenStream) -> TokenStream {
    liestab_symbolic::expand(attr.into(), item.into()).into()
}
