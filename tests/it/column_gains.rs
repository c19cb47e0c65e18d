//! Gains per frame column: Fig. 2 as published is the general law with smaller bracket gains
//! (SciPy DOP853 at rtol 1e-9 as the oracle: every `near(..)` figure is printed by
//! `python3 bench/reference/column_gains.py`, see bench/reference/README.md).

use liestab_tests::scenarios;

use liestab::models::FrontWheelCar;
use liestab::{BuildError, Controller, Diagnostic, Feedback, Trajectory};
use scenarios::*;

/// Mean and max of `|x|` over `t in [5, 10]` (continuous feedback, the paper's disturbances
/// and `x0`), SciPy DOP853 at rtol 1e-9, atol 1e-12: `python3 bench/reference/column_gains.py`
/// (records every 0.002 s as here).
fn run(gains: [f64; 4], triple: (u32, u32)) -> Trajectory<4, 2> {
    Controller::builder(FrontWheelCar)
        .eps(0.5)
        .column_gains(gains)
        .degree2_frequencies([7])
        .degree3_frequencies([triple])
        .unchecked_frequencies()
        .build()
        .unwrap()
        .simulate(car_x0(), 10.0)
        .drift(car_drift)
        .feedback(Feedback::Continuous)
        .record_every(0.002)
        .run()
        .unwrap()
}

fn near(what: &str, value: f64, expected: f64) {
    assert!((value / expected - 1.0).abs() < 0.05, "{what}: {value}, SciPy {expected}");
}

#[test]
fn the_printed_car_law_is_the_general_law_with_bracket_gains_15_over_7_and_15_over_4() {
    let tr = run([15.0, 15.0, 15.0 / 7.0, 15.0 / 4.0], (3, 1));
    near("mean", tr.mean_error_after(5.0), 0.054);
    near("max", tr.max_error_after(5.0), 0.140);
    assert!(!tr.diagnostics.iter().any(|d| matches!(d, Diagnostic::BracketGainTooLarge { .. })));
}

#[test]
fn valid_frequencies_with_bracket_gains_below_2_over_eps() {
    let tr = run([15.0, 15.0, 15.0 / 7.0, 3.0], (1, 4));
    near("mean", tr.mean_error_after(5.0), 0.069);
    near("max", tr.max_error_after(5.0), 0.256);
    let tr = run([15.0, 15.0, 2.0, 2.0], (1, 4));
    near("mean", tr.mean_error_after(5.0), 0.058);
    near("max", tr.max_error_after(5.0), 0.231);
}

#[test]
fn a_scalar_gain_overshoots_on_the_bracket_columns_and_says_so() {
    let tr = run([15.0; 4], (3, 1));
    near("mean", tr.mean_error_after(5.0), 1.160);
    near("max", tr.max_error_after(5.0), 2.822);
    let notes: Vec<&Diagnostic> = tr
        .diagnostics
        .iter()
        .filter(|d| matches!(d, Diagnostic::BracketGainTooLarge { .. }))
        .collect();
    assert_eq!(
        notes,
        [
            &Diagnostic::BracketGainTooLarge {
                column: "[drive, steer]",
                gamma_eps: 7.5,
                suggested_gain: 2.0
            },
            &Diagnostic::BracketGainTooLarge {
                column: "[[drive, steer], drive]",
                gamma_eps: 7.5,
                suggested_gain: 2.0
            },
        ]
    );
    let tr = run([15.0; 4], (1, 4));
    near("mean", tr.mean_error_after(5.0), 0.791);
    near("max", tr.max_error_after(5.0), 2.807);
}

#[test]
fn column_gains_scale_the_coefficients_column_by_column() {
    let x = liestab::nalgebra::SVector::from([0.3, -0.2, 0.4, 0.1]);
    let scalar = Controller::builder(FrontWheelCar).gamma(1.0).build().unwrap();
    let gains = [2.0, 3.0, 0.5, 0.25];
    let c = Controller::builder(FrontWheelCar).column_gains(gains).build().unwrap();
    let (a1, a) = (scalar.coefficients(0.0, &x).unwrap(), c.coefficients(0.0, &x).unwrap());
    for j in 0..4 {
        assert!((a[j] - gains[j] * a1[j]).abs() < 1e-14, "column {j}: {} vs {}", a[j], a1[j]);
    }
    assert_eq!(c.max_gain(), 3.0);
    assert_eq!(c.column_gains(), &gains);
    // Sampled mode judges the theorem's condition by the largest gain.
    let c = Controller::builder(FrontWheelCar).eps(0.5).column_gains(gains).build().unwrap();
    assert!(c.violates_sampling_condition());
    let notes = c.simulate(car_x0(), 1.0).diagnostics();
    assert_eq!(notes, [Diagnostic::SamplingConditionViolated { gamma_eps: 1.5 }]);
}

#[test]
fn invalid_column_gains_are_build_errors() {
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = Controller::builder(FrontWheelCar)
            .column_gains([1.0, bad, 1.0, 1.0])
            .build()
            .unwrap_err();
        assert!(
            matches!(e, BuildError::InvalidParameter { name: "column_gains", value } if value.to_bits() == bad.to_bits()),
            "{e}"
        );
    }
    // gamma() after column_gains() goes back to a scalar gain.
    let c = Controller::builder(FrontWheelCar).column_gains([1.0, 2.0, 3.0, 4.0]).gamma(0.5);
    assert_eq!(c.build().unwrap().column_gains(), &[0.5; 4]);
}

#[test]
fn a_disturbance_at_a_controller_frequency_is_reported() {
    // Fig. 2's n2 = sin(20 pi t) is 10 Hz: at eps = 0.5 that is kappa = 5, kappa3 of (1, 4).
    let c = car_controller_valid_gains(15.0, 0.5).unwrap();
    let hz = [5.0, 10.0];
    let notes = c
        .simulate(car_x0(), 1.0)
        .feedback(Feedback::Continuous)
        .disturbance_frequencies(&hz)
        .diagnostics();
    assert_eq!(
        notes,
        [Diagnostic::DisturbanceResonance {
            frequency_hz: 10.0,
            column: "[[drive, steer], drive]",
            name: "kappa3",
            kappa: 5
        }]
    );
    assert_eq!(
        notes[0].to_string(),
        "the disturbance at 10 Hz oscillates at kappa3 = 5 of column [[drive, steer], drive] (f \
         eps = kappa); choose other frequencies or another eps"
    );
    // The paper's (7; 3, 1) has kappa3 = 4: no coincidence.
    let c = car_controller_published(15.0, 0.5).unwrap();
    let sim = c.simulate(car_x0(), 1.0).feedback(Feedback::Continuous);
    assert!(sim.disturbance_frequencies(&hz).diagnostics().is_empty());
}
