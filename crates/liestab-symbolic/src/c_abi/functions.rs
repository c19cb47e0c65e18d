//! The exported `extern "C"` functions of one system, and the types they name.

use proc_macro2::{Ident, Span, TokenStream};
use quote::{format_ident, quote};

use super::args::{Export, Float};

/// The types and constants the functions refer to, as the proc macro or the header
/// generator defines them.
#[derive(Clone, Debug)]
pub struct Types {
    /// The items defined before the functions.
    pub prelude: TokenStream,
    /// The controller handle's type (`car_controller`).
    pub controller: TokenStream,
    /// The settings' type.
    pub settings: TokenStream,
    /// The status's type.
    pub status: TokenStream,
    /// The number of states and of inputs, as expressions.
    pub dims: (TokenStream, TokenStream),
}

/// `car_` + `rest` as an identifier.
fn c_name(export: &Export, rest: &str) -> Ident {
    Ident::new(&format!("{}_{rest}", export.prefix), Span::call_site())
}

/// A hidden item's name, unique per export in one module.
fn hidden(export: &Export, rest: &str) -> Ident {
    format_ident!("__LIESTAB_{}_{rest}", export.prefix.to_uppercase())
}

fn float(export: &Export) -> TokenStream {
    match export.float {
        Float::F32 => quote!(f32),
        Float::F64 => quote!(f64),
    }
}

impl Types {
    /// For the proc macro: the dimensions inferred from the system's implementation, the types
    /// as aliases of `liestab_ffi`'s, the names packed as C strings.
    pub fn inferred(export: &Export) -> Types {
        let sys = &export.system;
        let (n, m) = (hidden(export, "N"), hidden(export, "M"));
        let f = float(export);
        let (controller, settings, status) =
            (c_name(export, "controller"), c_name(export, "settings"), c_name(export, "status"));
        let upper = export.prefix.to_uppercase();
        let (states, inputs) = (format_ident!("{upper}_STATES"), format_ident!("{upper}_INPUTS"));
        let trait_ = quote!(<#sys as ::liestab_ffi::__private::ControlAffine<#n, #m>>);
        let packed = |what: &str, names: TokenStream| {
            let (len, bytes) = (hidden(export, &format!("{what}_LEN")), hidden(export, what));
            quote! {
                #[doc(hidden)]
                const #len: usize = ::liestab_ffi::names::packed_len(&#names);
                #[doc(hidden)]
                static #bytes: [u8; #len] = ::liestab_ffi::names::pack::<#len>(&#names);
            }
        };
        let state_names = packed("STATE_NAMES", quote!(#trait_::STATE_NAMES));
        let input_names = packed("INPUT_NAMES", quote!(#trait_::FIELD_NAMES));
        let column_names = packed("COLUMN_NAMES", quote!(#trait_::COLUMN_NAMES));
        let prelude = quote! {
            #[doc(hidden)]
            const #n: usize = ::liestab_ffi::__private::states::<#sys, _, _>();
            #[doc(hidden)]
            const #m: usize = ::liestab_ffi::__private::inputs::<#sys, _, _>();
            /// The controller behind a C handle.
            #[allow(non_camel_case_types)]
            pub type #controller = ::liestab_ffi::Handle<#sys, #n, #m, #f>;
            /// The settings a controller is built from.
            #[allow(non_camel_case_types)]
            pub type #settings = ::liestab_ffi::Settings<#n, #m>;
            /// What an entry point did.
            #[allow(non_camel_case_types)]
            pub type #status = ::liestab_ffi::Status;
            /// The number of states.
            pub const #states: usize = #n;
            /// The number of inputs.
            pub const #inputs: usize = #m;
            #state_names
            #input_names
            #column_names
        };
        Types {
            prelude,
            controller: quote!(#controller),
            settings: quote!(#settings),
            status: quote!(#status),
            dims: (quote!(#n), quote!(#m)),
        }
    }

    /// For the header: the dimensions as literals, the handle an opaque struct, the settings
    /// and the status `liestab_ffi`'s own definitions (which the generator hands to cbindgen
    /// beside these functions).
    pub fn literal(export: &Export, states: usize, inputs: usize) -> Types {
        let controller = c_name(export, "controller");
        let prelude = quote! {
            /// A controller (opaque): from `init` into your storage, or from `create`.
            pub struct #controller { _opaque: u8 }
        };
        Types {
            prelude,
            controller: quote!(#controller),
            settings: quote!(Settings<#states, #inputs>),
            status: quote!(Status),
            dims: (quote!(#states), quote!(#inputs)),
        }
    }
}

/// Every exported function of `export`.
pub fn emit_functions(export: &Export, types: &Types) -> TokenStream {
    let mut out = construction(export, types);
    out.extend(ownership(export, types));
    out.extend(control(export, types));
    out.extend(checking(export, types));
    out.extend(messages(export, types));
    out
}

/// The attributes every exported function has.
fn exported() -> TokenStream {
    quote! {
        #[unsafe(no_mangle)]
        #[allow(unsafe_code)]
    }
}

/// `S, N, M, T` for the entry points.
fn generics(export: &Export, types: &Types) -> TokenStream {
    let (sys, f, (n, m)) = (&export.system, float(export), &types.dims);
    quote!(#sys, #n, #m, #f)
}

/// The system value each controller is built with.
fn system_value(export: &Export) -> TokenStream {
    let sys = &export.system;
    match &export.value {
        Some(expr) => quote!(|| -> #sys { #expr }),
        None => quote!(<#sys as ::core::default::Default>::default),
    }
}

/// The default settings, the storage's size and alignment, `init`.
fn construction(export: &Export, types: &Types) -> TokenStream {
    let (attrs, g, value) = (exported(), generics(export, types), system_value(export));
    let Types { controller: c, settings: s, status: st, dims: (n, m), .. } = types;
    let names = ["default_settings", "controller_size", "controller_align", "init"];
    let [defaults, size, align, init] = names.map(|name| c_name(export, name));
    quote! {
        /// The Rust builder's defaults: gamma 1, eps 0.1, target 0, automatic frequencies, no
        /// input limits, equal amplitude weights.
        #attrs
        pub extern "C" fn #defaults() -> #s {
            ::liestab_ffi::entry::default_settings::<#n, #m>()
        }
        /// The bytes of storage `init` needs.
        #attrs
        pub extern "C" fn #size() -> usize {
            ::liestab_ffi::entry::controller_size::<#c>()
        }
        /// The alignment `init`'s storage needs.
        #attrs
        pub extern "C" fn #align() -> usize {
            ::liestab_ffi::entry::controller_align::<#c>()
        }
        /// Builds a controller from `settings` into `storage` (`size` bytes, aligned to
        /// `controller_align()`; no allocation), which is then the handle. A refusal leaves
        /// `storage` unused; `check_settings` gives its full message.
        ///
        /// # Safety
        /// `storage` holds `size` writable bytes; `settings` points to settings.
        #attrs
        pub unsafe extern "C" fn #init(
            storage: *mut ::core::ffi::c_void,
            size: usize,
            settings: *const #s,
        ) -> #st {
            unsafe { ::liestab_ffi::entry::init::<#g>(storage, size, settings, #value) }
        }
    }
}

/// `create`, `free`, `check_settings`.
fn ownership(export: &Export, types: &Types) -> TokenStream {
    let (attrs, g, value) = (exported(), generics(export, types), system_value(export));
    let Types { controller: c, settings: s, status: st, .. } = types;
    let [create, free, check] =
        ["create", "free", "check_settings"].map(|name| c_name(export, name));
    quote! {
        /// Builds a controller from `settings` on the heap and writes its handle to `*out`
        /// (free it with `free`); `NO_ALLOCATOR` in a library built without std.
        ///
        /// # Safety
        /// `settings` points to settings; `out` has room for one pointer.
        #attrs
        pub unsafe extern "C" fn #create(settings: *const #s, out: *mut *mut #c) -> #st {
            unsafe { ::liestab_ffi::entry::create::<#g>(settings, out, #value) }
        }
        /// Frees a handle from `create` (NULL is ignored).
        ///
        /// # Safety
        /// `controller` came from `create` and is freed once.
        #attrs
        pub unsafe extern "C" fn #free(controller: *mut #c) {
            unsafe { ::liestab_ffi::entry::free::<#c>(controller) }
        }
        /// Checks `settings` as `init` would, writing the full message (the Rust error's, or
        /// `ok`) to `message` (`capacity` bytes, truncated, NUL-terminated; NULL with 0
        /// for none).
        ///
        /// # Safety
        /// `settings` points to settings; `message` holds `capacity` writable bytes.
        #attrs
        pub unsafe extern "C" fn #check(
            settings: *const #s,
            message: *mut ::core::ffi::c_char,
            capacity: usize,
        ) -> #st {
            unsafe { ::liestab_ffi::entry::check_settings::<#g>(settings, message, capacity, #value) }
        }
    }
}

/// `sample`, `inputs`, `coefficients`.
fn control(export: &Export, types: &Types) -> TokenStream {
    let (attrs, g, f) = (exported(), generics(export, types), float(export));
    let Types { controller: c, status: st, .. } = types;
    let [sample, inputs, coefficients] =
        ["sample", "inputs", "coefficients"].map(|name| c_name(export, name));
    quote! {
        /// Samples the state `x` (`STATES` values) at the sampling time `t` (or 0 at each
        /// sample, passing the time since it to `inputs`): computes and holds the
        /// coefficients a(x) for the period. Refuses a non-finite state and a singular frame
        /// (and then drops the held coefficients).
        ///
        /// # Safety
        /// `controller` is a handle; `x` points to `STATES` values.
        #attrs
        pub unsafe extern "C" fn #sample(controller: *mut #c, t: #f, x: *const #f) -> #st {
            unsafe { ::liestab_ffi::entry::sample::<#g>(controller, t, x) }
        }
        /// Writes the inputs at time `t` (`INPUTS` values to `u`) from the held coefficients:
        /// call it at the actuator rate until the next sample. Refuses a time whose
        /// oscillator phase is lost and an input that overflows.
        ///
        /// # Safety
        /// `controller` is a handle; `u` has room for `INPUTS` values.
        #attrs
        pub unsafe extern "C" fn #inputs(controller: *mut #c, t: #f, u: *mut #f) -> #st {
            unsafe { ::liestab_ffi::entry::inputs::<#g>(controller, t, u) }
        }
        /// Writes the held coefficients a(x(t_j)) (`STATES` values to `a`).
        ///
        /// # Safety
        /// `controller` is a handle; `a` has room for `STATES` values.
        #attrs
        pub unsafe extern "C" fn #coefficients(controller: *mut #c, a: *mut #f) -> #st {
            unsafe { ::liestab_ffi::entry::coefficients::<#g>(controller, a) }
        }
    }
}

/// `frame`, `fields`: the system's vector fields, for checking.
fn checking(export: &Export, types: &Types) -> TokenStream {
    let (attrs, g, f) = (exported(), generics(export, types), float(export));
    let Types { controller: c, status: st, .. } = types;
    let [frame, fields] = ["frame", "fields"].map(|name| c_name(export, name));
    quote! {
        /// Writes the frame F(x) at `x` (`STATES` values): `STATES * STATES` values to `out`,
        /// column j (a field or bracket, `COLUMN_*`) at `out[j * STATES]`.
        ///
        /// # Safety
        /// `controller` is a handle; `x` points to `STATES` values; `out` has room for
        /// `STATES * STATES`.
        #attrs
        pub unsafe extern "C" fn #frame(controller: *mut #c, x: *const #f, out: *mut #f) -> #st {
            unsafe { ::liestab_ffi::entry::frame::<#g>(controller, x, out) }
        }
        /// Writes the input fields at `x`: `INPUTS * STATES` values to `out`, field i at
        /// `out[i * STATES]`.
        ///
        /// # Safety
        /// `controller` is a handle; `x` points to `STATES` values; `out` has room for
        /// `INPUTS * STATES`.
        #attrs
        pub unsafe extern "C" fn #fields(controller: *mut #c, x: *const #f, out: *mut #f) -> #st {
            unsafe { ::liestab_ffi::entry::fields::<#g>(controller, x, out) }
        }
    }
}

/// `last_error`, `status_message` and the names.
fn messages(export: &Export, types: &Types) -> TokenStream {
    let (attrs, g) = (exported(), generics(export, types));
    let Types { controller: c, status: st, .. } = types;
    let [last, message] = ["last_error", "status_message"].map(|name| c_name(export, name));
    let name_fn = |what: &str, doc: &str| {
        let (func, bytes) = (
            c_name(export, &format!("{what}_name")),
            hidden(export, &format!("{}_NAMES", what.to_uppercase())),
        );
        let doc = format!(
            " The name of {doc} `k` (a static NUL-terminated string), or NULL past the last."
        );
        quote! {
            #[doc = #doc]
            #attrs
            pub extern "C" fn #func(k: usize) -> *const ::core::ffi::c_char {
                ::liestab_ffi::names::name(&#bytes, k)
            }
        }
    };
    let names = [("state", "state"), ("input", "input (field)"), ("column", "frame column")]
        .map(|(what, doc)| name_fn(what, doc));
    quote! {
        /// Returns the status of the controller's last call and writes its full message (the
        /// Rust error's, with the time and state; `ok` after a success) to `message`
        /// (`capacity` bytes, truncated, NUL-terminated; NULL with 0 for none).
        ///
        /// # Safety
        /// `controller` is a handle; `message` holds `capacity` writable bytes.
        #attrs
        pub unsafe extern "C" fn #last(
            controller: *mut #c,
            message: *mut ::core::ffi::c_char,
            capacity: usize,
        ) -> #st {
            unsafe { ::liestab_ffi::entry::last_error::<#g>(controller, message, capacity) }
        }
        /// One sentence for a status code (static, NUL-terminated; any integer).
        #attrs
        pub extern "C" fn #message(status: i32) -> *const ::core::ffi::c_char {
            ::liestab_ffi::entry::status_message(status)
        }
        #(#names)*
    }
}
