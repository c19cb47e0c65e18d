//! A written frame, `frame = [...]`: each column read as a left-normed bracket word of the
//! fields, the frame checked to be square and free of repeated or antisymmetric columns, and
//! every bracket of degree 4 checked to be one that the control law covers (two fields).

use proc_macro2::Span;

use liestab_core::{FrameColumn, MAX_DEGREE};

use super::attr::FrameItem;
use super::errors::{did_you_mean, Errors};
use crate::lie::column::column_name;
use crate::lie::hall::{distinct_fields, law_covers};

/// The shapes a column may have, for the messages.
const COLUMN_SHAPES: &str = "a column is a field (degree 1), `[a, b]` (degree 2), `[[a, b], c]` (degree 3) or `[[[a, b], c], d]` (degree 4)";

/// The brackets of degree 4 that the control law covers, for the messages.
const DEGREE4_WORDS: &str = "liestab's control law covers brackets of degree 4 of two fields only (`[[[a, b], a], a]`, `[[[a, b], a], b]`, `[[[a, b], b], a]`, `[[[a, b], b], b]`)";

/// Every written column as a word with its span; `None` for a column with an error (recorded
/// in `errors`, as are a frame that is not `n x n`, repeated columns and brackets of degree 4
/// that the law does not cover).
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
    let mut words: Vec<_> =
        items.iter().map(|item| column_word(item, field_names, errors)).collect();
    check_words(&mut words, field_names, errors);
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

/// The number of fields in a column as written.
fn degree(item: &FrameItem) -> usize {
    match item {
        FrameItem::Field(_) => 1,
        FrameItem::Bracket(_, l, r) => degree(l) + degree(r),
    }
}

/// The fields of a left-normed column, innermost first: `[[a, b], c]` is `[a, b, c]`; `None`
/// for any other shape.
fn left_normed(item: &FrameItem) -> Option<Vec<&syn::Ident>> {
    match item {
        FrameItem::Field(a) => Some(vec![a]),
        FrameItem::Bracket(_, l, r) => match &**r {
            FrameItem::Field(c) => {
                let mut w = left_normed(l)?;
                w.push(c);
                Some(w)
            }
            FrameItem::Bracket(..) => None,
        },
    }
}

/// The left-normed word that a column with a field in every bracket equals by antisymmetry
/// alone, and the sign: `[a, [b, c]] = -[[b, c], a]`. `None` for a bracket of two brackets.
fn by_antisymmetry(item: &FrameItem) -> Option<(bool, Vec<&syn::Ident>)> {
    match item {
        FrameItem::Field(a) => Some((false, vec![a])),
        FrameItem::Bracket(_, l, r) => match (&**l, &**r) {
            (_, FrameItem::Field(c)) => {
                let (minus, mut w) = by_antisymmetry(l)?;
                w.push(c);
                Some((minus, w))
            }
            (FrameItem::Field(a), _) => {
                let (minus, mut w) = by_antisymmetry(r)?;
                w.push(a);
                Some((!minus, w))
            }
            _ => None,
        },
    }
}

/// A column as written, `[a, [b, c]]`.
fn written(item: &FrameItem) -> String {
    match item {
        FrameItem::Field(a) => a.to_string(),
        FrameItem::Bracket(_, l, r) => format!("[{}, {}]", written(l), written(r)),
    }
}

/// The left-normed bracket of `letters`, `[[a, b], c]`.
fn word_text(letters: &[String]) -> String {
    let mut out = letters.first().cloned().unwrap_or_default();
    for l in letters.iter().skip(1) {
        out = format!("[{out}, {l}]");
    }
    out
}

/// The word of one column: a field, `[a, b]`, `[[a, b], c]` or `[[[a, b], c], d]`.
fn column_word(
    item: &FrameItem,
    fields: &[String],
    errors: &mut Errors,
) -> Option<(FrameColumn, Span)> {
    let span = item.span();
    let d = degree(item);
    if d > MAX_DEGREE {
        errors.push(
            span,
            format!(
                "this bracket has degree {d}: brackets of degree 5 or more are not supported; {COLUMN_SHAPES}"
            ),
        );
        return None;
    }
    if let Some(idents) = left_normed(item) {
        let letters: Vec<Option<usize>> =
            idents.iter().map(|id| field_index(id, fields, errors)).collect();
        let letters: Vec<usize> = letters.into_iter().collect::<Option<_>>()?;
        return FrameColumn::from_letters(&letters).map(|w| (w, span));
    }
    let msg = match by_antisymmetry(item) {
        Some((minus, idents)) => {
            let names: Vec<String> = idents.iter().map(|i| i.to_string()).collect();
            let shape = if d == 3 {
                "with the inner bracket first, as `[[a, b], c]`"
            } else {
                "with the inner brackets first, as `[[[a, b], c], d]`"
            };
            format!(
                "write a bracket of degree {d} {shape}: `{}` equals `{}{}`",
                written(item),
                if minus { "-" } else { "" },
                word_text(&names)
            )
        }
        None => two_brackets(item),
    };
    errors.push(span, msg);
    None
}

/// Why `[[a, b], [c, d]]` (the one shape of degree 4 without a field in its outer bracket) is
/// not a column, and what it equals.
fn two_brackets(item: &FrameItem) -> String {
    let head = format!(
        "a bracket of two brackets, `{}`, has degree 4 but is not left-normed ({COLUMN_SHAPES})",
        written(item)
    );
    let FrameItem::Bracket(_, l, r) = item else { return head };
    let pair = |x: &FrameItem| match x {
        FrameItem::Bracket(_, a, b) => match (&**a, &**b) {
            (FrameItem::Field(a), FrameItem::Field(b)) => Some((a.to_string(), b.to_string())),
            _ => None,
        },
        FrameItem::Field(_) => None,
    };
    let (Some((a, b)), Some((c, d))) = (pair(l), pair(r)) else { return head };
    if a == b || c == d {
        let x = if a == b { &a } else { &c };
        return format!("{head}; it is identically zero, since `[{x}, {x}]` is");
    }
    if (a == c && b == d) || (a == d && b == c) {
        return format!(
            "{head}; it is identically zero: it brackets `[{a}, {b}]` with itself, up to sign"
        );
    }
    let inner = [a.clone(), b.clone()];
    let with = |x: &str, y: &str| {
        let mut w = inner.to_vec();
        w.extend([x.to_string(), y.to_string()]);
        word_text(&w)
    };
    let mut names = vec![a.clone(), b.clone(), c.clone(), d.clone()];
    names.sort_unstable();
    names.dedup();
    format!(
        "{head}; by the Jacobi identity it equals `{}` - `{}`, brackets of {} fields, but {DEGREE4_WORDS}",
        with(&c, &d),
        with(&d, &c),
        three_or_four(names.len())
    )
}

/// How many fields a bracket of degree 4 that the law does not cover brackets, in words.
fn three_or_four(count: usize) -> &'static str {
    if count == 3 {
        "three"
    } else {
        "four"
    }
}

/// A word up to the identities that relate two words of the same letters: antisymmetry of the
/// inner bracket (`[b, a, ..] = -[a, b, ..]`) and, in degree 4, `[a, b, a, b] = [a, b, b, a]`
/// (their difference is `[[a, b], [a, b]] = 0`). The normal form, whether it is minus the
/// word, and whether the second identity was used.
fn normal_form(k: FrameColumn) -> Option<(FrameColumn, bool, bool)> {
    let mut letters = [0; MAX_DEGREE];
    let letters = &mut letters[..k.degree()];
    letters.copy_from_slice(k.letters());
    let mut minus = false;
    if letters.len() >= 2 && letters[0] > letters[1] {
        letters.swap(0, 1);
        minus = true;
    }
    let mut jacobi = false;
    if letters.len() == 4 && letters[2] > letters[3] {
        let (a, b) = (letters[0], letters[1]);
        if (letters[2], letters[3]) == (b, a) {
            letters.swap(2, 3);
            jacobi = true;
        }
    }
    FrameColumn::from_letters(letters).map(|w| (w, minus, jacobi))
}

/// Self-brackets, repeated columns (up to the identities of [`normal_form`]) and brackets of
/// degree 4 of more than two fields (which become `None`: they are not evaluated).
fn check_words(words: &mut [Option<(FrameColumn, Span)>], fields: &[String], errors: &mut Errors) {
    for j in 0..words.len() {
        let Some((k, span)) = words[j] else { continue };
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
        let this = column_name(k, fields);
        if !law_covers(k) {
            let count = three_or_four(distinct_fields(k));
            errors.push(span, format!("{DEGREE4_WORDS}, and `{this}` uses {count} fields"));
            words[j] = None;
            continue;
        }
        let Some((norm, minus, jacobi)) = normal_form(k) else { continue };
        let earlier = words[..j].iter().flatten().find_map(|&(e, _)| {
            normal_form(e).filter(|(n, ..)| *n == norm).map(|(_, m, jac)| (e, m, jac))
        });
        let Some((e, e_minus, e_jacobi)) = earlier else { continue };
        let that = column_name(e, fields);
        let msg = if e == k {
            format!("column `{this}` appears twice in the frame")
        } else if jacobi == e_jacobi {
            format!("column `{this}` is minus column `{that}` (brackets are antisymmetric); the frame would be singular")
        } else {
            let inner =
                column_name(FrameColumn::bracket(norm.letters()[0], norm.letters()[1]), fields);
            let (relation, combination) =
                if minus == e_minus { ("equals", "difference") } else { ("is minus", "sum") };
            format!("column `{this}` {relation} column `{that}`: their {combination} is `[{inner}, {inner}] = 0` (the Jacobi identity); the frame would be singular")
        };
        errors.push(span, msg);
    }
}
