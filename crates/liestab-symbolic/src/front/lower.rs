//! Lowering DSL expressions (Rust syntax) into the graph, resolving names and functions.

use proc_macro2::Span;
use syn::spanned::Spanned;
use syn::{BinOp, Expr, Lit, UnOp};

use super::errors::{did_you_mean, Errors};
use crate::expr::{Func, Graph, Id, Node};

/// The functions of the DSL: name and number of arguments. The one list that parsing, the
/// docs and the error messages read.
pub const FUNCTIONS: &[(&str, usize)] = &[
    ("sin", 1),
    ("cos", 1),
    ("tan", 1),
    ("sec", 1),
    ("csc", 1),
    ("cot", 1),
    ("asin", 1),
    ("acos", 1),
    ("atan", 1),
    ("atan2", 2),
    ("sinh", 1),
    ("cosh", 1),
    ("tanh", 1),
    ("exp", 1),
    ("ln", 1),
    ("sqrt", 1),
    ("abs", 1),
    ("signum", 1),
    ("powi", 2),
    ("powf", 2),
    ("pow", 2),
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
        Expr::Lit(lit) => match &lit.lit {
            Lit::Int(i) => number(g, i.base10_digits(), i.suffix(), i.span(), errors),
            Lit::Float(f) => number(g, f.base10_digits(), f.suffix(), f.span(), errors),
            other => {
                errors.push(other.span(), "expected a number");
                None
            }
        },
        Expr::Paren(p) => lower(g, &p.expr, scope, errors),
        Expr::Group(p) => lower(g, &p.expr, scope, errors),
        Expr::Path(p) => {
            let Some(ident) = p.path.get_ident().filter(|_| p.qself.is_none()) else {
                errors.push(
                    p.span(),
                    "expected a plain name (a state variable, a parameter or `pi`)",
                );
                return None;
            };
            resolve(g, &ident.to_string(), ident.span(), scope, errors)
        }
        Expr::Unary(u) => match u.op {
            UnOp::Neg(_) => {
                let a = lower(g, &u.expr, scope, errors)?;
                Some(g.neg(a))
            }
            _ => {
                errors.push(u.op.span(), "only unary minus is supported");
                let _ = lower(g, &u.expr, scope, errors);
                None
            }
        },
        // `x ** 2` is `x * (*2)` in Rust.
        Expr::Binary(b) if matches!(b.op, BinOp::Mul(_)) && is_deref(&b.right) => {
            errors.push(
                b.op.span(),
                "`**` is not a power in Rust (it reads as `*` and a dereference); write \
                 `powi(x, 2)` for an integer power or `powf(x, 1.5)` for a real one",
            );
            let _ = lower(g, &b.left, scope, errors);
            if let Expr::Unary(u) = &*b.right {
                let _ = lower(g, &u.expr, scope, errors);
            }
            None
        }
        Expr::Binary(b) => {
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

fn call(
    g: &mut Graph,
    name: &str,
    name_span: Span,
    span: Span,
    args: &[&Expr],
    scope: &Scope<'_>,
    errors: &mut Errors,
) -> Option<Id> {
    let Some(&(_, arity)) = FUNCTIONS.iter().find(|(f, _)| *f == name) else {
        let list: Vec<&str> = FUNCTIONS.iter().map(|(f, _)| *f).collect();
        let alias = ALIASES
            .iter()
            .find(|(a, _)| *a == name)
            .map(|(_, f)| format!(" (did you mean `{f}`?)"));
        errors.push(
            name_span,
            format!(
                "unknown function `{name}`{}; the supported functions are {}",
                alias.unwrap_or_else(|| did_you_mean(name, list.iter().copied())),
                list.join(", ")
            ),
        );
        for a in args {
            let _ = lower(g, a, scope, errors);
        }
        return None;
    };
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
    if name == "powi" {
        let base = lower(g, args[0], scope, errors);
        let n = integer_literal(args[1]);
        if n.is_none() {
            errors.push(
                args[1].span(),
                "the exponent of `powi` must be an integer literal such as `2` or `-1`; use \
                 `powf` for any other exponent",
            );
        }
        return Some(g.powi(base?, n?));
    }
    let mut ids = Vec::with_capacity(args.len());
    for a in args {
        ids.push(lower(g, a, scope, errors));
    }
    let ids: Vec<Id> = ids.into_iter().collect::<Option<_>>()?;
    let a = ids[0];
    Some(match name {
        "sin" => g.func(Func::Sin, a),
        "cos" => g.func(Func::Cos, a),
        "tan" => g.tan(a),
        "sec" => g.sec(a),
        "csc" => g.csc(a),
        "cot" => g.cot(a),
        "asin" => g.func(Func::Asin, a),
        "acos" => g.func(Func::Acos, a),
        "atan" => g.func(Func::Atan, a),
        "atan2" => g.atan2(a, ids[1]),
        "sinh" => g.func(Func::Sinh, a),
        "cosh" => g.func(Func::Cosh, a),
        "tanh" => g.func(Func::Tanh, a),
        "exp" => g.func(Func::Exp, a),
        "ln" => g.func(Func::Ln, a),
        "sqrt" => g.func(Func::Sqrt, a),
        "abs" => g.func(Func::Abs, a),
        "signum" => g.func(Func::Signum, a),
        // `pow` and `powf`: an integer constant exponent becomes an integer power.
        _ => g.powf(a, ids[1]),
    })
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
