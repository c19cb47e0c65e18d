//! A validated system: names, fields and frame columns as graph nodes.

use proc_macro2::Span;
use syn::spanned::Spanned;

use crate::auto_frame::{self, choose_frame, frame_line};
use crate::bracket::BracketCache;
use crate::errors::{did_you_mean, Errors};
use crate::eval::eval;
use crate::expr::{Graph, Id};
use crate::independence::dependent_column;
use crate::lower::{lower, Scope};
use crate::parse::{FrameItem, FrameSpec, SystemAttr};
use crate::sample::Sampler;

pub use liestab_core::FrameColumn;

/// One column of the frame.
#[derive(Clone, Debug)]
pub struct Column {
    /// Which field or bracket.
    pub kind: FrameColumn,
    /// As the user wrote it, e.g. `[drive, steer]`.
    pub name: String,
    /// Its `n` entries.
    pub entries: Vec<Id>,
}

/// A system ready for emission.
#[derive(Clone, Debug)]
pub struct System {
    /// All expressions, shared.
    pub graph: Graph,
    /// State variable names.
    pub state: Vec<String>,
    /// Parameter names (the struct's `f64` fields).
    pub params: Vec<String>,
    /// Field names, in declared order (one per input).
    pub field_names: Vec<String>,
    /// `fields[i][k]`: entry `k` of field `i`.
    pub fields: Vec<Vec<Id>>,
    /// The frame's columns in declared order.
    pub columns: Vec<Column>,
    /// True when `frame = auto` chose the columns.
    pub frame_chosen: bool,
}

/// The struct-side input: parameters and the other named fields.
#[derive(Default)]
pub struct StructInfo {
    /// Named `f64` fields.
    pub params: Vec<String>,
    /// Named fields of other types, with the type as written.
    pub other_fields: Vec<(String, String)>,
}

/// States at which the frame is sampled for the rank check.
const RANK_SAMPLES: usize = 8;

impl System {
    /// Validates the parsed attribute against the struct and expands every column.
    pub fn build(attr: SystemAttr, info: &StructInfo, call_site: Span) -> syn::Result<System> {
        let mut errors = Errors::default();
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
            errors.push_error(missing("frame", "[field, [field, field], ...]"));
        }
        let (Some((state_key, state)), Some((_, field_defs)), Some((frame_key, frame, frame_span))) =
            (attr.state, attr.fields, attr.frame)
        else {
            return Err(errors.finish().err().unwrap_or_else(|| missing("state", "[...]")));
        };

        // Names.
        let state_names: Vec<String> = state.iter().map(|i| i.to_string()).collect();
        if state.is_empty() {
            errors.push(state_key.span(), "the state is empty; name at least one state variable");
        }
        for (i, id) in state.iter().enumerate() {
            let name = &state_names[i];
            if state_names[..i].contains(name) {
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
        let field_names: Vec<String> = field_defs.iter().map(|f| f.name.to_string()).collect();
        if field_defs.is_empty() {
            errors.push(call_site, "`fields` is empty; a system needs at least one input field");
        }
        for (i, f) in field_defs.iter().enumerate() {
            if field_names[..i].contains(&field_names[i]) {
                errors.push(f.name.span(), format!("field `{}` is declared twice", field_names[i]));
            }
        }

        // Fields.
        let n = state.len();
        let mut graph = Graph::new();
        let scope =
            Scope { state: &state_names, params: &info.params, other_fields: &info.other_fields };
        let mut fields: Vec<Option<Vec<Id>>> = Vec::with_capacity(field_defs.len());
        for f in &field_defs {
            if f.entries.len() != n && n > 0 {
                errors.push(
                    f.span,
                    format!(
                        "field `{}` has {} entr{} but the state has {n} variable{} ({})",
                        f.name,
                        f.entries.len(),
                        if f.entries.len() == 1 { "y" } else { "ies" },
                        if n == 1 { "" } else { "s" },
                        state_names.join(", ")
                    ),
                );
            }
            let entries: Vec<Option<Id>> =
                f.entries.iter().map(|e| lower(&mut graph, e, &scope, &mut errors)).collect();
            let entries: Option<Vec<Id>> = entries.into_iter().collect();
            match entries {
                Some(es) if es.len() == n => {
                    if n > 0 && es.iter().all(|&e| graph.is_zero(e)) {
                        errors.push(
                            f.name.span(),
                            format!(
                                "field `{}` is identically zero, so its input does nothing",
                                f.name
                            ),
                        );
                    }
                    fields.push(Some(es));
                }
                _ => fields.push(None),
            }
        }

        // Frame structure.
        let fields: Option<Vec<Vec<Id>>> = fields.into_iter().collect();
        let frame_chosen = matches!(frame, FrameSpec::Auto(_));
        let kinds: Vec<Option<(FrameColumn, Span)>> = match &frame {
            FrameSpec::Written(items) => {
                if items.len() != n && n > 0 {
                    errors.push(
                        frame_span,
                        format!(
                            "the frame has {} column{} but the state has {n} variables; `F(x)` must be square",
                            items.len(),
                            if items.len() == 1 { "" } else { "s" },
                        ),
                    );
                }
                let kinds: Vec<_> =
                    items.iter().map(|item| column_kind(item, &field_names, &mut errors)).collect();
                check_duplicates(&kinds, &field_names, &mut errors);
                kinds
            }
            // The choice depends on every field being right, so it waits for their errors.
            FrameSpec::Auto(auto) => match &fields {
                Some(fields) if errors.is_empty() => {
                    let input = auto_frame::Fields {
                        graph: &graph,
                        fields,
                        names: &field_names,
                        state: &state_names,
                        params: info.params.len(),
                    };
                    match choose_frame(&input) {
                        Ok(chosen) => chosen.into_iter().map(|k| Some((k, frame_span))).collect(),
                        Err(msg) => {
                            errors.push_error(syn::Error::new_spanned(
                                quote::quote!(#frame_key = #auto),
                                msg,
                            ));
                            Vec::new()
                        }
                    }
                }
                _ => Vec::new(),
            },
        };

        // Columns, for every column that parsed, so that a vanishing bracket is reported
        // together with unrelated mistakes.
        let mut brackets = BracketCache::default();
        let mut columns: Vec<Option<Column>> = Vec::with_capacity(kinds.len());
        for kind in &kinds {
            let (Some(fields), Some((kind, span))) = (&fields, *kind) else {
                columns.push(None);
                continue;
            };
            let entries = brackets.entries(&mut graph, fields, kind);
            let name = column_name(kind, &field_names);
            let self_bracket = kind.degree() >= 2 && kind.letter(0) == kind.letter(1);
            let is_bracket = !kind.is_field();
            if is_bracket && !self_bracket && entries.iter().all(|&e| graph.is_zero(e)) {
                errors.push(
                    span,
                    format!("the bracket `{name}` is identically zero, so it cannot be a column of the frame"),
                );
            }
            columns.push(Some(Column { kind, name, entries }));
        }
        errors.finish()?;
        // Every `None` above recorded an error, so the lists are complete here.
        let (Some(fields), Some(columns)) =
            (fields, columns.into_iter().collect::<Option<Vec<Column>>>())
        else {
            return Err(syn::Error::new(call_site, "liestab could not read this system"));
        };
        let system = System {
            graph,
            state: state_names,
            params: info.params.clone(),
            field_names,
            fields,
            columns,
            frame_chosen,
        };
        if let Err(msg) = system.check_rank() {
            let hint = system
                .auto_frame()
                .map(|line| format!(". `frame = auto` would choose `{line}`"))
                .unwrap_or_default();
            return Err(syn::Error::new(frame_span, format!("{msg}{hint}")));
        }
        Ok(system)
    }

    /// All outputs of the frame, column by column.
    pub fn frame_outputs(&self) -> Vec<Id> {
        self.columns.iter().flat_map(|c| c.entries.iter().copied()).collect()
    }

    /// All outputs of the fields, field by field.
    pub fn field_outputs(&self) -> Vec<Id> {
        self.fields.iter().flatten().copied().collect()
    }

    /// `F(x)` at one state, column-major, evaluated in `f64`.
    pub fn eval_frame(&self, state: &[f64], params: &[f64]) -> Vec<f64> {
        eval(&self.graph, &self.frame_outputs(), state, params)
    }

    /// The `frame = [...]` line of the frame that `frame = auto` chooses, if there is one.
    pub fn auto_frame(&self) -> Option<String> {
        let input = auto_frame::Fields {
            graph: &self.graph,
            fields: &self.fields,
            names: &self.field_names,
            state: &self.state,
            params: self.params.len(),
        };
        choose_frame(&input).ok().map(|kinds| frame_line(&kinds, &self.field_names))
    }

    /// For a written frame that is singular at the origin (at every parameter draw) while
    /// `frame = auto` finds a regular one there: that frame's `frame = [...]` line.
    pub fn origin_suggestion(&self) -> Option<String> {
        if self.frame_chosen {
            return None;
        }
        let n = self.state.len();
        let mut rng = Sampler::default();
        let origin = vec![0.0; n];
        let singular = (0..4).all(|_| {
            let f = self.eval_frame(&origin, &rng.params(self.params.len()));
            f.iter().any(|v| !v.is_finite()) || dependent_column(&f, n).is_some()
        });
        if !singular {
            return None;
        }
        self.auto_frame().filter(|line| *line != self.frame_line())
    }

    /// The `frame = [...]` line that writes this system's frame in the attribute.
    pub fn frame_line(&self) -> String {
        let kinds: Vec<FrameColumn> = self.columns.iter().map(|c| c.kind).collect();
        frame_line(&kinds, &self.field_names)
    }

    /// Rejects a frame that is rank-deficient at every sampled state, saying which column.
    fn check_rank(&self) -> Result<(), String> {
        let n = self.state.len();
        let mut rng = Sampler::default();
        let mut first_dependent: Option<usize> = None;
        for _ in 0..RANK_SAMPLES {
            let x = rng.state(n, 1.0);
            let p = rng.params(self.params.len());
            let f = self.eval_frame(&x, &p);
            if f.iter().any(|v| !v.is_finite()) {
                continue;
            }
            match dependent_column(&f, n) {
                None => return Ok(()),
                Some(j) => {
                    first_dependent.get_or_insert(j);
                }
            }
        }
        let Some(j) = first_dependent else {
            return Ok(());
        };
        let before: Vec<String> =
            self.columns[..j].iter().map(|c| format!("`{}`", c.name)).collect();
        Err(if before.is_empty() {
            format!(
                "the frame is singular at every sampled state: column `{}` vanishes there",
                self.columns[j].name
            )
        } else {
            format!(
                "the frame is singular at every sampled state: column `{}` is a linear combination of {}; choose another column",
                self.columns[j].name,
                before.join(", ")
            )
        })
    }
}

/// The display name of a column, e.g. `[[drive, steer], drive]`.
pub fn column_name(kind: FrameColumn, fields: &[String]) -> String {
    let names: Vec<&str> = fields.iter().map(String::as_str).collect();
    kind.named(&names).to_string()
}

fn field_index(id: &syn::Ident, fields: &[String], errors: &mut Errors) -> Option<usize> {
    let name = id.to_string();
    let pos = fields.iter().position(|f| *f == name);
    if pos.is_none() {
        errors.push(
            id.span(),
            format!(
                "the frame names `{name}`, which is not a field{}; the fields are {}",
                did_you_mean(&name, fields.iter().map(String::as_str)),
                fields.iter().map(|f| format!("`{f}`")).collect::<Vec<_>>().join(", ")
            ),
        );
    }
    pos
}

fn column_kind(
    item: &FrameItem,
    fields: &[String],
    errors: &mut Errors,
) -> Option<(FrameColumn, Span)> {
    use FrameItem::{Bracket, Field};
    match item {
        Field(id) => Some((FrameColumn::field(field_index(id, fields, errors)?), id.span())),
        Bracket(span, l, r) => match (&**l, &**r) {
            (Field(a), Field(b)) => {
                let (a, b) = (field_index(a, fields, errors), field_index(b, fields, errors));
                Some((FrameColumn::bracket(a?, b?), *span))
            }
            (Bracket(_, a, b), Field(c)) => match (&**a, &**b) {
                (Field(a), Field(b)) => {
                    let a = field_index(a, fields, errors);
                    let b = field_index(b, fields, errors);
                    let c = field_index(c, fields, errors);
                    Some((FrameColumn::word([a?, b?, c?]), *span))
                }
                _ => {
                    errors.push(
                        *span,
                        "brackets deeper than second order are not supported; a column is a field, `[a, b]` or `[[a, b], c]`",
                    );
                    None
                }
            },
            (Field(a), Bracket(_, b, c)) => {
                let inner = match (&**b, &**c) {
                    (Field(b), Field(c)) => format!("[{b}, {c}]"),
                    _ => "[b, c]".to_string(),
                };
                errors.push(
                    *span,
                    format!(
                        "write second-order brackets with the inner bracket first, as `[[a, b], c]`: `[{a}, {inner}]` equals `-[{inner}, {a}]`"
                    ),
                );
                None
            }
            (Bracket(..), Bracket(..)) => {
                let deep = [l, r].iter().any(|x| matches!(&***x, Bracket(_, p, q) if matches!(**p, Bracket(..)) || matches!(**q, Bracket(..))));
                let msg = if deep {
                    "brackets deeper than second order are not supported; a column is a field, `[a, b]` or `[[a, b], c]`"
                } else {
                    "a bracket of two brackets, `[[a, b], [c, d]]`, is of third order; a column is a field, `[a, b]` or `[[a, b], c]`"
                };
                errors.push(*span, msg);
                None
            }
        },
    }
}

fn check_duplicates(kinds: &[Option<(FrameColumn, Span)>], fields: &[String], errors: &mut Errors) {
    // Antisymmetry: [a, b] = -[b, a], so both span the same line.
    let canon = |k: FrameColumn| {
        let mut letters = [0; liestab_core::MAX_DEGREE];
        let letters = &mut letters[..k.degree()];
        letters.copy_from_slice(k.letters());
        if letters.len() >= 2 && letters[0] > letters[1] {
            letters.swap(0, 1);
        }
        FrameColumn::from_letters(letters)
    };
    for (j, k) in kinds.iter().enumerate() {
        let Some((k, span)) = *k else { continue };
        if let (Some(a), Some(b)) = (k.letter(0), k.letter(1)) {
            if a == b {
                errors.push(
                    span,
                    format!(
                        "`[{0}, {0}]` is identically zero (a bracket of a field with itself)",
                        fields[a]
                    ),
                );
                continue;
            }
        }
        let earlier = kinds[..j].iter().flatten().find(|(e, _)| canon(*e) == canon(k));
        if let Some((e, _)) = earlier {
            let (this, that) = (column_name(k, fields), column_name(*e, fields));
            let msg = if *e == k {
                format!("column `{this}` appears twice in the frame")
            } else {
                format!("column `{this}` is minus column `{that}` (brackets are antisymmetric); the frame would be singular")
            };
            errors.push(span, msg);
        }
    }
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
