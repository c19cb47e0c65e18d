//! A random system: base fields that make its frame regular, random formulas added to them,
//! coordinates and columns shuffled, names drawn.

use std::fmt::Write as _;

use crate::expr::{mul, num, var, Ex, Names, FUNCTIONS};
use crate::formulas::{join, Gen};
use crate::rng::Rng;
use crate::structure::{structure, structure_degree4, Structure};
use crate::system::{Col, Sys};

pub(crate) const STATE_NAMES: [[&str; 5]; 5] = [
    ["x1", "x2", "x3", "x4", "x5"],
    ["a", "b", "c", "d", "e"],
    ["q0", "q1", "q2", "q3", "q4"],
    ["theta", "phi", "psi", "rho", "z"],
    ["y0", "y1", "y2", "y3", "y4"],
];
pub(crate) const PARAM_NAMES: [[&str; 2]; 4] =
    [["p0", "p1"], ["k", "r"], ["alpha", "beta"], ["mu", "nu"]];
pub(crate) const FIELD_NAMES: [[&str; 3]; 4] =
    [["f1", "f2", "f3"], ["drive", "steer", "lift"], ["g0", "g1", "g2"], ["u", "v", "w"]];

/// A random system with brackets of degree 1 to 3.
pub(crate) fn generate(rng: &mut Rng, index: usize) -> Sys {
    let n = rng.pick(&[2, 2, 2, 3, 3, 3, 3, 3, 3, 4, 4, 4, 4, 4, 4, 5, 5, 5, 5, 5]);
    let m = if n == 2 || rng.chance(0.55) { 2 } else { 3 };
    let structure = structure(rng, n, m);
    build(rng, index, n, m, structure)
}

/// A random system with a bracket of degree 4 ([`structure_degree4`]).
pub(crate) fn generate_degree4(rng: &mut Rng, index: usize) -> Sys {
    let n = rng.pick(&[4, 5]);
    let m = if n == 5 && rng.chance(0.3) { 3 } else { 2 };
    let structure = structure_degree4(rng, n, m);
    build(rng, index, n, m, structure)
}

/// The system of a frame structure: base fields, random formulas added to them, shuffled and
/// named.
fn build(rng: &mut Rng, index: usize, n: usize, m: usize, structure: Structure) -> Sys {
    let Structure { coord, columns } = structure;

    // Base fields: visible field i is (a multiple of) e_coord(i); bracket column s gets an
    // `x_r e_s` term in one of its fields so that the bracket has a component along e_s.
    let mut base: Vec<Vec<Vec<Ex>>> = vec![vec![Vec::new(); n]; m];
    let nonzero = |rng: &mut Rng| {
        let v = rng.pick(&[1.0, 0.5, 1.5, 2.0]);
        if rng.chance(0.3) {
            -v
        } else {
            v
        }
    };
    for (s, col) in columns.iter().enumerate() {
        match *col {
            Col::Field(i) => base[i][s].push(num(nonzero(rng))),
            Col::Degree2(a, b) => {
                let (target, from) = match (coord[a], coord[b]) {
                    (Some(ca), Some(cb)) => {
                        if rng.chance(0.5) {
                            (b, ca)
                        } else {
                            (a, cb)
                        }
                    }
                    (Some(ca), None) => (b, ca),
                    (None, Some(cb)) => (a, cb),
                    (None, None) => unreachable!("a bracket has a visible field"),
                };
                base[target][s].push(mul(num(nonzero(rng)), var(from)));
            }
            Col::Degree3(a, b, c) => {
                let inner = columns
                    .iter()
                    .position(|k| *k == Col::Degree2(a, b) || *k == Col::Degree2(b, a))
                    .expect("the inner bracket is a column");
                base[c][s].push(mul(num(nonzero(rng)), var(inner)));
            }
            Col::Degree4(a, b, c, d) => {
                let inner = columns
                    .iter()
                    .position(|k| *k == Col::Degree3(a, b, c) || *k == Col::Degree3(b, a, c))
                    .expect("the inner bracket is a column");
                base[d][s].push(mul(num(nonzero(rng)), var(inner)));
            }
        }
    }

    let params = rng.below(3);
    // Degree-3 brackets differentiate everything twice: keep those systems leaner.
    let degree3 = columns.iter().filter(|c| matches!(c, Col::Degree3(..))).count();
    // Degree 4 differentiates everything three times: leaner still, and no nested terms.
    let degree4 = columns.iter().any(|c| matches!(c, Col::Degree4(..)));
    let lean = if degree3 >= 2 || degree4 { 0.5 } else { 1.0 };
    let per_entry = lean * (3.0 / (n * m) as f64).clamp(0.15, 0.5);
    let nested = if degree4 {
        0.0
    } else if degree3 >= 1 {
        0.2
    } else {
        0.35
    };
    let mut g = Gen { rng, n, params, next_function: index % FUNCTIONS.len() };
    let mut fields: Vec<Vec<Ex>> = Vec::with_capacity(m);
    for base_i in base {
        let mut entries = Vec::with_capacity(n);
        let forced = g.rng.below(n);
        for (r, terms) in base_i.into_iter().enumerate() {
            let mut parts: Vec<((Ex, f64), bool)> =
                terms.into_iter().map(|t| ((t, 1.0), false)).collect();
            if r == forced || g.rng.chance(per_entry) {
                let k = if degree4 { g.rng.range(2, 3) } else { g.rng.range(3, 6) };
                for _ in 0..k {
                    let depth = usize::from(g.rng.chance(nested));
                    let t = g.term(depth);
                    let neg = g.rng.chance(0.35);
                    let at = g.rng.below(parts.len() + 1);
                    parts.insert(at, (t, neg));
                }
            }
            entries.push(if parts.is_empty() { num(0.0) } else { join(parts).0 });
        }
        fields.push(entries);
    }
    let rng = g.rng;

    // Rename coordinates and shuffle the frame's columns.
    let mut sigma: Vec<usize> = (0..n).collect();
    rng.shuffle(&mut sigma);
    let fields: Vec<Vec<Ex>> = fields
        .iter()
        .map(|f| {
            let mut out = vec![num(0.0); n];
            for (r, e) in f.iter().enumerate() {
                out[sigma[r]] = e.map_vars(&sigma);
            }
            out
        })
        .collect();
    let mut frame = columns;
    rng.shuffle(&mut frame);

    let set = rng.below(STATE_NAMES.len());
    let state: Vec<String> = STATE_NAMES[set][..n].iter().map(|s| s.to_string()).collect();
    let pset = rng.below(PARAM_NAMES.len());
    let param_names: Vec<String> =
        PARAM_NAMES[pset][..params].iter().map(|s| s.to_string()).collect();
    let param_values: Vec<f64> = (0..params).map(|_| rng.param_value()).collect();
    let fset = rng.below(FIELD_NAMES.len());
    let field_names: Vec<String> = FIELD_NAMES[fset][..m].iter().map(|s| s.to_string()).collect();
    let names = Names { state, params: param_names };

    let mut attr = String::new();
    let _ = writeln!(attr, "    state = [{}],", names.state.join(", "));
    attr.push_str("    fields = {\n");
    for (name, f) in field_names.iter().zip(&fields) {
        let entries: Vec<String> = f.iter().map(|e| e.dsl(&names)).collect();
        let _ = writeln!(attr, "        {name}: [{}],", entries.join(", "));
    }
    attr.push_str("    },\n");
    let cols: Vec<String> = frame.iter().map(|c| c.dsl(&field_names)).collect();
    let _ = writeln!(attr, "    frame = [{}],", cols.join(", "));

    let generic = rng.chance(0.1);
    Sys {
        name: format!("Gen{index:03}"),
        doc: format!("Generated system {index}: {n} states, {m} fields."),
        names,
        param_values,
        fields,
        frame,
        attr,
        generic,
    }
}
