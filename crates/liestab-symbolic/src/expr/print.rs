//! Formulas as text in the DSL's own syntax, so a printed bracket can be pasted back.

use super::graph::{Graph, Id, Node, Real};

/// Longest formula printed in full; a DAG printed as a tree can grow exponentially.
pub const MAX_FORMULA_LEN: usize = 4000;

/// Names of the symbols a formula may mention.
#[derive(Clone, Copy, Debug)]
pub struct Names<'a> {
    /// State variable names, by index.
    pub state: &'a [String],
    /// Parameter names, by index.
    pub params: &'a [String],
}

/// The formula of `id`, truncated with an ellipsis past [`MAX_FORMULA_LEN`] bytes (at a
/// character boundary).
pub fn formula(g: &Graph, id: Id, names: Names<'_>) -> String {
    let mut out = String::new();
    let complete = write(g, id, names, Prec::Sum, &mut out);
    if !complete {
        // At a character boundary: names may be non-ASCII (`theta` written `θ`).
        let mut cut = MAX_FORMULA_LEN.min(out.len());
        while !out.is_char_boundary(cut) {
            cut -= 1;
        }
        out.truncate(cut);
        out.push_str(" ...");
    }
    out
}

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Sum,
    Product,
}

/// Formats a coefficient or constant as a DSL literal.
pub fn number(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v:?}")
    }
}

/// Writes `id` into `out`; false once the output has grown past the limit.
fn write(g: &Graph, id: Id, names: Names<'_>, ctx: Prec, out: &mut String) -> bool {
    if out.len() > MAX_FORMULA_LEN {
        return false;
    }
    match g.node(id) {
        Node::Const(c) => {
            let v = c.get();
            if v < 0.0 && ctx > Prec::Sum {
                out.push_str(&format!("({})", number(v)));
            } else {
                out.push_str(&number(v));
            }
        }
        Node::Pi => out.push_str("pi"),
        // A name missing from `names` is a bug upstream; printed by index rather than panic.
        Node::Var(i) => match names.state.get(*i as usize) {
            Some(name) => out.push_str(name),
            None => out.push_str(&format!("x[{i}]")),
        },
        Node::Param(i) => match names.params.get(*i as usize) {
            Some(name) => out.push_str(name),
            None => out.push_str(&format!("p[{i}]")),
        },
        Node::Sum(k, ts) => return write_sum(g, k.get(), ts, names, ctx, out),
        Node::Product(fs) => return write_product(g, fs, names, out),
        Node::Powf(b, e) => return call(g, "powf", &[*b, *e], names, out),
        Node::Func(f, a) => return call(g, f.name(), &[*a], names, out),
        Node::Atan2(y, x) => return call(g, "atan2", &[*y, *x], names, out),
    }
    true
}

/// Writes the sum `k + sum c t`, parenthesised inside a product.
fn write_sum(
    g: &Graph,
    k: f64,
    ts: &[(Id, Real)],
    names: Names<'_>,
    ctx: Prec,
    out: &mut String,
) -> bool {
    let paren = ctx > Prec::Sum;
    if paren {
        out.push('(');
    }
    let mut first = true;
    if k != 0.0 {
        out.push_str(&number(k));
        first = false;
    }
    for &(t, c) in ts {
        let c = c.get();
        if first {
            if c == -1.0 {
                out.push('-');
            } else if c != 1.0 {
                out.push_str(&number(c));
                out.push('*');
            }
        } else {
            out.push_str(if c < 0.0 { " - " } else { " + " });
            if c.abs() != 1.0 {
                out.push_str(&number(c.abs()));
                out.push('*');
            }
        }
        first = false;
        if !write(g, t, names, Prec::Product, out) {
            return false;
        }
    }
    if paren {
        out.push(')');
    }
    true
}

/// Writes the product of `base^e`: the positive powers, then `/` and the negative ones.
fn write_product(g: &Graph, fs: &[(Id, i32)], names: Names<'_>, out: &mut String) -> bool {
    let num: Vec<(Id, i32)> = fs.iter().copied().filter(|f| f.1 > 0).collect();
    let den: Vec<(Id, i32)> = fs.iter().map(|&(b, e)| (b, -e)).filter(|f| f.1 > 0).collect();
    if num.is_empty() {
        out.push('1');
    }
    if !write_factors(g, &num, names, out) {
        return false;
    }
    if !den.is_empty() {
        out.push('/');
        // Products are flat and sums parenthesise themselves: only several factors need
        // parentheses here.
        let paren = den.len() > 1;
        if paren {
            out.push('(');
        }
        if !write_factors(g, &den, names, out) {
            return false;
        }
        if paren {
            out.push(')');
        }
    }
    true
}

fn write_factors(g: &Graph, fs: &[(Id, i32)], names: Names<'_>, out: &mut String) -> bool {
    for (i, &(b, e)) in fs.iter().enumerate() {
        if i > 0 {
            out.push('*');
        }
        let ok = if e == 1 {
            write(g, b, names, Prec::Product, out)
        } else {
            out.push_str("powi(");
            let ok = write(g, b, names, Prec::Sum, out);
            out.push_str(&format!(", {e})"));
            ok
        };
        if !ok {
            return false;
        }
    }
    true
}

fn call(g: &Graph, name: &str, args: &[Id], names: Names<'_>, out: &mut String) -> bool {
    out.push_str(name);
    out.push('(');
    for (i, &a) in args.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        if !write(g, a, names, Prec::Sum, out) {
            return false;
        }
    }
    out.push(')');
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn long_formulas_of_non_ascii_names_are_cut_between_characters() {
        // `a` then two-byte letters: byte MAX_FORMULA_LEN falls inside a letter.
        let long = format!("a{}", "θ".repeat(MAX_FORMULA_LEN));
        let state = [long, "φ".to_string()];
        let mut g = Graph::new();
        let (x, y) = (g.var(0), g.var(1));
        let sum = g.add(x, y);
        let f = formula(&g, sum, Names { state: &state, params: &[] });
        assert!(f.ends_with(" ..."), "truncated");
        assert!(f.len() <= MAX_FORMULA_LEN + " ...".len());
        assert!(f.starts_with("aθθ"));
    }
}
