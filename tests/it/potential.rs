//! Potentials (`#[liestab::potential]`) and the gradient-flow law
//! `a(x, t) = -Gamma F(x)^{-1} grad P(x, t)`: the emitted gradient against num-dual and finite
//! differences, the quadratic potential against the paper's law to the bit, obstacles avoided
//! at every recorded instant, a moving target followed with an error that shrinks with `eps`,
//! and the typed errors.

use liestab::models::{FrontWheelCar, Unicycle};
use liestab::nalgebra::SVector;
use liestab::{
    BuildError, ControlAffine, ControlError, Controller, ControllerBuilder, Feedback, Integrator,
    Potential, RunError, Trajectory,
};
use num_dual::{Dual64, DualNum};
use rand::{rngs::StdRng, Rng, SeedableRng};

/// A moving, parametrised potential using most of the DSL's functions.
#[liestab::potential(
    state = [x, y, theta],
    time = t,
    value = k * powi(x - cos(t), 2) / 2 + ln(1 + y * y) * exp(-t / tau) + sqrt(1 + theta * theta)
        + w / ((x - cx) * (x - cx) + (y - cy) * (y - cy) - r * r) + atan2(y, 2 + x * x),
)]
#[derive(Clone, Copy, Debug)]
struct Mixed {
    k: f64,
    tau: f64,
    w: f64,
    cx: f64,
    cy: f64,
    r: f64,
}

const MIXED: Mixed = Mixed { k: 1.5, tau: 2.0, w: 0.3, cx: 3.0, cy: -2.0, r: 0.5 };

/// `Mixed`'s value written by hand, in dual numbers.
fn mixed_by_hand(p: &Mixed, t: f64, x: [Dual64; 3]) -> Dual64 {
    let [x, y, th] = x;
    let dx = x - p.cx;
    let dy = y - p.cy;
    (x - t.cos()).powi(2) * (p.k / 2.0)
        + (y * y + 1.0).ln() * (-t / p.tau).exp()
        + (th * th + 1.0).sqrt()
        + (dx * dx + dy * dy - p.r * p.r).recip() * p.w
        + y.atan2(x * x + 2.0)
}

#[test]
fn the_emitted_gradient_equals_num_dual_and_finite_differences() {
    let mut rng = StdRng::seed_from_u64(29);
    for _ in 0..200 {
        let x: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.5..1.5));
        let t = rng.random_range(0.0..5.0);
        let xv = SVector::from(x);
        let value = MIXED.value(t, &xv);
        let by_hand = mixed_by_hand(&MIXED, t, x.map(Dual64::from)).re;
        assert!((value - by_hand).abs() <= 1e-13 * by_hand.abs().max(1.0), "{value} {by_hand}");
        let gradient = MIXED.gradient(t, &xv);
        for k in 0..3 {
            let seeded: [Dual64; 3] =
                std::array::from_fn(|i| Dual64::new(x[i], if i == k { 1.0 } else { 0.0 }));
            let dual = mixed_by_hand(&MIXED, t, seeded).eps;
            assert!(
                (gradient[k] - dual).abs() <= 1e-12 * dual.abs().max(1.0),
                "dP/dx{k} at {x:?}, t = {t}: emitted {} num-dual {dual}",
                gradient[k]
            );
            let h = 1e-6;
            let (mut up, mut down) = (xv, xv);
            up[k] += h;
            down[k] -= h;
            let fd = (MIXED.value(t, &up) - MIXED.value(t, &down)) / (2.0 * h);
            assert!((gradient[k] - fd).abs() <= 1e-6 * fd.abs().max(1.0), "{} {fd}", gradient[k]);
        }
    }
    // The same code in f32 agrees to f32's precision.
    let x32 = SVector::<f32, 3>::new(0.3, -0.7, 1.1);
    let g32 = MIXED.gradient(0.5f32, &x32);
    let g64 = MIXED.gradient(0.5, &x32.map(f64::from));
    for k in 0..3 {
        assert!((f64::from(g32[k]) - g64[k]).abs() <= 1e-5 * g64[k].abs().max(1.0));
    }
}

/// `|x - x*|^2 / 2` around the target `(a, b, c)`, written as a potential.
#[liestab::potential(
    state = [x, y, theta],
    value = ((x - a) * (x - a) + (y - b) * (y - b) + (theta - c) * (theta - c)) / 2,
)]
#[derive(Clone, Copy, Debug)]
struct Quadratic3 {
    a: f64,
    b: f64,
    c: f64,
}

/// The car's `|x - x*|^2 / 2`.
#[liestab::potential(
    state = [x, y, theta, phi],
    value = (powi(x - a, 2) + powi(y - b, 2) + powi(theta - c, 2) + powi(phi - d, 2)) / 2,
)]
#[derive(Clone, Copy, Debug)]
struct Quadratic4 {
    a: f64,
    b: f64,
    c: f64,
    d: f64,
}

/// The same run of a controller with and without the potential, to the bit.
fn same_runs<S, P, const N: usize, const M: usize>(
    plain: &ControllerBuilder<S, N, M>,
    potential: P,
    x0: SVector<f64, N>,
) where
    S: ControlAffine<N, M> + Clone,
    P: Potential<N>,
{
    let with = plain.clone().potential(potential).build().expect("builds");
    let plain = plain.clone().build().expect("builds");
    for feedback in [Feedback::Sampled, Feedback::Continuous] {
        let run = |c: &dyn Fn() -> Result<Trajectory<N, M>, RunError<N, M>>| c().expect("runs");
        let a = run(&|| plain.simulate(x0, 3.0).feedback(feedback).record_inputs(true).run());
        let b = run(&|| with.simulate(x0, 3.0).feedback(feedback).record_inputs(true).run());
        assert_eq!(a.times, b.times);
        assert_eq!(a.states, b.states, "{feedback:?}");
        assert_eq!(a.inputs, b.inputs, "{feedback:?}");
    }
    let x = x0.map(|v| v * 0.7 + 0.1);
    assert_eq!(plain.coefficients(0.3, &x), with.coefficients(0.3, &x));
}

#[test]
fn the_quadratic_potential_is_the_papers_law_to_the_bit() {
    let target = SVector::from([0.2, -0.1, 0.3]);
    let quadratic = Quadratic3 { a: 0.2, b: -0.1, c: 0.3 };
    let unicycle = Controller::builder(Unicycle { r: 0.5 }).target(target);
    let x0 = SVector::from([1.0, -0.5, 0.8]);
    same_runs(&unicycle, quadratic, x0);
    same_runs(&unicycle.clone().gamma(3.0).eps(0.2).input_limits([0.3, 1.0]), quadratic, x0);
    same_runs(&unicycle.clone().column_gains([1.0, 2.0, 0.5]), quadratic, x0);
    // The car's frame is solved by the emitted straight-line code (the fused path).
    const { assert!(<FrontWheelCar as ControlAffine<4, 2>>::FUSED) };
    let car = Controller::builder(FrontWheelCar).target(SVector::from([0.1, 0.2, -0.1, 0.05]));
    same_runs(&car, Quadratic4 { a: 0.1, b: 0.2, c: -0.1, d: 0.05 }, SVector::from([0.5; 4]));
    // In f32, through `Sample`.
    let plain = unicycle.clone().build_in::<f32>().expect("builds");
    let with = unicycle.potential(quadratic).build_in::<f32>().expect("builds");
    let x = SVector::<f32, 3>::new(0.9, -0.4, 0.7);
    let (a, b) = (plain.sample(0.0, &x).expect("samples"), with.sample(0.0, &x).expect("samples"));
    assert_eq!(a.coefficients(), b.coefficients());
    assert_eq!(a.inputs(0.037), b.inputs(0.037));
}

/// `P = (|p|^2 (1 + w / (|p - c|^2 - r^2)) + theta^2) / 2` for the position `p`: the distance
/// to the origin, with a barrier that grows without bound at the disc's edge (finite inside:
/// a sampled state must not step across) and vanishes at the target (the factor `|p|^2`), so
/// that the target stays the minimum.
#[liestab::potential(
    state = [x, y, theta],
    value = ((x * x + y * y) * (1 + w / ((x - cx) * (x - cx) + (y - cy) * (y - cy) - r * r))
        + theta * theta) / 2,
)]
#[derive(Clone, Copy, Debug)]
struct AroundDisc {
    w: f64,
    cx: f64,
    cy: f64,
    r: f64,
}

/// The same for the car, whose steering angle is the fourth state.
#[liestab::potential(
    state = [x, y, theta, phi],
    value = ((x * x + y * y) * (1 + w / ((x - cx) * (x - cx) + (y - cy) * (y - cy) - r * r))
        + theta * theta + phi * phi) / 2,
)]
#[derive(Clone, Copy, Debug)]
struct CarAroundDisc {
    w: f64,
    cx: f64,
    cy: f64,
    r: f64,
}

/// The smallest distance of the recorded positions to `(cx, cy)`.
fn closest<const N: usize, const M: usize>(run: &Trajectory<N, M>, cx: f64, cy: f64) -> f64 {
    run.states.iter().map(|s| (s[0] - cx).hypot(s[1] - cy)).fold(f64::INFINITY, f64::min)
}

/// Starts behind a disc of radius 0.3 centred at `(-1, 0)`, the target at the origin.
const STARTS: [[f64; 3]; 4] =
    [[-2.0, 0.3, 0.0], [-2.0, -0.4, 1.0], [-1.8, 0.6, -1.0], [-2.2, -0.2, 2.0]];

#[test]
fn a_unicycle_passes_a_disc_without_entering_it() {
    let disc = AroundDisc { w: 0.2, cx: -1.0, cy: 0.0, r: 0.3 };
    let template = Controller::builder(Unicycle { r: 1.0 }).eps(0.5).input_limits([0.5, 2.0]);
    let avoiding = template.clone().potential(disc).build().expect("builds");
    let plain = template.potential(AroundDisc { w: 0.0, ..disc }).build().expect("builds");
    let mut entered = 0;
    // README: the paper's law comes within these distances of the centre (to 10%).
    let plain_closest = [0.168, 0.158, 0.337, 0.031];
    for (x0, expected) in STARTS.into_iter().zip(plain_closest) {
        let simulate = |c: &Controller<_, 3, 2>| {
            c.simulate(SVector::from(x0), 200.0)
                .integrator(Integrator::rk4())
                .record_every(0.5 / 64.0)
                .run()
                .expect("runs")
        };
        let run = simulate(&avoiding);
        let gap = closest(&run, disc.cx, disc.cy);
        println!("from {x0:?}: closest {gap:.3}, final error {:.1e}", run.final_error());
        // Bounds fixed before the runs: 5 cm outside the disc at every recorded instant
        // (measured: 0.66 to 0.71 m from the centre), parked to 1e-5 (1.9e-6 at worst).
        assert!(gap > disc.r + 0.05, "from {x0:?}: came within {gap} of the centre");
        assert!(run.final_error() < 1e-5, "from {x0:?}: {}", run.final_error());
        assert!((0.66..0.72).contains(&gap), "README: 0.66 to 0.71 m, from {x0:?}: {gap}");
        let plain_gap = closest(&simulate(&plain), disc.cx, disc.cy);
        assert!((plain_gap / expected - 1.0).abs() < 0.1, "from {x0:?}: {plain_gap}");
        if plain_gap < disc.r {
            entered += 1;
        }
    }
    // Without the barrier the same law drives through the disc from most of these starts.
    assert!(entered >= 2, "only {entered} plain runs entered the disc");
}

#[test]
fn a_car_passes_a_disc_without_entering_it() {
    let disc = CarAroundDisc { w: 0.5, cx: -1.0, cy: 0.0, r: 0.3 };
    let car = Controller::builder(FrontWheelCar).eps(0.1).potential(disc).build().expect("builds");
    // From (-2, -0.4) heading 1 rad (`STARTS[1]`) every sampled state stays outside, but the
    // first periods' oscillations sweep to 3 cm of the centre: the excursion within a period,
    // which a barrier on the sampled states does not see (`state_excursions`).
    for [x, y, th] in [STARTS[0], [-2.0, -0.4, 0.0], STARTS[2], STARTS[3]] {
        let run = car
            .simulate(SVector::from([x, y, th, 0.0]), 100.0)
            .integrator(Integrator::rk4())
            .record_every(0.1 / 64.0)
            .run()
            .expect("runs");
        let gap = closest(&run, disc.cx, disc.cy);
        println!("from {:?}: closest {gap:.3}, final error {:.1e}", [x, y, th], run.final_error());
        // Measured: 0.41 to 0.68 m from the centre.
        assert!(gap > disc.r + 0.05, "from {x:?}: came within {gap} of the centre");
        assert!(run.final_error() < 1e-6, "from {x:?}: {}", run.final_error());
    }
}

/// `|x - x*(t)|^2 / 2` for a target running around a circle of radius `rho` at angular speed
/// `omega`, heading along the circle.
#[liestab::potential(
    state = [x, y, theta],
    time = t,
    value = (powi(x - rho * cos(omega * t), 2) + powi(y - rho * sin(omega * t), 2)
        + powi(theta - omega * t - pi / 2, 2)) / 2,
)]
#[derive(Clone, Copy, Debug)]
struct Circle {
    rho: f64,
    omega: f64,
}

#[test]
fn a_moving_potential_reads_the_time_on_every_path() {
    // At t = 1.3 the circle's potential is the quadratic around x*(1.3): the emitted solve, the
    // general LU, the fused right-hand side and the general one all read the same time.
    let (circle, t) = (Circle { rho: 1.0, omega: 0.5 }, 1.3);
    let w = circle.omega * t;
    let around = Quadratic3 { a: w.cos(), b: w.sin(), c: w + std::f64::consts::FRAC_PI_2 };
    let unicycle = Controller::builder(Unicycle { r: 1.0 });
    let moving = unicycle.clone().potential(circle).build().expect("builds");
    let frozen = unicycle.potential(around).build().expect("builds");
    let x = SVector::from([0.4, -0.3, 0.9]);
    let close = |a: SVector<f64, 3>, b: SVector<f64, 3>| {
        assert!((a - b).norm() <= 1e-13 * b.norm().max(1.0), "{a} against {b}");
    };
    close(moving.coefficients(t, &x).unwrap(), frozen.coefficients(t, &x).unwrap());
    close(moving.coefficients_general(t, &x).unwrap(), frozen.coefficients(t, &x).unwrap());
    close(moving.control_rhs(t, &x).unwrap(), frozen.control_rhs(t, &x).unwrap());
    let n = SVector::zeros();
    close(moving.control_rhs_general(t, &x, &n).unwrap(), frozen.control_rhs(t, &x).unwrap());
    // And the time matters: at t = 0 the target is elsewhere.
    let at_zero = moving.coefficients(0.0, &x).unwrap();
    assert!((at_zero - frozen.coefficients(t, &x).unwrap()).norm() > 0.1);
}

/// The largest distance to the moving target over `t in [5, 10]`.
fn tracking_error(eps: f64) -> f64 {
    let circle = Circle { rho: 1.0, omega: 0.5 };
    let c = Controller::builder(Unicycle { r: 1.0 })
        .eps(eps)
        .gamma(0.5 / eps)
        .potential(circle)
        .build()
        .expect("builds");
    let run = c
        .simulate(SVector::from([1.0, 0.0, std::f64::consts::FRAC_PI_2]), 10.0)
        .record_every(eps / 16.0)
        .run()
        .expect("runs");
    let target = |t: f64| {
        let w = circle.omega * t;
        SVector::from([w.cos(), w.sin(), w + std::f64::consts::FRAC_PI_2])
    };
    run.times
        .iter()
        .zip(&run.states)
        .filter(|(t, _)| **t >= 5.0)
        .map(|(t, x)| (x - target(*t)).norm())
        .fold(0.0, f64::max)
}

#[test]
fn a_moving_target_is_followed_with_an_error_that_shrinks_with_eps() {
    // At gamma eps = 1/2 the averaged lag is |xdot*| / gamma = 2 eps |xdot*|: first order.
    let errors: Vec<f64> = [0.2, 0.1, 0.05].into_iter().map(tracking_error).collect();
    println!("tracking errors at eps 0.2, 0.1, 0.05: {errors:?}");
    for pair in errors.windows(2) {
        let ratio = pair[1] / pair[0];
        assert!((0.35..0.7).contains(&ratio), "errors {errors:?}: ratio {ratio}");
    }
    // README's figures, to 10%.
    for (e, readme) in errors.iter().zip([0.29, 0.15, 0.073]) {
        assert!((e / readme - 1.0).abs() < 0.1, "{errors:?}");
    }
}

/// A logarithmic barrier: `P` is not defined inside the disc, so the gradient is NaN there.
#[liestab::potential(
    state = [x, y, theta],
    value = (x * x + y * y + theta * theta) / 2 - ln((x - 2) * (x - 2) + y * y - 0.25),
)]
#[derive(Clone, Copy, Debug)]
struct LogBarrier;

/// A potential over other names than the unicycle's.
#[liestab::potential(state = [px, py, heading], value = px * px + py * py + heading * heading)]
#[derive(Clone, Copy, Debug)]
struct OtherNames;

/// A potential whose gradient is infinite at the origin.
#[liestab::potential(state = [x, y, theta], value = sqrt(x * x + y * y) + 1 / theta)]
#[derive(Clone, Copy, Debug)]
struct PoleAtTarget;

#[test]
fn bad_potentials_are_typed_errors() {
    let unicycle = Controller::builder(Unicycle { r: 1.0 });
    let c = unicycle.clone().potential(LogBarrier).build().expect("builds");
    let inside = SVector::from([2.1, 0.0, 0.0]);
    let err = c.coefficients(0.0, &inside).expect_err("inside the disc");
    assert!(matches!(err, ControlError::NonFiniteGradient { .. }), "{err:?}");
    assert_eq!(
        err.to_string(),
        "the potential's gradient is not finite at t = 0, x = (2.1, 0, 0): the state is outside \
         the region where P is finite (inside an obstacle or beyond a barrier), P is not \
         differentiable there, or P overflows"
    );
    assert!(matches!(c.inputs(0.0, &inside), Err(ControlError::NonFiniteGradient { .. })));
    assert!(matches!(c.control_rhs(0.0, &inside), Err(ControlError::NonFiniteGradient { .. })));
    let err = unicycle.clone().potential(OtherNames).build().expect_err("other names");
    assert_eq!(
        err.to_string(),
        "the potential's state [px, py, heading] differs from the system's [x, y, theta]; \
         declare both with the same state variables in the same order"
    );
    let err = unicycle.potential(PoleAtTarget).build().expect_err("a pole");
    assert!(matches!(err, BuildError::NonFiniteGradientAtTarget { index: 0, .. }), "{err:?}");
    assert!(err.to_string().starts_with("the potential's gradient is not finite at the target"));
}

#[test]
fn the_descent_limit_shortens_the_descent_and_nothing_else() {
    let unicycle = Controller::builder(Unicycle { r: 0.5 });
    let plain = unicycle.clone().build().expect("builds");
    let limited = unicycle.clone().descent_limit(0.25).build().expect("builds");
    // a is linear in the descent direction without limits or shaping: a longer direction is
    // scaled to length 0.25, a shorter one is kept.
    let far = SVector::from([1.0, -2.0, 0.5]);
    let scale = 0.25 / far.norm();
    let (a, b) = (plain.coefficients(0.0, &far).unwrap(), limited.coefficients(0.0, &far).unwrap());
    assert!((b - a * scale).norm() <= 1e-12 * a.norm(), "{a} {b}");
    // The closed loop's fused right-hand side applies the same limit as `inputs`.
    let u = limited.inputs(0.03, &far).unwrap();
    let rhs = limited.control_rhs(0.03, &far).unwrap();
    let expected = limited.system().fields(&far) * u;
    assert!((rhs - expected).norm() <= 1e-12 * expected.norm(), "{rhs} {expected}");
    let near = SVector::from([0.1, -0.05, 0.02]);
    assert_eq!(plain.coefficients(0.0, &near), limited.coefficients(0.0, &near));
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err = unicycle.clone().descent_limit(bad).build().expect_err("refused");
        assert!(
            matches!(err, BuildError::InvalidParameter { name: "descent_limit", .. }),
            "{err:?}"
        );
    }
}

/// A steep slope: `grad P = (s, 0, 0)` everywhere.
#[liestab::potential(state = [x, y, theta], value = s * x)]
#[derive(Clone, Copy, Debug)]
struct Slope {
    s: f64,
}

#[test]
fn a_descent_too_long_for_its_norm_is_still_shortened() {
    // In f32 the norm of (1e20, 0, 0) overflows; the shortened direction must not become zero.
    let c = Controller::builder(Unicycle { r: 1.0 })
        .target(SVector::from([1.0, 0.0, 0.0]))
        .descent_limit(0.5)
        .potential(Slope { s: 1e20 })
        .build_in::<f32>()
        .expect("builds");
    let reference = Controller::builder(Unicycle { r: 1.0 })
        .target(SVector::from([1.0, 0.0, 0.0]))
        .build_in::<f32>()
        .expect("builds");
    // At the origin heading 0, x* - x = (1, 0, 0): the reference descends (0.5, 0, 0) scaled
    // by two.
    let x = SVector::<f32, 3>::zeros();
    let a = c.coefficients(0.0, &x).expect("finite");
    let expected = reference.coefficients(0.0, &x).expect("finite") * -0.5;
    assert!((a - expected).norm() <= 1e-6, "{a} against {expected}");
}

#[test]
fn a_descent_limit_keeps_steep_barrier_steps_short() {
    // Without input limits the gradient near the barrier makes long sampled steps: from some
    // starts the unicycle is thrown away (final errors 92 and 310 at eps 0.5) or across the
    // edge (0.24 m from the centre at eps 0.2). With the descent shortened to 0.5 every run
    // parks and stays 0.45 m or more from the centre (measured).
    let disc = AroundDisc { w: 0.2, cx: -1.0, cy: 0.0, r: 0.3 };
    for (eps, gamma) in [(0.5, 1.0), (0.2, 2.0)] {
        let template = Controller::builder(Unicycle { r: 1.0 }).eps(eps).gamma(gamma);
        let free = template.clone().potential(disc).build().expect("builds");
        let short = template.descent_limit(0.5).potential(disc).build().expect("builds");
        let mut failures = 0;
        for x0 in STARTS {
            let simulate = |c: &Controller<_, 3, 2>| {
                let run = c.simulate(SVector::from(x0), 100.0).integrator(Integrator::rk4());
                run.record_every(eps / 64.0).run().expect("runs")
            };
            let run = simulate(&free);
            if closest(&run, disc.cx, disc.cy) < disc.r || run.final_error() > 1e-6 {
                failures += 1;
            }
            let run = simulate(&short);
            let gap = closest(&run, disc.cx, disc.cy);
            assert!(gap > disc.r + 0.1, "eps {eps}, from {x0:?}: within {gap} of the centre");
            assert!(run.final_error() < 1e-6, "eps {eps}, from {x0:?}: {}", run.final_error());
        }
        assert!(failures >= 1, "eps {eps}: every run without the limit parked outside the disc");
    }
}
