//! Frame columns of degree 4, `[[[a, b], c], d]`: parsed, bracketed exactly, chosen by
//! `frame = auto`, emitted, and refused with the reason when the control law does not cover
//! them (three or four fields, degree 5, a bracket of two brackets).

use liestab_symbolic::eval::eval;
use liestab_symbolic::lie::bracket::BracketCache;
use liestab_symbolic::rng::Sampler;
use liestab_symbolic::{expand_str, Expansion, FrameColumn};

const CHAINED5: &str = include_str!("../data/chained5.txt");
const TRAILERS: &str = include_str!("../data/trailers.txt");
const TRAILERS_ITEM: &str =
    "pub struct Trailers { pub d0: f64, pub d1: f64, pub l1: f64, pub l2: f64 }";

fn expand(attr: &str, item: &str) -> Expansion {
    expand_str(attr, item).unwrap_or_else(|e| panic!("{attr}: {e}"))
}

/// Every message of the compile error of `attr`.
fn errors(attr: &str) -> Vec<String> {
    match expand_str(attr, TRAILERS_ITEM) {
        Ok(_) => panic!("{attr} expanded"),
        Err(e) => e.into_iter().map(|e| e.to_string()).collect(),
    }
}

/// The written frame replaced by `frame = auto`.
fn auto(attr: &str) -> String {
    let start = attr.find("frame = [").expect("a written frame");
    format!("{}frame = auto", &attr[..start])
}

/// `det` of the column-major `n x n` matrix `f` (Gaussian elimination with partial pivoting).
fn det(mut f: Vec<f64>, n: usize) -> f64 {
    let mut d = 1.0;
    for k in 0..n {
        let p = (k..n).max_by(|&i, &j| f[k * n + i].abs().total_cmp(&f[k * n + j].abs()));
        let p = p.expect("a row");
        if p != k {
            for c in 0..n {
                f.swap(c * n + p, c * n + k);
            }
            d = -d;
        }
        let pivot = f[k * n + k];
        d *= pivot;
        for i in k + 1..n {
            let l = f[k * n + i] / pivot;
            for c in k..n {
                f[c * n + i] -= l * f[c * n + k];
            }
        }
    }
    d
}

#[test]
fn the_chained_form_of_order_5_has_the_closed_form_frame() {
    let e = expand(CHAINED5, "pub struct Chained5;");
    let s = &e.system;
    assert_eq!(s.columns[4].kind, FrameColumn::word([0, 1, 0, 0]));
    assert_eq!(s.columns[4].name, "[[[f1, f2], f1], f1]");
    // f1 = (1, 0, x2, x3, x4), f2 = e2: [f1, f2] = -e3, [[f1, f2], f1] = -e4 and
    // [[[f1, f2], f1], f1] = -e5, at every state.
    let mut rng = Sampler::seeded(5);
    for _ in 0..10 {
        let x = rng.state(5, 1.0);
        let f = s.eval_frame(&x, &[]);
        let e = |k: usize, v: f64| (0..5).map(move |i| if i == k { v } else { 0.0 });
        let want: Vec<f64> = [1.0, 0.0, x[1], x[2], x[3]]
            .into_iter()
            .chain(e(1, 1.0))
            .chain(e(2, -1.0))
            .chain(e(3, -1.0))
            .chain(e(4, -1.0))
            .collect();
        assert_eq!(f, want, "at {x:?}");
    }
    let code = e.tokens.to_string();
    assert!(code.contains(":: liestab :: FrameColumn :: word ([0 , 1 , 0 , 0])"), "{code}");
    assert!(code.contains("\"[[[f1, f2], f1], f1]\""), "{code}");
    // The law's two terms of the degree-4 column go to its two fields.
    assert!(
        code.contains("let (__c4_0 , __c4_1) : (T , T) = law . degree4 (4 , __ga [4]) ;"),
        "{code}"
    );
    assert!(code.contains("let __u0 : T = (law . input_offset (0) + __c0_0 + __c2_0 + __c3_0 + __c3_2 + __c4_0) ;"), "{code}");
    assert!(
        code.contains(
            "let __u1 : T = (law . input_offset (1) + __c1_0 + __c2_1 + __c3_1 + __c4_1) ;"
        ),
        "{code}"
    );
    assert!(e.stats.fused.is_some(), "the triangular frame is solved symbolically");
}

#[test]
fn the_two_trailer_robot_has_the_papers_determinant_at_the_origin() {
    let e = expand(TRAILERS, TRAILERS_ITEM);
    let s = &e.system;
    assert_eq!(s.params, ["d0", "d1", "l1", "l2"]);
    // The paper's frame (f1, f2, [f1, f2], [f1, [f1, f2]], [f1, [f1, [f1, f2]]]) has
    // det F(0) = -(d0 + l1)(d0 + l2)(d1 + l2) / (l1^4 l2^4); the left-normed
    // [[f1, f2], f1] is minus its fourth column and [[[f1, f2], f1], f1] its fifth.
    let sets: [[f64; 4]; 4] =
        [[0.1, 0.1, 1.0, 1.0], [1.0; 4], [0.3, 0.2, 0.8, 1.5], [0.0, 0.5, 1.2, 0.7]];
    for p in sets {
        let [d0, d1, l1, l2] = p;
        let want = (d0 + l1) * (d0 + l2) * (d1 + l2) / (l1.powi(4) * l2.powi(4));
        let got = det(s.eval_frame(&[0.0; 5], &p), 5);
        assert!((got - want).abs() <= 1e-12 * want, "{p:?}: det F(0) = {got}, not {want}");
    }
    assert!((det(s.eval_frame(&[0.0; 5], &sets[0]), 5) - 1.331).abs() < 1e-12);
}

#[test]
fn brackets_of_degree_4_satisfy_the_jacobi_identity() {
    // [[[a, b], a], b] - [[[a, b], b], a] = [[a, b], [a, b]] = 0, a relation between two
    // different chains of derivatives of the trailers' fields.
    let e = expand(TRAILERS, TRAILERS_ITEM);
    let s = &e.system;
    let mut g = s.graph.clone();
    let mut cache = BracketCache::default();
    let aabb = cache.entries(&mut g, &s.fields, FrameColumn::word([0, 1, 0, 1]));
    let abba = cache.entries(&mut g, &s.fields, FrameColumn::word([0, 1, 1, 0]));
    let bbaa = cache.entries(&mut g, &s.fields, FrameColumn::word([1, 0, 1, 0]));
    let mut rng = Sampler::seeded(7);
    let mut nonzero = 0;
    for _ in 0..20 {
        let x = rng.state(5, 1.0);
        let p = rng.params(4);
        let (u, v, w) = (eval(&g, &aabb, &x, &p), eval(&g, &abba, &x, &p), eval(&g, &bbaa, &x, &p));
        let scale = u.iter().fold(1.0f64, |m, a| m.max(a.abs()));
        for k in 0..5 {
            assert!((u[k] - v[k]).abs() <= 1e-12 * scale, "{x:?}: {u:?} vs {v:?}");
            assert!((u[k] + w[k]).abs() <= 1e-12 * scale, "{x:?}: {u:?} vs -{w:?}");
        }
        nonzero += usize::from(u.iter().any(|a| a.abs() > 1e-3));
    }
    // The identity is not `0 = 0`: the bracket is away from zero at most states (it has zeros).
    assert!(nonzero >= 15, "the bracket is away from zero at {nonzero} of 20 states");
}

#[test]
fn frame_auto_chooses_the_papers_frames_of_degree_4() {
    let paper = "frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]]";
    let chained = expand(&auto(CHAINED5), "pub struct S;");
    assert!(chained.system.frame_chosen);
    assert_eq!(chained.system.frame_line(), paper);
    let trailers = expand(&auto(TRAILERS), TRAILERS_ITEM);
    assert_eq!(trailers.system.frame_line(), paper);
    // The chosen frame is the written one afterwards: the same code.
    let written = expand(TRAILERS, TRAILERS_ITEM).tokens.to_string();
    let chosen = trailers.tokens.to_string();
    let item = TRAILERS_ITEM.parse::<proc_macro2::TokenStream>().expect("tokens").to_string();
    assert!(chosen.ends_with(written.trim_start_matches(&item)), "{chosen}");
}

#[test]
fn a_system_of_degree_5_is_an_error_naming_degree_5() {
    let chained6 = "state = [x1, x2, x3, x4, x5, x6], fields = { \
        f1: [1, 0, x2, x3, x4, x5], f2: [0, 1, 0, 0, 0, 0] }, frame = auto";
    assert_eq!(
        errors(chained6),
        ["`frame = auto` found no frame: the fields and their brackets up to degree 4 span 5 of 6 directions at x = 0 (tried `f1`, `f2`, `[f1, f2]`, `[[f1, f2], f1]`, `[[[f1, f2], f1], f1]`; `[[f1, f2], f2]`, `[[[f1, f2], f1], f2]` and `[[[f1, f2], f2], f2]` are identically zero). Either the system is not controllable near x = 0, or it needs brackets that liestab's control law does not cover: of degree 5 or more (as the chained form of order 6 or a car with three trailers do). The law's frame columns are fields, `[a, b]`, `[[a, b], c]` and the brackets of degree 4 of two fields, `[[[a, b], a], a]`, `[[[a, b], a], b]` and `[[[a, b], b], b]`"]
    );
    let written = chained6.replace(
        "frame = auto",
        "frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1], [[[[f1, f2], f1], f1], f1]]",
    );
    assert_eq!(
        errors(&written),
        ["this bracket has degree 5: brackets of degree 5 or more are not supported; a column is a field (degree 1), `[a, b]` (degree 2), `[[a, b], c]` (degree 3) or `[[[a, b], c], d]` (degree 4)"]
    );
    // Three fields that need a bracket of degree 4 of three fields: the message says so.
    let three = "state = [x1, x2, x3, x4, x5, x6], fields = { f1: [1, 0, 0, 0, 0, 0], \
        f2: [0, 1, x1, 0, 0, 0], f3: [0, 0, 0, 1, x3, x5] }, frame = auto";
    let msg = &errors(three)[0];
    assert!(msg.contains("up to degree 4 span 5 of 6 directions"), "{msg}");
    assert!(msg.contains("(as the chained form of order 6 or a car with three trailers do), or of degree 4 of three or more fields."), "{msg}");
}

#[test]
fn brackets_of_degree_4_of_three_or_four_fields_are_refused() {
    let fields = "state = [x1, x2, x3, x4, x5], fields = { f1: [1, 0, x2, x3, x4], \
        f2: [0, 1, 0, 0, 0], f3: [0, 0, 0, 0, 1], f4: [0, 0, 0, 1, 0] }";
    let frame = |cols: &str| format!("{fields}, frame = [f1, f2, [f1, f2], {cols}]");
    let law = "liestab's control law covers brackets of degree 4 of two fields only (`[[[a, b], a], a]`, `[[[a, b], a], b]`, `[[[a, b], b], a]`, `[[[a, b], b], b]`)";
    assert_eq!(
        errors(&frame("[[f1, f2], f1], [[[f1, f2], f1], f3]")),
        [format!("{law}, and `[[[f1, f2], f1], f3]` uses three fields")]
    );
    assert_eq!(
        errors(&frame("[[[f1, f2], f3], f4], [[[f3, f3], f2], f1]")),
        [
            format!("{law}, and `[[[f1, f2], f3], f4]` uses four fields"),
            "`[f3, f3]` is identically zero (a bracket of a field with itself)".to_string(),
        ]
    );
}

#[test]
fn misshapen_brackets_of_degree_4_get_their_left_normed_form() {
    let fields = "state = [x1, x2, x3, x4, x5], fields = { f1: [1, 0, x2, x3, x4], \
        f2: [0, 1, 0, 0, 0], f3: [0, 0, 0, 0, 1] }";
    let frame = |cols: &str| format!("{fields}, frame = [f1, f2, {cols}]");
    let shapes = "a column is a field (degree 1), `[a, b]` (degree 2), `[[a, b], c]` (degree 3) or `[[[a, b], c], d]` (degree 4)";
    assert_eq!(
        errors(&frame("[f1, [f1, [f1, f2]]], [[f1, [f1, f2]], f2], [[f1, f2], f1]")),
        [
            "write a bracket of degree 4 with the inner brackets first, as `[[[a, b], c], d]`: `[f1, [f1, [f1, f2]]]` equals `[[[f1, f2], f1], f1]`",
            "write a bracket of degree 4 with the inner brackets first, as `[[[a, b], c], d]`: `[[f1, [f1, f2]], f2]` equals `-[[[f1, f2], f1], f2]`",
        ]
    );
    assert_eq!(
        errors(&frame("[[f1, f2], [f2, f1]], [[f1, f1], [f1, f2]], [[f1, f2], [f1, f3]]")),
        [
            format!("a bracket of two brackets, `[[f1, f2], [f2, f1]]`, has degree 4 but is not left-normed ({shapes}); it is identically zero: it brackets `[f1, f2]` with itself, up to sign"),
            format!("a bracket of two brackets, `[[f1, f1], [f1, f2]]`, has degree 4 but is not left-normed ({shapes}); it is identically zero, since `[f1, f1]` is"),
            format!("a bracket of two brackets, `[[f1, f2], [f1, f3]]`, has degree 4 but is not left-normed ({shapes}); by the Jacobi identity it equals `[[[f1, f2], f1], f3]` - `[[[f1, f2], f3], f1]`, brackets of three fields, but liestab's control law covers brackets of degree 4 of two fields only (`[[[a, b], a], a]`, `[[[a, b], a], b]`, `[[[a, b], b], a]`, `[[[a, b], b], b]`)"),
        ]
    );
}

#[test]
fn columns_equal_by_the_jacobi_identity_are_repeated_columns() {
    let attr = TRAILERS.replace(
        "frame = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]]",
        "frame = [f1, [[[f1, f2], f1], f2], [[[f1, f2], f2], f1], [[[f2, f1], f2], f1], [[[f2, f1], f1], f2]]",
    );
    assert_eq!(
        errors(&attr),
        [
            "column `[[[f1, f2], f2], f1]` equals column `[[[f1, f2], f1], f2]`: their difference is `[[f1, f2], [f1, f2]] = 0` (the Jacobi identity); the frame would be singular",
            "column `[[[f2, f1], f2], f1]` is minus column `[[[f1, f2], f1], f2]`: their sum is `[[f1, f2], [f1, f2]] = 0` (the Jacobi identity); the frame would be singular",
            "column `[[[f2, f1], f1], f2]` is minus column `[[[f1, f2], f1], f2]` (brackets are antisymmetric); the frame would be singular",
        ]
    );
}

#[test]
fn a_vanishing_bracket_of_degree_4_is_reported() {
    // The chained form's [[[f1, f2], f1], f2] is zero.
    let attr = CHAINED5.replace("[[[f1, f2], f1], f1]]", "[[[f1, f2], f1], f2]]");
    assert_eq!(
        errors(&attr),
        ["the bracket `[[[f1, f2], f1], f2]` is identically zero, so it cannot be a column of the frame"]
    );
    let attr = CHAINED5.replace("[[[f1, f2], f1], f1]]", "[[[f2, f2], f1], f1]]");
    assert_eq!(
        errors(&attr),
        ["`[f2, f2]` is identically zero (a bracket of a field with itself)"]
    );
}
