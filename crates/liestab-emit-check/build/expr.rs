//! Expressions of the DSL: built by the generator or parsed from the data files, written as
//! DSL text for the macro and as Rust over num-dual for the oracle.

/// The functions of the DSL (README, "Declaring a system").
pub(crate) const FUNCTIONS: [&str; 21] = [
    "sin", "cos", "tan", "sec", "csc", "cot", "asin", "acos", "atan", "atan2", "sinh", "cosh",
    "tanh", "exp", "ln", "sqrt", "abs", "signum", "powi", "powf", "pow",
];

#[derive(Clone, Debug)]
pub(crate) enum Ex {
    /// A non-negative literal as written.
    Num(String),
    Var(usize),
    Param(usize),
    Pi,
    /// A name not yet resolved (parsing only).
    Name(String),
    Neg(Box<Ex>),
    Bin(char, Box<Ex>, Box<Ex>),
    /// Function, arguments, written in method syntax.
    Call(&'static str, Vec<Ex>, bool),
}

pub(crate) fn num(v: f64) -> Ex {
    assert!(v.is_finite());
    if v < 0.0 {
        return Ex::Neg(Box::new(num(-v)));
    }
    if v.fract() == 0.0 && v < 1e6 {
        Ex::Num(format!("{}", v as i64))
    } else {
        Ex::Num(format!("{v:?}"))
    }
}

pub(crate) fn bin(op: char, a: Ex, b: Ex) -> Ex {
    Ex::Bin(op, Box::new(a), Box::new(b))
}

pub(crate) fn add(a: Ex, b: Ex) -> Ex {
    bin('+', a, b)
}

pub(crate) fn mul(a: Ex, b: Ex) -> Ex {
    bin('*', a, b)
}

pub(crate) fn var(k: usize) -> Ex {
    Ex::Var(k)
}

pub(crate) fn sq(a: &Ex) -> Ex {
    mul(a.clone(), a.clone())
}

impl Ex {
    pub(crate) fn visit(&self, f: &mut dyn FnMut(&Ex)) {
        f(self);
        match self {
            Ex::Neg(a) => a.visit(f),
            Ex::Bin(_, a, b) => {
                a.visit(f);
                b.visit(f);
            }
            Ex::Call(_, args, _) => args.iter().for_each(|a| a.visit(f)),
            _ => {}
        }
    }

    pub(crate) fn map_vars(&self, sigma: &[usize]) -> Ex {
        match self {
            Ex::Var(k) => Ex::Var(sigma[*k]),
            Ex::Neg(a) => Ex::Neg(Box::new(a.map_vars(sigma))),
            Ex::Bin(op, a, b) => bin(*op, a.map_vars(sigma), b.map_vars(sigma)),
            Ex::Call(f, args, m) => {
                Ex::Call(f, args.iter().map(|a| a.map_vars(sigma)).collect(), *m)
            }
            other => other.clone(),
        }
    }

    /// Resolves parsed names against the state; anything else but `pi` becomes a parameter.
    pub(crate) fn resolve(self, state: &[String], params: &mut Vec<String>) -> Ex {
        match self {
            Ex::Name(n) => {
                if let Some(k) = state.iter().position(|s| *s == n) {
                    Ex::Var(k)
                } else if n == "pi" {
                    Ex::Pi
                } else if let Some(k) = params.iter().position(|p| *p == n) {
                    Ex::Param(k)
                } else {
                    params.push(n);
                    Ex::Param(params.len() - 1)
                }
            }
            Ex::Neg(a) => Ex::Neg(Box::new(a.resolve(state, params))),
            Ex::Bin(op, a, b) => {
                let a = a.resolve(state, params);
                bin(op, a, b.resolve(state, params))
            }
            Ex::Call(f, args, m) => {
                Ex::Call(f, args.into_iter().map(|a| a.resolve(state, params)).collect(), m)
            }
            other => other,
        }
    }

    /// The value of a literal, possibly negated.
    pub(crate) fn literal(&self) -> Option<f64> {
        match self {
            Ex::Num(s) => s.parse().ok(),
            Ex::Neg(a) => a.literal().map(|v| -v),
            _ => None,
        }
    }

    pub(crate) fn is_atom(&self) -> bool {
        matches!(self, Ex::Var(_) | Ex::Param(_) | Ex::Pi | Ex::Call(..))
    }

    /// DSL text.
    pub(crate) fn dsl(&self, s: &Names) -> String {
        match self {
            Ex::Num(v) => v.clone(),
            Ex::Var(k) => s.state[*k].clone(),
            Ex::Param(k) => s.params[*k].clone(),
            Ex::Pi => "pi".into(),
            Ex::Name(n) => n.clone(),
            Ex::Neg(a) if a.is_atom() || matches!(**a, Ex::Num(_)) => format!("-{}", a.dsl(s)),
            Ex::Neg(a) => format!("-({})", a.dsl(s)),
            Ex::Bin(op, a, b) => format!("({} {op} {})", a.dsl(s), b.dsl(s)),
            Ex::Call(f, args, false) => {
                let args: Vec<String> = args.iter().map(|a| a.dsl(s)).collect();
                format!("{f}({})", args.join(", "))
            }
            Ex::Call(f, args, true) => {
                let recv = if args[0].is_atom() || matches!(args[0], Ex::Bin(..)) {
                    args[0].dsl(s)
                } else {
                    format!("({})", args[0].dsl(s))
                };
                let rest: Vec<String> = args[1..].iter().map(|a| a.dsl(s)).collect();
                format!("{recv}.{f}({})", rest.join(", "))
            }
        }
    }

    /// Rust for a state-free subexpression of numbers, parameters and `pi`, as an `f64`.
    pub(crate) fn scalar(&self, s: &Names) -> Option<String> {
        match self {
            Ex::Num(v) => Some(format!("{:?}", v.parse::<f64>().expect("literal"))),
            Ex::Param(k) => Some(format!("self.{}", s.params[*k])),
            Ex::Pi => Some("::core::f64::consts::PI".into()),
            Ex::Neg(a) => a.scalar(s).map(|a| format!("(-{a})")),
            Ex::Bin(op, a, b) => Some(format!("({} {op} {})", a.scalar(s)?, b.scalar(s)?)),
            _ => None,
        }
    }

    /// Rust over `D: DualNum<Primitive = f64>`, with `self.<param>` for parameters; constant
    /// operands stay `f64` (num-dual's scalar operations), which keeps the oracle cheap to
    /// compile.
    pub(crate) fn rust(&self, s: &Names) -> String {
        if let Some(c) = self.scalar(s) {
            return format!("D::from({c})");
        }
        match self {
            Ex::Var(k) => format!("x[{k}]"),
            Ex::Num(_) | Ex::Param(_) | Ex::Pi => unreachable!("scalars are handled above"),
            Ex::Name(n) => panic!("unresolved name {n}"),
            Ex::Neg(a) => format!("(-{})", a.rust(s)),
            Ex::Bin(op, a, b) => match (a.scalar(s), b.scalar(s), op) {
                (Some(c), None, '*') => format!("({} * {c})", b.rust(s)),
                (Some(c), None, '+') => format!("({} + {c})", b.rust(s)),
                (Some(c), None, '-') => format!("(-{} + {c})", b.rust(s)),
                (Some(c), None, _) => format!("({}.recip() * {c})", b.rust(s)),
                (None, Some(c), op) => format!("({} {op} {c})", a.rust(s)),
                _ => format!("({} {op} {})", a.rust(s), b.rust(s)),
            },
            Ex::Call(f, args, _) => {
                let a = args[0].rust(s);
                match *f {
                    "sec" | "csc" | "cot" => format!("::liestab_emit_check::ops::{f}({a})"),
                    "atan2" => format!("{a}.atan2({})", args[1].rust(s)),
                    "powi" => {
                        let n = args[1].literal().expect("powi takes an integer literal");
                        format!("{a}.powi({})", n as i32)
                    }
                    "powf" | "pow" => match args[1].literal() {
                        Some(e) if e.fract() == 0.0 => format!("{a}.powi({})", e as i32),
                        Some(e) => format!("{a}.powf({e:?})"),
                        None => format!("{a}.powd({})", args[1].rust(s)),
                    },
                    _ => format!("{a}.{f}()"),
                }
            }
        }
    }
}

pub(crate) struct Names {
    pub(crate) state: Vec<String>,
    pub(crate) params: Vec<String>,
}
