//! Collecting several `syn::Error`s so that independent mistakes are reported together.

use proc_macro2::Span;

/// An accumulator of compile errors.
#[derive(Default)]
pub struct Errors(Option<syn::Error>);

impl Errors {
    /// Records an error at `span`.
    pub fn push(&mut self, span: Span, msg: impl std::fmt::Display) {
        self.push_error(syn::Error::new(span, msg));
    }

    /// Records an existing error.
    pub fn push_error(&mut self, e: syn::Error) {
        match &mut self.0 {
            Some(all) => all.combine(e),
            None => self.0 = Some(e),
        }
    }

    /// True when nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.0.is_none()
    }

    /// `Ok(())` if nothing was recorded, otherwise all errors combined.
    pub fn finish(&mut self) -> syn::Result<()> {
        match self.0.take() {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }
}

/// Levenshtein distance, for "did you mean" hints.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The candidate closest to `name`, if it is close enough to be a plausible typo, or else the
/// longest candidate (of three or more letters) that `name` starts with (`cosine` -> `cos`).
pub fn suggest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    let limit = name.chars().count().div_ceil(3).max(1);
    let lower = name.to_lowercase();
    let candidates: Vec<&str> = candidates.into_iter().collect();
    candidates
        .iter()
        .map(|c| (distance(&lower, &c.to_lowercase()), *c))
        .filter(|&(d, _)| d <= limit)
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
        .or_else(|| {
            candidates
                .iter()
                .filter(|c| c.chars().count() >= 3 && lower.starts_with(&c.to_lowercase()))
                .max_by_key(|c| c.len())
                .copied()
        })
}

/// `" (did you mean `x`?)"` or nothing.
pub fn did_you_mean<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    match suggest(name, candidates) {
        Some(s) => format!(" (did you mean `{s}`?)"),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::suggest;

    #[test]
    fn suggestions_for_typos_and_long_names() {
        let functions = ["sin", "cos", "tan", "exp", "ln", "sinh"];
        assert_eq!(suggest("sinus", functions), Some("sin"));
        assert_eq!(suggest("cosine", functions), Some("cos"));
        assert_eq!(suggest("sine", functions), Some("sin"));
        assert_eq!(suggest("tangent", functions), Some("tan"));
        assert_eq!(suggest("exponential", functions), Some("exp"));
        assert_eq!(suggest("sinhx", functions), Some("sinh"));
        // Two-letter names are not offered as prefixes.
        assert_eq!(suggest("lnnnnnn", functions), None);
        assert_eq!(suggest("velocity", functions), None);
    }
}
