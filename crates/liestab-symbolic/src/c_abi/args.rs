//! The arguments of `export_c!`: the system's type, then `prefix = "car"` (required),
//! `float = f32 | f64` (default `f64`) and `system = expr` (the value each controller is
//! built with; default `Default::default()`).

use proc_macro2::Span;
use syn::parse::{Parse, ParseStream};
use syn::{Expr, Ident, LitStr, Token, Type};

/// The float type the exported controller computes in (and the C side passes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Float {
    /// `float` in C.
    F32,
    /// `double` in C.
    F64,
}

impl Float {
    /// The Rust type's name.
    pub fn rust_name(self) -> &'static str {
        match self {
            Float::F32 => "f32",
            Float::F64 => "f64",
        }
    }
}

/// The parsed arguments of one `export_c!`.
#[derive(Clone, Debug)]
pub struct Export {
    /// The system's type.
    pub system: Type,
    /// What every exported name starts with (`car` gives `car_sample`, `CAR_STATES`).
    pub prefix: String,
    /// The float type.
    pub float: Float,
    /// The system value, if not `Default::default()`.
    pub value: Option<Expr>,
}

impl Parse for Export {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let system: Type = input.parse()?;
        let (mut prefix, mut float, mut value) = (None, None, None);
        while !input.is_empty() {
            input.parse::<Token![,]>()?;
            if input.is_empty() {
                break;
            }
            let key: Ident = input.parse()?;
            input.parse::<Token![=]>()?;
            let repeated = |seen: bool| {
                if seen {
                    Err(syn::Error::new(key.span(), format!("`{key}` is given twice")))
                } else {
                    Ok(())
                }
            };
            match key.to_string().as_str() {
                "prefix" => {
                    repeated(prefix.is_some())?;
                    prefix = Some(parse_prefix(input)?);
                }
                "float" => {
                    repeated(float.is_some())?;
                    float = Some(parse_float(input)?);
                }
                "system" => {
                    repeated(value.is_some())?;
                    value = Some(input.parse::<Expr>()?);
                }
                _ => {
                    return Err(syn::Error::new(
                        key.span(),
                        format!("unknown key `{key}`: expected `prefix`, `float` or `system`"),
                    ))
                }
            }
        }
        let Some(prefix) = prefix else {
            return Err(syn::Error::new(
                Span::call_site(),
                "missing `prefix = \"...\"`: the C names start with it (`car` gives `car_sample`)",
            ));
        };
        Ok(Export { system, prefix, float: float.unwrap_or(Float::F64), value })
    }
}

/// A prefix that makes C identifiers: a letter or `_`, then letters, digits and `_`.
fn parse_prefix(input: ParseStream) -> syn::Result<String> {
    let lit: LitStr = input.parse()?;
    let s = lit.value();
    let mut chars = s.chars();
    let first_ok = chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_');
    if !first_ok || !chars.all(|c| c.is_ascii_alphanumeric() || c == '_') {
        return Err(syn::Error::new(
            lit.span(),
            format!("prefix `{s}` is not a C identifier: use ASCII letters, digits and `_`, not starting with a digit"),
        ));
    }
    Ok(s)
}

fn parse_float(input: ParseStream) -> syn::Result<Float> {
    let ident: Ident = input.parse()?;
    match ident.to_string().as_str() {
        "f32" => Ok(Float::F32),
        "f64" => Ok(Float::F64),
        other => {
            Err(syn::Error::new(ident.span(), format!("float `{other}`: expected `f32` or `f64`")))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Export, Float};

    fn parse(s: &str) -> Result<Export, String> {
        syn::parse_str::<Export>(s).map_err(|e| e.to_string())
    }

    #[test]
    fn the_arguments_parse_with_their_defaults() {
        let e = parse("liestab::models::FrontWheelCar, prefix = \"car\"").expect("valid");
        assert_eq!((e.prefix.as_str(), e.float, e.value.is_none()), ("car", Float::F64, true));
        let e = parse("Unicycle, float = f32, system = Unicycle { r: 0.5 }, prefix = \"uni\",")
            .expect("valid");
        assert_eq!((e.prefix.as_str(), e.float, e.value.is_some()), ("uni", Float::F32, true));
    }

    #[test]
    fn malformed_arguments_say_what_is_wrong() {
        let cases = [
            ("Car", "missing `prefix = \"...\"`: the C names start with it (`car` gives `car_sample`)"),
            ("Car, prefix = \"9car\"", "prefix `9car` is not a C identifier: use ASCII letters, digits and `_`, not starting with a digit"),
            ("Car, prefix = \"car-1\"", "prefix `car-1` is not a C identifier: use ASCII letters, digits and `_`, not starting with a digit"),
            ("Car, prefix = \"a\", prefix = \"b\"", "`prefix` is given twice"),
            ("Car, prefix = \"a\", float = f16", "float `f16`: expected `f32` or `f64`"),
            ("Car, prefix = \"a\", name = \"b\"", "unknown key `name`: expected `prefix`, `float` or `system`"),
        ];
        for (input, message) in cases {
            assert_eq!(parse(input).err().as_deref(), Some(message), "{input}");
        }
    }
}
