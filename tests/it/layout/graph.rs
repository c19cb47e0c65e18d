//! The import graph: which file of a crate refers to which, and its circles.
//!
//! A file refers to another through `use crate::...`, `use super::...`, `use self::...`,
//! `use child::...` (every branch of a use tree) and paths such as `crate::expr::graph::Graph`
//! in the code. A path refers to the file of its longest prefix that is a module
//! (`crate::expr::Graph` is `expr/mod.rs`, `crate::expr::graph::Graph` is `expr/graph.rs`), so
//! a file that imports through its parent's re-export while the parent names it is a circle:
//! import from the file that defines the item. Inherent `impl Graph` blocks in other files
//! than the type's are method calls, which this reading does not see.

use std::collections::btree_map::Entry;
use std::collections::{BTreeMap, BTreeSet, VecDeque};

use super::source::is_word;
use super::File;

/// The files (indices) that each file refers to, itself left out.
pub(super) fn edges(files: &[File]) -> Vec<BTreeSet<usize>> {
    let modules: BTreeMap<Vec<String>, usize> =
        files.iter().enumerate().map(|(i, f)| (f.module.clone(), i)).collect();
    let mut edges = vec![BTreeSet::new(); files.len()];
    for (i, f) in files.iter().enumerate() {
        for p in paths(&f.code) {
            if let Some(j) = resolve(&p, &f.module, &modules).filter(|&j| j != i) {
                edges[i].insert(j);
            }
        }
    }
    edges
}

/// Every path that `code` (stripped) names: each branch of its use trees, and the maximal
/// `a::b::c` sequences elsewhere.
pub(super) fn paths(code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let mut outside_uses = String::with_capacity(code.len());
    let mut rest = code;
    loop {
        let found = rest
            .match_indices("use ")
            .find(|&(k, _)| rest[..k].chars().next_back().is_none_or(|ch| !is_word(ch)));
        let Some((k, _)) = found else {
            outside_uses.push_str(rest);
            break;
        };
        outside_uses.push_str(&rest[..k]);
        let after = &rest[k + 4..];
        let end = after.find(';').unwrap_or(after.len());
        expand_tree(&after[..end], &[], &mut out);
        rest = &after[(end + 1).min(after.len())..];
    }
    out.extend(code_paths(&outside_uses));
    out
}

/// Expands a use tree (`crate::a::{b, c::{d as e, self}}`) into paths.
fn expand_tree(tree: &str, prefix: &[String], out: &mut Vec<Vec<String>>) {
    let tree = tree.trim();
    if tree.is_empty() {
        return;
    }
    if let Some(open) = tree.find('{') {
        let mut base = prefix.to_vec();
        base.extend(segments(&tree[..open]));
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
    let mut path = prefix.to_vec();
    let leaf = tree.split(" as ").next().unwrap_or(tree);
    let leaf = segments(leaf).take_while(|s| s != "*");
    path.extend(leaf.filter(|s| s != "self" || prefix.is_empty()));
    out.push(path);
}

/// The segments of `a::b::` (empty ones left out).
fn segments(path: &str) -> impl Iterator<Item = String> + '_ {
    path.split("::").map(str::trim).filter(|s| !s.is_empty()).map(String::from)
}

/// The maximal `ident::ident::...` sequences of `code` (spaces around `::` allowed).
fn code_paths(code: &str) -> Vec<Vec<String>> {
    let chars: Vec<char> = code.chars().collect();
    let skip_spaces = |mut k: usize| {
        while chars.get(k) == Some(&' ') {
            k += 1;
        }
        k
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if !is_word(chars[i]) || i > 0 && (is_word(chars[i - 1]) || chars[i - 1] == ':') {
            i += 1;
            continue;
        }
        let mut segs = Vec::new();
        loop {
            let start = i;
            while i < chars.len() && is_word(chars[i]) {
                i += 1;
            }
            segs.push(chars[start..i].iter().collect::<String>());
            let k = skip_spaces(i);
            if !(chars.get(k) == Some(&':') && chars.get(k + 1) == Some(&':')) {
                break;
            }
            let k = skip_spaces(k + 2);
            if !chars.get(k).is_some_and(|&ch| is_word(ch)) {
                break;
            }
            i = k;
        }
        if segs.len() >= 2 {
            out.push(segs);
        }
    }
    out
}

/// The file (index) that `path`, written in module `from`, refers to, if it is in this crate:
/// rooted at `crate`, `self`, `super` (repeated) or a child module of `from`.
pub(super) fn resolve(
    path: &[String],
    from: &[String],
    modules: &BTreeMap<Vec<String>, usize>,
) -> Option<usize> {
    let (first, rest) = path.split_first()?;
    let mut abs: Vec<String> = match first.as_str() {
        "crate" => Vec::new(),
        "self" => from.to_vec(),
        "super" => from.split_last()?.1.to_vec(),
        child => {
            let mut m = from.to_vec();
            m.push(child.to_string());
            if !modules.contains_key(&m) {
                return None; // an external crate, a type or a local name
            }
            m
        }
    };
    let mut rest = rest.iter().peekable();
    while rest.next_if(|s| *s == "super").is_some() {
        abs.pop()?;
    }
    abs.extend(rest.cloned());
    (0..=abs.len()).rev().find_map(|k| modules.get(&abs[..k]).copied())
}

/// Every group of two or more files that reach each other, each as one circle through it
/// and the group's members.
pub(super) fn circles(edges: &[BTreeSet<usize>]) -> Vec<(Vec<usize>, Vec<usize>)> {
    let reach: Vec<BTreeSet<usize>> = (0..edges.len()).map(|v| reachable(edges, v)).collect();
    let mut seen = BTreeSet::new();
    let mut out = Vec::new();
    for v in 0..edges.len() {
        if seen.contains(&v) {
            continue;
        }
        let group: Vec<usize> =
            reach[v].iter().copied().filter(|&w| reach[w].contains(&v)).collect();
        seen.extend(group.iter().copied());
        if group.len() >= 2 {
            out.push((circle_through(edges, &group), group));
        }
    }
    out
}

/// The files reachable from `from` (itself included).
fn reachable(edges: &[BTreeSet<usize>], from: usize) -> BTreeSet<usize> {
    let mut seen = BTreeSet::new();
    let mut stack = vec![from];
    while let Some(v) = stack.pop() {
        if seen.insert(v) {
            stack.extend(edges[v].iter().copied());
        }
    }
    seen
}

/// A circle from the group's first file back to it, inside the group (every file of a group
/// reaches every other): a shortest path out along the group's edges, found breadth first.
fn circle_through(edges: &[BTreeSet<usize>], group: &[usize]) -> Vec<usize> {
    let start = group[0];
    let mut parent = BTreeMap::new();
    let mut queue = VecDeque::from([start]);
    while let Some(v) = queue.pop_front() {
        for &w in edges[v].iter().filter(|w| group.contains(w)) {
            if w == start {
                let mut circle = vec![start, v];
                while let Some(&p) = parent.get(circle.last().expect("not empty")) {
                    circle.push(p);
                }
                circle.reverse(); // start, ..., v, start: the chain of parents ends at start
                return circle;
            }
            if let Entry::Vacant(first_visit) = parent.entry(w) {
                first_visit.insert(v);
                queue.push_back(w);
            }
        }
    }
    vec![start]
}
