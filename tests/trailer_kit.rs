//! The trailer kit (`examples/trailer_kit.rs`): from the start of issue 29 that parks soonest,
//! the recorded trajectory stays within the input limits and the hitch bound at every instant,
//! and parks (measured: 2231 s, hitch 74.5 degrees, inputs 0.94 and 0.59 of the limits).

#[allow(dead_code)]
#[path = "../examples/trailer_kit.rs"]
mod kit;

use liestab::nalgebra::SVector;

#[test]
fn the_kit_parks_within_its_limits_and_its_hitch_bound() {
    let c = kit::controller().expect("builds");
    let shortest = c.eps() / f64::from(c.max_kappa());
    let run = c
        .simulate(SVector::from([0.15, -0.1, -0.3, -0.2, -0.1]), 2400.0)
        .record_every(shortest / 16.0)
        .record_inputs(true)
        .run()
        .expect("runs");
    // Bounds fixed in advance: the limits themselves, the 80-degree hitch, parked by 2400 s.
    let peaks =
        run.inputs.iter().fold([0.0f64; 2], |m, u| [m[0].max(u[0].abs()), m[1].max(u[1].abs())]);
    assert!(peaks[0] <= 0.22 && peaks[1] <= 2.84, "recorded peaks {peaks:?}");
    assert!(run.peak_inputs[0] <= 0.22 && run.peak_inputs[1] <= 2.84, "{:?}", run.peak_inputs);
    let hitch = kit::largest_hitch(&run);
    assert!(hitch < 80f64.to_radians(), "hitch {} deg", hitch.to_degrees());
    let park = kit::time_to_park(&run).expect("parks");
    assert!(park < 2400.0, "parked after {park} s");
}
