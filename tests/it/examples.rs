//! Each example's scenario with the example's settings, asserting the figures that README.md
//! and the example's output state (measured with the default integrator, Dormand-Prince at
//! rtol 1e-10, and confirmed by a run with tolerances 100x tighter).

use liestab_tests::scenarios;

use liestab::models::RollingPenny;
use liestab::nalgebra::SVector;
use liestab::{Controller, Feedback, Integrator, SimError, Verdict};
use scenarios::*;

/// Asserts `value` within `rel` (relative) of `expected`.
fn near(what: &str, value: f64, expected: f64, rel: f64) {
    assert!((value / expected - 1.0).abs() < rel, "{what}: {value}, README says {expected}");
}

#[test]
fn underwater_fig_1a_settles_near_the_origin() {
    let c = underwater_controller(10.0, 0.1).unwrap();
    let tr = underwater_fig1(&c, underwater_drift_1a).run().unwrap();
    near("final |x|", tr.final_error(), 0.5129, 1e-3);
    near("max |x| over the last half", tr.practical_radius(), 1.177, 1e-2);
    assert!(matches!(tr.verdict(), Verdict::Settled { .. }), "{}", tr.verdict());
}

#[test]
fn underwater_fig_1b_converges_to_the_origin() {
    let c = underwater_controller(10.0, 0.1).unwrap();
    let tr = underwater_fig1(&c, underwater_drift_1b).run().unwrap();
    // README: about 1e-6 at t = 10 (5.6e-7 at rtol 1e-12; the tail amplifies rounding).
    assert!(tr.final_error() < 3e-6, "{}", tr.final_error());
    assert!(tr.verdict().converged(), "{}", tr.verdict());
}

#[test]
fn underwater_sampling_needs_small_eps() {
    // The paper's gamma * eps = 1 with sampling diverges (to |x| = 63 by t = 4; the same at
    // rtol 1e-12) ...
    let c = underwater_controller(10.0, 0.1).unwrap();
    for integrator in [Integrator::default(), Integrator::dormand_prince(1e-12, 1e-14)] {
        let tr = c
            .simulate(underwater_x0(), 4.0)
            .drift(underwater_drift_1a)
            .domain(underwater_domain)
            .feedback(Feedback::Sampled)
            .integrator(integrator)
            .run()
            .unwrap();
        // It wanders far from the target (radius ~100 over the last half), never converging.
        assert!(!tr.verdict().converged() && tr.final_error() > 30.0, "{}", tr.verdict());
        assert!(tr.practical_radius() > 3.0 * underwater_x0().norm(), "{}", tr.verdict());
    }
    // ... while eps = 0.02 < 1/gamma, as the example runs it, settles.
    let c = underwater_controller(10.0, 0.02).unwrap();
    let tr = c
        .simulate(underwater_x0(), 10.0)
        .drift(underwater_drift_1a)
        .domain(underwater_domain)
        .feedback(Feedback::Sampled)
        .run()
        .unwrap();
    near("final |x|", tr.final_error(), 0.3067, 1e-2);
    near("max |x| over the last half", tr.practical_radius(), 0.724, 1e-2);
}

#[test]
fn car_paper_and_valid_frequencies_both_settle_at_radius_about_3() {
    assert!(car_paper_rejection().starts_with("kappa4 = -2 is not positive"));
    let radii = [2.823, 2.789];
    let controllers = [car_controller_paper(15.0, 0.5), car_controller_valid(15.0, 0.5)];
    for (c, radius) in controllers.into_iter().zip(radii) {
        let tr = c
            .unwrap()
            .simulate(car_x0(), 10.0)
            .drift(car_drift)
            .feedback(Feedback::Continuous)
            .run()
            .unwrap();
        near("max |x| over the last half", tr.practical_radius(), radius, 2e-2);
        assert!(matches!(tr.verdict(), Verdict::Settled { .. }), "{}", tr.verdict());
    }
}

#[test]
fn car_as_published_and_with_valid_frequencies_and_small_bracket_gains() {
    let expected = [(0.0538, 0.1397), (0.0691, 0.2558)];
    let controllers = [car_controller_published(15.0, 0.5), car_controller_valid_gains(15.0, 0.5)];
    for (c, (mean, max)) in controllers.into_iter().zip(expected) {
        let tr = c
            .unwrap()
            .simulate(car_x0(), 10.0)
            .drift(car_drift)
            .feedback(Feedback::Continuous)
            .run()
            .unwrap();
        near("mean |x| over the last half", tr.mean_error_after(5.0), mean, 2e-2);
        near("max |x| over the last half", tr.max_error_after(5.0), max, 2e-2);
    }
}

#[test]
fn car_sampling_at_the_papers_gamma_eps_diverges() {
    let c = car_controller_valid(15.0, 0.5).unwrap();
    match c
        .simulate(car_x0(), 5.0)
        .drift(car_drift)
        .feedback(Feedback::Sampled)
        .norm_bound(1e3)
        .run()
    {
        Ok(tr) => panic!("expected divergence, final |x| = {}", tr.final_error()),
        Err(e) => assert!(matches!(e.sim_error(), Some(SimError::NormBound { .. })), "{e}"),
    }
}

#[test]
fn unicycle_parks() {
    let c = Controller::builder(unicycle()).gamma(1.0).eps(0.1).build().unwrap();
    let tr = c.simulate(unicycle_x0(), 10.0).run().unwrap();
    // README: from |x0| = 2.45 to 6.6e-5 in 10 s.
    near("final |x|", tr.final_error(), 6.59e-5, 2e-2);
    assert!(tr.verdict().converged(), "{}", tr.verdict());
}

#[test]
fn three_input_system_converges_without_drift_and_settles_with() {
    let c = three_input_controller(1.0, 0.1).unwrap();
    let tr = c.simulate(three_input_x0(), 12.0).run().unwrap();
    near("final |x| without drift", tr.final_error(), 1.28e-5, 2e-2);
    assert!(tr.verdict().converged(), "{}", tr.verdict());
    let drift = |t: f64, _x: &SVector<f64, 5>| SVector::from([0.0, 0.0, 0.2 * t.cos(), 0.0, 0.1]);
    let tr = c.simulate(three_input_x0(), 12.0).drift(drift).run().unwrap();
    near("radius with drift", tr.practical_radius(), 0.415, 2e-2);
    assert!(matches!(tr.verdict(), Verdict::Settled { .. }), "{}", tr.verdict());
}

#[test]
fn the_penny_parks_at_the_origin_and_at_a_target_and_continuous_feedback_runs_away() {
    let x0 = SVector::from([0.5, -0.5, 0.5, 0.5]);
    let target = SVector::from([1.0, 0.5, 0.0, 1.0]);
    let c = Controller::builder(RollingPenny { r: 0.5 }).build().unwrap();
    let tr = c.simulate(x0, 20.0).run().unwrap();
    assert!(tr.final_error() < 1e-9, "{}", tr.final_error());
    let c = Controller::builder(RollingPenny { r: 0.5 }).target(target).build().unwrap();
    let tr = c.simulate(x0, 20.0).run().unwrap();
    assert!(tr.final_error() < 1e-8, "{}", tr.final_error());
    assert!(tr.verdict().converged());
    // README's row "penny, continuous": final 47.7, max over t > T/2 50.3 (SciPy DOP853 at
    // rtol 1e-10: |x(20)| = 47.71, `python3 bench/reference/first_hour.py`).
    let c = Controller::builder(RollingPenny { r: 0.5 }).build().unwrap();
    let tr = c.simulate(x0, 20.0).feedback(Feedback::Continuous).run().unwrap();
    assert!((tr.final_error() - 47.7).abs() < 0.05, "{}", tr.final_error());
    assert!((tr.practical_radius() - 50.3).abs() < 0.05, "{}", tr.practical_radius());
    assert!(tr.verdict().diverged(), "{}", tr.verdict());
}

#[test]
fn the_burger_parks_when_readme_says() {
    // README's table (examples/turtlebot.rs): sampled, gamma = 0.5, eps = 1 s, recorded every
    // 0.02 s: the park times to within two recording steps, the same with tolerances 100x
    // tighter, and the peak inputs (commanded, before any clipping).
    let times = [
        [22.6, 21.6, 13.8],
        [131.8, 89.6, 127.9],
        [97.6, 158.7, 84.6],
        [76.7, 164.6, 78.6],
        [22.5, 9.5, 25.6],
        [7.6, 8.7, 9.6],
    ];
    let peaks =
        [[0.22, 2.84], [0.22, 0.26], [0.32, 0.33], [0.09, 1.08], [2.02, 2.52], [2.02, 2.52]];
    let finer = Integrator::DormandPrince { rtol: 1e-12, atol: 1e-14, max_step: None };
    for (((name, b, clip), times), peaks) in
        burger_designs(0.5, 1.0).into_iter().zip(times).zip(peaks)
    {
        let c = b.build().unwrap();
        let mut worst = [0.0f64; 2];
        for (x0, want) in BURGER_STARTS.iter().zip(times) {
            let x0 = SVector::from([x0[0], x0[1], x0[2]]);
            for integrator in [None, Some(finer)] {
                let mut sim = c.simulate(x0, 300.0).record_every(0.02);
                if let Some(i) = integrator {
                    sim = sim.integrator(i);
                }
                let sim = if clip { sim.saturation(BURGER_LIMITS) } else { sim };
                let tr = sim.run().unwrap();
                let t = parked(&tr).unwrap();
                assert!(
                    (t - want).abs() < 0.05,
                    "{name} {x0:?}: parked at {t}, README says {want}"
                );
                for (w, p) in worst.iter_mut().zip(tr.peak_inputs.iter()) {
                    *w = w.max(*p);
                }
            }
        }
        for (w, p) in worst.iter().zip(peaks) {
            assert!((w - p).abs() <= 0.006, "{name}: peaks {worst:?}, README {peaks:?}");
        }
    }
}

#[test]
fn the_burger_with_a_trailer_parks_within_its_limits_at_the_helpers_design() {
    // README: the design helper's eps = 8 s, gamma = 0.75 / 8 parks the Burger with a trailer
    // (d0 = 0.115 m, l1 = 0.15 m) from the three starts at 351.4, 319.4, 381.6 s, within the
    // limits throughout (every stage of the sampled run counts in peak_inputs).
    use liestab::models::OneTrailer;
    let b = Controller::builder(OneTrailer { d0: 0.115, l1: 0.15 }).gamma(0.75 / 8.0).eps(8.0);
    let c = burger_limited(b).build().unwrap();
    let finer = Integrator::DormandPrince { rtol: 1e-12, atol: 1e-14, max_step: None };
    for (x0, want) in BURGER_STARTS.iter().zip([351.4, 319.4, 381.6]) {
        let sim = || c.simulate(SVector::from(*x0), 600.0).record_every(0.02);
        for tr in [sim().run().unwrap(), sim().integrator(finer).run().unwrap()] {
            let t = parked(&tr).unwrap();
            assert!((t - want).abs() < 0.05, "{x0:?}: parked at {t}, README says {want}");
            let p = &tr.peak_inputs;
            assert!(p[0] <= BURGER_LIMITS[0] && p[1] <= BURGER_LIMITS[1], "{p:?}");
        }
    }
}
