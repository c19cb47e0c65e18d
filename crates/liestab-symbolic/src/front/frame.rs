//! A written frame, `frame = [...]`: each column read as a bracket word of the fields, the
//! frame checked to be square and free of repeated or antisymmetric columns.

use proc_macro2::Span;

use liestab_core::FrameColumn;

use super::attr::FrameItem;
use super::errors::{did_you_mean, Errors};
use crate::lie::column::column_name;

/// The shapes a column may have, for the messages.
const COLUMN_SHAPES: &str =
    "a column is a field (degree 1), `[a, b]` (degree 2) or `[[a, b], c]` (degree 3)";

/// Every written column as a word with its span; `None` for a column with an error (recorded
/// in `errors`, as are a frame that is not `n x n` and repeated columns).
pub fn written_frame(
    items: &[FrameItem],
    n: usize,
    frame_span: Span,
    field_names: &[String],
    errors: &mut Errors,
) -> Vec<Option<(FrameColumn, Span)>> {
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
    let words: Vec<_> = items.iter().map(|item| column_word(item, field_names, errors)).collect();
    check_duplicates(&words, field_names, errors);
    words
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

/// The word of one column: a field, `[a, b]` or `[[a, b], c]`.
fn column_word(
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
            (Bracket(_, a, b), Field(c)) => {
                match (&**a, &**b) {
                    (Field(a), Field(b)) => {
                        let a = field_index(a, fields, errors);
                        let b = field_index(b, fields, errors);
                        let c = field_index(c, fields, errors);
                        Some((FrameColumn::word([a?, b?, c?]), *span))
                    }
                    _ => {
                        errors.push(
                        *span,
                        format!("brackets of degree 4 or more are not supported yet; {COLUMN_SHAPES}"),
                    );
                        None
                    }
                }
            }
            (Field(a), Bracket(_, b, c)) => {
                let inner = match (&**b, &**c) {
                    (Field(b), Field(c)) => format!("[{b}, {c}]"),
                    _ => "[b, c]".to_string(),
                };
                errors.push(
                    *span,
                    format!(
                        "write a bracket of degree 3 with the inner bracket first, as `[[a, b], c]`: `[{a}, {inner}]` equals `-[{inner}, {a}]`"
                    ),
                );
                None
            }
            (Bracket(..), Bracket(..)) => {
                let deep = [l, r].iter().any(|x| matches!(&***x, Bracket(_, p, q) if matches!(**p, Bracket(..)) || matches!(**q, Bracket(..))));
                let msg = if deep {
                    format!("brackets of degree 4 or more are not supported yet; {COLUMN_SHAPES}")
                } else {
                    format!("a bracket of two brackets, `[[a, b], [c, d]]`, has degree 4, which is not supported yet; {COLUMN_SHAPES}")
                };
                errors.push(*span, msg);
                None
            }
        },
    }
}

fn check_duplicates(words: &[Option<(FrameColumn, Span)>], fields: &[String], errors: &mut Errors) {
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
    for (j, k) in words.iter().enumerate() {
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
        let earlier = words[..j].iter().flatten().find(|(e, _)| canon(*e) == canon(k));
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
