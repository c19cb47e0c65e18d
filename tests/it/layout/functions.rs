//! The function counter: every function with a body, its first line and its length.

use super::source::{extent, is_word, Extent};

/// One function with a body: its name, the line of its `fn` (from 1) and its length in lines,
/// from that line to the closing brace's.
#[derive(Debug, PartialEq)]
pub(super) struct Function {
    pub(super) name: String,
    pub(super) line: usize,
    pub(super) lines: usize,
}

/// Every function with a body in `code` (stripped, tests blanked), methods in `impl` and
/// `trait` blocks included; a nested function counts in its own right and in the one around
/// it. A declaration (`fn f(&self);`) and a `fn(f64) -> f64` type have no body.
pub(super) fn functions(code: &str) -> Vec<Function> {
    let mut out = Vec::new();
    for (k, _) in code.match_indices("fn ") {
        if code[..k].chars().next_back().is_some_and(is_word) {
            continue; // `Fn ` or a name ending in `fn`
        }
        let after = code[k + 3..].trim_start();
        let name: String = after.chars().take_while(|&ch| is_word(ch)).collect();
        if name.is_empty() {
            continue; // a type such as `fn(f64) -> f64`
        }
        let Extent::Body(_, close) = extent(code, k) else { continue };
        out.push(Function {
            name,
            line: code[..k].matches('\n').count() + 1,
            lines: code[k..=close].lines().count(),
        });
    }
    out
}
