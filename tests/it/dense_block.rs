//! Frames that are one dense block, beyond the macro's symbolic inverses (6 x 6, and a 4 x 4
//! one that is singular on a plane): the emitted solve, which hands the block's entries to the
//! runtime's unrolled LU, against nalgebra's LU of the same frame and against the controller's
//! general LU (bit for bit), and its refusals against its condition estimate.

use liestab::nalgebra::SVector;
use liestab::{ControlAffine, ControlError, Controller};
use liestab_symbolic::rng::Sampler;

/// Two unicycles in mixed coordinates: `z = (I - 0.1 J) x` (`J` all ones) and every field
/// `(I + 0.25 J) g(z)`, so that every entry of the frame is non-zero.
#[liestab::system(
    state = [x1, x2, x3, x4, x5, x6],
    fields = {
        roll1: [
            cos(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + 0.25 * (cos(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            sin(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + 0.25 * (cos(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            0.25 * (cos(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            0.25 * (cos(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            0.25 * (cos(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            0.25 * (cos(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x3 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
        ],
        turn1: [
            0.25,
            0.25,
            1.25,
            0.25,
            0.25,
            0.25,
        ],
        roll2: [
            0.25 * (cos(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            0.25 * (cos(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            0.25 * (cos(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            cos(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + 0.25 * (cos(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            sin(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + 0.25 * (cos(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
            0.25 * (cos(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6)) + sin(x6 - 0.1 * (x1 + x2 + x3 + x4 + x5 + x6))),
        ],
        turn2: [
            0.25,
            0.25,
            0.25,
            0.25,
            0.25,
            1.25,
        ],
    },
    frame = [roll1, turn1, [roll1, turn1], roll2, turn2, [roll2, turn2]],
)]
#[derive(Clone, Copy, Debug, Default)]
struct Mixed;

/// Four inputs whose frame is one dense 4 x 4 block, singular where `x1 = 1` (the first field
/// vanishes there) and diagonally dominant at the origin.
#[liestab::system(
    state = [x1, x2, x3, x4],
    fields = {
        f1: [(1 - x1) * (1 + 0.1 * cos(x2)), 0.2 * (1 - x1), 0.3 * (1 - x1), 0.1 * (1 - x1)],
        f2: [0.2, 1 + 0.1 * sin(x3), 0.1, 0.3],
        f3: [0.1, 0.2 * cos(x4), 1, 0.2],
        f4: [0.3, 0.1, 0.2 * sin(x1), 1],
    },
    frame = [f1, f2, f3, f4],
)]
#[derive(Clone, Copy, Debug, Default)]
struct Dense4;

/// `count` states in `[-3, 3]^6`.
fn states(count: usize) -> Vec<SVector<f64, 6>> {
    let mut s = Sampler::default();
    (0..count).map(|_| SVector::from_fn(|_, _| 3.0 * (2.0 * s.unit() - 1.0))).collect()
}

#[test]
fn a_dense_six_by_six_frame_is_solved_as_nalgebra_solves_it() {
    const { assert!(Mixed::FUSED) };
    assert_eq!(Mixed::BLOCK_DETERMINANTS, ["(LU at run time)"]);
    let c = Controller::builder(Mixed).gamma(1.0).eps(0.1).build().expect("regular at 0");
    assert_eq!(crate::fused_solve::paths_agree(&c, 3.0, None), 500);
    for x in states(500) {
        // nalgebra's LU of the frame as it is (the controller's permutes rows and columns to
        // the block structure, so its pivots differ; its solution agrees to rounding).
        let want = Mixed.frame(&x).lu().solve(&-x).expect("regular");
        let (condition, _) = c.condition_estimates(&x);
        let a = c.coefficients(0.0, &x).expect("well conditioned");
        // The emitted entries and the unrolled LU give the general LU's results.
        assert_eq!(a, c.coefficients_general(0.0, &x).expect("the same"), "{x}");
        assert_eq!(c.condition_estimates(&x), (condition, Some(condition)), "{x}");
        let tolerance = 1e-13 * condition * (1.0 + want.norm());
        assert!((a - want).norm() <= tolerance, "{x}: {a} vs {want}");
    }
}

#[test]
fn a_dense_frame_is_refused_where_its_condition_exceeds_the_bound() {
    let xs = states(500);
    let c = Controller::builder(Mixed).gamma(1.0).eps(0.1).build().expect("regular at 0");
    let mut conditions: Vec<f64> = xs.iter().map(|x| c.condition_estimates(x).0).collect();
    conditions.sort_by(f64::total_cmp);
    // Half the states above the bound; the frame at 0 is below it.
    let bound = conditions[250];
    let c = Controller::builder(Mixed).gamma(1.0).eps(0.1).max_condition(bound).build();
    let c = c.expect("regular at 0");
    let (mut refused, mut accepted) = (0, 0);
    for x in xs {
        let (condition, _) = c.condition_estimates(&x);
        let got = c.coefficients(0.0, &x);
        assert_eq!(format!("{got:?}"), format!("{:?}", c.coefficients_general(0.0, &x)));
        if (condition - bound).abs() < 1e-9 * bound {
            continue;
        }
        match got {
            Ok(_) => {
                assert!(condition < bound, "{x}: accepted at {condition}");
                accepted += 1;
            }
            Err(ControlError::SingularFrame { condition: reported, .. }) => {
                assert!(condition > bound, "{x}: refused at {condition}");
                assert_eq!(reported, condition);
                refused += 1;
            }
            Err(e) => panic!("{x}: {e}"),
        }
    }
    assert!(refused > 200 && accepted > 200, "{refused} refused, {accepted} accepted");
    let nan = SVector::<f64, 6>::from_fn(|i, _| if i == 2 { f64::NAN } else { 0.1 });
    assert!(c.coefficients(0.0, &nan).is_err());
}

#[test]
fn a_dense_four_by_four_frame_is_refused_where_it_is_singular_as_the_general_lu_refuses_it() {
    const { assert!(Dense4::FUSED) };
    let c = Controller::builder(Dense4).max_condition(1e6).build().expect("regular at 0");
    assert_eq!(crate::fused_solve::paths_agree(&c, 2.0, None), 500);
    let fmt = |r: &dyn std::fmt::Debug| format!("{r:?}");
    // On the plane x1 = 1 the first column is zero: a zero pivot; just beside it, a condition
    // estimate far above the bound. Both paths refuse alike, to the bit.
    for x1 in [1.0, 1.0 - 1e-9, 1.0 + 1e-12] {
        let x = SVector::from([x1, 0.3, -0.2, 0.5]);
        let (general, fused) = c.condition_estimates(&x);
        assert_eq!(fused, Some(general), "{x}");
        let got = c.coefficients(0.0, &x);
        assert_eq!(fmt(&got), fmt(&c.coefficients_general(0.0, &x)), "{x}");
        let Err(ControlError::SingularFrame { condition, .. }) = got else { panic!("{got:?}") };
        assert_eq!(condition, general);
        let rhs = c.control_rhs(0.0, &x);
        assert!(
            matches!(rhs, Err(ControlError::SingularFrame { condition: r, .. }) if r == general)
        );
    }
    let (at_plane, _) = c.condition_estimates(&SVector::from([1.0, 0.3, -0.2, 0.5]));
    assert_eq!(at_plane, f64::INFINITY);
}

#[test]
fn the_emitted_lu_block_runs_in_f32_and_refuses_the_same_plane() {
    let c64 = Controller::builder(Dense4).build().expect("regular at 0");
    let c32 = Controller::builder(Dense4).build_in::<f32>().expect("regular at 0");
    for x in states(200).iter().map(|x| x.fixed_rows::<4>(0).into_owned() * (2.0 / 3.0)) {
        let (a, b) = (c64.coefficients(0.0, &x), c32.coefficients(0.0, &x.map(|v| v as f32)));
        match (a, b) {
            (Ok(a), Ok(b)) => {
                let (_, fused) = c64.condition_estimates(&x);
                let tolerance = 1e-5 * fused.expect("specialised") * (1.0 + a.norm());
                assert!((a - b.map(f64::from)).norm() <= tolerance, "{x}: {a} vs {b}");
            }
            (a, b) => panic!("{x}: f64 {a:?}, f32 {b:?}"),
        }
    }
    let plane = SVector::from([1.0f32, 0.3, -0.2, 0.5]);
    let got = c32.coefficients(0.0, &plane);
    assert!(
        matches!(got, Err(ControlError::SingularFrame { condition, .. }) if condition == f64::INFINITY),
        "{got:?}"
    );
}
