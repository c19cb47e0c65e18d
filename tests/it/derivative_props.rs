//! Property test: for random expression trees over every supported function, the symbolic
//! derivative agrees with forward-mode automatic differentiation (num-dual) wherever both are
//! finite.

use liestab_symbolic::eval::eval;
use liestab_symbolic::lower::{lower_str, Scope, FUNCTIONS};
use liestab_symbolic::Graph;
use num_dual::{Dual64, DualNum};
use std::cell::Cell;

use proptest::prelude::*;
use proptest::test_runner::TestRunner;

#[derive(Clone, Debug)]
enum E {
    Var(usize),
    Num(f64),
    Bin(char, Box<E>, Box<E>),
    Neg(Box<E>),
    Call(&'static str, Box<E>),
    Atan2(Box<E>, Box<E>),
    Powi(Box<E>, i32),
    Powf(Box<E>, f64),
    PowfExpr(Box<E>, Box<E>),
}

const UNARY: [&str; 17] = [
    "sin", "cos", "tan", "sec", "csc", "cot", "asin", "acos", "atan", "sinh", "cosh", "tanh",
    "exp", "ln", "sqrt", "abs", "signum",
];

impl E {
    fn dsl(&self) -> String {
        match self {
            E::Var(0) => "x".into(),
            E::Var(_) => "y".into(),
            E::Num(v) => format!("{v:?}"),
            E::Bin(op, a, b) => format!("({} {op} {})", a.dsl(), b.dsl()),
            E::Neg(a) => format!("-({})", a.dsl()),
            E::Call(f, a) => format!("{f}({})", a.dsl()),
            E::Atan2(a, b) => format!("atan2({}, {})", a.dsl(), b.dsl()),
            E::Powi(a, n) => format!("powi({}, {n})", a.dsl()),
            E::Powf(a, e) => format!("powf({}, {e:?})", a.dsl()),
            E::PowfExpr(a, b) => format!("pow({}, {})", a.dsl(), b.dsl()),
        }
    }

    fn eval<D: DualNum<Primitive = f64> + Copy>(&self, x: D, y: D) -> D {
        match self {
            E::Var(0) => x,
            E::Var(_) => y,
            E::Num(v) => D::from(*v),
            E::Bin(op, a, b) => {
                let (a, b) = (a.eval(x, y), b.eval(x, y));
                match op {
                    '+' => a + b,
                    '-' => a - b,
                    '*' => a * b,
                    _ => a / b,
                }
            }
            E::Neg(a) => -a.eval(x, y),
            E::Call(f, a) => {
                let a = a.eval(x, y);
                match *f {
                    "sin" => a.sin(),
                    "cos" => a.cos(),
                    "tan" => a.tan(),
                    "sec" => a.cos().recip(),
                    "csc" => a.sin().recip(),
                    "cot" => a.tan().recip(),
                    "asin" => a.asin(),
                    "acos" => a.acos(),
                    "atan" => a.atan(),
                    "sinh" => a.sinh(),
                    "cosh" => a.cosh(),
                    "tanh" => a.tanh(),
                    "exp" => a.exp(),
                    "ln" => a.ln(),
                    "sqrt" => a.sqrt(),
                    "abs" => a.abs(),
                    _ => a.signum(),
                }
            }
            E::Atan2(a, b) => a.eval(x, y).atan2(b.eval(x, y)),
            E::Powi(a, n) => a.eval(x, y).powi(*n),
            E::Powf(a, e) => a.eval(x, y).powf(*e),
            // a^b = exp(b ln a) for a > 0, as the symbolic rule assumes.
            E::PowfExpr(a, b) => (b.eval(x, y) * a.eval(x, y).ln()).exp(),
        }
    }
}

fn expr() -> impl Strategy<Value = E> {
    let leaf = prop_oneof![
        (0usize..2).prop_map(E::Var),
        // `+ 0.0` turns -0.0 into 0.0: signed zeros pick sides of branch cuts (atan2), which a
        // canonical form does not keep.
        (-3.0f64..3.0).prop_map(|v| E::Num((v * 4.0).round() / 4.0 + 0.0)),
    ];
    leaf.prop_recursive(5, 40, 2, |inner| {
        prop_oneof![
            (prop_oneof![Just('+'), Just('-'), Just('*'), Just('/')], inner.clone(), inner.clone())
                .prop_map(|(op, a, b)| E::Bin(op, Box::new(a), Box::new(b))),
            inner.clone().prop_map(|a| E::Neg(Box::new(a))),
            (0..UNARY.len(), inner.clone()).prop_map(|(f, a)| E::Call(UNARY[f], Box::new(a))),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| E::Atan2(Box::new(a), Box::new(b))),
            (inner.clone(), -3i32..4).prop_map(|(a, n)| E::Powi(Box::new(a), n)),
            (inner.clone(), prop_oneof![Just(0.5), Just(1.5), Just(-0.5), Just(2.25)])
                .prop_map(|(a, e)| E::Powf(Box::new(a), e)),
            (inner.clone(), inner).prop_map(|(a, b)| E::PowfExpr(Box::new(a), Box::new(b))),
        ]
    })
}

#[test]
fn the_generator_covers_every_supported_function() {
    for (name, _) in FUNCTIONS {
        let covered = UNARY.contains(name) || ["atan2", "powi", "powf", "pow"].contains(name);
        assert!(covered, "{name} is not generated");
    }
}

/// The property over `CASES` random trees (fixed seed), counting what it really compares.
#[test]
fn symbolic_derivative_matches_dual_numbers() {
    const CASES: u32 = 2000;
    let config = ProptestConfig {
        cases: CASES,
        rng_seed: proptest::test_runner::RngSeed::Fixed(0x5eed_1e57),
        failure_persistence: None,
        ..ProptestConfig::default()
    };
    let mut runner = TestRunner::new(config);
    // Trees that lowered, and comparisons made per slot: the value, d/dx and d/dy.
    let lowered = Cell::new(0usize);
    let compared = Cell::new([0usize; 3]);
    let result = runner.run(&(expr(), -2.0f64..2.0, -2.0f64..2.0), |(e, x, y)| {
        let src = e.dsl();
        let names = ["x".to_string(), "y".to_string()];
        let scope = Scope { state: &names, params: &[], other_fields: &[] };
        let mut g = Graph::new();
        // Constant subexpressions such as `ln(-1)` are rightly rejected; skip those trees.
        let Ok(id) = lower_str(&mut g, &src, &scope) else { return Ok(()) };
        lowered.set(lowered.get() + 1);
        let dx = g.diff(id, 0);
        let dy = g.diff(id, 1);
        let sym = eval(&g, &[id, dx, dy], &[x, y], &[]);
        let ad_x = e.eval(Dual64::new(x, 1.0), Dual64::new(y, 0.0));
        let ad_y = e.eval(Dual64::new(x, 0.0), Dual64::new(y, 1.0));
        for (slot, (s, a)) in
            [(sym[0], ad_x.re), (sym[1], ad_x.eps), (sym[2], ad_y.eps)].into_iter().enumerate()
        {
            if !(s.is_finite() && a.is_finite()) || a.abs() > 1e8 || !ad_x.re.is_finite() {
                continue;
            }
            let tol = 1e-7 * (1.0 + a.abs().max(s.abs()));
            prop_assert!((s - a).abs() <= tol, "{src} at ({x}, {y}): symbolic {s} vs dual {a}");
            let mut counts = compared.get();
            counts[slot] += 1;
            compared.set(counts);
        }
        Ok(())
    });
    if let Err(e) = result {
        panic!("{e}");
    }
    // Measured with this seed: 1696 of the 2000 trees lowered, and 1192, 1176 and 1172
    // comparisons of the value, d/dx and d/dy (the rest are non-finite or beyond 1e8 at the
    // sampled point). The minimums keep the property from passing when most cases are skipped.
    let (lowered, compared) = (lowered.get(), compared.get());
    assert!(lowered >= 1500, "only {lowered} of {CASES} trees lowered");
    for (slot, n) in ["value", "d/dx", "d/dy"].iter().zip(compared) {
        assert!(
            n >= 1000,
            "only {n} comparisons of the {slot} (lowered {lowered}, compared {compared:?})"
        );
    }
}
