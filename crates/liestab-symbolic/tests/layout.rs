//! The crate's layout: no file-level import circles, and no file too long to read.
//!
//! Reads `src/**/*.rs`, builds the graph of the files that each file refers to (through
//! `use crate::...`, `use super::...`, `use self::...`, `use child::...` and paths such as
//! `crate::expr::graph::Graph` in the code) and asserts that it is acyclic, printing a circle if
//! not. A path refers to the file of its longest prefix that is a module (`crate::expr::Graph`
//! is `expr/mod.rs`, `crate::expr::graph::Graph` is `expr/graph.rs`). Comments, string literals
//! and `#[cfg(test)]` modules (inline or in their own file) are left out: tests may use the
//! whole pipeline. Inherent `impl Graph` blocks in other files than the type's are method
//! calls, which this reading does not see; the crate keeps them acyclic by construction
//! (see `expr/mod.rs`).
//!
//! Every file has at most [`MAX_LINES`] lines and every function at most [`MAX_FN_LINES`],
//! not counting `#[cfg(test)]` modules.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The longest a file may be, without its tests.
const MAX_LINES: usize = 450;

/// The longest a function may be, from its `fn` line to its closing brace, without its tests.
const MAX_FN_LINES: usize = 60;

/// One source file: its module path (`["expr", "graph"]`) and its code.
struct File {
    rel: String,
    module: Vec<String>,
    code: String,
}

fn collect(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("read src") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            collect(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The module path of a file below `src`.
fn module_of(rel: &Path) -> Vec<String> {
    let mut parts: Vec<String> =
        rel.iter().map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string()).collect();
    if matches!(parts.last().map(String::as_str), Some("lib" | "mod")) && !parts.is_empty() {
        parts.pop();
    }
    parts
}

/// `src` with comments, string and character literals blanked (newlines kept).
fn strip(src: &str) -> String {
    let c: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    let blank = |out: &mut String, ch: char| out.push(if ch == '\n' { '\n' } else { ' ' });
    while i < c.len() {
        if c[i] == '/' && c.get(i + 1) == Some(&'/') {
            while i < c.len() && c[i] != '\n' {
                blank(&mut out, c[i]);
                i += 1;
            }
        } else if c[i] == '/' && c.get(i + 1) == Some(&'*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    out.push_str("  ");
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    out.push_str("  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    blank(&mut out, c[i]);
                    i += 1;
                }
            }
        } else if c[i] == 'r'
            && (c.get(i + 1) == Some(&'"') || c.get(i + 1) == Some(&'#'))
            && (i == 0 || !(c[i - 1].is_alphanumeric() || c[i - 1] == '_'))
        {
            let mut j = i + 1;
            let mut hashes = 0;
            while c.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if c.get(j) != Some(&'"') {
                out.push(c[i]);
                i += 1;
                continue;
            }
            let end: String =
                std::iter::once('"').chain(std::iter::repeat_n('#', hashes)).collect();
            let rest: String = c[j + 1..].iter().collect();
            let len = rest.find(&end).map_or(rest.chars().count(), |k| rest[..k].chars().count());
            for &ch in &c[i..(j + 1 + len + end.len()).min(c.len())] {
                blank(&mut out, ch);
            }
            i = j + 1 + len + end.len();
        } else if c[i] == '"' {
            blank(&mut out, c[i]);
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    blank(&mut out, c[i]);
                    i += 1;
                }
                if i < c.len() {
                    blank(&mut out, c[i]);
                    i += 1;
                }
            }
            if i < c.len() {
                blank(&mut out, c[i]);
                i += 1;
            }
        } else if c[i] == '\'' {
            // A character literal ('x', '\n', '\u{..}') or a lifetime ('a).
            let lit_end = if c.get(i + 1) == Some(&'\\') {
                (i + 2..c.len()).find(|&k| c[k] == '\'')
            } else if c.get(i + 2) == Some(&'\'') {
                Some(i + 2)
            } else {
                None
            };
            match lit_end {
                Some(e) => {
                    for &ch in &c[i..=e] {
                        blank(&mut out, ch);
                    }
                    i = e + 1;
                }
                None => {
                    out.push(c[i]);
                    i += 1;
                }
            }
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

/// `code` without its `#[cfg(test)]` items, and the names of `#[cfg(test)] mod name;` files.
fn without_tests(code: &str) -> (String, Vec<String>) {
    let mut out = String::new();
    let mut test_files = Vec::new();
    let mut rest = code;
    while let Some(k) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..k]);
        let after = &rest[k + "#[cfg(test)]".len()..];
        // The item ends at the `;` or the brace that closes its first `{`, whichever is first.
        let semi = after.find(';');
        let brace = after.find('{');
        let end = match (semi, brace) {
            (Some(s), Some(b)) if s < b => s + 1,
            (Some(s), None) => s + 1,
            (_, Some(b)) => {
                let mut depth = 0;
                let mut end = after.len();
                for (i, ch) in after.char_indices().skip_while(|&(i, _)| i < b) {
                    match ch {
                        '{' => depth += 1,
                        '}' => {
                            depth -= 1;
                            if depth == 0 {
                                end = i + 1;
                                break;
                            }
                        }
                        _ => {}
                    }
                }
                end
            }
            (None, None) => after.len(),
        };
        let item = &after[..end];
        let words: Vec<&str> = item
            .split(|ch: char| !(ch.is_alphanumeric() || ch == '_'))
            .filter(|w| !w.is_empty())
            .collect();
        if item.trim_end().ends_with(';') {
            if let Some(p) = words.iter().position(|w| *w == "mod") {
                if let Some(name) = words.get(p + 1) {
                    test_files.push(name.to_string());
                }
            }
        }
        // Keep the line count honest: only the newlines of the test item go.
        rest = &after[end..];
    }
    out.push_str(rest);
    (out, test_files)
}

/// Every function with a body in `code` (comments and strings blanked): its name and its
/// lines, from the line of `fn` to that of the closing brace. A nested function counts in its
/// own right and in the one around it.
fn functions(code: &str) -> Vec<(String, usize)> {
    let is_word = |ch: char| ch.is_alphanumeric() || ch == '_';
    let mut out = Vec::new();
    for (k, _) in code.match_indices("fn ") {
        if code[..k].chars().next_back().is_some_and(is_word) {
            continue;
        }
        let rest = code[k + 3..].trim_start();
        let name: String = rest.chars().take_while(|&ch| is_word(ch)).collect();
        if name.is_empty() {
            continue; // a type such as `fn(f64) -> f64`
        }
        // The signature ends at the first `{` or `;` outside its parentheses and brackets.
        let mut depth = 0i32;
        let mut open = None;
        for (i, ch) in rest.char_indices() {
            match ch {
                '(' | '[' => depth += 1,
                ')' | ']' => depth -= 1,
                ';' if depth == 0 => break,
                '{' if depth == 0 => {
                    open = Some(i);
                    break;
                }
                _ => {}
            }
        }
        let Some(open) = open else { continue }; // a declaration without a body
        let mut depth = 0i32;
        let close = rest[open..].char_indices().find_map(|(i, ch)| {
            match ch {
                '{' => depth += 1,
                '}' => depth -= 1,
                _ => {}
            }
            (depth == 0).then_some(open + i)
        });
        let end = close.unwrap_or(rest.len());
        out.push((name, rest[..end].matches('\n').count() + 1));
    }
    out
}

/// Expands a use tree (`crate::a::{b, c::{d as e, self}}`) into paths.
fn expand_tree(tree: &str, prefix: &[String], out: &mut Vec<Vec<String>>) {
    let tree = tree.trim();
    if tree.is_empty() {
        return;
    }
    if let Some(open) = tree.find('{') {
        let head = tree[..open].trim().trim_end_matches("::");
        let mut base = prefix.to_vec();
        base.extend(head.split("::").map(str::trim).filter(|s| !s.is_empty()).map(String::from));
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let mut depth = 0;
        let mut start = 0;
        for (i, ch) in inner.char_indices() {
            match ch {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    expand_tree(&inner[start..i], &base, out);
                    start = i + 1;
                }
                _ => {}
            }
        }
        expand_tree(&inner[start..], &base, out);
        return;
    }
    let tree = tree.split(" as ").next().unwrap_or(tree);
    let mut path = prefix.to_vec();
    for seg in tree.split("::").map(str::trim).filter(|s| !s.is_empty()) {
        if seg == "self" && !path.is_empty() {
            continue;
        }
        if seg == "*" {
            break;
        }
        path.push(seg.to_string());
    }
    out.push(path);
}

/// Every path that `code` names: the use trees, and `a::b::c` sequences elsewhere.
fn paths(code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let is_word = |ch: char| ch.is_alphanumeric() || ch == '_';
    // Use statements.
    let mut rest_code = String::new();
    let mut rest = code;
    loop {
        let found = rest
            .match_indices("use ")
            .find(|&(k, _)| rest[..k].chars().next_back().is_none_or(|ch| !is_word(ch)));
        let Some((k, _)) = found else {
            rest_code.push_str(rest);
            break;
        };
        rest_code.push_str(&rest[..k]);
        let after = &rest[k + 4..];
        let end = after.find(';').unwrap_or(after.len());
        expand_tree(&after[..end], &[], &mut out);
        rest = &after[(end + 1).min(after.len())..];
    }
    // Other paths: maximal `ident::ident::...` sequences.
    let chars: Vec<char> = rest_code.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        if is_word(chars[i]) && (i == 0 || !is_word(chars[i - 1]) && chars[i - 1] != ':') {
            let mut segs = Vec::new();
            let mut j = i;
            loop {
                let start = j;
                while j < chars.len() && is_word(chars[j]) {
                    j += 1;
                }
                segs.push(chars[start..j].iter().collect::<String>());
                let mut k = j;
                while k < chars.len() && chars[k] == ' ' {
                    k += 1;
                }
                if chars.get(k) == Some(&':') && chars.get(k + 1) == Some(&':') {
                    k += 2;
                    while k < chars.len() && chars[k] == ' ' {
                        k += 1;
                    }
                    if k < chars.len() && is_word(chars[k]) {
                        j = k;
                        continue;
                    }
                }
                break;
            }
            if segs.len() >= 2 {
                out.push(segs);
            }
            i = j.max(i + 1);
        } else {
            i += 1;
        }
    }
    out
}

/// The file (index) that `path`, written in module `from`, refers to, if it is in this crate.
fn resolve(
    path: &[String],
    from: &[String],
    modules: &BTreeMap<Vec<String>, usize>,
) -> Option<usize> {
    let mut abs: Vec<String> = match path.first().map(String::as_str) {
        Some("crate") => Vec::new(),
        Some("self") => from.to_vec(),
        Some("super") => {
            let mut m = from.to_vec();
            m.pop();
            m
        }
        Some(first) => {
            let mut child = from.to_vec();
            child.push(first.to_string());
            if !modules.contains_key(&child) {
                return None; // an external crate, a type or a local name
            }
            let mut m = from.to_vec();
            m.push(first.to_string());
            m.extend(path[1..].iter().cloned());
            return longest(&m, modules);
        }
        None => return None,
    };
    let mut segs = path[1..].iter().peekable();
    while segs.peek().map(|s| s.as_str()) == Some("super") {
        abs.pop();
        segs.next();
    }
    abs.extend(segs.cloned());
    longest(&abs, modules)
}

fn longest(abs: &[String], modules: &BTreeMap<Vec<String>, usize>) -> Option<usize> {
    (0..=abs.len()).rev().find_map(|k| modules.get(&abs[..k]).copied())
}

/// A circle of the graph, if there is one.
fn find_cycle(edges: &[BTreeSet<usize>]) -> Option<Vec<usize>> {
    fn visit(
        v: usize,
        edges: &[BTreeSet<usize>],
        state: &mut [u8],
        stack: &mut Vec<usize>,
    ) -> Option<Vec<usize>> {
        state[v] = 1;
        stack.push(v);
        for &w in &edges[v] {
            if state[w] == 1 {
                let start = stack.iter().position(|&s| s == w).unwrap_or(0);
                let mut cycle = stack[start..].to_vec();
                cycle.push(w);
                return Some(cycle);
            }
            if state[w] == 0 {
                if let Some(c) = visit(w, edges, state, stack) {
                    return Some(c);
                }
            }
        }
        stack.pop();
        state[v] = 2;
        None
    }
    let mut state = vec![0u8; edges.len()];
    for v in 0..edges.len() {
        if state[v] == 0 {
            if let Some(c) = visit(v, edges, &mut state, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

/// Whether `to` can be reached from `from` (in one step or more, or `from == to`).
fn reaches(edges: &[BTreeSet<usize>], from: usize, to: usize) -> bool {
    let mut seen = vec![false; edges.len()];
    let mut stack = vec![from];
    while let Some(v) = stack.pop() {
        if v == to {
            return true;
        }
        if !std::mem::replace(&mut seen[v], true) {
            stack.extend(edges[v].iter().copied());
        }
    }
    false
}

fn read_files() -> Vec<File> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut paths = Vec::new();
    collect(&src, &mut paths);
    paths.sort();
    let mut files: Vec<File> = paths
        .iter()
        .map(|p| {
            let rel = p.strip_prefix(&src).expect("below src");
            let text = std::fs::read_to_string(p).expect("read");
            File {
                rel: rel.to_string_lossy().into_owned(),
                module: module_of(rel),
                code: strip(&text),
            }
        })
        .collect();
    // Drop the files of `#[cfg(test)] mod name;` and the test items of the others.
    let mut test_modules = BTreeSet::new();
    for f in &mut files {
        let (code, tests) = without_tests(&f.code);
        f.code = code;
        for t in tests {
            let mut m = f.module.clone();
            m.push(t);
            test_modules.insert(m);
        }
    }
    files.retain(|f| !test_modules.iter().any(|t| f.module.starts_with(t)));
    files
}

#[test]
fn files_import_each_other_without_circles() {
    let files = read_files();
    let modules: BTreeMap<Vec<String>, usize> =
        files.iter().enumerate().map(|(i, f)| (f.module.clone(), i)).collect();
    let mut edges = vec![BTreeSet::new(); files.len()];
    for (i, f) in files.iter().enumerate() {
        for p in paths(&f.code) {
            if let Some(j) = resolve(&p, &f.module, &modules) {
                if j != i {
                    edges[i].insert(j);
                }
            }
        }
    }
    let count: usize = edges.iter().map(BTreeSet::len).sum();
    println!("{} files, {count} file-level references", files.len());
    for (i, e) in edges.iter().enumerate() {
        let to: Vec<&str> = e.iter().map(|&j| files[j].rel.as_str()).collect();
        println!("  {} -> {}", files[i].rel, to.join(", "));
    }
    // Every group of files that reach each other, each with one circle through it.
    let mut circles = Vec::new();
    let mut seen = BTreeSet::new();
    for v in 0..files.len() {
        if seen.contains(&v) {
            continue;
        }
        let group: Vec<usize> =
            (0..files.len()).filter(|&w| reaches(&edges, v, w) && reaches(&edges, w, v)).collect();
        seen.extend(group.iter().copied());
        if group.len() < 2 {
            continue;
        }
        let inside: Vec<BTreeSet<usize>> = (0..files.len())
            .map(|a| edges[a].iter().copied().filter(|b| group.contains(b)).collect())
            .collect();
        let cycle = find_cycle(&inside).unwrap_or_default();
        let names: Vec<&str> = cycle.iter().map(|&i| files[i].rel.as_str()).collect();
        let members: Vec<&str> = group.iter().map(|&i| files[i].rel.as_str()).collect();
        circles.push(format!("{} (among {})", names.join(" -> "), members.join(", ")));
    }
    assert!(circles.is_empty(), "import circles:\n  {}", circles.join("\n  "));
}

#[test]
fn no_file_is_too_long() {
    let long: Vec<String> = read_files()
        .iter()
        .map(|f| (f.rel.clone(), f.code.trim_end().lines().count()))
        .filter(|&(_, n)| n > MAX_LINES)
        .map(|(rel, n)| format!("{rel}: {n} lines"))
        .collect();
    assert!(long.is_empty(), "files over {MAX_LINES} lines (tests excluded): {long:?}");
}

#[test]
fn no_function_is_too_long() {
    let mut long = Vec::new();
    for f in read_files() {
        for (name, n) in functions(&f.code) {
            if n > MAX_FN_LINES {
                long.push(format!("{}: `{name}`, {n} lines", f.rel));
            }
        }
    }
    assert!(long.is_empty(), "functions over {MAX_FN_LINES} lines (tests excluded): {long:#?}");
}

#[test]
fn the_reader_sees_what_it_should() {
    // The parser of this test, on a small sample: use trees, paths in code, comments, strings.
    let code = strip(
        "use crate::a::{b::{C, D as E}, self};\n// crate::x::y\nlet s = \"crate::z::w\";\nlet v = super::q::f(crate::r::S);\n#[cfg(test)]\nmod tests { use crate::t::T; }\n",
    );
    let (code, _) = without_tests(&code);
    let mut p: Vec<String> = paths(&code).iter().map(|p| p.join("::")).collect();
    p.sort();
    assert_eq!(p, ["crate::a", "crate::a::b::C", "crate::a::b::D", "crate::r::S", "super::q::f"]);
    assert_eq!(module_of(Path::new("expr/mod.rs")), ["expr"]);
    assert_eq!(module_of(Path::new("expr/graph.rs")), ["expr", "graph"]);
    assert!(module_of(Path::new("lib.rs")).is_empty());
    // Function lengths: a one-liner, a nested function, a declaration, a `fn` type, a string.
    let code = strip(
        "pub fn one() {}\nfn outer(x: [u8; 2]) -> u8 {\n    fn inner() {\n        let s = \"}\";\n    }\n    x[0]\n}\ntrait T { fn declared(&self); }\ntype F = fn(u8) -> u8;\n",
    );
    let found = functions(&code);
    let expected = [("one", 1), ("outer", 6), ("inner", 3)];
    let expected: Vec<(String, usize)> =
        expected.iter().map(|&(name, n)| (name.to_string(), n)).collect();
    assert_eq!(found, expected);
}
