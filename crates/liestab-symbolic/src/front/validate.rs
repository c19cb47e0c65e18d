//! The first phase of [`System::build`](crate::System::build): the attribute has its three keys,
//! and the names it declares are valid.

use proc_macro2::Span;
use syn::Ident;

use super::attr::{FieldDef, FrameSpec, SystemAttr};
use super::errors::Errors;
use super::item::StructInfo;

/// The attribute with every key present.
pub struct Keys {
    /// The `state` key, for spans.
    pub state_key: Ident,
    /// The state variables as written.
    pub state: Vec<Ident>,
    /// The fields as written.
    pub fields: Vec<FieldDef>,
    /// The `frame` key, for spans.
    pub frame_key: Ident,
    /// The frame: written columns or `auto`.
    pub frame: FrameSpec,
    /// The span of the frame's value.
    pub frame_span: Span,
}

/// The names a system declares, in order.
pub struct Declared {
    /// State variable names.
    pub state: Vec<String>,
    /// Field names.
    pub fields: Vec<String>,
}

/// The three keys, or an error for each one that is missing.
pub fn required_keys(attr: SystemAttr, call_site: Span, errors: &mut Errors) -> syn::Result<Keys> {
    let missing = |key: &str, example: &str| {
        syn::Error::new(
            call_site,
            format!("missing `{key} = {example}` in `#[liestab::system(...)]`"),
        )
    };
    if attr.state.is_none() {
        errors.push_error(missing("state", "[x, y, ...]"));
    }
    if attr.fields.is_none() {
        errors.push_error(missing("fields", "{ name: [...], ... }"));
    }
    if attr.frame.is_none() {
        errors.push_error(syn::Error::new(
            call_site,
            "missing `frame = auto` (liestab chooses the columns) or `frame = [field, [field, field], ...]` in `#[liestab::system(...)]`",
        ));
    }
    let (Some((state_key, state)), Some((_, fields)), Some((frame_key, frame, frame_span))) =
        (attr.state, attr.fields, attr.frame)
    else {
        return Err(errors.finish().err().unwrap_or_else(|| missing("state", "[...]")));
    };
    Ok(Keys { state_key, state, fields, frame_key, frame, frame_span })
}

/// The state and field names, recording an error for an empty state or field list, a name
/// declared twice, and a state variable named as a parameter or `pi`.
pub fn validate_names(
    keys: &Keys,
    info: &StructInfo,
    call_site: Span,
    errors: &mut Errors,
) -> Declared {
    let state_names = state_names(&keys.state, &keys.state_key, info, errors);
    let field_defs = &keys.fields;
    let field_names: Vec<String> = field_defs.iter().map(|f| f.name.to_string()).collect();
    if field_defs.is_empty() {
        errors.push(call_site, "`fields` is empty; a system needs at least one input field");
    }
    for (i, f) in field_defs.iter().enumerate() {
        if field_names[..i].contains(&field_names[i]) {
            errors.push(f.name.span(), format!("field `{}` is declared twice", field_names[i]));
        }
    }
    Declared { state: state_names, fields: field_names }
}

/// The state variables' names, recording an error for an empty list, a name declared twice,
/// and a state variable named as a parameter or `pi` (shared with `#[liestab::potential]`).
pub fn state_names(
    state: &[Ident],
    key: &Ident,
    info: &StructInfo,
    errors: &mut Errors,
) -> Vec<String> {
    let names: Vec<String> = state.iter().map(|i| i.to_string()).collect();
    if state.is_empty() {
        errors.push(key.span(), "the state is empty; name at least one state variable");
    }
    for (i, id) in state.iter().enumerate() {
        let name = &names[i];
        if names[..i].contains(name) {
            errors.push(id.span(), format!("state variable `{name}` is declared twice"));
        } else if info.params.contains(name) {
            errors.push(
                id.span(),
                format!("state variable `{name}` has the name of a parameter (a field of the struct); rename one of them"),
            );
        } else if name == "pi" {
            errors.push(id.span(), "`pi` is the constant; choose another state name");
        }
    }
    names
}
