//! The struct that the attribute is on: its named `f64` fields are the parameters.

use syn::spanned::Spanned;

/// The struct-side input: parameters and the other named fields.
#[derive(Default)]
pub struct StructInfo {
    /// Named `f64` fields.
    pub params: Vec<String>,
    /// Named fields of other types, with the type as written.
    pub other_fields: Vec<(String, String)>,
}

/// Reads parameters from the struct: named `f64` fields.
pub fn struct_info(item: &syn::ItemStruct) -> syn::Result<StructInfo> {
    let mut info = StructInfo::default();
    match &item.fields {
        syn::Fields::Named(named) => {
            for f in &named.named {
                let name = f.ident.as_ref().map(|i| i.to_string()).unwrap_or_default();
                let ty = &f.ty;
                let is_f64 =
                    matches!(ty, syn::Type::Path(p) if p.qself.is_none() && p.path.is_ident("f64"));
                if is_f64 && name == "pi" {
                    return Err(syn::Error::new(
                        f.ident.as_ref().map_or_else(|| f.span(), |i| i.span()),
                        "a parameter named `pi` would hide the constant `pi` in expressions; rename the field",
                    ));
                } else if is_f64 {
                    info.params.push(name);
                } else {
                    info.other_fields.push((name, quote::quote!(#ty).to_string()));
                }
            }
        }
        syn::Fields::Unnamed(u) if !u.unnamed.is_empty() => {
            return Err(syn::Error::new(
                u.span(),
                "parameters are named `f64` fields; use `struct Name { pub r: f64 }` instead of a tuple struct",
            ));
        }
        _ => {}
    }
    Ok(info)
}
