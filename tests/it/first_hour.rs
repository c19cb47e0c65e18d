//! A new user's first hour, through the public API: systems liestab does not ship in its
//! examples' scenarios, default settings, verdicts, half-given frequencies, a frame singular at
//! the target, and the messages a user reads.

use liestab::models::{Hovercraft, RollingPenny};
use liestab::nalgebra::SVector;
use liestab::{
    BuildError, ColumnFrequency, ControlAffine, Controller, Diagnostic, Feedback, FrequencyError,
    Verdict,
};

fn penny() -> RollingPenny {
    RollingPenny { r: 0.5 }
}

fn penny_x0() -> SVector<f64, 4> {
    SVector::from([0.5, -0.5, 0.5, 0.5])
}

#[test]
fn the_penny_converges_with_default_settings() {
    let c = Controller::builder(penny()).build().unwrap();
    assert_eq!(c.frequencies()[2..], [ColumnFrequency::Degree2(1), ColumnFrequency::Degree3(2, 5)]);
    let tr = c.simulate(penny_x0(), 20.0).run().unwrap();
    assert!(tr.final_error() < 1e-8, "final |x| = {}", tr.final_error());
    assert!(tr.verdict().converged(), "{}", tr.verdict());
    assert_eq!(tr.diagnostics, [Diagnostic::Verdict(tr.verdict())]);
}

#[test]
fn continuous_feedback_has_no_guarantee() {
    // The counter-example of the `Feedback` docs: the same loop with u = h(t, x(t)).
    let c = Controller::builder(penny()).build().unwrap();
    let tr = c.simulate(penny_x0(), 10.0).feedback(Feedback::Continuous).run().unwrap();
    let e5 = tr.errors()[tr.times.iter().position(|t| (t - 5.0).abs() < 1e-9).unwrap()];
    // SciPy DOP853 at rtol 1e-10, atol 1e-12: |x(5)| = 43, |x(10)| = 46 (43.2 and 46.2 from
    // `python3 bench/reference/first_hour.py`, see bench/reference/README.md).
    assert!((e5 - 43.0).abs() < 1.0, "|x(5)| = {e5}");
    assert!((tr.final_error() - 46.0).abs() < 1.0, "|x(10)| = {}", tr.final_error());
    let v = tr.verdict();
    assert!(v.diverged(), "{v}");
    assert_eq!(tr.diagnostics.last(), Some(&Diagnostic::Verdict(v)));
    assert!(v.to_string().starts_with("diverged: |x - x*| went from 1.000e0 to 4.6"), "{v}");
}

#[test]
fn a_diverging_sampled_run_says_so() {
    // gamma * eps = 2 breaks the theorem's eps < 1 / gamma.
    let c = Controller::builder(penny()).gamma(20.0).eps(0.1).build().unwrap();
    let tr = c.simulate(penny_x0(), 10.0).run().unwrap();
    assert!(tr.final_error() > 1.0, "final |x| = {}", tr.final_error());
    assert_eq!(
        tr.diagnostics,
        [
            Diagnostic::SamplingConditionViolated { gamma_eps: 2.0 },
            Diagnostic::Verdict(tr.verdict())
        ]
    );
    assert!(tr.verdict().diverged(), "{}", tr.verdict());
}

#[test]
fn a_bounded_drift_settles_in_a_neighbourhood() {
    let c = Controller::builder(penny()).build().unwrap();
    let drift = |t: f64, _x: &SVector<f64, 4>| SVector::from([0.05 * t.sin(), 0.02, 0.0, 0.0]);
    let tr = c.simulate(penny_x0(), 20.0).drift(drift).run().unwrap();
    match tr.verdict() {
        Verdict::Settled { radius, initial_error } => {
            assert_eq!(initial_error, 1.0);
            assert_eq!(radius, tr.practical_radius());
            assert!(radius < 0.5 * initial_error, "radius {radius}");
        }
        v => panic!("expected a neighbourhood, got {v}"),
    }
}

#[test]
fn half_given_frequencies_are_completed_around_the_given_ones() {
    // Only the triple given: the pair's kappa avoids kappa1 = 1 (the old error: "kappa of
    // [roll, steer] = kappa1 of [[roll, steer], steer] (1 = 1)").
    let c = Controller::builder(penny()).degree3_frequencies([(1, 4)]).build().unwrap();
    assert_eq!(c.frequencies()[2..], [ColumnFrequency::Degree2(2), ColumnFrequency::Degree3(1, 4)]);
    // Only the pair given: the triple is the smallest valid one beside kappa = 7 (the
    // automatic (2, 5) clashed with the old automatic kappa3 = 7 of the pair ... and (1, 4) is
    // free now that kappa1 = 1 is not taken by the pair).
    let c = Controller::builder(penny()).degree2_frequencies([7]).build().unwrap();
    assert_eq!(c.frequencies()[3], ColumnFrequency::Degree3(1, 4));
    // kappa = 3 clashes with kappa4 = 5 - 2 of the automatic (2, 5): the next candidate.
    let c = Controller::builder(penny()).degree2_frequencies([3]).build().unwrap();
    assert_eq!(c.frequencies()[3], ColumnFrequency::Degree3(1, 5));
    let tr = c.simulate(penny_x0(), 20.0).run().unwrap();
    assert!(tr.verdict().converged(), "{}", tr.verdict());
}

#[test]
fn frequency_errors_name_the_nearest_valid_choice_and_the_automatic_columns() {
    let e = Controller::builder(penny()).degree3_frequencies([(1, 3)]).build().unwrap_err();
    assert_eq!(
        e.to_string(),
        "resonance of order 3: 2*kappa1 = kappa4 for column [[roll, steer], steer] (2*1 = 2); \
         here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1; nearest valid choice: kappa1 = 1, kappa2 = 4 for column [[roll, steer], steer] (all \
         other values were given; [roll, steer] not given, chosen automatically around them)"
    );
    let e = Controller::builder(penny())
        .degree2_frequencies([5])
        .degree3_frequencies([(1, 4)])
        .build()
        .unwrap_err();
    assert_eq!(
        e.to_string(),
        "frequencies must be pairwise distinct: kappa of [roll, steer] = kappa3 of [[roll, \
         steer], steer] (5 = 5); here kappa3 = kappa1 + kappa2 and kappa4 = kappa2 - kappa1; \
         nearest valid choice: kappa = 6 for column [roll, \
         steer]"
    );
    let e = Controller::builder(penny()).degree3_frequencies([(1, u32::MAX)]).build().unwrap_err();
    assert!(
        matches!(
            &e,
            BuildError::Frequency(FrequencyError::TooLarge { name: "kappa2", max: 10_000, .. })
        ),
        "{e}"
    );
}

/// A field that vanishes on `x = 0` makes `F` singular at the origin.
#[liestab::system(
    state = [x, y, z],
    fields = { a: [1, 0, 0], c: [0, 1, 0], b: [0, 0, x] },
    frame = [a, c, b],
)]
#[derive(Clone, Copy, Debug)]
struct VanishingAtOrigin;

#[test]
fn a_frame_singular_at_the_target_is_refused() {
    let e = Controller::builder(VanishingAtOrigin).build().unwrap_err();
    assert!(matches!(&e, BuildError::SingularAtTarget { condition, .. } if *condition > 1e10));
    assert!(
        e.to_string()
            .starts_with("the frame F(x) is singular at the target x* = 0 (condition estimate "),
        "{e}"
    );
    // The macro saw that the written frame is singular at the origin and what `auto` picks.
    assert!(
        e.to_string().ends_with(
            "choose other frame columns or another target; `frame = auto` would choose `frame = \
             [a, c, [a, b]]`"
        ),
        "{e}"
    );
    // Elsewhere the frame is regular, so another target is accepted.
    let c = Controller::builder(VanishingAtOrigin).target(SVector::from([1.0, 0.0, 0.0])).build();
    assert!(c.is_ok());
}

#[test]
fn a_hovercraft_parks_at_a_non_zero_target() {
    let target = SVector::from([1.0, 2.0, 0.5]);
    let c = Controller::builder(Hovercraft).target(target).build().unwrap();
    let tr = c.simulate(SVector::zeros(), 20.0).run().unwrap();
    assert!(tr.verdict().converged(), "{}", tr.verdict());
    assert!((tr.states.last().unwrap() - target).norm() < 1e-6);
}

#[test]
fn drift_closures_need_no_type_annotations() {
    let c = Controller::builder(Hovercraft).build().unwrap();
    let tr = c
        .simulate(SVector::from([0.3, 0.2, 0.1]), 1.0)
        .drift(|t, x| SVector::from([0.01 * t.sin(), 0.01 * x[0], 0.0]))
        .domain(|x| x.norm() < 10.0)
        .run()
        .unwrap();
    assert!(tr.final_error() < 0.36);
}

#[test]
fn states_in_messages_are_written_as_tuples() {
    let c = Controller::builder(Hovercraft).build().unwrap();
    let e = c.coefficients(0.5, &SVector::from([0.0, 1.0, f64::NAN])).unwrap_err();
    assert_eq!(e.to_string(), "the state is not finite at t = 0.5: x = (0, 1, NaN)");
}

#[test]
fn the_readme_example_runs_in_the_safe_mode() {
    use liestab::models::FrontWheelCar;
    let controller = Controller::builder(FrontWheelCar)
        .gamma(1.0)
        .eps(0.05)
        .degree2_frequencies([7])
        .degree3_frequencies([(1, 4)])
        .build()
        .unwrap();
    let trajectory = controller
        .simulate(SVector::from([1.0, -0.8, 0.5, 0.3]), 12.0)
        .drift(|t, _x| SVector::from([0.05 * t.sin(), 0.0, 0.0, 0.0]))
        .run()
        .unwrap();
    assert_eq!(trajectory.diagnostics.len(), 1, "only the verdict: {:?}", trajectory.diagnostics);
    match trajectory.verdict() {
        Verdict::Settled { radius, .. } => assert!(radius < 0.2, "radius {radius}"),
        v => panic!("{v}"),
    }
}

#[test]
fn unchecked_frequencies_choose_the_rest_around_the_given_ones() {
    use liestab::models::FrontWheelCar;
    // kappa = 2 given: the automatic triple must not take kappa1 = 2 (the checked (2, 5)).
    let c = Controller::builder(FrontWheelCar)
        .degree2_frequencies([2])
        .unchecked_frequencies()
        .build()
        .unwrap();
    let ColumnFrequency::Degree3(k1, k2) = c.frequencies()[3] else { panic!("a triple") };
    assert!(![k1, k2, k1 + k2, k2 - k1].contains(&2), "{k1}, {k2}");
}

#[test]
fn a_control_task_with_samples_reproduces_the_sampled_simulation() {
    use liestab::integrate::rk4_step;
    // The firmware's loop: sample at t_j, then only the oscillators until t_j + eps.
    let c = Controller::builder(penny()).build().unwrap();
    let (eps, per) = (c.eps(), 80);
    let h = eps / per as f64;
    let mut x = penny_x0();
    for j in 0..20 {
        let s = c.sample(j as f64 * eps, &x).unwrap();
        assert_eq!(s.next_time(), s.time() + eps);
        for k in 0..per {
            let t = s.time() + k as f64 * h;
            let mut f = |t: f64, y: &SVector<f64, 4>| -> Result<_, ()> {
                Ok(c.system().fields(y) * s.inputs(t))
            };
            x = rk4_step(&mut f, t, &x, h).unwrap();
        }
    }
    let tr = c
        .simulate(penny_x0(), 2.0)
        .integrator(liestab::Integrator::Rk4 { steps_per_period: Some(per) })
        .run()
        .unwrap();
    let (_, last) = tr.last().unwrap();
    assert!((last - x).norm() < 1e-12, "{} vs {}", last, x);
}
