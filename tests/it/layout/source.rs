//! What the checker reads of a source file: its module path, and its code with comments,
//! string and character literals and `#[cfg(test)]` items blanked (newlines kept, so that a
//! line number in the code is one in the file).

use std::path::Path;

/// The module path of a file below `src` (`["expr", "graph"]` for `expr/graph.rs`, `["expr"]`
/// for `expr/mod.rs`, `[]` for `lib.rs`).
pub(super) fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> =
        rel.iter().map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string()).collect();
    if matches!(parts.last().map(String::as_str), Some("lib" | "mod")) {
        parts.pop();
    }
    parts
}

/// Whether `ch` can be part of an identifier.
pub(super) fn is_word(ch: char) -> bool {
    ch.is_alphanumeric() || ch == '_'
}

/// `src` with comments, string and character literals blanked (newlines kept).
pub(super) fn strip(src: &str) -> String {
    let c: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < c.len() {
        match literal_or_comment_end(&c, i) {
            Some(end) => {
                out.extend(c[i..end].iter().map(|&ch| if ch == '\n' { '\n' } else { ' ' }));
                i = end;
            }
            None => {
                out.push(c[i]);
                i += 1;
            }
        }
    }
    out
}

/// Where the comment or literal that starts at `i` ends (one past it), if one starts there.
fn literal_or_comment_end(c: &[char], i: usize) -> Option<usize> {
    match (c[i], c.get(i + 1)) {
        ('/', Some('/')) => Some((i..c.len()).find(|&k| c[k] == '\n').unwrap_or(c.len())),
        ('/', Some('*')) => Some(block_comment_end(c, i)),
        ('r', Some('"' | '#')) if starts_token(c, i) => raw_string_end(c, i),
        ('"', _) => Some(string_end(c, i + 1)),
        ('\'', _) => char_literal_end(c, i),
        _ => None,
    }
}

/// Whether a token can start at `i`: not inside an identifier (a `b` prefix, as in `br"..."`,
/// is allowed).
fn starts_token(c: &[char], i: usize) -> bool {
    match i.checked_sub(1).map(|k| c[k]) {
        None => true,
        Some('b') => i < 2 || !is_word(c[i - 2]),
        Some(before) => !is_word(before),
    }
}

/// The end of the (nested) block comment that starts at `i`.
fn block_comment_end(c: &[char], i: usize) -> usize {
    let (mut depth, mut k) = (0, i);
    while k < c.len() {
        match (c[k], c.get(k + 1)) {
            ('/', Some('*')) => {
                depth += 1;
                k += 2;
            }
            ('*', Some('/')) => {
                depth -= 1;
                k += 2;
                if depth == 0 {
                    return k;
                }
            }
            _ => k += 1,
        }
    }
    c.len()
}

/// The end of the raw string `r#"..."#` that starts at `i`, if `r` starts one.
fn raw_string_end(c: &[char], i: usize) -> Option<usize> {
    let hashes = c[i + 1..].iter().take_while(|&&ch| ch == '#').count();
    let open = i + 1 + hashes;
    if c.get(open) != Some(&'"') {
        return None; // `r#ident`
    }
    let closes = |k: usize| {
        c[k] == '"' && c[k + 1..].iter().take(hashes).filter(|&&h| h == '#').count() == hashes
    };
    Some((open + 1..c.len()).find(|&k| closes(k)).map_or(c.len(), |k| k + 1 + hashes))
}

/// The end of the string whose contents start at `i` (after its opening quote).
fn string_end(c: &[char], mut i: usize) -> usize {
    while i < c.len() {
        match c[i] {
            '\\' => i += 2,
            '"' => return i + 1,
            _ => i += 1,
        }
    }
    c.len()
}

/// The end of the character literal (`'x'`, `'\''`, `'\u{..}'`) at `i`; none for a lifetime.
fn char_literal_end(c: &[char], i: usize) -> Option<usize> {
    if c.get(i + 1) == Some(&'\\') {
        (i + 3..c.len()).find(|&k| c[k] == '\'').map(|k| k + 1)
    } else if c.get(i + 2) == Some(&'\'') {
        Some(i + 3)
    } else {
        None
    }
}

/// Where the item whose signature starts at `start` of `code` (stripped) ends.
#[derive(Debug, PartialEq)]
pub(super) enum Extent {
    /// A body: the byte offsets of its `{` and of the `}` that closes it.
    Body(usize, usize),
    /// No body: the offset of the `;` that ends the item (a declaration, `mod name;`, `use`).
    Declaration(usize),
}

/// The extent of the item at `start`: its first `{` or `;` outside parentheses and brackets
/// (`[f64; 2]` in a signature ends nothing), and for a `{`, the brace that closes it.
pub(super) fn extent(code: &str, start: usize) -> Extent {
    let mut depth = 0i32;
    let mut open = None;
    for (i, ch) in code[start..].char_indices() {
        match ch {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ';' if depth == 0 => return Extent::Declaration(start + i),
            '{' if depth == 0 => {
                open = Some(start + i);
                break;
            }
            _ => {}
        }
    }
    let Some(open) = open else { return Extent::Declaration(code.len()) };
    let mut depth = 0i32;
    let close = code[open..].char_indices().find_map(|(i, ch)| {
        match ch {
            '{' => depth += 1,
            '}' => depth -= 1,
            _ => {}
        }
        (depth == 0).then_some(open + i)
    });
    Extent::Body(open, close.unwrap_or(code.len() - 1))
}

/// `code` (stripped) without its tests: every `#[cfg(test)]` item (an inline module, a
/// function, a `use`) blanked, newlines kept; the number of lines left outside those items;
/// and the names of the `#[cfg(test)] mod name;` files.
pub(super) fn without_tests(code: &str) -> (String, usize, Vec<String>) {
    const MARK: &str = "#[cfg(test)]";
    let mut blanked = String::with_capacity(code.len());
    let mut kept = String::with_capacity(code.len());
    let mut test_files = Vec::new();
    let mut rest = code;
    while let Some(k) = rest.find(MARK) {
        blanked.push_str(&rest[..k]);
        kept.push_str(&rest[..k]);
        let after = &rest[k..];
        let end = match extent(after, MARK.len()) {
            Extent::Body(_, close) => close + 1,
            Extent::Declaration(semi) => {
                test_files.extend(declared_module(&after[MARK.len()..semi]));
                (semi + 1).min(after.len())
            }
        };
        blanked.extend(after[..end].chars().map(|ch| if ch == '\n' { '\n' } else { ' ' }));
        rest = &after[end..];
    }
    blanked.push_str(rest);
    kept.push_str(rest);
    (blanked, kept.trim_end().lines().count(), test_files)
}

/// The `name` of an item `mod name` (attributes and visibility before it), if it is one.
fn declared_module(item: &str) -> Option<String> {
    let words: Vec<&str> = item.split(|ch: char| !is_word(ch)).filter(|w| !w.is_empty()).collect();
    let at = words.iter().position(|w| *w == "mod")?;
    words.get(at + 1).map(|name| name.to_string())
}
