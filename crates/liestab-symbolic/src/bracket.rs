//! The Lie bracket, the one definition that every frame column uses.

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
