//! What `liestab::export_c!(System, prefix = "car")` expands to: `extern "C"` functions over
//! one system's controller, which call `liestab_ffi`. Kept apart from the system's emitters:
//! it reads only the macro's arguments, not the declaration.
//!
//! The same functions are emitted twice: by the proc macro, where the dimensions are inferred
//! from the system's `ControlAffine` implementation, and by the header generator
//! (`liestab_ffi::header`, in a build script), with the dimensions and names as literals and
//! the types cbindgen should see, so that the header declares exactly what the library
//! exports.
//!
//! - `args.rs`: the macro's arguments;
//! - `functions.rs`: the exported functions;
//! - `constants.rs`: the header's constants (dimensions, indices, names and formulas);
//! - `docs.rs`: the C names in the documentation.

mod args;
mod constants;
mod docs;
mod functions;

pub use args::{Export, Float};
pub use constants::{header_constants, Names};
pub use docs::{prefix_doc_literals, prefix_docs};
pub use functions::{emit_functions, Types};

use proc_macro2::TokenStream;

/// `export_c!`'s expansion: the arguments parsed, the functions emitted; a malformed
/// argument is a compile error at its tokens.
pub fn expand_export_c(input: TokenStream) -> TokenStream {
    match syn::parse2::<Export>(input) {
        Ok(export) => {
            let types = Types::inferred(&export);
            let prelude = types.prelude.clone();
            let functions = emit_functions(&export, &types);
            prefix_doc_literals(quote::quote! { #prelude #functions }, &export.prefix)
        }
        Err(e) => e.to_compile_error(),
    }
}
