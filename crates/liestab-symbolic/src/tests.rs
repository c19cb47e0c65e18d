//! Unit tests of the core against closed forms and finite differences.

use std::str::FromStr;

use proc_macro2::TokenStream;

use crate::expr::eval::eval;
use crate::expr::print::{formula, Names};
use crate::expr::{Func, Graph};
use crate::{expand_system, Expansion};

fn expand(attr: &str, item: &str) -> syn::Result<Expansion> {
    let attr = TokenStream::from_str(attr).expect("attr tokens");
    let item = TokenStream::from_str(item).expect("item tokens");
    expand_system(attr, item)
}

const CAR: &str = include_str!("../tests/data/car.txt");

const UNDERWATER: &str = include_str!("../tests/data/underwater.txt");

#[test]
fn canonical_form_identities() {
    let mut g = Graph::new();
    let x = g.var(0);
    let y = g.var(1);
    let zero = g.constant(0.0);
    let one = g.constant(1.0);
    assert_eq!(g.sub(x, x), zero);
    let zx = g.mul(zero, x);
    assert_eq!(zx, zero);
    assert_eq!(g.mul(one, x), x);
    assert_eq!(g.div(x, x), one);
    let nx = g.neg(x);
    assert_eq!(g.neg(nx), x);
    assert_eq!(g.add(x, y), g.add(y, x));
    assert_eq!(g.mul(x, y), g.mul(y, x));
    let xy = g.mul(x, y);
    let xy_over_y = g.div(xy, y);
    assert_eq!(xy_over_y, x);
    let two = g.constant(2.0);
    let three = g.constant(3.0);
    let six = g.mul(two, three);
    assert_eq!(g.as_const(six), Some(6.0));
    // sin^2 + cos^2 folds, also under a common factor.
    let s = g.func(Func::Sin, x);
    let c = g.func(Func::Cos, x);
    let s2 = g.powi(s, 2);
    let c2 = g.powi(c, 2);
    let s2y = g.mul(s2, y);
    let c2y = g.mul(c2, y);
    assert_eq!(g.add(s2y, c2y), y);
    let one_again = g.add(s2, c2);
    assert_eq!(one_again, one);
}

#[test]
fn derivatives_match_central_differences() {
    let exprs = [
        "sin(x) * cos(y)",
        "tan(x * y)",
        "sec(x) + csc(y) + cot(x + y)",
        "asin(x / 3)",
        "acos(y / 2)",
        "atan(x * y)",
        "atan2(y, x + 3)",
        "sinh(x) * cosh(y) + tanh(x * y)",
        "exp(x) * ln(y + 3)",
        "sqrt(x * x + y * y + 1)",
        "powi(x, 3) / powi(y + 3, 2)",
        "powf(y + 3, x)",
        "pow(x + 2, 1.5)",
        "x.sin().powi(2) + y.cos()",
        "abs(x - 5) * y",
    ];
    for src in exprs {
        let mut g = Graph::new();
        let e: syn::Expr = syn::parse_str(src).expect("expression");
        let names = ["x".to_string(), "y".to_string()];
        let scope = crate::front::lower::Scope { state: &names, params: &[], other_fields: &[] };
        let mut errs = crate::front::errors::Errors::default();
        let id = crate::front::lower::lower(&mut g, &e, &scope, &mut errs).expect(src);
        let dx = g.diff(id, 0);
        let dy = g.diff(id, 1);
        for &(a, b) in &[(0.3, 0.7), (-0.4, 0.2), (0.9, -0.6)] {
            let h = 1e-6;
            let f = |p: [f64; 2]| eval(&g, &[id], &p, &[])[0];
            let fd_x = (f([a + h, b]) - f([a - h, b])) / (2.0 * h);
            let fd_y = (f([a, b + h]) - f([a, b - h])) / (2.0 * h);
            let sym = eval(&g, &[dx, dy], &[a, b], &[]);
            assert!((sym[0] - fd_x).abs() < 1e-6 * (1.0 + fd_x.abs()), "{src} d/dx at ({a},{b})");
            assert!((sym[1] - fd_y).abs() < 1e-6 * (1.0 + fd_y.abs()), "{src} d/dy at ({a},{b})");
        }
    }
}

#[test]
fn car_brackets_print_as_closed_forms() {
    let e = expand(CAR, "pub struct Car;").expect("car expands");
    let s = &e.system;
    let names = Names { state: &s.state, params: &s.params };
    let col = |j: usize| -> Vec<String> {
        s.columns[j].entries.iter().map(|&id| formula(&s.graph, id, names)).collect()
    };
    assert_eq!(col(2), ["cos(theta)*sin(phi)", "sin(theta)*sin(phi)", "-cos(phi)", "0"]);
    assert_eq!(col(3), ["sin(theta)", "-cos(theta)", "0", "0"]);
}

#[test]
fn printed_formulas_parse_back_to_the_same_values() {
    let e = expand(UNDERWATER, "pub struct Auv;").expect("expands");
    let s = &e.system;
    let names = Names { state: &s.state, params: &s.params };
    let x = [0.1, -0.2, 0.3, 0.4, -0.5, 0.6];
    for col in &s.columns {
        for &id in &col.entries {
            let text = formula(&s.graph, id, names);
            let parsed: syn::Expr = syn::parse_str(&text).expect("printed formula parses");
            let mut g = Graph::new();
            let scope =
                crate::front::lower::Scope { state: &s.state, params: &[], other_fields: &[] };
            let mut errs = crate::front::errors::Errors::default();
            let back =
                crate::front::lower::lower(&mut g, &parsed, &scope, &mut errs).expect("lowers");
            let (a, b) = (eval(&s.graph, &[id], &x, &[])[0], eval(&g, &[back], &x, &[])[0]);
            assert!((a - b).abs() < 1e-14, "{text}: {a} vs {b}");
        }
    }
}

#[test]
fn underwater_frame_needs_three_sin_cos_and_nothing_else() {
    let e = expand(UNDERWATER, "pub struct Auv;").expect("expands");
    let calls = &e.stats.frame.calls;
    assert_eq!(calls.get("sin_cos"), Some(&3), "{}", e.stats.frame);
    assert_eq!(calls.len(), 1, "only sin_cos: {}", e.stats.frame);
    assert_eq!(e.stats.joint.calls.get("sin_cos"), Some(&3));
    // `1 / cos(x5)` is shared by four entries: one division.
    assert_eq!(e.stats.frame.div, 1, "{}", e.stats.frame);
}

#[test]
fn emitted_code_is_straight_line_with_absolute_paths() {
    let e = expand(CAR, "pub struct Car;").expect("expands");
    let code = e.tokens.to_string();
    assert_eq!(code.matches(" for ").count(), 1, "only `impl ... for Car`");
    for token in code.split_whitespace() {
        let forbidden = ["while", "loop", "Vec", "Box", "vec", "String", "iter", "alloc"];
        assert!(!forbidden.contains(&token), "emitted code contains `{token}`");
    }
    for (pos, _) in code.match_indices("liestab") {
        assert_eq!(
            &code[pos - 3..pos],
            ":: ",
            "relative path near `{}`",
            &code[pos - 10..pos + 10]
        );
    }
    assert!(code.contains(":: liestab :: ControlAffine < 4 , 2 >"));
}

const STRESS: &str = include_str!("../tests/data/stress.txt");

#[test]
fn stress_system_expands_and_emits_code_linear_in_the_dag() {
    let e = expand(STRESS, "pub struct Stress;").expect("stress system expands");
    assert_eq!(e.system.columns.len(), 8);
    let nodes = e.system.graph.len();
    let ops = e.stats.joint.total();
    // Every emitted operation belongs to one DAG node (sin_cos covers two), so the code is at
    // most a constant factor larger than the DAG: each node emits a bounded number of ops per
    // operand, and operands are DAG edges.
    let edges: usize = (0..nodes).map(|i| e.system.graph.children(crate::Id(i as u32)).len()).sum();
    assert!(ops <= 2 * edges + nodes, "{ops} ops for {nodes} nodes and {edges} edges");
    let tokens = e.tokens.to_string().len();
    assert!(tokens < 200 * (nodes + edges), "{tokens} bytes of code for {nodes} nodes");
}

/// `frame = auto` over the attribute text `attr`: the chosen `frame = [...]` line.
fn auto_line(attr: &str) -> String {
    let e = expand(attr, "pub struct S;").unwrap_or_else(|e| panic!("{attr}: {e}"));
    assert!(e.system.frame_chosen);
    e.system.frame_line()
}

#[test]
fn auto_frame_reproduces_the_papers_frames() {
    let underwater =
        UNDERWATER.replace("frame = [f1, f2, f3, f4, [f1, f3], [f1, f4]]", "frame = auto");
    assert_eq!(auto_line(&underwater), "frame = [f1, f2, f3, f4, [f1, f3], [f1, f4]]");
    let car = CAR
        .replace("frame = [drive, steer, [drive, steer], [[drive, steer], drive]]", "frame = auto");
    assert_eq!(auto_line(&car), "frame = [drive, steer, [drive, steer], [[drive, steer], drive]]");
    let nilpotent = "state = [x1, x2, x3, x4, x5], fields = { f1: [1, 0, 0, 0, 0], \
        f2: [0, 1, x1, 0, 0], f3: [0, 0, 0, 1, x3] }, frame = auto";
    assert_eq!(auto_line(nilpotent), "frame = [f1, f2, f3, [f1, f2], [[f1, f2], f3]]");
}

#[test]
fn auto_frame_is_the_written_frame_afterwards() {
    let written = expand(CAR, "pub struct S;").expect("car");
    let auto = CAR
        .replace("frame = [drive, steer, [drive, steer], [[drive, steer], drive]]", "frame = auto");
    let auto = expand(&auto, "pub struct S;").expect("car, auto");
    // The search brackets candidates in a copy of the graph: the emitted code is the same.
    assert_eq!(auto.system.graph.len(), written.system.graph.len());
    let w = written.tokens.to_string();
    let a = auto.tokens.to_string();
    assert!(a.ends_with(w.trim_start_matches("pub struct S ;")), "{a}");
    assert!(a.contains("Frame chosen by `frame = auto`"), "{a}");
    assert!(!written.system.frame_chosen);
}

#[test]
fn auto_frame_takes_no_more_brackets_than_needed() {
    // Three fields in R^5 whose brackets of degree 2 span the rest.
    let three = "state = [x1, x2, x3, x4, x5], fields = { f1: [1, 0, 0, 0, 0], \
        f2: [0, 1, 0, x1, 0], f3: [0, 0, 1, 0, x2] }, frame = auto";
    assert_eq!(auto_line(three), "frame = [f1, f2, f3, [f1, f2], [f2, f3]]");
    // Fully actuated: the fields alone.
    assert_eq!(
        auto_line("state = [x, y], fields = { a: [1, x], b: [y, 1] }, frame = auto"),
        "frame = [a, b]"
    );
    let penny = "state = [x, y, theta, phi], fields = { roll: [r * cos(phi), r * sin(phi), 1, 0], \
        steer: [0, 0, 0, 1] }, frame = auto";
    let e = expand(penny, "pub struct P { pub r: f64 }").expect("penny");
    assert_eq!(
        e.system.frame_line(),
        "frame = [roll, steer, [roll, steer], [[roll, steer], steer]]"
    );
}

#[test]
fn auto_frame_skips_brackets_that_vanish_at_the_origin() {
    // [f1, f2] = x1 e3 is non-zero at every sample but zero at x = 0; [[f1, f2], f1] = e3.
    let line = auto_line(
        "state = [x1, x2, x3], fields = { f1: [1, 0, 0], f2: [0, 1, x1 * x1 / 2] }, frame = auto",
    );
    assert_eq!(line, "frame = [f1, f2, [[f1, f2], f1]]");
    // With x1^3, the brackets of degree 2 and 3 vanish at x = 0 and the one of degree 4 is
    // 6 e3 (its prefix is not a column: the only candidate).
    let line = auto_line(
        "state = [x1, x2, x3], fields = { f1: [1, 0, 0], f2: [0, 1, powi(x1, 3)] }, frame = auto",
    );
    assert_eq!(line, "frame = [f1, f2, [[[f1, f2], f1], f1]]");
}

#[test]
fn auto_frame_explains_why_there_is_none() {
    let err = |attr: &str| match expand(attr, "pub struct S;") {
        Ok(_) => panic!("{attr} expanded"),
        Err(e) => e.to_string(),
    };
    let chained6 = err("state = [x1, x2, x3, x4, x5, x6], fields = { \
        f1: [1, 0, x2, x3, x4, x5], f2: [0, 1, 0, 0, 0, 0] }, frame = auto");
    assert!(chained6.contains("up to degree 4 span 5 of 6 directions at x = 0"), "{chained6}");
    assert!(
        chained6.contains("tried `f1`, `f2`, `[f1, f2]`, `[[f1, f2], f1]`, `[[[f1, f2], f1], f1]`"),
        "{chained6}"
    );
    assert!(
        chained6.contains(
            "`[[f1, f2], f2]`, `[[[f1, f2], f1], f2]` and `[[[f1, f2], f2], f2]` are identically zero"
        ),
        "{chained6}"
    );
    assert!(chained6.contains("of degree 5 or more (as the chained form of order 6"), "{chained6}");
    let flat = err("state = [x, y, z], fields = { a: [1, 0, 0], b: [0, 1, 0] }, frame = auto");
    assert!(flat.contains("span 2 of 3 directions"), "{flat}");
    let vanishing = err("state = [x1, x2, x3], fields = { f1: [1, 0, 0], \
        f2: [0, 1, powi(x1, 4)] }, frame = auto");
    assert!(
        vanishing
            .contains("`[f1, f2]`, `[[f1, f2], f1]` and `[[[f1, f2], f1], f1]` vanish at x = 0"),
        "{vanishing}"
    );
    let one = err("state = [x1, x2, x3, x4], fields = { f1: [1, 0, 0, 0], \
        f2: [0, 1, powi(x1, 2), 0] }, frame = auto");
    assert!(one.contains("span 3 of 4 directions"), "{one}");
    assert!(one.contains("; `[f1, f2]` vanishes at x = 0;"), "{one}");
    let pole = err("state = [x, y], fields = { a: [1 / x, 0], b: [0, 1] }, frame = auto");
    assert!(pole.contains("field `a` is not finite there (its entry for `x`)"), "{pole}");
}

#[test]
fn written_singular_frame_gets_the_auto_suggestion() {
    let bad = CAR.replace("[[drive, steer], drive]]", "[[drive, steer], steer]]");
    let e = match expand(&bad, "pub struct S;") {
        Ok(_) => panic!("singular frame expanded"),
        Err(e) => e.to_string(),
    };
    assert!(
        e.ends_with(". `frame = auto` would choose `frame = [drive, steer, [drive, steer], [[drive, steer], drive]]`"),
        "{e}"
    );
}

#[test]
fn frame_value_must_be_auto_or_a_list() {
    let Err(e) = expand("state = [x], fields = { f: [1] }, frame = automatic", "pub struct S;")
    else {
        panic!("expanded");
    };
    assert!(e.to_string().contains("(did you mean `auto`?)"), "{e}");
}

#[test]
fn cse_binds_exactly_the_shared_nodes() {
    use crate::emit::cse::{schedule, Step};
    let mut g = Graph::new();
    let (x0, x1, x2, x3) = (g.var(0), g.var(1), g.var(2), g.var(3));
    let t = g.mul(x0, x1);
    let (a, b) = (g.add(t, x2), g.add(t, x3));
    let lets = |s: &crate::emit::cse::Schedule, id| {
        s.steps.iter().filter(|st| matches!(st, Step::Let(i) if *i == id)).count()
    };
    // Used by two outputs: bound once.
    let s = schedule(&g, &[a, b]);
    assert!(s.bound[t.index()] && lets(&s, t) == 1);
    // Used once (the outputs themselves are bound by the emitter): inlined.
    let u = g.add(x2, x3);
    let s = schedule(&g, &[u, a]);
    assert!(!s.bound[u.index()] && !s.bound[t.index()]);
    // An output that is also part of another output: bound, computed once.
    let s = schedule(&g, &[t, a]);
    assert!(s.bound[t.index()] && lets(&s, t) == 1);
    // A chain of squares shares every level: one multiplication and one addition per level.
    let mut c = x0;
    for _ in 0..30 {
        let sq = g.mul(c, c);
        c = g.add(sq, x1);
    }
    let s = schedule(&g, &[c]);
    assert!(s.ops.total() <= 2 * 30 + 2, "{}", s.ops);
}

#[test]
fn formulas_of_long_non_ascii_names_are_cut_between_characters() {
    // The printed formula of `h`'s last entry passes MAX_FORMULA_LEN bytes inside the name of
    // two-byte letters (it starts at byte 5), where a cut at that byte would split a letter.
    let theta = "θ".repeat(crate::expr::print::MAX_FORMULA_LEN / 2 + 100);
    let attr = format!(
        "state = [xx, {theta}, y], fields = {{ f: [1, 0, 0], g: [0, 1, 0], h: [0, 0, xx + {theta} + y] }}, frame = [f, g, h]"
    );
    let e = expand(&attr, "struct S;").expect("expands");
    let tokens = e.tokens.to_string();
    assert!(tokens.contains(" ...\""), "the formula is cut with an ellipsis");
}

#[test]
fn the_emitter_refuses_non_finite_constants() {
    // `System::build` rejects them at their tokens; a system changed afterwards meets the
    // emitter's own check instead of a silent NaN.
    let mut e = expand(CAR, "struct Car;").expect("car");
    let inf = e.system.graph.constant(f64::INFINITY);
    e.system.fields[1][3] = inf;
    let item: syn::ItemStruct = syn::parse_str("struct Car;").expect("item");
    let err = crate::emit::emit_impl(&e.system, &item).expect_err("an error");
    assert!(err.to_string().contains("not a finite `f64`"), "{err}");
}
