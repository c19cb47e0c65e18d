//! The runtime's source layout: no file-level import circles, no long files, no long functions.
//!
//! Reads `src/**/*.rs`, builds the graph of the files' references to each other (every
//! `crate::...`, `super::...` and `self::...` path in code, and a `mod.rs`'s re-exports of its
//! children), and asserts that it has no cycle, that no file exceeds [`MAX_LINES`] lines and
//! that no function outside the tests has more than [`MAX_FUNCTION_LINES`] lines of code.
//! Paths resolve to the deepest file that they name: `crate::control::Controller` is
//! `control/mod.rs`, `crate::control::controller::Controller` is `control/controller.rs`, so a
//! file that imports through its parent's re-export is a circle (import from the file that
//! defines the item). An inline `#[cfg(test)] mod tests` at the end of a file is skipped: its
//! `super::` is the file itself.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The longest file allowed.
const MAX_LINES: usize = 450;

/// The longest function allowed, in lines of code (signature to closing brace, without
/// comment and blank lines).
const MAX_FUNCTION_LINES: usize = 60;

/// A file's module path: `["control", "builder"]` for `src/control/builder.rs`, `[]` for
/// `src/lib.rs`, `["control"]` for `src/control/mod.rs`.
type ModPath = Vec<String>;

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).expect("readable src") {
        let path = entry.expect("entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

fn module_path(src: &Path, file: &Path) -> ModPath {
    let rel = file.strip_prefix(src).expect("under src");
    let mut parts: Vec<String> =
        rel.iter().map(|p| p.to_string_lossy().trim_end_matches(".rs").to_string()).collect();
    if matches!(parts.last().map(String::as_str), Some("mod" | "lib")) {
        parts.pop();
    }
    parts
}

/// The code of a file without comments, string literals and a trailing inline test module.
fn code(text: &str) -> String {
    let mut out = String::new();
    let mut lines = text.lines().peekable();
    while let Some(line) = lines.next() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("#[cfg(test)]")
            && lines.peek().is_some_and(|l| {
                let l = l.trim_start();
                // A test module shared with other files' tests is `pub(crate)`.
                l.strip_prefix("pub(crate) ").unwrap_or(l).starts_with("mod tests {")
            })
        {
            break;
        }
        let line = match line.find("//") {
            Some(k) => &line[..k],
            None => line,
        };
        // Drop string literals (messages may mention paths).
        let mut in_str = false;
        let mut prev = ' ';
        for ch in line.chars() {
            if ch == '"' && prev != '\\' {
                in_str = !in_str;
            } else if !in_str {
                out.push(ch);
            }
            prev = ch;
        }
        out.push('\n');
    }
    out
}

/// Every path `crate::a::b`, `super::a`, `self::a` in the code, and in a `use` with braces
/// every branch, as segments; plus `child::...` in a file that declares `mod child;`.
fn paths(code: &str, children: &BTreeSet<String>) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let bytes: Vec<char> = code.chars().collect();
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut i = 0;
    while i < bytes.len() {
        if !is_ident(bytes[i]) || (i > 0 && (is_ident(bytes[i - 1]) || bytes[i - 1] == ':')) {
            i += 1;
            continue;
        }
        // Read a path a::b::{c, d::e}.
        let mut word = String::new();
        while i < bytes.len() && is_ident(bytes[i]) {
            word.push(bytes[i]);
            i += 1;
        }
        let rooted =
            matches!(word.as_str(), "crate" | "super" | "self") || children.contains(&word);
        if !(rooted && i + 1 < bytes.len() && bytes[i] == ':' && bytes[i + 1] == ':') {
            continue;
        }
        let mut segs = vec![word];
        loop {
            if !(i + 1 < bytes.len() && bytes[i] == ':' && bytes[i + 1] == ':') {
                out.push(segs);
                break;
            }
            i += 2;
            if i < bytes.len() && bytes[i] == '{' {
                // A use tree: each branch's first segments (enough to resolve to a file).
                let mut depth = 0;
                let mut branch = String::new();
                while i < bytes.len() {
                    let c = bytes[i];
                    i += 1;
                    match c {
                        '{' => {
                            depth += 1;
                            if depth > 1 {
                                branch.push(c);
                            }
                        }
                        '}' => {
                            depth -= 1;
                            if depth == 0 {
                                push_branch(&segs, &branch, &mut out);
                                break;
                            }
                            branch.push(c);
                        }
                        ',' if depth == 1 => {
                            push_branch(&segs, &branch, &mut out);
                            branch.clear();
                        }
                        _ => branch.push(c),
                    }
                }
                break;
            }
            let mut seg = String::new();
            while i < bytes.len() && is_ident(bytes[i]) {
                seg.push(bytes[i]);
                i += 1;
            }
            if seg.is_empty() {
                out.push(segs);
                break;
            }
            segs.push(seg);
        }
    }
    out
}

fn push_branch(prefix: &[String], branch: &str, out: &mut Vec<Vec<String>>) {
    let mut segs = prefix.to_vec();
    for seg in branch.split("::") {
        let seg: String =
            seg.trim().chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        if seg.is_empty() {
            break;
        }
        segs.push(seg);
    }
    out.push(segs);
}

/// The file a path names from module `from` (the deepest module file on the way).
fn resolve(from: &ModPath, segs: &[String], files: &BTreeMap<ModPath, PathBuf>) -> Option<ModPath> {
    let mut module: ModPath = match segs[0].as_str() {
        "crate" => Vec::new(),
        "super" => {
            let mut m = from.clone();
            m.pop()?;
            m
        }
        "self" => from.clone(),
        child => {
            let mut m = from.clone();
            m.push(child.to_string());
            if !files.contains_key(&m) {
                return None;
            }
            m
        }
    };
    let mut rest = segs[1..].iter().peekable();
    // `super::super::`.
    while rest.peek().is_some_and(|s| *s == "super") {
        rest.next();
        module.pop()?;
    }
    for seg in rest {
        let mut next = module.clone();
        next.push(seg.clone());
        if files.contains_key(&next) {
            module = next;
        } else {
            break;
        }
    }
    Some(module)
}

fn find_cycle(graph: &BTreeMap<ModPath, BTreeSet<ModPath>>) -> Option<Vec<ModPath>> {
    // 0 = unvisited, 1 = on the stack, 2 = done.
    fn visit(
        n: &ModPath,
        graph: &BTreeMap<ModPath, BTreeSet<ModPath>>,
        state: &mut BTreeMap<ModPath, u8>,
        stack: &mut Vec<ModPath>,
    ) -> Option<Vec<ModPath>> {
        state.insert(n.clone(), 1);
        stack.push(n.clone());
        for m in graph.get(n).into_iter().flatten() {
            match state.get(m).copied().unwrap_or(0) {
                1 => {
                    let k = stack.iter().position(|s| s == m).expect("on the stack");
                    let mut cycle = stack[k..].to_vec();
                    cycle.push(m.clone());
                    return Some(cycle);
                }
                0 => {
                    if let Some(c) = visit(m, graph, state, stack) {
                        return Some(c);
                    }
                }
                _ => {}
            }
        }
        stack.pop();
        state.insert(n.clone(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in graph.keys() {
        if state.get(n).copied().unwrap_or(0) == 0 {
            if let Some(c) = visit(n, graph, &mut state, &mut Vec::new()) {
                return Some(c);
            }
        }
    }
    None
}

fn show(m: &ModPath) -> String {
    if m.is_empty() {
        "lib".to_string()
    } else {
        m.join("/")
    }
}

struct Layout {
    files: BTreeMap<ModPath, PathBuf>,
    graph: BTreeMap<ModPath, BTreeSet<ModPath>>,
}

fn layout() -> Layout {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut list = Vec::new();
    rust_files(&src, &mut list);
    let files: BTreeMap<ModPath, PathBuf> =
        list.iter().map(|f| (module_path(&src, f), f.clone())).collect();
    let mut graph = BTreeMap::new();
    for (module, file) in &files {
        let text = std::fs::read_to_string(file).expect("readable");
        let code = code(&text);
        let children: BTreeSet<String> = code
            .lines()
            .filter_map(|l| {
                let l = l.trim();
                let l = l.strip_prefix("pub ").unwrap_or(l);
                let l = l.strip_prefix("pub(crate) ").unwrap_or(l);
                l.strip_prefix("mod ")?.strip_suffix(';').map(str::to_string)
            })
            .collect();
        let mut edges = BTreeSet::new();
        for p in paths(&code, &children) {
            if let Some(target) = resolve(module, &p, &files) {
                if target != *module {
                    edges.insert(target);
                }
            }
        }
        graph.insert(module.clone(), edges);
    }
    Layout { files, graph }
}

#[test]
fn files_import_each_other_without_circles() {
    let Layout { graph, .. } = layout();
    if let Some(cycle) = find_cycle(&graph) {
        let shown: Vec<String> = cycle.iter().map(show).collect();
        let mutual: Vec<String> = graph
            .iter()
            .flat_map(|(a, out)| out.iter().map(move |b| (a, b)))
            .filter(|(a, b)| a < b && graph.get(*b).is_some_and(|o| o.contains(*a)))
            .map(|(a, b)| format!("{} <-> {}", show(a), show(b)))
            .collect();
        panic!(
            "import circle: {} (files importing each other: {})",
            shown.join(" -> "),
            mutual.join(", ")
        );
    }
}

#[test]
fn no_file_is_long() {
    let Layout { files, .. } = layout();
    let long: Vec<String> = files
        .iter()
        .filter_map(|(m, f)| {
            let n = std::fs::read_to_string(f).expect("readable").lines().count();
            (n > MAX_LINES).then(|| format!("{} ({n} lines)", show(m)))
        })
        .collect();
    assert!(long.is_empty(), "files over {MAX_LINES} lines: {}", long.join(", "));
}

#[test]
fn the_graph_sees_the_imports() {
    // The checker itself: a file's imports are found and resolved to files.
    let Layout { graph, .. } = layout();
    let edges = |m: &[&str]| {
        let m: ModPath = m.iter().map(|s| s.to_string()).collect();
        graph.get(&m).cloned().unwrap_or_default()
    };
    let all: usize = graph.values().map(BTreeSet::len).sum();
    assert!(all > 20, "only {all} edges found: {graph:?}");
    assert!(!edges(&["error"]).is_empty(), "error.rs imports the frequency errors");
}

/// Every function of `code` (as [`code`] leaves it) with its name, first line (from 1) and
/// lines of code.
fn functions(code: &str) -> Vec<(String, usize, usize)> {
    let lines: Vec<&str> = code.lines().collect();
    let mut out = Vec::new();
    for (start, line) in lines.iter().enumerate() {
        let Some(k) = find_fn(line) else { continue };
        let name: String =
            line[k + 3..].chars().take_while(|c| c.is_alphanumeric() || *c == '_').collect();
        // The body: from the first `{` after the signature (none before a `;` outside the
        // signature's brackets, as in `[f64; M]`: a declaration) to its matching `}`.
        let (mut depth, mut brackets, mut opened, mut end) = (0i32, 0i32, false, None);
        'scan: for (i, l) in lines.iter().enumerate().skip(start) {
            let from = if i == start { k } else { 0 };
            for ch in l[from..].chars() {
                match ch {
                    '(' | '[' if !opened => brackets += 1,
                    ')' | ']' if !opened => brackets -= 1,
                    ';' if !opened && brackets == 0 => break 'scan,
                    '{' => {
                        depth += 1;
                        opened = true;
                    }
                    '}' => {
                        depth -= 1;
                        if opened && depth == 0 {
                            end = Some(i);
                            break 'scan;
                        }
                    }
                    _ => {}
                }
            }
        }
        if let Some(end) = end {
            let count = lines[start..=end].iter().filter(|l| !l.trim().is_empty()).count();
            out.push((name, start + 1, count));
        }
    }
    out
}

/// The position of a `fn ` keyword in `line`, if it starts an item (not `Fn(` or a name
/// ending in `fn`).
fn find_fn(line: &str) -> Option<usize> {
    let k = line.find("fn ")?;
    let before = line[..k].chars().last();
    before
        .is_none_or(|c| c == ' ' || c == '(')
        .then_some(k)
        .filter(|_| !line.trim_start().starts_with("//"))
}

/// Test modules kept in their own files.
fn is_test_file(file: &Path) -> bool {
    file.file_stem().is_some_and(|s| s == "tests" || s.to_string_lossy().ends_with("_tests"))
}

#[test]
fn no_function_is_long() {
    let Layout { files, .. } = layout();
    let mut long = Vec::new();
    for (m, f) in files.iter().filter(|(_, f)| !is_test_file(f)) {
        let code = code(&std::fs::read_to_string(f).expect("readable"));
        for (name, line, n) in functions(&code) {
            if n > MAX_FUNCTION_LINES {
                long.push(format!("{}:{line} {name} ({n} lines)", show(m)));
            }
        }
    }
    assert!(long.is_empty(), "functions over {MAX_FUNCTION_LINES} lines: {}", long.join(", "));
}

#[test]
fn the_function_counter_sees_bodies_and_skips_declarations() {
    // The checker itself, on a made-up file: a declaration has no body, comments and blank
    // lines do not count, nested braces close where they should.
    let text = "trait T {\n    fn declared(&self);\n}\nfn f(x: u32) -> u32 {\n    // why\n\n    \
                if x > 1 { x } else { 0 }\n}\npub(crate) fn g(a: [f64; 2]) {}\n";
    let found = functions(&code(text));
    let got: Vec<(&str, usize, usize)> =
        found.iter().map(|(n, l, c)| (n.as_str(), *l, *c)).collect();
    assert_eq!(got, [("f", 4, 3), ("g", 9, 1)]);
    // And it reads the real tree: build_in is a function of a few dozen lines.
    let Layout { files, .. } = layout();
    let build = files.get(&vec!["control".to_string(), "build".to_string()]).expect("build.rs");
    let code = code(&std::fs::read_to_string(build).expect("readable"));
    let n = functions(&code).into_iter().find(|(n, _, _)| n == "build_in").expect("build_in").2;
    assert!((10..=MAX_FUNCTION_LINES).contains(&n), "build_in: {n} lines");
}
