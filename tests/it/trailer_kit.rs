//! The trailer kit (`examples/trailer_kit.rs`): from the three starts of issue 29 the recorded
//! trajectory stays within the input limits and the hitch bound at every instant, and parks
//! within the hour (measured: 2962, 780 and 2115 s; hitch 74.2, 76.2 and 44.8 degrees).

#[allow(dead_code)]
#[path = "../../examples/trailer_kit.rs"]
mod kit;

use liestab::nalgebra::SVector;

#[test]
fn the_kit_parks_within_the_hour_its_limits_and_its_hitch_bound() {
    let c = kit::controller().expect("builds");
    let shortest = c.eps() / f64::from(c.max_kappa());
    for x0 in kit::STARTS {
        let run = c
            .simulate(SVector::from(x0), 3600.0)
            .record_every(shortest / 16.0)
            .record_inputs(true)
            .run()
            .expect("runs");
        // Bounds fixed in advance: the limits themselves, the 80-degree hitch, parked within
        // the hour (issue 29's goal).
        let peaks = run
            .inputs
            .iter()
            .fold([0.0f64; 2], |m, u| [m[0].max(u[0].abs()), m[1].max(u[1].abs())]);
        assert!(peaks[0] <= 0.22 && peaks[1] <= 2.84, "from {x0:?}: recorded peaks {peaks:?}");
        let bound = run.peak_inputs;
        assert!(bound[0] <= 0.22 && bound[1] <= 2.84, "from {x0:?}: {bound:?}");
        assert!(run.states.iter().all(kit::within_hitch_bound), "from {x0:?}: jackknifed");
        let park = kit::time_to_park(&run).expect("parks");
        assert!(park < 3600.0, "from {x0:?}: parked after {park} s");
    }
}
