//! Frames with a bracket of degree 4, as `#[liestab::system]` emits them: the chained form of
//! order 5 and the robot with two off-hooked trailers (`tests/support/degree4.rs`) against
//! closed forms and runtime automatic differentiation, the frames that `frame = auto` chooses,
//! the emitted solve, and the fused path's routing of each column's terms to the inputs.

use liestab_tests::ad;
use liestab_tests::degree4;

use ad::{oracle_frame, Fields};
use degree4::{
    two_trailers_det_at_origin, CarWithTrailer, Chained5, Chained5Auto, OneTrailer, TwoTrailers,
};
use liestab::nalgebra::{SMatrix, SVector};
use liestab::{ColumnLaw, ControlAffine, FrameColumn};
use rand::{rngs::StdRng, Rng, SeedableRng};

/// The paper's frame `(f1, f2, [f1, f2], [f1, [f1, f2]], [f1, [f1, [f1, f2]]])`, left-normed
/// (`[f1, [f1, f2]] = -[[f1, f2], f1]`, `[f1, [f1, [f1, f2]]] = [[[f1, f2], f1], f1]`).
const PAPER: [FrameColumn; 5] = [
    FrameColumn::field(0),
    FrameColumn::field(1),
    FrameColumn::bracket(0, 1),
    FrameColumn::word([0, 1, 0]),
    FrameColumn::word([0, 1, 0, 0]),
];

fn random_state<const N: usize>(rng: &mut StdRng, scale: f64) -> [f64; N] {
    std::array::from_fn(|_| rng.random_range(-scale..scale))
}

/// The emitted frame against num-dual on the hand-written fields at random states.
fn check_against_ad<S: ControlAffine<N, M> + Fields<N>, const N: usize, const M: usize>(s: &S) {
    let mut rng = StdRng::seed_from_u64(4);
    for _ in 0..50 {
        let x = random_state::<N>(&mut rng, 1.0);
        let emitted = s.frame(&SVector::from(x));
        let oracle = oracle_frame(s, &S::FRAME, &x);
        for (a, b) in emitted.iter().zip(oracle.iter()) {
            assert!((a - b).abs() <= 1e-11 * a.abs().max(1.0), "{emitted} vs {oracle} at {x:?}");
        }
    }
}

#[test]
fn the_chained_form_of_order_5_has_the_closed_form_frame() {
    assert_eq!(Chained5::FRAME, PAPER);
    assert_eq!(Chained5::COLUMN_NAMES[4], "[[[f1, f2], f1], f1]");
    assert_eq!(Chained5::FRAME_FORMULAS[4], ["0", "0", "0", "0", "-1"]);
    let x = SVector::from([0.3, -0.7, 0.2, 0.5, -0.1]);
    let want = SMatrix::<f64, 5, 5>::from_columns(&[
        SVector::from([1.0, 0.0, -0.7, 0.2, 0.5]),
        SVector::from([0.0, 1.0, 0.0, 0.0, 0.0]),
        -SVector::<f64, 5>::ith(2, 1.0),
        -SVector::<f64, 5>::ith(3, 1.0),
        -SVector::<f64, 5>::ith(4, 1.0),
    ]);
    assert_eq!(Chained5.frame(&x), want);
    check_against_ad(&Chained5);
    assert!(Chained5.describe().contains(
        "\nframe = [f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]]\n\
         F column 0: f1 = [1, 0, x2, x3, x4]\n"
    ));
}

#[test]
fn the_two_trailer_robot_has_the_papers_determinant() {
    let sets = [
        TwoTrailers::PAPER,
        TwoTrailers::UNIT,
        TwoTrailers { d0: 0.3, d1: 0.2, l1: 0.8, l2: 1.5 },
        TwoTrailers { d0: 0.0, d1: 0.5, l1: 1.2, l2: 0.7 },
        TwoTrailers { d0: 0.25, d1: 0.0, l1: 2.0, l2: 0.5 },
    ];
    for p in sets {
        let det: f64 = p.frame(&SVector::<f64, 5>::zeros()).determinant();
        let want = two_trailers_det_at_origin(&p);
        assert!((det - want).abs() <= 1e-12 * want, "{p:?}: det F(0) = {det}, not {want}");
        check_against_ad(&p);
    }
    let origin = SVector::<f64, 5>::zeros();
    assert!((TwoTrailers::PAPER.frame(&origin).determinant() - 1.331).abs() < 1e-12);
    assert!((TwoTrailers::UNIT.frame(&origin).determinant() - 8.0).abs() < 1e-12);
}

#[test]
fn frame_auto_chooses_the_papers_frames() {
    assert_eq!(Chained5Auto::FRAME, PAPER);
    assert_eq!(Chained5Auto::FRAME_FORMULAS, Chained5::FRAME_FORMULAS);
    let p = TwoTrailers::PAPER;
    assert_eq!(TwoTrailers::FRAME, PAPER);
    assert_eq!(degree4::TwoTrailersAuto::FRAME, PAPER);
    assert_eq!(degree4::TwoTrailersAuto::FRAME_FORMULAS, TwoTrailers::FRAME_FORMULAS);
    let x = SVector::from([0.1, -0.1, 0.1, 0.05, -0.05]);
    assert_eq!(degree4::auto(p).frame(&x), p.frame(&x));
    assert_eq!(
        CarWithTrailer::COLUMN_NAMES,
        [
            "drive",
            "steer",
            "[drive, steer]",
            "[[drive, steer], drive]",
            "[[[drive, steer], drive], drive]"
        ]
    );
    assert_eq!(OneTrailer::FRAME, PAPER[..4]);
}

/// The emitted solve of `F(x) a = b` against `F(x)`, wherever the frame is regular.
fn check_solve<S: ControlAffine<N, M>, const N: usize, const M: usize>(s: &S) {
    assert!(S::FUSED);
    let mut rng = StdRng::seed_from_u64(9);
    for _ in 0..50 {
        let x = SVector::from(random_state::<N>(&mut rng, 0.5));
        let b = SVector::from(random_state::<N>(&mut rng, 1.0));
        let (a, hi, lo) = s.solve_frame(&x, &b).expect("FUSED");
        let f = s.frame(&x);
        assert!((f * a - b).norm() <= 1e-10 * (1.0 + a.norm() * f.norm()), "at {x}");
        assert!(hi >= lo && lo > 0.0);
    }
}

#[test]
fn the_frames_are_solved_symbolically() {
    check_solve(&Chained5);
    check_solve(&CarWithTrailer);
    // The chained form's frame is triangular with constant diagonal: every block is 1 x 1.
    assert_eq!(Chained5::BLOCK_DETERMINANTS, ["1", "1", "-1", "-1", "-1"]);
    // With the trailers' parameters symbolic, the determinant of the 2 x 2 block of rows x4, x5
    // multiplies out past the symbolic solve's limit: the emitted code hands that block to the
    // runtime's unrolled LU (the other two blocks, 2 x 2 and 1 x 1, have determinant 1).
    check_solve(&TwoTrailers::PAPER);
    assert_eq!(TwoTrailers::BLOCK_DETERMINANTS, ["1", "1", "(LU at run time)"]);
}

/// A law whose terms name their column and position, so that the fused path's routing shows.
struct Tagged;

impl ColumnLaw<f64, 5> for Tagged {
    type Error = ();
    fn coefficients(
        &self,
        solved: &SVector<f64, 5>,
        _: f64,
        _: f64,
    ) -> Result<SVector<f64, 5>, ()> {
        Ok(*solved)
    }
    fn degree1(&self, j: usize, a: f64) -> f64 {
        a + j as f64
    }
    fn degree2(&self, j: usize, a: f64) -> (f64, f64) {
        (10.0 * a + j as f64, 20.0 + j as f64)
    }
    fn degree3(&self, j: usize, a: f64) -> (f64, f64, f64) {
        (100.0 * a, 200.0 + j as f64, 300.0 + j as f64)
    }
    fn degree4(&self, j: usize, a: f64) -> (f64, f64) {
        (1000.0 * a + j as f64, 2000.0 + a)
    }
    fn input_offset(&self, i: usize) -> f64 {
        0.5 * (i + 1) as f64
    }
}

/// The inputs that the law's terms give, routed by hand: a degree-4 column's two terms go to
/// the word's two fields, `letters[0]` and `letters[1]`.
fn tagged_inputs(frame: &[FrameColumn], a: &SVector<f64, 5>) -> [f64; 2] {
    let law = Tagged;
    let mut u = [law.input_offset(0), law.input_offset(1)];
    for (j, c) in frame.iter().enumerate() {
        match *c.letters() {
            [i] => u[i] += law.degree1(j, a[j]),
            [p, q] => {
                let (s, t) = law.degree2(j, a[j]);
                u[p] += s;
                u[q] += t;
            }
            [p, q, r] => {
                let (s, t, v) = law.degree3(j, a[j]);
                u[p] += s;
                u[q] += t;
                u[r] += v;
            }
            [p, q, ..] => {
                let (s, t) = law.degree4(j, a[j]);
                u[p] += s;
                u[q] += t;
            }
            [] => unreachable!(),
        }
    }
    u
}

fn check_routing<S: ControlAffine<5, 2>>(s: &S) {
    let mut rng = StdRng::seed_from_u64(11);
    for _ in 0..20 {
        let x = SVector::from(random_state::<5>(&mut rng, 0.5));
        let b = SVector::from(random_state::<5>(&mut rng, 1.0));
        let fused = s.fused_rhs(&x, &b, &Tagged).expect("FUSED").expect("the law accepts");
        let a = s.frame(&x).lu().solve(&b).expect("regular");
        let u = tagged_inputs(&S::FRAME, &a);
        let want = s.fields(&x) * SVector::from(u);
        assert!((fused - want).norm() <= 1e-9 * (1.0 + want.norm()), "{fused} vs {want} at {x}");
    }
}

#[test]
fn the_fused_path_routes_degree_4_terms_to_the_words_two_fields() {
    check_routing(&Chained5);
    check_routing(&CarWithTrailer);
}

#[test]
fn a_bracket_of_degree_5_is_a_compile_error() {
    let chained6 = "state = [x1, x2, x3, x4, x5, x6], fields = { \
        f1: [1, 0, x2, x3, x4, x5], f2: [0, 1, 0, 0, 0, 0] }, frame = auto";
    let e = liestab_symbolic::expand_str(chained6, "struct S;").err().expect("an error");
    let e = e.to_string();
    assert!(e.contains("up to degree 4 span 5 of 6 directions at x = 0"), "{e}");
    assert!(e.contains("of degree 5 or more (as the chained form of order 6"), "{e}");
}
