//! Dormand-Prince's dense output in a simulation: it is built only for the steps that a
//! recording time falls inside, so recording must change nothing else (the same steps and the
//! same final state, to the bit), and the states recorded inside steps must be the continuous
//! extension's, not a step's end.

use crate::common::Unicycle;
use liestab_runtime::{Controller, Integrator};
use nalgebra::SVector;

const DP: Integrator = Integrator::DormandPrince { rtol: 1e-9, atol: 1e-12, max_step: None };

#[test]
fn recording_inside_steps_changes_no_step() {
    let c = Controller::builder(Unicycle).build().unwrap();
    let x0 = SVector::from([1.0, -0.5, 0.3]);
    let dense = c.simulate(x0, 4.0).integrator(DP).record_every(0.013).run().unwrap();
    let sparse = c.simulate(x0, 4.0).integrator(DP).record_every(4.0).run().unwrap();
    assert!(dense.times.len() > 300 && sparse.times.len() == 2, "{}", sparse.times.len());
    assert_eq!((dense.steps, dense.rejected_steps), (sparse.steps, sparse.rejected_steps));
    let last = |tr: &liestab_runtime::Trajectory<3, 2>| tr.states.last().unwrap().map(f64::to_bits);
    assert_eq!(last(&dense), last(&sparse));
}

#[test]
fn states_recorded_inside_steps_follow_the_continuous_extension() {
    let c = Controller::builder(Unicycle).build().unwrap();
    let x0 = SVector::from([1.0, -0.5, 0.3]);
    let run = c.simulate(x0, 4.0).integrator(DP).record_every(0.013).run().unwrap();
    // Every recording time but the ends falls strictly inside some step (~1500 steps here).
    assert!(run.steps > 1000 && run.times.len() > 300, "{} steps", run.steps);
    // RK4 with 400 steps per period (errors of order 1e-10 here) records at its step ends:
    // compared where those are the same times.
    let fine = Integrator::Rk4 { steps_per_period: Some(400) };
    let reference = c.simulate(x0, 4.0).integrator(fine).record_every(0.013).run().unwrap();
    let pairs: Vec<_> = run
        .times
        .iter()
        .zip(&run.states)
        .filter_map(|(t, x)| {
            let k = reference.times.iter().position(|r| (r - t).abs() < 1e-12)?;
            Some((x, reference.states[k]))
        })
        .collect();
    assert!(pairs.len() > 100, "{} common times", pairs.len());
    let worst = pairs.iter().map(|(a, b)| (*a - b).norm()).fold(0.0, f64::max);
    // Fourth-order interpolation at rtol 1e-9; a step's end instead of the extension would be
    // off by the motion within a step (|xdot| h, of order 1e-3 here).
    assert!(worst < 1e-6, "{worst:e}");
}
