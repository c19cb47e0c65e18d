//! `#[liestab::potential(state = [...], time = t, value = ...)]`: the attribute parsed, its
//! names validated and its value lowered into the graph with its exact gradient.

use proc_macro2::Span;
use quote::ToTokens;
use syn::parse::{ParseStream, Parser};
use syn::spanned::Spanned;
use syn::{Expr, Ident};

use super::attr::{parse_entries, state_list};
use super::errors::Errors;
use super::item::StructInfo;
use super::lower::{lower, Scope};
use super::validate::state_names;
use crate::expr::{Graph, Id};

/// The keys of the attribute, in the order the docs present them.
pub const POTENTIAL_KEYS: [&str; 3] = ["state", "time", "value"];

/// A potential lowered into its graph: the value and its derivative by each state variable.
pub struct PotentialModel {
    /// The graph holding the value and the gradient.
    pub graph: Graph,
    /// State variable names, in order; the time, if named, is variable `state.len()`.
    pub state: Vec<String>,
    /// The time's name, if the potential depends on it.
    pub time: Option<String>,
    /// Parameter names (the struct's `f64` fields).
    pub params: Vec<String>,
    /// `P`.
    pub value: Id,
    /// `dP / dx_k`, by state variable.
    pub gradient: Vec<Id>,
}

/// The parsed arguments, every span kept.
#[derive(Default)]
struct PotentialAttr {
    state: Option<(Ident, Vec<Ident>)>,
    time: Option<Ident>,
    value: Option<(Ident, Expr)>,
}

/// Parses, validates and lowers the attribute's arguments for a struct with `info`.
pub fn potential_model(
    tokens: proc_macro2::TokenStream,
    info: &StructInfo,
    call_site: Span,
) -> syn::Result<PotentialModel> {
    let attr = parse_potential_attr(tokens)?;
    let mut errors = Errors::default();
    let (Some((state_key, state)), Some((_, value))) = (&attr.state, &attr.value) else {
        if attr.state.is_none() {
            errors.push(call_site, "missing `state = [x, y, ...]` in `#[liestab::potential(...)]`");
        }
        if attr.value.is_none() {
            errors.push(call_site, "missing `value = ...` (the potential P as one expression) in `#[liestab::potential(...)]`");
        }
        let missing = syn::Error::new(call_site, "missing keys in `#[liestab::potential(...)]`");
        return Err(errors.finish().err().unwrap_or(missing));
    };
    let names = state_names(state, state_key, info, &mut errors);
    let time = attr.time.as_ref().map(|t| t.to_string());
    if let (Some(t), Some(id)) = (&time, &attr.time) {
        if names.contains(t) || info.params.contains(t) || t == "pi" {
            errors.push(id.span(), format!("the time `{t}` has the name of a state variable, a parameter or `pi`; choose another"));
        }
    }
    errors.finish()?;
    lower_value(value, names, time, info)
}

/// The value lowered (the time as the variable after the state) and differentiated.
fn lower_value(
    value: &Expr,
    state: Vec<String>,
    time: Option<String>,
    info: &StructInfo,
) -> syn::Result<PotentialModel> {
    let mut errors = Errors::default();
    if matches!(value, Expr::Array(_) | Expr::Tuple(_)) {
        errors.push(value.span(), "the value of a potential is one expression (a scalar), not a list; add the terms, as in `(x - a) * (x - a) + w / (r - b)`");
        errors.finish()?;
    }
    let mut scope_names = state.clone();
    scope_names.extend(time.iter().cloned());
    if time.is_none() && !state.iter().chain(&info.params).any(|n| n == "t") {
        if let Some(span) = find_ident(value.to_token_stream(), "t") {
            errors.push(span, "`t` is not declared: a potential that depends on the time names it with `time = t`");
            // Lowered as a variable, so that `t` is reported once.
            scope_names.push("t".to_string());
        }
    }
    let scope =
        Scope { state: &scope_names, params: &info.params, other_fields: &info.other_fields };
    let mut graph = Graph::new();
    let Some(p) = lower(&mut graph, value, &scope, &mut errors) else {
        errors.finish()?;
        return Err(syn::Error::new(value.span(), "invalid potential"));
    };
    errors.finish()?;
    let gradient: Vec<Id> = (0..state.len() as u32).map(|k| graph.diff(p, k)).collect();
    let mut outputs = gradient.clone();
    outputs.push(p);
    if graph.has_non_finite(&outputs) {
        return Err(syn::Error::new(
            value.span(),
            "the potential or its gradient has a coefficient that is not a finite `f64`; scale the potential's terms",
        ));
    }
    Ok(PotentialModel { graph, state, time, params: info.params.clone(), value: p, gradient })
}

fn parse_potential_attr(tokens: proc_macro2::TokenStream) -> syn::Result<PotentialAttr> {
    let parser = |input: ParseStream| -> syn::Result<PotentialAttr> {
        let mut attr = PotentialAttr::default();
        let listed = "`state`, `time` (optional) and `value`";
        parse_entries(input, &POTENTIAL_KEYS, listed, |key, input| {
            match key.to_string().as_str() {
                "state" => attr.state = Some((key, state_list(input)?)),
                "time" => {
                    let t: Ident = input.parse().map_err(|e| {
                        syn::Error::new(e.span(), "the time is a plain name such as `t`")
                    })?;
                    attr.time = Some(t);
                }
                _ => attr.value = Some((key, input.parse()?)),
            }
            Ok(())
        })?;
        Ok(attr)
    };
    parser.parse2(tokens)
}

/// The span of the first identifier `name` in `tokens`, looking inside groups.
fn find_ident(tokens: proc_macro2::TokenStream, name: &str) -> Option<Span> {
    tokens.into_iter().find_map(|tree| match tree {
        proc_macro2::TokenTree::Ident(id) if id == name => Some(id.span()),
        proc_macro2::TokenTree::Group(g) => find_ident(g.stream(), name),
        _ => None,
    })
}
