//! The checker's readers, on small made-up files and on the real tree: each of these fails
//! if the reader it names stops seeing what it should.

use std::collections::BTreeMap;
use std::path::Path;

use super::functions::{functions, Function};
use super::graph::{circles, edges, paths, resolve};
use super::source::{module_of, strip, without_tests};
use super::{read_crate, File, MAX_FN_LINES};

/// A made-up file read as the checker reads a real one.
fn file(rel: &str, text: &str) -> File {
    let module = module_of(Path::new(rel));
    let (code, lines, _) = without_tests(&strip(text));
    File { rel: rel.to_string(), module, code, lines }
}

fn sorted_paths(code: &str) -> Vec<String> {
    let mut p: Vec<String> = paths(code).iter().map(|p| p.join("::")).collect();
    p.sort();
    p
}

#[test]
fn the_reader_sees_what_it_should() {
    // Use trees, paths in code, comments, strings, `#[cfg(test)]` modules.
    let text = "use crate::a::{b::{C, D as E}, self};\n// crate::x::y\nlet s = \"crate::z::w\";\n\
                let v = super::q::f(crate::r::S);\n#[cfg(test)]\nmod tests { use crate::t::T; }\n";
    let (code, lines, _) = without_tests(&strip(text));
    assert_eq!(
        sorted_paths(&code),
        ["crate::a", "crate::a::b::C", "crate::a::b::D", "crate::r::S", "super::q::f"]
    );
    assert_eq!(lines, 4, "the test module's lines are left out: {code:?}");
    // Block comments (nested), raw and byte strings, character literals and lifetimes.
    let text = "/* crate::c::d /* crate::e::f */ crate::g::h */ fn f<'a>(x: &'a str) {\n\
                let q = '\"'; let b = '{'; let e = '\\''; let r = r#\"crate::i::j \" }\"#;\n\
                let y = br\"crate::k::l\"; crate::m::N }\n";
    let code = strip(text);
    assert_eq!(sorted_paths(&code), ["crate::m::N"], "{code:?}");
    assert_eq!(code.lines().count(), 3);
    assert_eq!(code.matches(['{', '}']).count(), 2, "only the function's braces: {code:?}");
    // `#[cfg(test)]` items: a function with a `;` in its signature, a module in its own file.
    let text = "#[cfg(test)]\nfn helper(x: [u8; 2]) -> [u8; 2] {\n    x\n}\nfn kept() {}\n\
                #[cfg(test)]\n#[path = \"tests.rs\"]\npub(crate) mod tests;\n";
    let (code, lines, test_files) = without_tests(&strip(text));
    assert_eq!(code.split_whitespace().collect::<Vec<_>>(), ["fn", "kept()", "{}"]);
    assert_eq!(code.lines().count(), 8, "line numbers kept");
    assert_eq!((lines, test_files), (2, vec!["tests".to_string()]));
    // Module paths.
    assert_eq!(module_of(Path::new("expr/mod.rs")), ["expr"]);
    assert_eq!(module_of(Path::new("expr/graph.rs")), ["expr", "graph"]);
    assert!(module_of(Path::new("lib.rs")).is_empty());
}

#[test]
fn the_graph_sees_the_imports() {
    // A made-up crate: every kind of reference, resolved to the file of its longest module.
    let files = [
        file("lib.rs", "mod a;\nmod c;\npub use a::b::B;\npub use c::f;\n"),
        file("a/mod.rs", "pub(crate) mod b;\nuse self::b::{B, inner::X};\n"),
        file("a/b.rs", "use super::super::c::{self, C};\npub struct B(std::vec::Vec<u8>);\n"),
        file("c.rs", "pub fn f() -> crate::a::b::B { todo!() }\n// crate::a::A\n"),
    ];
    let modules: BTreeMap<Vec<String>, usize> =
        files.iter().enumerate().map(|(i, f)| (f.module.clone(), i)).collect();
    let p = |s: &str| s.split("::").map(String::from).collect::<Vec<_>>();
    assert_eq!(resolve(&p("crate::a::A"), &[], &modules), Some(1));
    assert_eq!(resolve(&p("super::c::C"), &p("a::b"), &modules), Some(1), "a/b.rs: super is a");
    assert_eq!(resolve(&p("b::B"), &p("a"), &modules), Some(2), "a child module");
    assert_eq!(resolve(&p("std::vec::Vec"), &p("a::b"), &modules), None, "another crate");
    assert_eq!(resolve(&p("super::X"), &[], &modules), None, "no parent of the root");
    let found = edges(&files);
    let named = |i: usize| found[i].iter().map(|&j| files[j].rel.as_str()).collect::<Vec<_>>();
    assert_eq!(named(0), ["a/b.rs", "c.rs"]);
    assert_eq!(named(1), ["a/b.rs"]);
    assert_eq!(named(2), ["c.rs"]);
    assert_eq!(named(3), ["a/b.rs"]);
    assert_eq!(circles(&found), [(vec![2, 3, 2], vec![2, 3])], "a/b.rs <-> c.rs");
    // And it reads the real trees: the runtime's files refer to each other, error.rs to the
    // frequency errors; every crate of more than one file has references.
    let runtime = read_crate("liestab-runtime", "crates/liestab-runtime");
    let runtime_edges = edges(&runtime.files);
    let all: usize = runtime_edges.iter().map(|e| e.len()).sum();
    assert!(all > 20, "only {all} edges found in the runtime");
    let error = runtime.files.iter().position(|f| f.rel == "error.rs").expect("error.rs");
    assert!(!runtime_edges[error].is_empty(), "error.rs imports the frequency errors");
    for krate in super::crates().iter().filter(|k| k.files.len() > 1) {
        let all: usize = edges(&krate.files).iter().map(|e| e.len()).sum();
        assert!(all > 0, "{}: no references among {} files", krate.name, krate.files.len());
    }
}

#[test]
fn the_function_counter_sees_bodies_and_skips_declarations() {
    // A declaration has no body, comments and blank lines count, nested braces close where
    // they should, a `;` in the signature's brackets ends nothing.
    let text = "trait T {\n    fn declared(&self);\n}\nfn f(x: u32) -> u32 {\n    // why\n\n    \
                if x > 1 { x } else { 0 }\n}\npub(crate) fn g(a: [f64; 2]) -> [f64; 2] { a }\n";
    let found = functions(&strip(text));
    let f = |name: &str, line, lines| Function { name: name.to_string(), line, lines };
    assert_eq!(found, [f("f", 4, 5), f("g", 9, 1)]);
    // A one-liner, a nested function, a method of an `impl`, a `fn` type, a string.
    let text = "pub fn one() {}\nfn outer(x: [u8; 2]) -> u8 {\n    fn inner() {\n        \
                let s = \"}\";\n    }\n    x[0]\n}\nimpl S { fn m(&self) -> impl Fn() {\n|| ()\n} }\n\
                type F = fn(u8) -> u8;\n";
    let found = functions(&strip(text));
    assert_eq!(found, [f("one", 1, 1), f("outer", 2, 6), f("inner", 3, 3), f("m", 8, 3)]);
    // And it reads the real tree: build_in is a function of a few dozen lines.
    let runtime = read_crate("liestab-runtime", "crates/liestab-runtime");
    let build = runtime.files.iter().find(|f| f.rel == "control/build.rs").expect("build.rs");
    let n = functions(&build.code).into_iter().find(|g| g.name == "build_in").expect("build_in");
    assert!((10..=MAX_FN_LINES).contains(&n.lines), "build_in: {} lines", n.lines);
}
