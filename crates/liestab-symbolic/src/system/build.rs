//! [`System::build`], phase by phase: required keys and names ([`front::validate`]), the
//! fields' formulas ([`front::fields`]), the frame's words (written, [`front::frame`], or chosen,
//! [`lie::auto_frame`]), the columns' entries ([`lie::bracket`]) and the rank check.
//!
//! Each phase records its errors and the later ones run on what parsed, so that independent
//! mistakes are reported together; a phase that needs every earlier one right (the automatic
//! frame, the rank check) runs only when there is no error so far.
//!
//! [`front::validate`]: crate::front::validate
//! [`front::fields`]: crate::front::fields
//! [`front::frame`]: crate::front::frame
//! [`lie::auto_frame`]: crate::lie::auto_frame
//! [`lie::bracket`]: crate::lie::bracket

use proc_macro2::Span;

use super::{Column, FrameColumn, StructInfo, System};
use crate::expr::{Graph, Id};
use crate::front::attr::{FrameSpec, SystemAttr};
use crate::front::errors::Errors;
use crate::front::fields::lower_fields;
use crate::front::frame::written_frame;
use crate::front::validate::{required_keys, validate_names, Declared, Keys};
use crate::lie::auto_frame::{self, choose_frame};
use crate::lie::bracket::BracketCache;
use crate::lie::column::column_name;
use crate::lie::rank::dependent_column;
use crate::rng::Sampler;

/// States at which the frame is sampled for the rank check.
const RANK_SAMPLES: usize = 8;
/// Every coordinate of a state sampled for the rank check lies in `[-RANK_RADIUS, RANK_RADIUS]`.
const RANK_RADIUS: f64 = 1.0;

/// A frame column as a word, with the span its errors point at.
type Word = Option<(FrameColumn, Span)>;

impl System {
    /// Validates the parsed attribute against the struct and expands every column.
    pub fn build(attr: SystemAttr, info: &StructInfo, call_site: Span) -> syn::Result<System> {
        let mut errors = Errors::default();
        let keys = required_keys(attr, call_site, &mut errors)?;
        let names = validate_names(&keys, info, call_site, &mut errors);
        let mut graph = Graph::new();
        let fields = lower_fields(&mut graph, &keys.fields, &names.state, info, &mut errors);
        let words = resolve_frame(&keys, &graph, fields.as_deref(), &names, info, &mut errors);
        let columns =
            evaluate_columns(&mut graph, fields.as_deref(), &words, &names.fields, &mut errors);
        errors.finish()?;
        // Every `None` above recorded an error, so the lists are complete here.
        let (Some(fields), Some(columns)) = (fields, columns) else {
            return Err(syn::Error::new(call_site, "liestab could not read this system"));
        };
        let system = System {
            graph,
            state: names.state,
            params: info.params.clone(),
            field_names: names.fields,
            fields,
            columns,
            frame_chosen: matches!(keys.frame, FrameSpec::Auto(_)),
        };
        system.check_rank(keys.frame_span)?;
        Ok(system)
    }

    /// Rejects a frame that is rank-deficient or not finite at every sampled state, saying
    /// which column and naming the frame `frame = auto` would choose.
    fn check_rank(&self, frame_span: Span) -> syn::Result<()> {
        let Some(msg) = self.singular_everywhere() else {
            return Ok(());
        };
        let hint = self
            .auto_frame()
            .map(|line| format!(". `frame = auto` would choose `{line}`"))
            .unwrap_or_default();
        Err(syn::Error::new(frame_span, format!("{msg}{hint}")))
    }

    /// Why the frame is singular (or not finite) at every sampled state, if it is.
    fn singular_everywhere(&self) -> Option<String> {
        let n = self.state.len();
        let mut rng = Sampler::default();
        let mut first_dependent: Option<usize> = None;
        let mut first_non_finite: Option<usize> = None;
        for _ in 0..RANK_SAMPLES {
            let x = rng.state(n, RANK_RADIUS);
            let p = rng.params(self.params.len());
            let f = self.eval_frame(&x, &p);
            if let Some(bad) = f.iter().position(|v| !v.is_finite()) {
                first_non_finite.get_or_insert(bad);
                continue;
            }
            match dependent_column(&f, n) {
                None => return None,
                Some(j) => {
                    first_dependent.get_or_insert(j);
                }
            }
        }
        let j = match (first_dependent, first_non_finite) {
            (Some(j), _) => j,
            (None, None) => return None,
            (None, Some(bad)) => {
                return Some(format!(
                    "the frame is not finite at any sampled state (|x_k| <= {RANK_RADIUS}): column `{}` has a non-finite entry for `{}` at the first one; a function is used outside its domain there, such as `sqrt` or `ln` of a negative number",
                    self.columns[bad / n.max(1)].name,
                    self.state[bad % n.max(1)],
                ))
            }
        };
        let before: Vec<String> =
            self.columns[..j].iter().map(|c| format!("`{}`", c.name)).collect();
        Some(if before.is_empty() {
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

/// The frame's words: the written columns, or those that `frame = auto` chooses. The choice
/// depends on every field being right, so it waits for their errors.
fn resolve_frame(
    keys: &Keys,
    graph: &Graph,
    fields: Option<&[Vec<Id>]>,
    names: &Declared,
    info: &StructInfo,
    errors: &mut Errors,
) -> Vec<Word> {
    let n = keys.state.len();
    match &keys.frame {
        FrameSpec::Written(items) => {
            written_frame(items, n, keys.frame_span, &names.fields, errors)
        }
        FrameSpec::Auto(auto) => match fields {
            Some(fields) if errors.is_empty() => {
                let input = auto_frame::Fields {
                    graph,
                    fields,
                    names: &names.fields,
                    state: &names.state,
                    params: info.params.len(),
                };
                match choose_frame(&input) {
                    Ok(chosen) => chosen.into_iter().map(|k| Some((k, keys.frame_span))).collect(),
                    Err(msg) => {
                        let frame_key = &keys.frame_key;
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
    }
}

/// The entries of every column whose word parsed (so that a vanishing bracket is reported
/// together with unrelated mistakes); `None` if a column is missing.
fn evaluate_columns(
    graph: &mut Graph,
    fields: Option<&[Vec<Id>]>,
    words: &[Word],
    field_names: &[String],
    errors: &mut Errors,
) -> Option<Vec<Column>> {
    let mut brackets = BracketCache::default();
    let mut columns: Vec<Option<Column>> = Vec::with_capacity(words.len());
    for word in words {
        let (Some(fields), Some((kind, span))) = (fields, *word) else {
            columns.push(None);
            continue;
        };
        let entries = brackets.entries(graph, fields, kind);
        let name = column_name(kind, field_names);
        let self_bracket = kind.degree() >= 2 && kind.letter(0) == kind.letter(1);
        let is_bracket = !kind.is_field();
        if is_bracket && !self_bracket && entries.iter().all(|&e| graph.is_zero(e)) {
            errors.push(
                span,
                format!("the bracket `{name}` is identically zero, so it cannot be a column of the frame"),
            );
        } else if graph.has_non_finite(&entries) {
            errors.push(
                span,
                format!("column `{name}` has a coefficient that is not a finite `f64` (it overflowed as the fields were differentiated); scale the fields or the state variables so that their coefficients are smaller"),
            );
        }
        columns.push(Some(Column { kind, name, entries }));
    }
    columns.into_iter().collect()
}
