//! The decay rate of a closed loop is the rate at the period boundaries: for a
//! scalar gain it is the averaged one-period map's `-ln(1 - gamma eps) / eps`, not the slower
//! rate of the in-period swings (0.84 for the first case below, fitted on their envelope).

use crate::common::Unicycle;
use liestab_runtime::{Controller, Integrator};
use nalgebra::SVector;

#[test]
fn the_decay_rate_is_the_averaged_maps() {
    for (gamma, eps) in [(1.0, 0.1), (1.0, 0.05), (2.0, 0.1)] {
        let c = Controller::builder(Unicycle).gamma(gamma).eps(eps).build().unwrap();
        let averaged = -(1.0f64 - gamma * eps).ln() / eps;
        for x0 in [[1.0, -0.5, 0.3], [1.0, -1.0, 2.0]] {
            for integrator in [Integrator::default(), Integrator::rk4()] {
                let tr = c.simulate(SVector::from(x0), 10.0).integrator(integrator).run().unwrap();
                let rate = tr.decay_rate().unwrap();
                // Measured: within 0.3% (1.0506 and 1.0524 against 1.0536 at gamma 1, eps 0.1).
                assert!(
                    (rate / averaged - 1.0).abs() < 5e-3,
                    "gamma {gamma}, eps {eps}, x0 {x0:?}, {integrator:?}: {rate} against \
                     {averaged}"
                );
            }
        }
    }
}
