//! Lowering DSL expressions (Rust syntax) into the graph, resolving names and functions.

use proc_macro2::Span;
use syn::spanned::Spanned;
use syn::{BinOp, Expr, Lit, UnOp};

use super::errors::{did_you_mean, Errors};
use crate::expr::{Func, Graph, Id, Node};

/// What a DSL function becomes in the graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lowering {
    /// A function node of the graph (its [`Func::name`] is the DSL's name).
    Func(Func),
    /// `tan(u)`, as `sin(u) / cos(u)`.
    Tan,
    /// `sec(u)`, as `1 / cos(u)`.
    Sec,
    /// `csc(u)`, as `1 / sin(u)`.
    Csc,
    /// `cot(u)`, as `cos(u) / sin(u)`.
    Cot,
    /// `atan2(y, x)`.
    Atan2,
    /// `powi(x, n)`, `n` an integer literal.
    Powi,
    /// `powf(x, e)` and `pow(x, e)`: an integer constant exponent becomes an integer power.
    Powf,
}

impl Lowering {
    /// How many arguments the function takes.
    pub fn arity(self) -> usize {
        match self {
            Lowering::Atan2 | Lowering::Powi | Lowering::Powf => 2,
            _ => 1,
        }
    }
}

/// The functions of the DSL by name: the one list that lowering, its arity check and its
/// error messages read.
pub const FUNCTIONS: &[(&str, Lowering)] = &[
    ("sin", Lowering::Func(Func::Sin)),
    ("cos", Lowering::Func(Func::Cos)),
    ("tan", Lowering::Tan),
    ("sec", Lowering::Sec),
    ("csc", Lowering::Csc),
    ("cot", Lowering::Cot),
    ("asin", Lowering::Func(Func::Asin)),
    ("acos", Lowering::Func(Func::Acos)),
    ("atan", Lowering::Func(Func::Atan)),
    ("atan2", Lowering::Atan2),
    ("sinh", Lowering::Func(Func::Sinh)),
    ("cosh", Lowering::Func(Func::Cosh)),
    ("tanh", Lowering::Func(Func::Tanh)),
    ("exp", Lowering::Func(Func::Exp)),
    ("ln", Lowering::Func(Func::Ln)),
    ("sqrt", Lowering::Func(Func::Sqrt)),
    ("abs", Lowering::Func(Func::Abs)),
    ("signum", Lowering::Func(Func::Signum)),
    ("powi", Lowering::Powi),
    ("powf", Lowering::Powf),
    ("pow", Lowering::Powf),
];

/// Names from other languages and their DSL spelling, for hints.
const ALIASES: &[(&str, &str)] = &[
    ("log", "ln"),
    ("arcsin", "asin"),
    ("arccos", "acos"),
    ("arctan", "atan"),
    ("tg", "tan"),
    ("ctg", "cot"),
    ("sign", "signum"),
    ("sgn", "signum"),
    ("fabs", "abs"),
    ("power", "powf"),
];

/// Names that expressions may refer to.
pub struct Scope<'a> {
    /// State variables, by index.
    pub state: &'a [String],
    /// Parameters (named `f64` fields of the struct), by index.
    pub params: &'a [String],
    /// Named fields of the struct that are not `f64`, with their type as written.
    pub other_fields: &'a [(String, String)],
}

/// Lowers `e` into `g`, recording every error in `errors`; `None` if any part failed.
pub fn lower(g: &mut Graph, e: &Expr, scope: &Scope<'_>, errors: &mut Errors) -> Option<Id> {
    let id = lower_inner(g, e, scope, errors)?;
    if has_nonfinite(g, id) {
        errors.push(
            e.span(),
            "this evaluates to a non-finite constant: a division by zero, or a function outside \
             its domain such as `ln(0)` or `sqrt(-1)`",
        );
        return None;
    }
    Some(id)
}

/// True if the node itself holds a non-finite number.
fn has_nonfinite(g: &Graph, id: Id) -> bool {
    match g.node(id) {
        Node::Const(c) => !c.get().is_finite(),
        Node::Sum(k, ts) => !k.get().is_finite() || ts.iter().any(|(_, c)| !c.get().is_finite()),
        _ => false,
    }
}

fn lower_inner(g: &mut Graph, e: &Expr, scope: &Scope<'_>, errors: &mut Errors) -> Option<Id> {
    match e {
        Expr::Lit(lit) => literal(g, &lit.lit, errors),
        Expr::Paren(p) => lower(g, &p.expr, scope, errors),
        Expr::Group(p) => lower(g, &p.expr, scope, errors),
        Expr::Path(p) => name(g, p, scope, errors),
        Expr::Unary(u) => unary(g, u, scope, errors),
        Expr::Binary(b) => binary(g, b, scope, errors),
        Expr::Call(c) => {
            let Expr::Path(p) = &*c.func else {
                errors.push(c.func.span(), "expected a function name");
                return None;
            };
            let Some(name) = p.path.get_ident() else {
                errors.push(p.span(), "expected a function name such as `sin`");
                return None;
            };
            let args: Vec<&Expr> = c.args.iter().collect();
            call(g, &name.to_string(), name.span(), c.span(), &args, scope, errors)
        }
        Expr::MethodCall(m) => {
            if m.turbofish.is_some() {
                errors.push(m.span(), "generic arguments are not supported here");
                return None;
            }
            let mut args: Vec<&Expr> = vec![&m.receiver];
            args.extend(m.args.iter());
            call(g, &m.method.to_string(), m.method.span(), m.span(), &args, scope, errors)
        }
        other => {
            errors.push(
                other.span(),
                "unsupported expression; use numbers, state variables, parameters, `pi`, \
                 `+ - * /`, parentheses and the functions listed in the docs",
            );
            None
        }
    }
}

/// A numeric literal.
fn literal(g: &mut Graph, lit: &Lit, errors: &mut Errors) -> Option<Id> {
    match lit {
        Lit::Int(i) => number(g, i.base10_digits(), i.suffix(), i.span(), errors),
        Lit::Float(f) => number(g, f.base10_digits(), f.suffix(), f.span(), errors),
        other => {
            errors.push(other.span(), "expected a number");
            None
        }
    }
}

/// A plain name: a state variable, a parameter or `pi`.
fn name(g: &mut Graph, p: &syn::ExprPath, scope: &Scope<'_>, errors: &mut Errors) -> Option<Id> {
    let Some(ident) = p.path.get_ident().filter(|_| p.qself.is_none()) else {
        errors.push(p.span(), "expected a plain name (a state variable, a parameter or `pi`)");
        return None;
    };
    resolve(g, &ident.to_string(), ident.span(), scope, errors)
}

/// `-e`; any other unary operator is an error (its operand is still checked).
fn unary(g: &mut Graph, u: &syn::ExprUnary, scope: &Scope<'_>, errors: &mut Errors) -> Option<Id> {
    match u.op {
        UnOp::Neg(_) => {
            let a = lower(g, &u.expr, scope, errors)?;
            Some(g.neg(a))
        }
        _ => {
            errors.push(u.op.span(), "only unary minus is supported");
            let _ = lower(g, &u.expr, scope, errors);
            None
        }
    }
}

/// `l + r`, `l - r`, `l * r`, `l / r`; both operands are checked whatever the operator.
fn binary(
    g: &mut Graph,
    b: &syn::ExprBinary,
    scope: &Scope<'_>,
    errors: &mut Errors,
) -> Option<Id> {
    // `x ** 2` is `x * (*2)` in Rust.
    if matches!(b.op, BinOp::Mul(_)) && is_deref(&b.right) {
        errors.push(
            b.op.span(),
            "`**` is not a power in Rust (it reads as `*` and a dereference); write \
             `powi(x, 2)` for an integer power or `powf(x, 1.5)` for a real one",
        );
        let _ = lower(g, &b.left, scope, errors);
        if let Expr::Unary(u) = &*b.right {
            let _ = lower(g, &u.expr, scope, errors);
        }
        return None;
    }
    let op = match b.op {
        BinOp::Add(_) | BinOp::Sub(_) | BinOp::Mul(_) | BinOp::Div(_) => Some(b.op),
        BinOp::BitXor(_) => {
            errors.push(
                b.op.span(),
                "`^` is bitwise xor in Rust, not a power; write `powi(x, 2)` for an \
                 integer power or `powf(x, 1.5)` for a real one",
            );
            None
        }
        _ => {
            errors.push(
                b.op.span(),
                "unsupported operator; expressions use `+`, `-`, `*`, `/` and functions",
            );
            None
        }
    };
    let l = lower(g, &b.left, scope, errors);
    let r = lower(g, &b.right, scope, errors);
    let (l, r) = (l?, r?);
    Some(match op? {
        BinOp::Add(_) => g.add(l, r),
        BinOp::Sub(_) => g.sub(l, r),
        BinOp::Mul(_) => g.mul(l, r),
        _ => g.div(l, r),
    })
}

fn number(
    g: &mut Graph,
    digits: &str,
    suffix: &str,
    span: Span,
    errors: &mut Errors,
) -> Option<Id> {
    if !matches!(suffix, "" | "f64" | "f32") {
        errors.push(span, format!("unsupported literal suffix `{suffix}`; write a plain number"));
        return None;
    }
    match digits.parse::<f64>() {
        Ok(v) if v.is_finite() => Some(g.constant(v)),
        _ => {
            errors.push(span, "this literal is not a finite `f64`");
            None
        }
    }
}

fn resolve(
    g: &mut Graph,
    name: &str,
    span: Span,
    scope: &Scope<'_>,
    errors: &mut Errors,
) -> Option<Id> {
    if let Some(i) = scope.state.iter().position(|s| s == name) {
        return Some(g.var(i as u32));
    }
    if let Some(i) = scope.params.iter().position(|s| s == name) {
        return Some(g.param(i as u32));
    }
    if name == "pi" {
        return Some(g.pi());
    }
    if let Some((_, ty)) = scope.other_fields.iter().find(|(f, _)| f == name) {
        errors.push(
            span,
            format!(
                "`{name}` is a field of type `{ty}`; only `f64` fields can be used as parameters"
            ),
        );
        return None;
    }
    let known = scope.state.iter().chain(scope.params).map(String::as_str).chain(["pi"]);
    let hint = did_you_mean(name, known);
    let hint =
        if hint.is_empty() && name == "PI" { "; did you mean `pi`?".to_string() } else { hint };
    errors.push(
        span,
        format!(
            "unknown name `{name}`{hint}; names are the state variables, the struct's `f64` \
             fields and `pi`"
        ),
    );
    None
}

/// The function `name` applied to `args`; `span` is the whole call's.
fn call(
    g: &mut Graph,
    name: &str,
    name_span: Span,
    span: Span,
    args: &[&Expr],
    scope: &Scope<'_>,
    errors: &mut Errors,
) -> Option<Id> {
    let Some(&(_, lowering)) = FUNCTIONS.iter().find(|(f, _)| *f == name) else {
        unknown_function(name, name_span, errors);
        for a in args {
            let _ = lower(g, a, scope, errors);
        }
        return None;
    };
    let arity = lowering.arity();
    if args.len() != arity {
        let plural = if arity == 1 { "" } else { "s" };
        errors.push(
            span,
            format!(
                "`{name}` takes {arity} argument{plural} but {} {} given",
                args.len(),
                if args.len() == 1 { "was" } else { "were" }
            ),
        );
        return None;
    }
    apply(g, lowering, args, scope, errors)
}

/// The function `lowering` applied to `args` (as many as its arity).
fn apply(
    g: &mut Graph,
    lowering: Lowering,
    args: &[&Expr],
    scope: &Scope<'_>,
    errors: &mut Errors,
) -> Option<Id> {
    if lowering == Lowering::Powi {
        return powi(g, args[0], args[1], scope, errors);
    }
    let mut ids = Vec::with_capacity(args.len());
    for a in args {
        ids.push(lower(g, a, scope, errors));
    }
    let ids: Vec<Id> = ids.into_iter().collect::<Option<_>>()?;
    let a = ids[0];
    Some(match lowering {
        Lowering::Func(f) => g.func(f, a),
        Lowering::Tan => g.tan(a),
        Lowering::Sec => g.sec(a),
        Lowering::Csc => g.csc(a),
        Lowering::Cot => g.cot(a),
        Lowering::Atan2 => g.atan2(a, ids[1]),
        // `powi` returned above.
        Lowering::Powf | Lowering::Powi => g.powf(a, ids[1]),
    })
}

/// `powi(base, n)`: `n` must be an integer literal (both arguments are checked).
fn powi(
    g: &mut Graph,
    base: &Expr,
    exponent: &Expr,
    scope: &Scope<'_>,
    errors: &mut Errors,
) -> Option<Id> {
    let base = lower(g, base, scope, errors);
    let n = integer_literal(exponent);
    if n.is_none() {
        errors.push(
            exponent.span(),
            "the exponent of `powi` must be an integer literal such as `2` or `-1`; use \
             `powf` for any other exponent",
        );
    }
    Some(g.powi(base?, n?))
}

/// The error for a name that is not a function of the DSL, with the likeliest spelling.
fn unknown_function(name: &str, span: Span, errors: &mut Errors) {
    let list: Vec<&str> = FUNCTIONS.iter().map(|(f, _)| *f).collect();
    let alias =
        ALIASES.iter().find(|(a, _)| *a == name).map(|(_, f)| format!(" (did you mean `{f}`?)"));
    errors.push(
        span,
        format!(
            "unknown function `{name}`{}; the supported functions are {}",
            alias.unwrap_or_else(|| did_you_mean(name, list.iter().copied())),
            list.join(", ")
        ),
    );
}

/// True for `*e`, a dereference.
fn is_deref(e: &Expr) -> bool {
    matches!(e, Expr::Unary(u) if matches!(u.op, UnOp::Deref(_)))
}

/// The value of an integer literal, possibly negated and parenthesised.
fn integer_literal(e: &Expr) -> Option<i32> {
    match e {
        Expr::Lit(syn::ExprLit { lit: Lit::Int(i), .. })
            if i.suffix().is_empty() || i.suffix() == "i32" =>
        {
            i.base10_parse::<i32>().ok()
        }
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => integer_literal(&u.expr)?.checked_neg(),
        Expr::Paren(p) => integer_literal(&p.expr),
        Expr::Group(p) => integer_literal(&p.expr),
        _ => None,
    }
}

/// Parses and lowers one expression written as text (for tests, benches and tools).
pub fn lower_str(g: &mut Graph, src: &str, scope: &Scope<'_>) -> syn::Result<Id> {
    let e: Expr = syn::parse_str(src)?;
    let mut errors = Errors::default();
    match lower(g, &e, scope, &mut errors) {
        Some(id) => Ok(id),
        None => Err(errors.finish().err().unwrap_or_else(|| syn::Error::new(e.span(), "invalid"))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn error(src: &str) -> String {
        let scope =
            Scope { state: &["x".to_string(), "y".to_string()], params: &[], other_fields: &[] };
        match lower_str(&mut Graph::new(), src, &scope) {
            Ok(_) => panic!("{src} lowered"),
            Err(e) => e.to_string(),
        }
    }

    #[test]
    fn graph_functions_are_listed_under_their_printed_names() {
        // A printed formula parses back only if each function node lowers from its own name.
        for &(name, lowering) in FUNCTIONS {
            if let Lowering::Func(f) = lowering {
                assert_eq!(f.name(), name);
            }
        }
    }

    #[test]
    fn the_macro_docs_list_every_function() {
        let docs = include_str!("../../../liestab-macros/src/lib.rs");
        let words: Vec<&str> = docs
            .lines()
            .filter_map(|l| l.trim_start().strip_prefix("/// | `"))
            .flat_map(|l| l.split('|').next().unwrap_or("").split(|c: char| !c.is_alphanumeric()))
            .collect();
        for (name, _) in FUNCTIONS {
            assert!(words.contains(name), "{name} is missing from the table in liestab-macros");
        }
    }

    #[test]
    fn the_arity_comes_from_the_table() {
        assert_eq!(error("atan2(x)"), "`atan2` takes 2 arguments but 1 was given");
        assert_eq!(error("x.sin(y)"), "`sin` takes 1 argument but 2 were given");
        assert_eq!(error("pow(x)"), "`pow` takes 2 arguments but 1 was given");
        assert!(error("arctan(x)").starts_with("unknown function `arctan` (did you mean `atan`?)"));
    }
}
