//! The documentation's wiring: every chapter of the guide is compiled as a doctest
//! (`src/guide.rs`), and every relative link in README.md, examples/README.md and the guide
//! names a file that exists; the guide's Rust that is not a doctest is an `{{#include}}` of a
//! file the workspace compiles.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The targets of the Markdown links `[text](target)` in `text`.
fn link_targets(text: &str) -> Vec<&str> {
    text.split("](").skip(1).filter_map(|rest| rest.split(')').next()).collect()
}

#[test]
fn every_chapter_in_the_summary_is_a_doctest() {
    let summary = read(&root().join("docs/guide/src/SUMMARY.md"));
    let chapters: BTreeSet<&str> = link_targets(&summary).into_iter().collect();
    let guide = read(&root().join("src/guide.rs"));
    let tested: BTreeSet<&str> =
        guide.split("=> \"").skip(1).filter_map(|rest| rest.split('"').next()).collect();
    assert!(!chapters.is_empty());
    assert_eq!(chapters, tested, "SUMMARY.md's chapters against src/guide.rs's `chapters!`");
}

#[test]
fn relative_links_name_existing_files() {
    let mut pages = vec![root().join("README.md"), root().join("examples/README.md")];
    let guide = root().join("docs/guide/src");
    for entry in std::fs::read_dir(&guide).expect("docs/guide/src") {
        let path = entry.expect("a directory entry").path();
        if path.extension().is_some_and(|e| e == "md") {
            pages.push(path);
        }
    }
    let mut broken = Vec::new();
    for page in &pages {
        let text = read(page);
        for target in link_targets(&text) {
            let file = target.split('#').next().unwrap_or_default();
            if file.is_empty() || file.contains("://") || file.starts_with("mailto:") {
                continue;
            }
            let dir = page.parent().expect("a page's folder");
            if !dir.join(file).exists() {
                broken.push(format!("{}: {target}", page.display()));
            }
        }
    }
    assert!(broken.is_empty(), "links to missing files:\n{}", broken.join("\n"));
}

/// The Rust blocks of `text` marked `ignore` (not doctests), without their fences.
fn ignored_rust_blocks(text: &str) -> Vec<&str> {
    text.split("```rust,ignore\n").skip(1).filter_map(|rest| rest.split("```").next()).collect()
}

#[test]
fn ignored_rust_in_the_guide_includes_compiled_files() {
    let guide = root().join("docs/guide/src");
    let mut loose = Vec::new();
    for entry in std::fs::read_dir(&guide).expect("docs/guide/src") {
        let page = entry.expect("a directory entry").path();
        if page.extension().is_none_or(|e| e != "md") {
            continue;
        }
        for block in ignored_rust_blocks(&read(&page)) {
            let file = block.trim().strip_prefix("{{#include ").and_then(|r| r.strip_suffix("}}"));
            let compiled = file.is_some_and(|f| {
                f.ends_with(".rs") && page.parent().expect("a folder").join(f).exists()
            });
            if !compiled {
                loose.push(format!("{}: {block}", page.display()));
            }
        }
    }
    assert!(
        loose.is_empty(),
        "ignored Rust blocks that are not an include of a .rs file:\n{}",
        loose.join("\n")
    );
}
