//! Parsing the attribute's arguments into a syntax tree that keeps every span.

use proc_macro2::{Span, TokenStream};
use syn::parse::{ParseStream, Parser};
use syn::punctuated::Punctuated;
use syn::{braced, bracketed, Expr, Ident, Token};

use super::errors::{did_you_mean, Errors};

/// The keys of the attribute, in the order the docs present them.
pub const KEYS: [&str; 3] = ["state", "fields", "frame"];

/// The parsed `#[liestab::system(...)]` arguments.
#[derive(Debug)]
pub struct SystemAttr {
    /// `state = [...]`: the key and the variable names.
    pub state: Option<(Ident, Vec<Ident>)>,
    /// `fields = { ... }`: the key and the fields.
    pub fields: Option<(Ident, Vec<FieldDef>)>,
    /// `frame = [...]` or `frame = auto`: the key, the columns or `auto`, and the span of the
    /// value.
    pub frame: Option<(Ident, FrameSpec, Span)>,
}

/// The value of `frame`: columns written by the user, or `auto` (liestab chooses them).
#[derive(Debug)]
pub enum FrameSpec {
    /// `frame = [...]`: the columns as written.
    Written(Vec<FrameItem>),
    /// `frame = auto`: the `auto` token.
    Auto(Ident),
}

/// One named vector field: `name: [e1, ..., en]`.
#[derive(Debug)]
pub struct FieldDef {
    /// The field's name.
    pub name: Ident,
    /// Its entries, one per state variable.
    pub entries: Vec<Expr>,
    /// Span of the bracketed entry list.
    pub span: Span,
}

/// One column of the frame: a field name or a bracket of two columns.
#[derive(Debug, Clone)]
pub enum FrameItem {
    /// A field, by name.
    Field(Ident),
    /// `[left, right]`, with the span of the brackets.
    Bracket(Span, Box<FrameItem>, Box<FrameItem>),
}

impl FrameItem {
    /// Span covering the whole item.
    pub fn span(&self) -> Span {
        match self {
            FrameItem::Field(id) => id.span(),
            FrameItem::Bracket(s, _, _) => *s,
        }
    }
}

/// Parses the attribute's arguments, collecting every error found.
pub fn parse_attr(tokens: TokenStream) -> syn::Result<SystemAttr> {
    let parser = |input: ParseStream| -> syn::Result<SystemAttr> {
        let mut attr = SystemAttr { state: None, fields: None, frame: None };
        parse_entries(input, &KEYS, "`state`, `fields` and `frame`", |key, input| {
            match key.to_string().as_str() {
                "state" => attr.state = Some((key, state_list(input)?)),
                "fields" => {
                    let content;
                    braced!(content in input);
                    let defs = separated(&content, "fields", parse_field)?;
                    attr.fields = Some((key, defs));
                }
                _ => {
                    let (spec, span) = parse_frame(input)?;
                    attr.frame = Some((key, spec, span));
                }
            }
            Ok(())
        })?;
        Ok(attr)
    };
    parser.parse2(tokens)
}

/// The value of `state = [x, y, ...]`: the variables' names.
pub(crate) fn state_list(input: ParseStream) -> syn::Result<Vec<Ident>> {
    let content;
    bracketed!(content in input);
    separated(&content, "state variables", |c| {
        c.parse::<Ident>().map_err(|e| {
            syn::Error::new(e.span(), "a state variable is a plain name such as `theta`")
        })
    })
}

/// The `key = value, ...` entries, every error found collected: `entry` parses the value of
/// each key among `keys` after its `key =`; a key given twice is an error, and an unknown one
/// (with a hint among `keys`, which are listed as `listed`) has its value skipped, so that the
/// remaining keys are still checked.
pub(crate) fn parse_entries(
    input: ParseStream,
    keys: &[&str],
    listed: &str,
    mut entry: impl FnMut(Ident, ParseStream) -> syn::Result<()>,
) -> syn::Result<()> {
    let mut errors = Errors::default();
    let mut seen: Vec<String> = Vec::new();
    while !input.is_empty() {
        let key: Ident = input.parse()?;
        input.parse::<Token![=]>()?;
        let name = key.to_string();
        if keys.contains(&name.as_str()) {
            if seen.contains(&name) {
                errors.push(key.span(), format!("`{name}` is given twice"));
            }
            seen.push(name);
            entry(key, input)?;
        } else {
            let hint = did_you_mean(&name, keys.iter().copied());
            errors.push(key.span(), format!("unknown key `{name}`{hint}; the keys are {listed}"));
            while !input.is_empty() && !input.peek(Token![,]) {
                input.parse::<proc_macro2::TokenTree>()?;
            }
        }
        if input.is_empty() {
            break;
        }
        input.parse::<Token![,]>()?;
    }
    errors.finish()
}

/// Items separated by commas (a trailing comma allowed), with a message naming what is listed.
fn separated<T>(
    input: ParseStream,
    what: &str,
    mut item: impl FnMut(ParseStream) -> syn::Result<T>,
) -> syn::Result<Vec<T>> {
    let mut out = Vec::new();
    while !input.is_empty() {
        out.push(item(input)?);
        if input.is_empty() {
            break;
        }
        if !input.peek(Token![,]) {
            return Err(input.error(format!("expected `,` between {what}")));
        }
        input.parse::<Token![,]>()?;
    }
    Ok(out)
}

fn parse_field(input: ParseStream) -> syn::Result<FieldDef> {
    let name: Ident = input.parse().map_err(|e| {
        syn::Error::new(e.span(), "expected a field such as `drive: [cos(theta), sin(theta), 0]`")
    })?;
    input.parse::<Token![:]>()?;
    let content;
    let list = bracketed!(content in input);
    let entries = Punctuated::<Expr, Token![,]>::parse_terminated(&content)?;
    Ok(FieldDef { name, entries: entries.into_iter().collect(), span: list.span.join() })
}

/// The value of `frame`: `auto` or a bracketed list of columns.
fn parse_frame(input: ParseStream) -> syn::Result<(FrameSpec, Span)> {
    if input.peek(Ident) {
        let word: Ident = input.parse()?;
        if word == "auto" {
            let span = word.span();
            return Ok((FrameSpec::Auto(word), span));
        }
        let hint = did_you_mean(&word.to_string(), ["auto"]);
        return Err(syn::Error::new(
            word.span(),
            format!(
                "expected `auto` or a list of columns such as `[drive, steer, [drive, steer]]`{hint}"
            ),
        ));
    }
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(
            "expected `auto` or a list of columns such as `[drive, steer, [drive, steer]]`",
        ));
    }
    let content;
    let list = bracketed!(content in input);
    let items = separated(&content, "columns", parse_frame_item)?;
    Ok((FrameSpec::Written(items), list.span.join()))
}

fn parse_frame_item(input: ParseStream) -> syn::Result<FrameItem> {
    if input.peek(syn::token::Bracket) {
        let content;
        let b = bracketed!(content in input);
        let span = b.span.join();
        let items =
            Punctuated::<FrameItem, Token![,]>::parse_terminated_with(&content, parse_frame_item)?;
        let mut items = items.into_iter();
        match (items.next(), items.next(), items.next()) {
            (Some(l), Some(r), None) => Ok(FrameItem::Bracket(span, Box::new(l), Box::new(r))),
            _ => Err(syn::Error::new(
                span,
                "a Lie bracket takes exactly two operands, as in `[drive, steer]`",
            )),
        }
    } else if input.peek(Ident) {
        Ok(FrameItem::Field(input.parse()?))
    } else {
        Err(input.error("expected a field name or a bracket such as `[drive, steer]`"))
    }
}
