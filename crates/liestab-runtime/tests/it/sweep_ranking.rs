//! Issue 33, the sweep side: `ranked_cells` never certifies a cell whose peaks are unknown or
//! above the limits; a ranking by settling time; unknown numbers written as `-`; what the decay
//! rate and the practical radius of a late-converging run measure.

use crate::common::Unicycle;
use liestab_runtime::{
    Controller, Feedback, RunOutcome, SimSettings, Sweep, SweepError, SweepRow, SweepTable, Verdict,
};
use nalgebra::SVector;
use proptest::prelude::*;

const LIMITS: [f64; 2] = [0.22, 2.84];

/// The Burger's limited design on the runtime's unicycle.
fn limited() -> liestab_runtime::ControllerBuilder<Unicycle, 3, 2> {
    Controller::builder(Unicycle).input_limits(LIMITS).amplitude_weights(LIMITS)
}

/// Eight starts on the circle `|(x, y)| = 0.5`.
fn circle() -> Vec<SVector<f64, 3>> {
    (0..8)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 8.0;
            SVector::from([0.5 * a.cos(), 0.5 * a.sin(), 0.0])
        })
        .collect()
}

#[test]
fn unknown_peaks_are_never_within_limits() {
    let sweep = |record: bool| {
        Sweep::new(limited(), 5.0)
            .settings(SimSettings::new().feedback(Feedback::Continuous).record_inputs(record))
            .eps([0.5, 1.0])
            .initial_states(circle().into_iter().take(2))
            .run()
            .unwrap()
    };
    let unseen = sweep(false);
    for c in unseen.cells() {
        assert_eq!(c.worst_peak_inputs.len(), 2);
        assert!(c.worst_peak_inputs.iter().all(|p| p.is_nan()), "{c:?}");
    }
    assert_eq!(unseen.ranked_cells(Some(&LIMITS)), vec![]);
    assert_eq!(unseen.ranked_cells(Some(&[f64::INFINITY; 2])), vec![]);
    assert_eq!(unseen.ranked_cells(None).len(), 2);
    // Recorded, the same runs have peaks; a cell is within limits iff its worst peaks are.
    let seen = sweep(true);
    for c in seen.cells() {
        let rows = seen.rows.iter().filter(|r| r.eps == c.eps);
        let worst = rows.fold(0.0, |w: f64, r| w.max(r.peak_inputs[0]));
        assert_eq!(c.worst_peak_inputs[0], worst);
    }
    let ranked = seen.ranked_cells(Some(&LIMITS));
    let within = seen
        .cells()
        .into_iter()
        .filter(|c| c.worst_peak_inputs.iter().zip(LIMITS).all(|(p, l)| *p <= l))
        .count();
    assert_eq!(ranked.len(), within);
}

/// A finished row of cell `(eps, 1)` with these peaks and final error.
fn row(index: usize, eps: f64, peaks: Vec<f64>, final_error: f64) -> SweepRow<1> {
    SweepRow {
        index,
        eps,
        gamma: 1.0,
        frequencies: "auto".to_string(),
        x0: SVector::from([1.0]),
        initial_error: 1.0,
        final_error,
        decay_rate: None,
        practical_radius: final_error,
        peak_inputs: peaks,
        settling_tolerance: None,
        settling_time: None,
        steps: 1,
        outcome: RunOutcome::Finished(Verdict::Converged { initial_error: 1.0, final_error }),
    }
}

fn table(rows: Vec<SweepRow<1>>) -> SweepTable<1> {
    SweepTable { state_names: vec!["x".to_string()], rows, shard: None }
}

#[test]
fn one_unknown_or_missing_peak_makes_the_cell_unknown() {
    let t = table(vec![
        row(0, 0.1, vec![0.1, 0.2], 1e-3),
        row(1, 0.1, vec![f64::NAN, 0.1], 1e-4),
        row(2, 0.2, vec![0.1, 0.2], 1e-2),
        row(3, 0.2, vec![0.1], 1e-2),
        row(4, 0.3, vec![0.2, 0.3], 1e-1),
        row(5, 0.3, vec![0.1, 0.2], 1e-1),
    ]);
    let cells = t.cells();
    assert!(cells[0].worst_peak_inputs[0].is_nan() && cells[0].worst_peak_inputs[1] == 0.2);
    assert!(cells[1].worst_peak_inputs[0] == 0.1 && cells[1].worst_peak_inputs[1].is_nan());
    assert_eq!(cells[2].worst_peak_inputs, vec![0.2, 0.3]);
    let eps = |cells: Vec<liestab_runtime::CellSummary>| -> Vec<f64> {
        cells.iter().map(|c| c.eps).collect()
    };
    assert_eq!(eps(t.ranked_cells(Some(&[1.0, 1.0]))), vec![0.3]);
    assert_eq!(eps(t.ranked_cells(Some(&[0.2, 0.3]))), vec![0.3]);
    assert_eq!(eps(t.ranked_cells(Some(&[0.2, 0.29]))), Vec::<f64>::new());
    assert_eq!(eps(t.ranked_cells(None)), vec![0.1, 0.2, 0.3]);
}

fn peak() -> impl Strategy<Value = f64> {
    prop_oneof![4 => 0.0..2.0f64, 1 => Just(f64::NAN), 1 => Just(f64::INFINITY)]
}

proptest! {
    /// Whatever the rows, a certified cell has known peaks, one per limit, all within them.
    #[test]
    fn ranked_cells_certify_only_known_peaks_within_the_limits(
        rows in prop::collection::vec(
            (0..4usize, prop::collection::vec(peak(), 0..3), 0.0..1.0f64), 1..16),
        limits in prop::collection::vec(0.0..2.0f64, 1..3),
    ) {
        let rows: Vec<SweepRow<1>> = rows
            .into_iter()
            .enumerate()
            .map(|(i, (cell, peaks, e))| row(i, cell as f64, peaks, e))
            .collect();
        let t = table(rows.clone());
        for c in t.ranked_cells(Some(&limits)) {
            for r in rows.iter().filter(|r| r.eps == c.eps) {
                prop_assert_eq!(r.peak_inputs.len(), limits.len());
                for (p, l) in r.peak_inputs.iter().zip(&limits) {
                    prop_assert!(*p <= *l, "{} > {} certified: {:?}", p, l, c);
                }
            }
        }
    }
}

#[test]
fn trajectories_settle_at_the_first_time_they_stay_within_the_tolerance() {
    let starts = [SVector::from([0.5, 0.0, 0.0])];
    let tr = Controller::builder(Unicycle).eps(0.5).build().unwrap();
    let run = tr.simulate(starts[0], 20.0).run().unwrap();
    let errors = run.errors();
    let t = run.settling_time(0.01).unwrap();
    let k = run.times.iter().position(|s| *s == t).unwrap();
    assert!(errors[k..].iter().all(|e| *e < 0.01) && errors[k - 1] >= 0.01);
    assert_eq!(run.settling_time(0.0), None);
    assert_eq!(run.settling_time(1.0), Some(0.0));
}

#[test]
fn ranking_by_settling_time_picks_the_cell_that_gets_there_first() {
    let table = Sweep::new(limited(), 150.0)
        .eps([0.5, 1.0, 2.0])
        .gamma_times_eps([0.375, 0.75])
        .settling_tolerance(0.01)
        .initial_states(circle())
        .run()
        .unwrap();
    let pick = |cells: Vec<liestab_runtime::CellSummary>| {
        let c = &cells[0];
        (c.eps, c.gamma, c.worst_settling_time)
    };
    // By the final error at 150 s: eps 0.5, within 1 cm after 21.9 s; eps 1 gets there in 17.75 s.
    assert_eq!(pick(table.ranked_cells(Some(&LIMITS))), (0.5, 1.5, Some(21.9375)));
    let by_time = table.ranked_cells_by_settling_time(Some(&LIMITS)).unwrap();
    assert_eq!(pick(by_time.clone()), (1.0, 0.75, Some(17.75)));
    let times: Vec<f64> = by_time.iter().map(|c| c.worst_settling_time.unwrap()).collect();
    assert_eq!(times, [17.75, 21.9375, 25.25, 26.875, 27.625, 41.5]);
    // The CSV keeps the settling columns; a file without them (older) reads without them.
    let mut csv = Vec::new();
    table.write_csv(&mut csv).unwrap();
    assert_eq!(SweepTable::<3>::read_csv(csv.as_slice()).unwrap(), table);
    let text = String::from_utf8(csv).unwrap();
    let old: String = text
        .lines()
        .map(|l| {
            let fields: Vec<&str> = l.split(',').collect();
            fields[..fields.len() - 2].join(",") + "\n"
        })
        .collect();
    let old = SweepTable::<3>::read_csv(old.as_bytes()).unwrap();
    assert!(old.rows.iter().all(|r| r.settling_time.is_none() && r.settling_tolerance.is_none()));
    let e = old.ranked_cells_by_settling_time(None).unwrap_err();
    assert_eq!(e, SweepError::NoSettlingTolerance { index: 0 });
    assert_eq!(
        e.to_string(),
        "run 0 has no settling time: give the sweep a tolerance with Sweep::settling_tolerance"
    );
}

#[test]
fn settling_tolerances_must_be_positive_finite_and_one() {
    for tol in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = Sweep::new(limited(), 1.0)
            .settling_tolerance(tol)
            .initial_states(circle())
            .run()
            .unwrap_err();
        assert_eq!(e, SweepError::InvalidSettlingTolerance { value: tol.to_string() });
    }
    let e = Sweep::new(limited(), 1.0).settling_tolerance(-1.0).initial_states(circle()).run();
    assert_eq!(e.unwrap_err().to_string(), "settling tolerance -1: it must be positive and finite");
    let mut rows = vec![row(0, 0.1, vec![], 0.0), row(1, 0.1, vec![], 0.0)];
    rows[0].settling_tolerance = Some(0.01);
    rows[1].settling_tolerance = Some(0.02);
    let e = table(rows).ranked_cells_by_settling_time(None).unwrap_err();
    assert_eq!(e, SweepError::DifferentTolerances { first: 0, other: 1 });
    assert_eq!(e.to_string(), "runs 0 and 1 measured their settling times at different tolerances");
}

#[test]
fn unknown_numbers_are_written_as_a_dash_and_read_back() {
    let mut t = table(vec![row(0, 0.1, vec![f64::NAN, 0.5], 1e-3)]);
    t.rows[0].final_error = f64::NAN;
    t.rows[0].practical_radius = f64::NAN;
    t.rows[0].outcome = RunOutcome::Invalid("no".to_string());
    let mut csv = Vec::new();
    t.write_csv(&mut csv).unwrap();
    let text = String::from_utf8(csv).unwrap();
    assert!(!text.contains("NaN"), "{text}");
    assert_eq!(text.lines().nth(1), Some("0,,,,0.1,1,auto,1,1,-,,-,- 0.5,1,invalid,no,,"));
    let back = SweepTable::<1>::read_csv(text.as_bytes()).unwrap();
    let r = &back.rows[0];
    assert!(r.final_error.is_nan() && r.practical_radius.is_nan() && r.peak_inputs[0].is_nan());
    assert_eq!(r.peak_inputs[1], 0.5);
    // Files of older versions wrote NaN: still read.
    let old = text.replace(",-,,-,- 0.5,", ",NaN,,NaN,NaN 0.5,");
    assert!(SweepTable::<1>::read_csv(old.as_bytes()).unwrap().rows[0].final_error.is_nan());
}

/// A row that looked suspicious in a sweep, reproduced: the limited Burger at `eps = 0.1`, `gamma = 1` from
/// a start 1.5 away drives at its speed limit for most of the run and converges late. Its
/// practical radius is the error near half time and its decay rate the early approach's
/// (only boundaries above twice that radius are fitted), as their docs say.
#[test]
fn a_late_convergence_reports_the_early_rate_and_the_half_time_error() {
    let x0 = SVector::from([-0.6412656679184916, 1.3517111521891394, -0.10795973414454489]);
    let table =
        Sweep::new(limited(), 300.0).eps([0.1]).gamma([1.0]).initial_states([x0]).run().unwrap();
    let r = &table.rows[0];
    assert_eq!(r.outcome.name(), "converged");
    assert!((r.initial_error - 1.5).abs() < 1e-12);
    assert!(r.final_error < 1e-12, "{r:?}");
    let rate = r.decay_rate.unwrap();
    assert!((rate - 0.0039968800431742614).abs() < 1e-6, "{rate}");
    assert!((r.practical_radius - 0.667).abs() < 5e-4, "{}", r.practical_radius);
    // The whole run's mean rate, ln(e0 / e_end) / 300 s = 0.097/s, is 24 times larger.
    let mean = (r.initial_error / r.final_error).ln() / 300.0;
    assert!(mean > 24.0 * rate, "{mean} {rate}");
}
