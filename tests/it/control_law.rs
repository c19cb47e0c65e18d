//! The controller against the theory: one-period averaging, Theorem 1, Corollary 1, the
//! frequency rules, the integrators, and the typed errors.

use std::f64::consts::PI;

use liestab::integrate::rk4;
use liestab::models::{
    ChainedForm, FrontWheelCar, ThreeInputNilpotent, UnderwaterVehicle, Unicycle,
};
use liestab::nalgebra::SVector;
use liestab::{
    BuildError, ColumnFrequency, ControlAffine, ControlError, Controller, Diagnostic, Feedback,
    FrequencyError, Integrator, RunError, SettingsError, SimError,
};

/// `|x(eps) - x0 - eps F(x0) a| / eps` for one period with `a` frozen, no drift.
fn averaging_error<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    x0: SVector<f64, N>,
    a: SVector<f64, N>,
    steps: usize,
) -> f64 {
    let s = c.system().clone();
    let eps = c.eps();
    let f = |t: f64, x: &SVector<f64, N>| -> Result<SVector<f64, N>, ()> {
        Ok(s.fields(x) * c.inputs_from_coefficients(t, &a))
    };
    let x1 = rk4(f, 0.0, eps, x0, steps).expect("no error");
    (x1 - x0 - s.frame(&x0) * a * eps).norm() / eps
}

#[test]
fn car_one_period_displacement_converges_at_the_third_order_rate() {
    let x0 = SVector::from([0.3, -0.2, 0.4, 0.2]);
    let a = SVector::from([0.0, 0.0, 0.0, 1.0]);
    let errs: Vec<f64> = [1e-2, 1e-3, 1e-4]
        .iter()
        .map(|&eps| {
            let c = Controller::builder(FrontWheelCar)
                .eps(eps)
                .degree2_frequencies([7])
                .degree3_frequencies([(1, 4)])
                .build()
                .unwrap();
            averaging_error(&c, x0, a, 4000)
        })
        .collect();
    // About (eps |a|)^(1/3): a factor 10^(-1/3) = 0.46 per decade.
    for w in errs.windows(2) {
        let ratio = w[1] / w[0];
        assert!(ratio > 0.3 && ratio < 0.6, "errors {errs:?}");
    }
    assert!(errs[2] < 0.05, "errors {errs:?}");
}

#[test]
fn underwater_one_period_displacement_converges_at_the_second_order_rate() {
    let x0 = SVector::from([0.1, 0.2, -0.1, 0.4, 0.3, -0.5]);
    let a = SVector::from([0.3, -0.2, 0.1, 0.4, 1.0, -0.5]);
    let errs: Vec<f64> = [1e-2, 1e-3, 1e-4]
        .iter()
        .map(|&eps| {
            let c = Controller::builder(UnderwaterVehicle).eps(eps).build().unwrap();
            averaging_error(&c, x0, a, 2000)
        })
        .collect();
    // About eps^(1/2): a factor 0.32 per decade.
    for w in errs.windows(2) {
        let ratio = w[1] / w[0];
        assert!(ratio > 0.2 && ratio < 0.45, "errors {errs:?}");
    }
}

#[test]
fn nilpotent_system_one_period_displacement_is_exact() {
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.5, -0.4]);
    // One bracket at a time: with both, the linear growth of x3 under the first-order bracket
    // meets the oscillation of u3 and leaves an o(eps) term.
    for a in [SVector::from([0.0, 0.0, 0.0, 0.7, 0.0]), SVector::from([0.0, 0.0, 0.0, 0.0, -1.3])] {
        for eps in [0.5, 0.1] {
            let c = Controller::builder(ThreeInputNilpotent).eps(eps).build().unwrap();
            let err = averaging_error(&c, x0, a, 20000);
            assert!(err < 1e-9, "eps = {eps}, a = {a}: error / eps = {err:e}");
        }
    }
}

fn car_drift(d: f64) -> impl Fn(f64, &SVector<f64, 4>) -> SVector<f64, 4> {
    move |t: f64, _x: &SVector<f64, 4>| SVector::from([d * (3.0 * t).sin(), d, 0.0, 0.0])
}

/// Is `d` a sampling-condition note (`gamma eps >= 1`)?
fn is_sampling_note(d: &Diagnostic) -> bool {
    matches!(d, Diagnostic::SamplingConditionViolated { .. })
}

#[test]
fn theorem_1_sampled_feedback_is_practically_exponentially_stable() {
    // Theory: at the sampling instants t_j = j eps the period moves x by -gamma eps (x - x*) +
    // o(eps), so |x(t_j)| falls as (1 - gamma eps)^j = e^{-lambda t_j} with
    // lambda = -ln(1 - gamma eps) / eps = 1.026 down to the drift's offset (about d / gamma,
    // linear in d); between the samples the triple's oscillations add about (eps |a|)^(1/3),
    // so the envelope's radius shrinks about as the cube root of d (a factor 0.63 for d / 4).
    //
    // Every constant below was fixed beforehand from separate runs of this loop with
    // Dormand-Prince at rtol 1e-8 and 1e-11 and RK4 at 112 and 448 steps per period, which agree
    // to 1e-4 (recording 56 times per period). Measured, for d = 0.2, 0.05, 0.0125:
    // - max |x(t_j)| over t_j in [6, 12]: 0.2140, 0.05343, 0.01337 (1.07 d);
    // - max |x(t)| over t in [6, 12]: 0.5566, 0.3085, 0.1868 (ratios 0.554, 0.605);
    // - the smallest r with |x(t)| <= |x0| e^{-0.9 t} + r at every record: 0.556, 0.306, 0.185
    //   (at the samples: 0.214, 0.0530, 0.0132);
    // - with d = 0, |x(t_j)| falls at the rate 1.03 from 0.49 at t = 1 to 1.7e-5 at t = 11.
    const LAMBDA0: f64 = 0.9;
    // (drift bound d, bound on the samples' radius, bound on the envelope's radius)
    const LEVELS: [(f64, f64, f64); 3] =
        [(0.2, 0.26, 0.65), (0.05, 0.065, 0.37), (0.0125, 0.0163, 0.23)];
    let (gamma, eps) = (1.0, 0.05);
    let c = Controller::builder(FrontWheelCar)
        .gamma(gamma)
        .eps(eps)
        .degree2_frequencies([1])
        .degree3_frequencies([(2, 5)])
        .build()
        .unwrap();
    assert!(!c.violates_sampling_condition());
    let x0 = SVector::from([1.0, -0.8, 0.5, 0.3]);
    let e0 = x0.norm();
    let run = |d: f64, every: f64| {
        let tr = c
            .simulate(x0, 12.0)
            .drift(car_drift(d))
            .feedback(Feedback::Sampled)
            .integrator(Integrator::dormand_prince(1e-8, 1e-10))
            .record_every(every)
            .run()
            .unwrap();
        assert!(!tr.diagnostics.iter().any(is_sampling_note), "{:?}", tr.diagnostics);
        tr
    };
    let radius = |tr: &liestab::Trajectory<4, 2>| tr.max_error_after(6.0);
    let (mut sample_radii, mut radii) = (Vec::new(), Vec::new());
    for (d, sample_bound, bound) in LEVELS {
        // The theorem's estimate |x(t)| <= |x0| e^{-lambda t} + rho, at the samples and at every
        // record in between, with lambda and rho fixed above.
        let samples = run(d, eps);
        for (t, e) in samples.times.iter().zip(samples.errors()) {
            assert!(e <= e0 * (-LAMBDA0 * t).exp() + sample_bound, "d = {d}, sample t = {t}: {e}");
        }
        let fine = run(d, eps / 56.0);
        for (t, e) in fine.times.iter().zip(fine.errors()) {
            assert!(e <= e0 * (-LAMBDA0 * t).exp() + bound, "d = {d}, t = {t}: {e}");
        }
        let (rs, r) = (radius(&samples), radius(&fine));
        assert!(rs <= sample_bound && rs >= 0.8 * d, "d = {d}: samples' radius {rs}");
        assert!(r <= bound, "d = {d}: radius {r}");
        sample_radii.push(rs);
        radii.push(r);
    }
    // Drift scaling, a factor 4 per level: linear at the samples, about a cube root in between.
    for w in sample_radii.windows(2) {
        let ratio = w[1] / w[0];
        assert!(ratio > 0.2 && ratio < 0.3, "samples' radii {sample_radii:?}");
    }
    for w in radii.windows(2) {
        let ratio = w[1] / w[0];
        assert!(ratio > 0.45 && ratio < 0.7, "radii {radii:?}");
    }
    // Without drift the samples decay at the theory's rate, to zero.
    let samples = run(0.0, eps);
    let pts: Vec<(f64, f64)> = samples
        .times
        .iter()
        .zip(samples.errors())
        .filter(|(t, _)| **t >= 1.0 && **t <= 11.0)
        .map(|(t, e)| (*t, e.ln()))
        .collect();
    let n = pts.len() as f64;
    let (mt, my) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| (a + t / n, b + y / n));
    let slope = pts.iter().map(|(t, y)| (t - mt) * (y - my)).sum::<f64>()
        / pts.iter().map(|(t, _)| (t - mt).powi(2)).sum::<f64>();
    let lambda = -(1.0 - gamma * eps).ln() / eps;
    assert!((-slope / lambda - 1.0).abs() < 0.1, "rate {} against {lambda}", -slope);
    for (t, e) in samples.times.iter().zip(samples.errors()) {
        assert!(e <= e0 * (-LAMBDA0 * t).exp() + 1e-12, "d = 0, sample t = {t}: {e}");
    }
}

#[test]
fn corollary_1_cubic_drift_goes_to_zero() {
    let c = Controller::builder(FrontWheelCar).gamma(1.0).eps(0.05).build().unwrap();
    let x0 = SVector::from([0.5, -0.4, 0.3, 0.2]);
    let cubic = |t: f64, x: &SVector<f64, 4>| {
        SVector::from([0.0, x[0].powi(3), x[1].powi(3) * t.sin(), 0.0])
    };
    let tr = c
        .simulate(x0, 15.0)
        .drift(cubic)
        .feedback(Feedback::Sampled)
        .integrator(Integrator::Rk4 { steps_per_period: None })
        .run()
        .unwrap();
    let lambda = tr.decay_rate().expect("fit");
    assert!(lambda > 0.2, "lambda = {lambda}");
    // No plateau: the envelope keeps falling by a factor exp(-lambda dt).
    let (early, late) = (tr.max_error_after(5.0), tr.max_error_after(10.0));
    assert!(late < 0.3 * early, "max after 5 s {early}, after 10 s {late}");
    assert!(tr.final_error() < 1e-2 * x0.norm(), "final error {}", tr.final_error());
}

#[test]
fn paper_and_corrected_car_frequencies() {
    let build = |k, k1, k2| {
        Controller::builder(FrontWheelCar)
            .degree2_frequencies([k])
            .degree3_frequencies([(k1, k2)])
            .build()
    };
    let e = build(7, 3, 1).unwrap_err();
    assert!(
        matches!(
            &e,
            BuildError::Frequency(FrequencyError::NotPositive { name: "kappa4", value: -2, .. })
        ),
        "{e}"
    );
    assert!(e
        .to_string()
        .contains("kappa4 = -2 is not positive for column [[drive, steer], drive]"));
    let e = build(7, 1, 3).unwrap_err();
    // The message names the relation first; a hint (the nearest valid choice) may follow.
    assert!(
        e.to_string().starts_with(
            "resonance of order 3: 2*kappa1 = kappa4 for column [[drive, steer], drive] (2*1 = 2)"
        ),
        "{e}"
    );
    let c = build(7, 1, 4).unwrap();
    assert_eq!(c.frequencies()[3], ColumnFrequency::Degree3(1, 4));
    // The unchecked path reproduces the paper's values.
    let paper = Controller::builder(FrontWheelCar)
        .degree2_frequencies([7])
        .degree3_frequencies([(3, 1)])
        .unchecked_frequencies()
        .build()
        .unwrap();
    assert_eq!(paper.frequencies()[3], ColumnFrequency::Degree3(3, 1));
}

#[test]
fn automatic_frequencies_are_valid_for_every_model() {
    fn check<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(s: S) {
        let c = Controller::builder(s.clone()).build().expect("automatic choice is valid");
        let f = *c.frequencies();
        let f: Vec<ColumnFrequency> = f.to_vec();
        let pairs: Vec<u32> = f
            .iter()
            .filter_map(|f| match *f {
                ColumnFrequency::Degree2(k) => Some(k),
                _ => None,
            })
            .collect();
        let triples: Vec<(u32, u32)> = f
            .iter()
            .filter_map(|f| match *f {
                ColumnFrequency::Degree3(a, b) => Some((a, b)),
                _ => None,
            })
            .collect();
        // Giving the same values explicitly passes the checked path.
        Controller::builder(s)
            .degree2_frequencies(pairs)
            .degree3_frequencies(triples)
            .build()
            .unwrap();
    }
    check(FrontWheelCar);
    check(UnderwaterVehicle);
    check(Unicycle { r: 1.0 });
    check(ChainedForm);
    check(ThreeInputNilpotent);
}

#[test]
fn invalid_parameters_are_build_errors() {
    let e = Controller::builder(FrontWheelCar).eps(0.0).build().unwrap_err();
    assert_eq!(e.to_string(), "invalid parameter eps = 0: it must be positive and finite");
    let e = Controller::builder(FrontWheelCar).gamma(-1.0).build().unwrap_err();
    assert_eq!(e, BuildError::InvalidParameter { name: "gamma", value: -1.0 });
    let e = Controller::builder(FrontWheelCar)
        .target(SVector::from([0.0, f64::NAN, 0.0, 0.0]))
        .build()
        .unwrap_err();
    assert!(matches!(e, BuildError::NonFiniteTarget { index: 1, .. }));
    let e = Controller::builder(FrontWheelCar).degree2_frequencies([1, 2]).build().unwrap_err();
    assert_eq!(
        e.to_string(),
        "degree-2 brackets: the frame has 1 such column(s) but 2 value(s) were given"
    );
    let c = Controller::builder(FrontWheelCar).build().unwrap();
    let e = c
        .simulate(SVector::zeros(), -1.0)
        .feedback(Feedback::Continuous)
        .integrator(Integrator::Rk4 { steps_per_period: None })
        .run()
        .unwrap_err();
    assert!(matches!(e, RunError::Invalid(SettingsError { name: "t_end", .. })), "{e}");
}

#[test]
fn singular_frame_is_a_typed_error_with_time_state_and_condition() {
    let c = Controller::builder(UnderwaterVehicle).max_condition(1e6).build().unwrap();
    let x = SVector::from([0.0, 0.0, 0.0, 0.1, PI / 2.0 - 1e-9, 0.0]);
    match c.coefficients(1.5, &x) {
        Err(ControlError::SingularFrame { t, x: at, condition, max_condition }) => {
            assert_eq!(max_condition, 1e6);
            assert_eq!(t, 1.5);
            assert_eq!(at, x);
            assert!(condition > 1e6, "{condition}");
        }
        other => panic!("expected a singular frame, got {other:?}"),
    }
    let e = c.coefficients(0.0, &SVector::from([f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0])).unwrap_err();
    assert!(matches!(e, ControlError::NonFiniteState { .. }));
}

#[test]
fn leaving_the_domain_keeps_the_trajectory_and_the_last_good_state() {
    // Sampled feedback with the paper's gamma * eps = 1 diverges (see the notes).
    let c = Controller::builder(UnderwaterVehicle)
        .gamma(10.0)
        .eps(0.1)
        .degree2_frequencies([1, 2])
        .build()
        .unwrap();
    let x0 = SVector::from([5.0, 10.0, 10.0, 1.5 * PI, PI / 4.0, -PI]);
    let sim = c
        .simulate(x0, 10.0)
        .feedback(Feedback::Sampled)
        .integrator(Integrator::Rk4 { steps_per_period: None })
        .domain(|x: &SVector<f64, 6>| x[4].abs() < PI / 2.0);
    assert_eq!(sim.diagnostics(), [Diagnostic::SamplingConditionViolated { gamma_eps: 1.0 }]);
    let e = sim.run().unwrap_err();
    let (t, x) = e.sim_error().expect("ran").last_good();
    assert!(matches!(e.sim_error(), Some(SimError::LeftDomain { .. })), "{e}");
    assert!(x[4].abs() < PI / 2.0 && t > 0.0 && t < 10.0);
    let tr = e.trajectory().expect("trajectory so far");
    assert!(!tr.times.is_empty() && *tr.times.last().unwrap() <= t);
    assert_eq!(tr.diagnostics.len(), 1);
}

#[test]
fn rk4_and_dormand_prince_agree_on_a_closed_loop() {
    let c = Controller::builder(Unicycle { r: 0.5 }).gamma(1.0).eps(0.1).build().unwrap();
    let x0 = SVector::from([1.0, -1.0, 0.5]);
    let drift = |t: f64, _x: &SVector<f64, 3>| SVector::from([0.1 * t.sin(), 0.05, 0.0]);
    for feedback in [Feedback::Sampled, Feedback::Continuous] {
        let rk = c
            .simulate(x0, 3.0)
            .drift(drift)
            .feedback(feedback)
            .integrator(Integrator::Rk4 { steps_per_period: Some(400) })
            .run()
            .unwrap();
        let dp = c
            .simulate(x0, 3.0)
            .drift(drift)
            .feedback(feedback)
            .integrator(Integrator::dormand_prince(1e-10, 1e-12))
            .run()
            .unwrap();
        assert_eq!(rk.times.len(), dp.times.len());
        for ((t1, a), (t2, b)) in
            rk.times.iter().zip(&rk.states).zip(dp.times.iter().zip(&dp.states))
        {
            assert!((t1 - t2).abs() < 1e-9);
            assert!((a - b).norm() < 1e-5, "{feedback:?} at t = {t1}: {}", (a - b).norm());
        }
    }
}

#[test]
fn rk4_shows_order_four_on_the_sampled_closed_loop() {
    let c = Controller::builder(Unicycle { r: 0.5 }).gamma(1.0).eps(0.1).build().unwrap();
    let x0 = SVector::from([1.0, -1.0, 0.5]);
    let run = |steps| {
        let tr = c
            .simulate(x0, 1.0)
            .feedback(Feedback::Sampled)
            .integrator(Integrator::Rk4 { steps_per_period: Some(steps) })
            .run()
            .unwrap();
        *tr.states.last().unwrap()
    };
    let reference = run(3200);
    let errs: Vec<f64> = [20, 40, 80].iter().map(|&s| (run(s) - reference).norm()).collect();
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((order - 4.0).abs() < 0.3, "observed order {order}: {errs:?}");
    }
}

#[test]
fn recorded_inputs_follow_the_control_law() {
    let c = Controller::builder(ChainedForm).gamma(2.0).eps(0.2).build().unwrap();
    let x0 = SVector::from([0.5, 0.1, -0.2, 0.3]);
    let tr = c
        .simulate(x0, 1.0)
        .feedback(Feedback::Continuous)
        .integrator(Integrator::Rk4 { steps_per_period: None })
        .record_inputs(true)
        .record_every(0.05)
        .run()
        .unwrap();
    assert_eq!(tr.inputs.len(), tr.times.len());
    // The law written out for the frame (f1, f2, [f1, f2], [[f1, f2], f1]), with `a` from
    // nalgebra's inverse: independent of how the controller computes and records them.
    let [_, _, ColumnFrequency::Degree2(kappa), ColumnFrequency::Degree3(k1, k2)] =
        *c.frequencies()
    else {
        panic!("frequencies {:?}", c.frequencies())
    };
    let (gamma, eps) = (2.0, 0.2);
    let s = c.system();
    for ((&t, x), u) in tr.times.iter().zip(&tr.states).zip(&tr.inputs) {
        let a = s.frame(x).try_inverse().expect("regular frame") * x * (-gamma);
        let (k, k1, k2) = (kappa as f64, k1 as f64, k2 as f64);
        let (w, w1, w2) = (2.0 * PI * k / eps, 2.0 * PI * k1 / eps, 2.0 * PI * k2 / eps);
        let amp = 2.0 * (PI * k * a[2].abs() / eps).sqrt();
        let c3 = 2.0 * (2.0 * PI * PI * (k1 + k2) * (k2 - k1) * a[3] / (eps * eps)).cbrt();
        let u1 = a[0]
            + amp * a[2].signum() * (w * t).cos()
            + c3 * (w1 * t).cos() * (1.0 + (w2 * t).sin());
        let u2 = a[1] + amp * (w * t).sin() + c3 * (w2 * t).sin();
        for (got, want) in u.iter().zip([u1, u2]) {
            assert!((got - want).abs() <= 1e-9 * (1.0 + want.abs()), "t = {t}: {u} vs {u1}, {u2}");
        }
    }
    let mut csv = Vec::new();
    tr.write_csv(&mut csv).unwrap();
    let header = String::from_utf8(csv).unwrap().lines().next().unwrap().to_string();
    assert_eq!(header, "t,x1,x2,x3,x4,error,u_f1,u_f2");
}

#[test]
fn the_final_state_is_recorded_at_t_end() {
    let c = Controller::builder(ChainedForm).gamma(1.0).eps(0.1).build().unwrap();
    let x0 = SVector::from([0.5, 0.1, -0.2, 0.3]);
    for integrator in
        [Integrator::Rk4 { steps_per_period: None }, Integrator::dormand_prince(1e-8, 1e-10)]
    {
        for feedback in [Feedback::Continuous, Feedback::Sampled] {
            let tr = c
                .simulate(x0, 1.03)
                .record_every(0.07)
                .integrator(integrator)
                .feedback(feedback)
                .run()
                .unwrap();
            let t_last = *tr.times.last().unwrap();
            assert!((t_last - 1.03).abs() < 1e-9, "{integrator:?}: last record at {t_last}");
            assert!(tr.times.windows(2).all(|w| w[1] > w[0]), "times increase");
        }
    }
}
