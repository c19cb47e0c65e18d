//! The Lie bracket, the one definition that every frame column uses, and the one cache of
//! the brackets of a system's fields.

use std::collections::HashMap;

use liestab_core::FrameColumn;

use crate::expr::{Graph, Id};

/// `Df(x) v`: the derivative of the vector field `f` along `v`, entry by entry.
pub fn directional(g: &mut Graph, f: &[Id], v: &[Id]) -> Vec<Id> {
    f.iter()
        .map(|&fi| {
            let mut terms = Vec::with_capacity(v.len());
            for (j, &vj) in v.iter().enumerate() {
                if g.is_zero(vj) {
                    continue;
                }
                let d = g.diff(fi, j as u32);
                if !g.is_zero(d) {
                    terms.push((g.mul(d, vj), 1.0));
                }
            }
            g.sum(0.0, terms)
        })
        .collect()
}

/// The Lie bracket `[f, g] = Dg f - Df g` (the paper's `L_f g - L_g f`).
pub fn lie_bracket(gr: &mut Graph, f: &[Id], g: &[Id]) -> Vec<Id> {
    let dg_f = directional(gr, g, f);
    let df_g = directional(gr, f, g);
    dg_f.into_iter().zip(df_g).map(|(a, b)| gr.sub(a, b)).collect()
}

/// The entries of bracket words of one system's fields, each computed once: a word
/// `[w, f_c]` is the bracket of its prefix `w` (cached) with `f_c`.
#[derive(Clone, Debug, Default)]
pub struct BracketCache {
    words: HashMap<FrameColumn, Vec<Id>>,
}

impl BracketCache {
    /// The entries of `column` over `fields` (`fields[i]`: the entries of `f_i`), added to
    /// `g`. A bracket of a vanishing word vanishes without differentiating.
    pub fn entries(&mut self, g: &mut Graph, fields: &[Vec<Id>], column: FrameColumn) -> Vec<Id> {
        if let Some(e) = self.words.get(&column) {
            return e.clone();
        }
        let last = &fields[column.last()];
        let entries = match column.prefix() {
            None => last.clone(),
            Some(prefix) => {
                let inner = self.entries(g, fields, prefix);
                if inner.iter().all(|&e| g.is_zero(e)) {
                    inner
                } else {
                    lie_bracket(g, &inner, last)
                }
            }
        };
        self.words.insert(column, entries.clone());
        entries
    }
}
