//! Every constant of the oscillating controls, against displacements that are known exactly
//! and against the formulas written out here independently of the runtime.
//!
//! The control law (NOTES.md, equations (3) to (5) of the paper): over one period `[0, eps]`
//! with the coefficients `a` frozen,
//! - a degree-2 column `(j1, j2)` with `w = 2 pi kappa / eps` adds
//!   `2 sqrt(pi kappa |a| / eps) sign(a) cos(w t)` to `u_j1` and
//!   `2 sqrt(pi kappa |a| / eps) sin(w t)` to `u_j2`;
//! - a degree-3 column `(l1, l2, l3)` with `w_i = 2 pi kappa_i / eps` and
//!   `c = 2 cbrt(2 pi^2 kappa3 kappa4 a / eps^2)`, `kappa3 = kappa1 + kappa2`,
//!   `kappa4 = kappa2 - kappa1`, adds `c cos(w1 t)` to `u_l1`, `c sin(w2 t)` to `u_l2` and
//!   `c cos(w1 t) sin(w2 t)` to `u_l3`;
//!
//! and the flow moves the state by `eps F(x0) a + o(eps)`. In the nilpotent systems below the
//! displacement is exactly `eps F(x0) a` when one kind of bracket is active (the cross terms of
//! distinct integer harmonics average out over a period), so a wrong constant (a factor 2,
//! `kappa` dropped, `kappa4` for `kappa3 kappa4`, `sign(a)` dropped, `cos` and `sin` swapped,
//! the `l3` product dropped, ...) shows as a relative error of order one, against `1e-13`
//! measured for the correct law.

use std::f64::consts::PI;

use liestab::integrate::rk4;
use liestab::models::{ChainedForm, FrontWheelCar, ThreeInputNilpotent};
use liestab::nalgebra::{SMatrix, SVector};
use liestab::{ColumnFrequency, ControlAffine, Controller, Feedback, Integrator};

/// The Heisenberg system: `[f1, f2] = Df2 f1 - Df1 f2 = (0, 0, 1/2) - (0, 0, -1/2) = e3`.
/// Under the pair inputs `(x1, x2)` runs `kappa` times around a circle of radius
/// `R = A / w`, `A = 2 sqrt(pi kappa |a| / eps)`, and `x3` gains the signed area
/// `sign(a) kappa pi R^2 = eps a` exactly.
#[liestab::system(
    state = [x1, x2, x3],
    fields = { f1: [1, 0, -x2 / 2], f2: [0, 1, x1 / 2] },
    frame = [f1, f2, [f1, f2]],
)]
#[derive(Clone, Copy, Debug, Default)]
struct Heisenberg;

/// The free nilpotent system of step 2 on three generators: `[fi, fj] = e_(ij)`. Three degree-2
/// columns at once, each with its own `kappa`; the cross terms of distinct harmonics vanish
/// over a period, so the displacement is exactly `eps (0, 0, 0, a12, a13, a23)`.
#[liestab::system(
    state = [x1, x2, x3, y12, y13, y23],
    fields = {
        f1: [1, 0, 0, -x2 / 2, -x3 / 2, 0],
        f2: [0, 1, 0, x1 / 2, 0, -x3 / 2],
        f3: [0, 0, 1, 0, x1 / 2, x2 / 2],
    },
    frame = [f1, f2, f3, [f1, f2], [f1, f3], [f2, f3]],
)]
#[derive(Clone, Copy, Debug, Default)]
struct FreeNilpotent3;

/// `(x(eps) - x0, eps F(x0) a)` for one period with `a` frozen, no drift (fixed-step RK4).
fn one_period<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    x0: SVector<f64, N>,
    a: SVector<f64, N>,
    steps: usize,
) -> (SVector<f64, N>, SVector<f64, N>) {
    let s = c.system().clone();
    let f = |t: f64, x: &SVector<f64, N>| -> Result<SVector<f64, N>, ()> {
        Ok(s.fields(x) * c.inputs_from_coefficients(t, &a))
    };
    let x1 = rk4(f, 0.0, c.eps(), x0, steps).expect("no error");
    (x1 - x0, s.frame(&x0) * a * c.eps())
}

/// Relative error of the one-period displacement against `eps F(x0) a`.
fn relative_error<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    x0: SVector<f64, N>,
    a: SVector<f64, N>,
) -> f64 {
    let (moved, expected) = one_period(c, x0, a, 10_000);
    (moved - expected).norm() / expected.norm()
}

#[test]
fn heisenberg_pair_displacement_is_exact_for_every_kappa_and_both_signs() {
    let x0 = SVector::from([0.3, -0.2, 0.1]);
    for kappa in [1, 2, 3, 5] {
        for a3 in [0.7, -1.3, -0.04] {
            for eps in [0.5, 0.1] {
                let c = Controller::builder(Heisenberg)
                    .eps(eps)
                    .degree2_frequencies([kappa])
                    .build()
                    .unwrap();
                assert_eq!(c.frequencies()[2], ColumnFrequency::Degree2(kappa));
                let err = relative_error(&c, x0, SVector::from([0.0, 0.0, a3]));
                // Measured: below 3e-14 for every case.
                assert!(
                    err < 1e-9,
                    "kappa = {kappa}, a = {a3}, eps = {eps}: relative error {err:e}"
                );
            }
        }
    }
}

#[test]
fn three_pair_columns_at_once_move_exactly_by_their_coefficients() {
    let x0 = SVector::from([0.3, -0.2, 0.1, 0.4, -0.5, 0.2]);
    for kappas in [[2, 3, 5], [5, 2, 3], [3, 5, 2]] {
        for sign in [1.0, -1.0] {
            let a = SVector::from([0.0, 0.0, 0.0, 0.8, -1.1, 0.5]) * sign;
            for eps in [0.5, 0.1] {
                let c = Controller::builder(FreeNilpotent3)
                    .eps(eps)
                    .degree2_frequencies(kappas)
                    .build()
                    .unwrap();
                let (moved, expected) = one_period(&c, x0, a, 10_000);
                // Each bracket coordinate on its own: a constant wrong for one kappa only
                // shows in that coordinate.
                for k in 3..6 {
                    let err = (moved[k] - expected[k]).abs() / expected[k].abs();
                    assert!(
                        err < 1e-9,
                        "kappas {kappas:?}, a = {a}, eps = {eps}, coordinate {k}: {} vs {}",
                        moved[k],
                        expected[k]
                    );
                }
                assert!((moved - expected).norm() < 1e-12, "kappas {kappas:?}, a = {a}");
            }
        }
    }
}

/// `(kappa1, kappa2)` for the triple tests, and whether the frequency rules accept them with a
/// pair `kappa = 11`. `(1, 2)` has `kappa4 = kappa1` (rejected): the displacement of a single
/// triple column in these nilpotent systems is exact anyway, and it gives `kappa3 kappa4 = 3`
/// against `kappa4 = 1`.
const TRIPLES: [((u32, u32), bool); 4] =
    [((1, 2), false), ((1, 4), true), ((2, 5), true), ((3, 7), true)];

fn triple_controller<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(
    s: S,
    eps: f64,
    triple: (u32, u32),
    valid: bool,
) -> Controller<S, N, M> {
    let b = Controller::builder(s.clone())
        .eps(eps)
        .degree2_frequencies([11])
        .degree3_frequencies([triple]);
    assert_eq!(b.clone().build().is_ok(), valid, "validity of {triple:?}");
    let c = if valid { b.build() } else { b.unchecked_frequencies().build() }.unwrap();
    assert_eq!(c.frequencies()[N - 1], ColumnFrequency::Degree3(triple.0, triple.1));
    c
}

#[test]
fn triple_displacement_is_exact_with_three_distinct_fields() {
    // ThreeInputNilpotent: [[f1, f2], f3] = e5 with u1, u2, u3 on three different fields.
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.5, -0.4]);
    for (triple, valid) in TRIPLES {
        for a5 in [0.9, -1.4, 0.05] {
            for eps in [0.5, 0.1] {
                let c = triple_controller(ThreeInputNilpotent, eps, triple, valid);
                let err = relative_error(&c, x0, SVector::from([0.0, 0.0, 0.0, 0.0, a5]));
                // Measured: below 1e-13.
                assert!(err < 1e-9, "{triple:?}, a = {a5}, eps = {eps}: relative error {err:e}");
            }
        }
    }
}

#[test]
fn triple_displacement_is_exact_when_l1_equals_l3() {
    // ChainedForm: [[f1, f2], f1] = -e4; u1 carries c cos(w1 t) (1 + sin(w2 t)).
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.5]);
    for (triple, valid) in TRIPLES {
        for a4 in [0.9, -1.4, 0.05] {
            for eps in [0.5, 0.1] {
                let c = triple_controller(ChainedForm, eps, triple, valid);
                let err = relative_error(&c, x0, SVector::from([0.0, 0.0, 0.0, a4]));
                // Measured: below 2e-13.
                assert!(err < 1e-9, "{triple:?}, a = {a4}, eps = {eps}: relative error {err:e}");
            }
        }
    }
}

#[test]
fn car_pair_column_one_period_error_shrinks_as_sqrt_eps_for_every_kappa_and_sign() {
    // Only the pair column active, so the triple's frequencies do not enter. Measured
    // error / eps at eps = 1e-2, 1e-3, 1e-4 (x0 below, |a3| = 1, both signs alike):
    // kappa 2: 3.98e-2, 1.26e-2, 3.99e-3; kappa 7: 2.13e-2, 6.74e-3, 2.13e-3;
    // kappa 11: 1.70e-2, 5.38e-3, 1.70e-3 (a factor 10^(-1/2) = 0.316 per decade). A pair
    // constant wrong by any factor leaves an error / eps of order one that does not shrink.
    let x0 = SVector::from([0.3, -0.2, 0.4, 0.2]);
    for kappa in [2, 7, 11] {
        for a3 in [1.0, -1.0] {
            let a = SVector::from([0.0, 0.0, a3, 0.0]);
            let errs: Vec<f64> = [1e-2, 1e-3, 1e-4]
                .iter()
                .map(|&eps| {
                    let c = Controller::builder(FrontWheelCar)
                        .eps(eps)
                        .degree2_frequencies([kappa])
                        .degree3_frequencies([(1, 4)])
                        .build()
                        .unwrap();
                    let (moved, expected) = one_period(&c, x0, a, 4000);
                    (moved - expected).norm() / eps
                })
                .collect();
            for w in errs.windows(2) {
                let ratio = w[1] / w[0];
                assert!(ratio > 0.28 && ratio < 0.36, "kappa = {kappa}, a = {a3}: {errs:?}");
            }
            assert!(errs[0] < 0.05 && errs[2] < 0.005, "kappa = {kappa}, a = {a3}: {errs:?}");
        }
    }
}

/// The car's inputs `(u_drive, u_steer)` for the frame `(drive, steer, [drive, steer],
/// [[drive, steer], drive])`, written out from the formulas.
fn car_formula(eps: f64, kappa: u32, (k1, k2): (u32, u32), a: [f64; 4], t: f64) -> [f64; 2] {
    let (k, k1, k2) = (kappa as f64, k1 as f64, k2 as f64);
    let w = 2.0 * PI * k / eps;
    let (w1, w2) = (2.0 * PI * k1 / eps, 2.0 * PI * k2 / eps);
    let amp = 2.0 * (PI * k * a[2].abs() / eps).sqrt();
    let sign = if a[2] < 0.0 { -1.0 } else { 1.0 };
    let (k3, k4) = (k1 + k2, k2 - k1);
    let c = 2.0 * (2.0 * PI * PI * k3 * k4 * a[3] / (eps * eps)).cbrt();
    let drive = a[0]
        + amp * sign * (w * t).cos()
        + c * (w1 * t).cos()
        + c * (w1 * t).cos() * (w2 * t).sin();
    let steer = a[1] + amp * (w * t).sin() + c * (w2 * t).sin();
    [drive, steer]
}

/// ThreeInputNilpotent's inputs for the frame `(f1, f2, f3, [f1, f2], [[f1, f2], f3])`.
fn nilpotent_formula(eps: f64, kappa: u32, (k1, k2): (u32, u32), a: [f64; 5], t: f64) -> [f64; 3] {
    let (k, k1, k2) = (kappa as f64, k1 as f64, k2 as f64);
    let w = 2.0 * PI * k / eps;
    let (w1, w2) = (2.0 * PI * k1 / eps, 2.0 * PI * k2 / eps);
    let amp = 2.0 * (PI * k * a[3].abs() / eps).sqrt();
    let sign = if a[3] < 0.0 { -1.0 } else { 1.0 };
    let c = 2.0 * (2.0 * PI * PI * (k1 + k2) * (k2 - k1) * a[4] / (eps * eps)).cbrt();
    [
        a[0] + amp * sign * (w * t).cos() + c * (w1 * t).cos(),
        a[1] + amp * (w * t).sin() + c * (w2 * t).sin(),
        a[2] + c * (w1 * t).cos() * (w2 * t).sin(),
    ]
}

fn assert_inputs_close<const M: usize>(u: &SVector<f64, M>, expected: &[f64; M], what: &str) {
    for (i, (got, want)) in u.iter().zip(expected).enumerate() {
        assert!(
            (got - want).abs() <= 1e-9 * (1.0 + want.abs()),
            "{what}: u[{i}] = {got}, formula {want} (inputs {u}, formula {expected:?})"
        );
    }
}

/// Times inside the first period and far out (the runtime reduces the phase modulo the period).
fn times(eps: f64) -> Vec<f64> {
    let mut ts: Vec<f64> = [0.0, 0.013, 1.0 / 7.0, 0.25, 0.37, 0.5, 0.61, 0.75, 0.999, 3.21, 40.3]
        .iter()
        .map(|f| f * eps)
        .collect();
    ts.extend([17.5, 123.456]);
    ts
}

#[test]
fn inputs_follow_the_formula_at_many_times() {
    for eps in [0.1, 0.37] {
        for (kappa, triple) in [(7, (1, 4)), (11, (2, 5)), (2, (3, 7))] {
            for a in [[0.3, -0.2, 0.8, 1.1], [-0.1, 0.4, -0.6, -0.9], [0.0, 0.0, 0.05, -2.5]] {
                let c = Controller::builder(FrontWheelCar)
                    .eps(eps)
                    .degree2_frequencies([kappa])
                    .degree3_frequencies([triple])
                    .build()
                    .unwrap();
                for t in times(eps) {
                    let u = c.inputs_from_coefficients(t, &SVector::from(a));
                    let what =
                        format!("car eps = {eps}, kappa {kappa} {triple:?}, a = {a:?}, t = {t}");
                    assert_inputs_close(&u, &car_formula(eps, kappa, triple, a, t), &what);
                }
            }
        }
        for (kappa, triple) in [(9, (1, 4)), (1, (2, 5)), (11, (3, 7))] {
            for a in [[0.3, -0.2, 0.1, 0.8, 1.1], [-0.1, 0.4, -0.3, -0.6, -0.9]] {
                let c = Controller::builder(ThreeInputNilpotent)
                    .eps(eps)
                    .degree2_frequencies([kappa])
                    .degree3_frequencies([triple])
                    .build()
                    .unwrap();
                for t in times(eps) {
                    let u = c.inputs_from_coefficients(t, &SVector::from(a));
                    let what = format!(
                        "nilpotent eps = {eps}, kappa {kappa} {triple:?}, a = {a:?}, t = {t}"
                    );
                    assert_inputs_close(&u, &nilpotent_formula(eps, kappa, triple, a, t), &what);
                }
            }
        }
    }
}

/// `a(x) = -gamma F(x)^{-1} (x - x*)` by nalgebra's inverse, independently of the runtime's solve.
fn coefficients<const N: usize>(
    gamma: f64,
    frame: SMatrix<f64, N, N>,
    x: &SVector<f64, N>,
) -> [f64; N] {
    let a = frame.try_inverse().expect("regular frame") * x * (-gamma);
    std::array::from_fn(|k| a[k])
}

#[test]
fn recorded_inputs_follow_the_formula_in_both_feedback_modes() {
    let (gamma, eps, kappa, triple) = (1.5, 0.1, 7, (1, 4));
    let c = Controller::builder(FrontWheelCar)
        .gamma(gamma)
        .eps(eps)
        .degree2_frequencies([kappa])
        .degree3_frequencies([triple])
        .build()
        .unwrap();
    // Signs of the compared bracket coefficients (a3 of the pair, a4 of the triple): both
    // must occur, or a dropped sign(a) could go unnoticed.
    let mut signs = [[false; 2]; 2];
    let mut note = |a: &[f64; 4]| {
        for (k, s) in signs.iter_mut().enumerate() {
            s[usize::from(a[2 + k] < 0.0)] = true;
        }
    };
    let mut compared = [0; 2];
    for x0 in [SVector::from([0.6, -0.4, 0.3, 0.2]), SVector::from([-0.5, 0.7, -0.4, -0.3])] {
        let run = |feedback, every| {
            c.simulate(x0, 1.0)
                .feedback(feedback)
                .integrator(Integrator::dormand_prince(1e-10, 1e-12))
                .record_inputs(true)
                .record_every(every)
                .run()
                .unwrap()
        };
        // Continuous: u(t) = h(t, x(t)) at every record.
        let tr = run(Feedback::Continuous, 0.0137);
        assert_eq!(tr.inputs.len(), tr.times.len());
        for ((t, x), u) in tr.times.iter().zip(&tr.states).zip(&tr.inputs) {
            let a = coefficients(gamma, FrontWheelCar.frame(x), x);
            note(&a);
            let what = format!("continuous from {x0}, t = {t}");
            assert_inputs_close(u, &car_formula(eps, kappa, triple, a, *t), &what);
            compared[0] += 1;
        }
        // Sampled: within period j the inputs use a(x(j eps)), held.
        let tr = run(Feedback::Sampled, eps / 4.0);
        let sample = |j: usize| {
            let k = tr
                .times
                .iter()
                .position(|t| (t - j as f64 * eps).abs() < 1e-9)
                .expect("a record at j eps");
            tr.states[k]
        };
        for (t, u) in tr.times.iter().zip(&tr.inputs) {
            let periods = t / eps;
            if (periods - periods.round()).abs() < 1e-6 {
                continue; // at a sampling instant, either period's coefficients apply
            }
            let xj = sample(periods.floor() as usize);
            let a = coefficients(gamma, FrontWheelCar.frame(&xj), &xj);
            note(&a);
            let what = format!("sampled from {x0}, t = {t}");
            assert_inputs_close(u, &car_formula(eps, kappa, triple, a, *t), &what);
            compared[1] += 1;
        }
    }
    assert!(compared[0] >= 140 && compared[1] >= 60, "records compared: {compared:?}");
    assert_eq!(signs, [[true; 2]; 2], "signs of (a3, a4) seen: [[+, -]; 2]");
}

#[test]
fn the_phase_is_reduced_to_one_period_so_late_times_are_exact() {
    // eps = 0.5 and t = eps (2^30 + 1/4) are exact binary numbers: after reduction the inputs
    // equal those at t = eps / 4 to rounding. Without it, 2 pi t / eps carries an error of
    // about 1e-6 rad.
    let c = Controller::builder(FrontWheelCar)
        .eps(0.5)
        .degree2_frequencies([7])
        .degree3_frequencies([(1, 4)])
        .build()
        .unwrap();
    let a = SVector::from([0.3, -0.2, 0.7, -1.1]);
    let early = c.inputs_from_coefficients(0.125, &a);
    let late = c.inputs_from_coefficients(0.5 * ((1u64 << 30) as f64 + 0.25), &a);
    assert!((early - late).norm() < 1e-9 * early.norm(), "{early} vs {late}");
}
