//! The documentation of the exported items names the C names: inside `code spans`, the
//! words the functions and constants are known by without their prefix (`sample`, `STATES`)
//! get it (`car_sample`, `CAR_STATES`), both in the Rust items' docs and in the header.

use proc_macro2::{Group, Literal, TokenStream, TokenTree};

/// The functions named in the docs by their unprefixed names.
const FUNCTIONS: [&str; 14] = [
    "default_settings",
    "controller_size",
    "controller_align",
    "init",
    "create",
    "free",
    "check_settings",
    "sample",
    "inputs",
    "coefficients",
    "frame",
    "fields",
    "last_error",
    "status_message",
];

/// The constants (and constant families, `COLUMN_*`) named in the docs.
const CONSTANTS: [&str; 5] = ["STATES", "INPUTS", "COLUMN_", "STATE_", "INPUT_"];

/// A word of a code span with the prefix, if it is one of the exported names.
fn prefixed(word: &str, prefix: &str) -> Option<String> {
    if FUNCTIONS.contains(&word) {
        return Some(format!("{prefix}_{word}"));
    }
    let status = word.strip_prefix("STATUS_").is_some() || word == "NO_ALLOCATOR";
    if status {
        let name = word.strip_prefix("STATUS_").unwrap_or(word);
        return Some(format!("{}_STATUS_{name}", prefix.to_uppercase()));
    }
    CONSTANTS
        .iter()
        .any(|c| word == *c || (c.ends_with('_') && word.starts_with(c)))
        .then(|| format!("{}_{word}", prefix.to_uppercase()))
}

/// `text` with the exported names inside its code spans prefixed.
pub fn prefix_docs(text: &str, prefix: &str) -> String {
    let mut out = String::with_capacity(text.len() + 32);
    for (k, part) in text.split('`').enumerate() {
        if k > 0 {
            out.push('`');
        }
        if k % 2 == 0 {
            out.push_str(part);
            continue;
        }
        let mut word = String::new();
        for c in part.chars().chain(std::iter::once('\0')) {
            if c.is_alphanumeric() || c == '_' {
                word.push(c);
                continue;
            }
            out.push_str(&prefixed(&word, prefix).unwrap_or_else(|| word.clone()));
            word.clear();
            if c != '\0' {
                out.push(c);
            }
        }
    }
    out
}

/// `tokens` with every string literal (in the emitted code: only the docs) passed through
/// [`prefix_docs`].
pub fn prefix_doc_literals(tokens: TokenStream, prefix: &str) -> TokenStream {
    tokens
        .into_iter()
        .map(|tree| match tree {
            TokenTree::Group(g) => {
                let mut group = Group::new(g.delimiter(), prefix_doc_literals(g.stream(), prefix));
                group.set_span(g.span());
                TokenTree::Group(group)
            }
            TokenTree::Literal(lit) => match syn::parse_str::<syn::LitStr>(&lit.to_string()) {
                Ok(s) => {
                    let mut new = Literal::string(&prefix_docs(&s.value(), prefix));
                    new.set_span(lit.span());
                    TokenTree::Literal(new)
                }
                Err(_) => TokenTree::Literal(lit),
            },
            other => other,
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::prefix_docs;

    #[test]
    fn names_in_code_spans_get_the_prefix_and_prose_does_not() {
        let doc = "call `sample` then `inputs` (`STATES * STATES` values, `COLUMN_*`); \
                   sample and STATES in prose stay; `NO_ALLOCATOR`, `x` and `sampled` too";
        assert_eq!(
            prefix_docs(doc, "car"),
            "call `car_sample` then `car_inputs` (`CAR_STATES * CAR_STATES` values, \
             `CAR_COLUMN_*`); sample and STATES in prose stay; `CAR_STATUS_NO_ALLOCATOR`, \
             `x` and `sampled` too"
        );
    }
}
