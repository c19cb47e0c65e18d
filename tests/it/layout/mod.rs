//! The layout of every library crate of the workspace: no file-level import circles, no file
//! too long to read, no function too long to read.
//!
//! For each crate of [`CRATES`], reads `src/**/*.rs`, leaves out comments, string and
//! character literals and `#[cfg(test)]` items (an inline test module, a test function, and a
//! `#[cfg(test)] mod name;` with its file: tests may use the whole pipeline), and asserts that
//! - the graph of the files that each file refers to ([`graph`]) is acyclic, printing a circle
//!   through every group of files that reach each other if not;
//! - every file has at most [`MAX_LINES`] lines, its tests left out;
//! - every function ([`functions`]) has at most [`MAX_FN_LINES`] lines.
//!
//! Each test names the crate and the file at fault. The limits are the same for every crate.

mod functions;
mod graph;
mod self_tests;
mod source;

use std::path::{Path, PathBuf};

/// The longest a file may be, without its tests.
const MAX_LINES: usize = 450;

/// The longest a function may be, from its `fn` line to its closing brace's (comments and
/// blank lines count: they are read too), without its tests.
const MAX_FN_LINES: usize = 60;

/// The workspace's library crates: each one's name and folder (with a `src/lib.rs`) below the
/// workspace's root. The peer benchmarks (bench/peers) and the C example (examples/c) are
/// programs around the library, not part of it.
const CRATES: [(&str, &str); 7] = [
    ("liestab", "."),
    ("liestab-core", "crates/liestab-core"),
    ("liestab-symbolic", "crates/liestab-symbolic"),
    ("liestab-macros", "crates/liestab-macros"),
    ("liestab-runtime", "crates/liestab-runtime"),
    ("liestab-ffi", "crates/liestab-ffi"),
    ("liestab-emit-check", "crates/liestab-emit-check"),
];

/// One source file of a crate, as the checker reads it.
pub(super) struct File {
    /// The path below the crate's `src` (`expr/graph.rs`).
    rel: String,
    /// The module path (`["expr", "graph"]`).
    module: Vec<String>,
    /// The code, comments, literals and tests blanked (line numbers kept).
    code: String,
    /// The number of lines without the tests.
    lines: usize,
}

/// One crate's source files (its test files left out).
struct Crate {
    name: &'static str,
    dir: &'static str,
    files: Vec<File>,
}

impl Crate {
    /// The crate's folder below the workspace's root, as a prefix of `src/`.
    fn dir_prefix(&self) -> String {
        if self.dir == "." {
            String::new()
        } else {
            format!("{}/", self.dir)
        }
    }

    /// How a message names file `f` of the crate: `liestab-ffi crates/liestab-ffi/src/raw.rs`.
    fn show(&self, f: &File) -> String {
        format!("{} {}src/{}", self.name, self.dir_prefix(), f.rel)
    }
}

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().expect("the workspace above tests/").into()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("read {}: {e}", dir.display())) {
        let path = entry.expect("a directory entry").path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The source files of the crate in `dir`, without the files of `#[cfg(test)] mod name;`.
fn read_crate(name: &'static str, dir: &'static str) -> Crate {
    let src = workspace_root().join(dir).join("src");
    assert!(src.join("lib.rs").is_file(), "{name}: no library at {}", src.display());
    let mut paths = Vec::new();
    rust_files(&src, &mut paths);
    paths.sort();
    let mut test_modules = Vec::new();
    let mut files = Vec::new();
    for p in &paths {
        let rel = p.strip_prefix(&src).expect("below src");
        let text = std::fs::read_to_string(p).expect("a readable source file");
        let module = source::module_of(rel);
        let (code, lines, tests) = source::without_tests(&source::strip(&text));
        test_modules.extend(tests.into_iter().map(|t| [module.clone(), vec![t]].concat()));
        files.push(File { rel: rel.to_string_lossy().into_owned(), module, code, lines });
    }
    files.retain(|f| !test_modules.iter().any(|t| f.module.starts_with(t)));
    Crate { name, dir, files }
}

fn crates() -> Vec<Crate> {
    CRATES.iter().map(|&(name, dir)| read_crate(name, dir)).collect()
}

/// Asserts that a rule found no breach, listing each one's message under `heading`.
fn assert_none(heading: &str, found: Vec<String>) {
    assert!(found.is_empty(), "{heading}:\n  {}", found.join("\n  "));
}

#[test]
fn files_import_each_other_without_circles() {
    let mut found = Vec::new();
    for krate in crates() {
        let edges = graph::edges(&krate.files);
        let count: usize = edges.iter().map(|e| e.len()).sum();
        println!("{}: {} files, {count} file-level references", krate.name, krate.files.len());
        let rel = |i: usize| krate.files[i].rel.as_str();
        for (i, e) in edges.iter().enumerate() {
            println!(
                "  {} -> {}",
                rel(i),
                e.iter().map(|&j| rel(j)).collect::<Vec<_>>().join(", ")
            );
        }
        for (circle, group) in graph::circles(&edges) {
            let what =
                format!("among {}", group.iter().map(|&i| rel(i)).collect::<Vec<_>>().join(", "));
            let circle: Vec<&str> = circle.iter().map(|&i| rel(i)).collect();
            let message = format!(
                "{} {}src: {} ({what})",
                krate.name,
                krate.dir_prefix(),
                circle.join(" -> ")
            );
            found.push(message);
        }
    }
    assert_none("import circles", found);
}

#[test]
fn no_file_is_too_long() {
    let mut found = Vec::new();
    for krate in crates() {
        for f in krate.files.iter().filter(|f| f.lines > MAX_LINES) {
            let message = format!("{}: {} lines", krate.show(f), f.lines);
            found.push(message);
        }
    }
    assert_none(&format!("files over {MAX_LINES} lines (tests left out)"), found);
}

#[test]
fn no_function_is_too_long() {
    let mut found = Vec::new();
    for krate in crates() {
        for f in &krate.files {
            for g in functions::functions(&f.code).into_iter().filter(|g| g.lines > MAX_FN_LINES) {
                let message =
                    format!("{}:{} `{}`: {} lines", krate.show(f), g.line, g.name, g.lines);
                found.push(message);
            }
        }
    }
    let heading = format!("functions over {MAX_FN_LINES} lines (tests left out)");
    assert_none(&heading, found);
}
