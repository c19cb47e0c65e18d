//! Evaluation and simulation benchmarks:
//! 1. `F(x)` for the underwater vehicle and the car: generated code, the hand-written closed
//!    forms of the notes, runtime AD (num-dual, nested duals for the degree-3 bracket) and
//!    central finite differences, all over varying states;
//! 2. one evaluation of the control law `u(t, x)`;
//! 3. the closed loop of Fig. 1a over 10 s: RK4 and Dormand-Prince, continuous and sampled.
//!
//! `cargo bench -p liestab-tests --bench runtime`

use liestab_tests::ad;
use liestab_tests::scenarios;

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::{SMatrix, SVector};
use liestab::{ControlAffine, Feedback, Integrator};

/// States spread over the domain, so that no branch predictor or cache sees one point.
fn states<const N: usize>(count: usize, scale: f64) -> Vec<SVector<f64, N>> {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    (0..count)
        .map(|_| {
            SVector::from_fn(|_, _| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                scale * (2.0 * ((s >> 11) as f64 / (1u64 << 53) as f64) - 1.0)
            })
        })
        .collect()
}

/// The closed forms of the notes, written by hand.
#[rustfmt::skip]
fn auv_closed_form(x: &SVector<f64, 6>) -> SMatrix<f64, 6, 6> {
    let (s4, c4) = x[3].sin_cos();
    let (s5, c5) = x[4].sin_cos();
    let (s6, c6) = x[5].sin_cos();
    let (t5, sec5) = (s5 / c5, 1.0 / c5);
    SMatrix::<f64, 6, 6>::from_column_slice(&[
        c5 * c6, c5 * s6, -s5, 0.0, 0.0, 0.0,
        0.0, 0.0, 0.0, 1.0, 0.0, 0.0,
        0.0, 0.0, 0.0, s4 * t5, c4, s4 * sec5,
        0.0, 0.0, 0.0, c4 * t5, -s4, c4 * sec5,
        s4 * s6 + s5 * c4 * c6, -s4 * c6 + s5 * s6 * c4, c4 * c5, 0.0, 0.0, 0.0,
        c4 * s6 - s4 * s5 * c6, -s4 * s5 * s6 - c4 * c6, -s4 * c5, 0.0, 0.0, 0.0,
    ])
}

#[rustfmt::skip]
fn car_closed_form(x: &SVector<f64, 4>) -> SMatrix<f64, 4, 4> {
    let (s3, c3) = x[2].sin_cos();
    let (s4, c4) = x[3].sin_cos();
    SMatrix::<f64, 4, 4>::from_column_slice(&[
        c3 * c4, s3 * c4, s4, 0.0,
        0.0, 0.0, 0.0, 1.0,
        s4 * c3, s3 * s4, -c4, 0.0,
        s3, -c3, 0.0, 0.0,
    ])
}

/// `F(x)` by central differences of the generated fields (nested for degree-3 brackets).
fn finite_difference_frame<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    s: &S,
    x: &SVector<f64, N>,
) -> SMatrix<f64, N, N> {
    const H: f64 = 1e-5;
    let field = |i: usize, y: &SVector<f64, N>| s.fields(y).column(i).into_owned();
    let along =
        |v: &dyn Fn(&SVector<f64, N>) -> SVector<f64, N>,
         y: &SVector<f64, N>,
         w: &SVector<f64, N>| { (v(&(y + w * H)) - v(&(y - w * H))) / (2.0 * H) };
    let bracket = |a: usize, b: usize, y: &SVector<f64, N>| {
        along(&|z| field(b, z), y, &field(a, y)) - along(&|z| field(a, z), y, &field(b, y))
    };
    let mut f = SMatrix::<f64, N, N>::zeros();
    for (j, c) in S::FRAME.iter().enumerate() {
        let col = match *c.letters() {
            [i] => field(i, x),
            [a, b] => bracket(a, b, x),
            [a, b, c] => {
                let g = bracket(a, b, x);
                along(&|z| field(c, z), x, &g) - along(&|z| bracket(a, b, z), x, &field(c, x))
            }
            _ => panic!("no reference for {c:?}"),
        };
        f.set_column(j, &col);
    }
    f
}

fn frame_benches(c: &mut Criterion) {
    let auv_x = states::<6>(1024, 1.2);
    let car_x = states::<4>(1024, 3.0);
    let mut g = c.benchmark_group("frame");
    macro_rules! bench {
        ($name:expr, $xs:expr, $f:expr) => {
            g.bench_function($name, |b| {
                let mut k = 0usize;
                b.iter(|| {
                    k = (k + 1) & 1023;
                    black_box($f(&$xs[k]))
                })
            });
        };
    }
    bench!("underwater/generated", auv_x, |x| UnderwaterVehicle.frame(x));
    bench!("underwater/closed_form", auv_x, auv_closed_form);
    bench!("underwater/num_dual", auv_x, |x: &SVector<f64, 6>| {
        ad::oracle_frame(&UnderwaterVehicle, &UnderwaterVehicle::FRAME, &(*x).into())
    });
    bench!("underwater/finite_differences", auv_x, |x| finite_difference_frame(
        &UnderwaterVehicle,
        x
    ));
    bench!("car/generated", car_x, |x| FrontWheelCar.frame(x));
    bench!("car/closed_form", car_x, car_closed_form);
    bench!("car/num_dual", car_x, |x: &SVector<f64, 4>| {
        ad::oracle_frame(&FrontWheelCar, &FrontWheelCar::FRAME, &(*x).into())
    });
    bench!("car/finite_differences", car_x, |x| finite_difference_frame(&FrontWheelCar, x));
    g.finish();
}

fn control_benches(c: &mut Criterion) {
    let auv = scenarios::underwater_controller(10.0, 0.1).expect("valid");
    let car = scenarios::car_controller_valid(15.0, 0.5).expect("valid");
    let auv_x = states::<6>(1024, 1.2);
    let car_x = states::<4>(1024, 3.0);
    let mut g = c.benchmark_group("control_law");
    g.bench_function("underwater/u(t,x)", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(auv.inputs(k as f64 * 1e-3, &auv_x[k]))
        })
    });
    // The pi_eps task: a sample per period (frame and solve), then only the oscillators.
    g.bench_function("underwater/sample(t_j,x)", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(auv.sample(0.0, &auv_x[k]).map(|s| *s.coefficients()))
        })
    });
    let held = auv.sample(0.0, &auv_x[0]).expect("regular");
    g.bench_function("underwater/Sample::inputs(t)", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(held.inputs(k as f64 * 1e-4))
        })
    });
    g.bench_function("car/u(t,x)", |b| {
        let mut k = 0usize;
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(car.inputs(k as f64 * 1e-3, &car_x[k]))
        })
    });
    g.finish();
}

fn closed_loop_benches(c: &mut Criterion) {
    let mut g = c.benchmark_group("closed_loop_fig1a_10s");
    g.sample_size(20);
    let continuous = scenarios::underwater_controller(10.0, 0.1).expect("valid");
    let sampled = scenarios::underwater_controller(10.0, 0.02).expect("valid");
    for (name, ctrl, feedback) in [
        ("continuous_eps0.1", &continuous, Feedback::Continuous),
        ("sampled_eps0.02", &sampled, Feedback::Sampled),
    ] {
        for (iname, integrator) in [
            ("rk4", Integrator::rk4()),
            ("dopri5_rtol1e-8", Integrator::dormand_prince(1e-8, 1e-10)),
        ] {
            g.bench_function(format!("{name}/{iname}"), |b| {
                b.iter(|| {
                    ctrl.simulate(scenarios::underwater_x0(), 10.0)
                        .drift(scenarios::underwater_drift_1a)
                        .domain(scenarios::underwater_domain)
                        .feedback(feedback)
                        .integrator(integrator)
                        .run()
                        .map(|t| t.final_error())
                })
            });
        }
    }
    g.finish();
}

/// What the emitter's alternative to symbolic block inverses would produce for the vehicle:
/// the same blocks (rows 0..3 with columns 5, 4, 0; rows 4, 5 with columns 3, 2; row 3 with
/// column 1), each eliminated as straight-line code in a pivot order fixed at compile time
/// (no search), multiplying by reciprocal pivots, with the pivot magnitudes for the check.
#[inline]
fn auv_fixed_pivot_lu(f: &SMatrix<f64, 6, 6>, b: &SVector<f64, 6>) -> (SVector<f64, 6>, f64, f64) {
    let mut a = [0.0f64; 6];
    // 3 x 3 block, pivot order as stored.
    let m = |i: usize, j: usize| f[([0, 1, 2][i], [5, 4, 0][j])];
    let r0 = 1.0 / m(0, 0);
    let (l1, l2) = (m(1, 0) * r0, m(2, 0) * r0);
    let (m11, m12) = (m(1, 1) - l1 * m(0, 1), m(1, 2) - l1 * m(0, 2));
    let (m21, m22) = (m(2, 1) - l2 * m(0, 1), m(2, 2) - l2 * m(0, 2));
    let r1 = 1.0 / m11;
    let l21 = m21 * r1;
    let m22 = m22 - l21 * m12;
    let r2 = 1.0 / m22;
    let y0 = b[0];
    let y1 = b[1] - l1 * y0;
    let y2 = b[2] - l2 * y0 - l21 * y1;
    a[0] = y2 * r2;
    a[4] = (y1 - m12 * a[0]) * r1;
    a[5] = (y0 - m(0, 1) * a[4] - m(0, 2) * a[0]) * r0;
    let (p0, p1, p2) = (m(0, 0).abs(), m11.abs(), m22.abs());
    // 2 x 2 block: rows 4, 5, columns 3, 2.
    let r3 = 1.0 / f[(4, 3)];
    let l = f[(5, 3)] * r3;
    let u = f[(5, 2)] - l * f[(4, 2)];
    let r4 = 1.0 / u;
    let y3 = b[4];
    let y4 = b[5] - l * y3;
    a[2] = y4 * r4;
    a[3] = (y3 - f[(4, 2)] * a[2]) * r3;
    let (p3, p4) = (f[(4, 3)].abs(), u.abs());
    // Row 3: f2 = e4 and the couplings to f3, f4.
    a[1] = (b[3] - f[(3, 2)] * a[2] - f[(3, 3)] * a[3]) / f[(3, 1)];
    let p5 = f[(3, 1)].abs();
    let hi = p0.max(p1).max(p2).max(p3).max(p4).max(p5);
    let lo = p0.min(p1).min(p2).min(p3).min(p4).min(p5);
    (SVector::from(a), hi, lo)
}

/// One closed-loop right-hand side of Fig. 1a piece by piece: the general path (fields and
/// frame, the block LU, the oscillators, `drift + f(x) u`) against the emitted solve
/// (`solve_frame`: frame and solve in one straight-line function).
fn rhs_profile_benches(c: &mut Criterion) {
    let auv = scenarios::underwater_controller(10.0, 0.1).expect("valid");
    let xs = states::<6>(1024, 1.2);
    let frames: Vec<_> = xs.iter().map(|x| UnderwaterVehicle.fields_and_frame(x)).collect();
    let coefs: Vec<_> = xs
        .iter()
        .zip(&frames)
        .map(|(x, (_, f))| auv.coefficients_with_frame(0.0, x, f).expect("regular"))
        .collect();
    // The alternative solve must solve: same solution and pivot range as the emitted one.
    for x in &xs {
        let (a, hi, lo) = auv_fixed_pivot_lu(&UnderwaterVehicle.frame(x), &(-x));
        let (e, _, _) = UnderwaterVehicle.solve_frame(x, &(-x)).expect("specialised");
        assert!((a - e).norm() <= 1e-9 * (1.0 + e.norm()), "{a} vs {e}");
        assert!(hi >= lo && lo > 0.0);
    }
    let mut g = c.benchmark_group("rhs_profile_underwater");
    macro_rules! bench {
        ($name:expr, $f:expr) => {
            g.bench_function($name, |b| {
                let mut k = 0usize;
                b.iter(|| {
                    k = (k + 1) & 1023;
                    black_box($f(k))
                })
            });
        };
    }
    bench!("general/fields_and_frame", |k: usize| UnderwaterVehicle.fields_and_frame(&xs[k]));
    bench!("general/solve", |k: usize| auv.coefficients_with_frame(0.0, &xs[k], &frames[k].1));
    bench!("general/oscillators", |k: usize| auv
        .inputs_from_coefficients(k as f64 * 1e-3, &coefs[k]));
    bench!("general/control_rhs", |k: usize| {
        auv.control_rhs_general(k as f64 * 1e-3, &xs[k], &SVector::zeros())
    });
    bench!("general/rhs", |k: usize| {
        let x = &xs[k];
        let t = k as f64 * 1e-3;
        let (fields, frame) = UnderwaterVehicle.fields_and_frame(x);
        auv.coefficients_with_frame(t, x, &frame).map(|a| {
            scenarios::underwater_drift_1a(t, x) + fields * auv.inputs_from_coefficients(t, &a)
        })
    });
    bench!("emitted/solve_frame", |k: usize| UnderwaterVehicle.solve_frame(&xs[k], &(-xs[k])));
    bench!("alternative/frame_then_fixed_pivot_lu", |k: usize| {
        auv_fixed_pivot_lu(&UnderwaterVehicle.frame(&xs[k]), &(-xs[k]))
    });
    let fused = |k: usize| auv.control_rhs(k as f64 * 1e-3, &xs[k]);
    bench!("emitted/control_rhs", fused);
    bench!("emitted/oscillators_and_checks", |k: usize| {
        auv.inputs_from_coefficients(k as f64 * 1e-3, &coefs[k])
    });
    g.finish();
}

criterion_group!(benches, frame_benches, control_benches, closed_loop_benches, rhs_profile_benches);
criterion_main!(benches);
