//! Each example's scenario on a short horizon, asserting what the example claims, so the
//! examples cannot break silently.

#[path = "../examples/common/scenarios.rs"]
mod scenarios;

use liestab::{Feedback, SimError};
use scenarios::*;

#[test]
fn underwater_fig_1a_stays_in_a_small_neighbourhood() {
    let c = underwater_controller(10.0, 0.1).unwrap();
    let tr = c
        .simulate(underwater_x0(), 4.0)
        .drift(underwater_drift_1a)
        .domain(underwater_domain)
        .run()
        .unwrap();
    let e0 = underwater_x0().norm();
    assert!(tr.max_error_after(1.0) < 0.15 * e0, "{}", tr.max_error_after(1.0));
    assert!(tr.decay_rate().unwrap() > 3.0);
}

#[test]
fn underwater_fig_1b_converges_towards_the_origin() {
    let c = underwater_controller(10.0, 0.1).unwrap();
    let tr = c
        .simulate(underwater_x0(), 4.0)
        .drift(underwater_drift_1b)
        .domain(underwater_domain)
        .run()
        .unwrap();
    assert!(tr.max_error_after(2.0) < 0.1 * underwater_x0().norm(), "{}", tr.max_error_after(2.0));
}

#[test]
fn underwater_sampling_needs_small_eps() {
    // The paper's gamma * eps = 1 with sampling leaves the domain (see the notes) ...
    let c = underwater_controller(10.0, 0.1).unwrap();
    let e = c
        .simulate(underwater_x0(), 4.0)
        .drift(underwater_drift_1a)
        .domain(underwater_domain)
        .feedback(Feedback::Sampled)
        .run()
        .unwrap_err();
    assert!(matches!(e.sim_error(), Some(SimError::LeftDomain { .. })), "{e}");
    // ... while eps = 0.02 < 1/gamma, as the example runs it, stays close.
    let c = underwater_controller(10.0, 0.02).unwrap();
    let tr = c
        .simulate(underwater_x0(), 4.0)
        .drift(underwater_drift_1a)
        .domain(underwater_domain)
        .feedback(Feedback::Sampled)
        .run()
        .unwrap();
    assert!(tr.max_error_after(2.0) < 2.0, "{}", tr.max_error_after(2.0));
}

#[test]
fn car_paper_frequencies_are_rejected_and_both_runs_stay_bounded() {
    assert!(car_paper_rejection().starts_with("kappa4 = -2 is not positive"));
    for c in [car_controller_paper(15.0, 0.5).unwrap(), car_controller_valid(15.0, 0.5).unwrap()] {
        let tr = c.simulate(car_x0(), 5.0).drift(car_drift).run().unwrap();
        assert!(tr.max_error_after(1.0) < 6.0, "{}", tr.max_error_after(1.0));
        assert!(tr.max_error_after(2.5) < car_x0().norm());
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
    let c = liestab::Controller::builder(unicycle()).gamma(1.0).eps(0.1).build().unwrap();
    let tr = c.simulate(unicycle_x0(), 10.0).run().unwrap();
    assert!(tr.final_error() < 0.01 * unicycle_x0().norm(), "{}", tr.final_error());
}

#[test]
fn three_input_system_converges_without_drift() {
    let c = three_input_controller(1.0, 0.1).unwrap();
    let tr = c.simulate(three_input_x0(), 12.0).run().unwrap();
    assert!(tr.final_error() < 0.05 * three_input_x0().norm(), "{}", tr.final_error());
    assert!(tr.decay_rate().unwrap() > 0.3);
}
