//! Sweeps: shards merge into the whole sweep row for row, failing runs are rows, cell
//! summaries agree with the rows, and the theorem's scaling of the practical radius with eps.

use liestab::models::{Hovercraft, RollingPenny};
use liestab::nalgebra::SVector;
use liestab::{
    Controller, Feedback, FrequencyChoice, Integrator, RunOutcome, SimSettings, Sweep, SweepError,
    SweepTable,
};

type V3 = SVector<f64, 3>;

fn hovercraft_sweep() -> Sweep<'static, Hovercraft, liestab::NoDrift, 3, 2> {
    Sweep::new(Controller::builder(Hovercraft), 6.0)
        .eps([0.05, 0.1, 0.2])
        .gamma([0.5, 1.0, 20.0])
        .frequencies([
            FrequencyChoice::automatic(),
            FrequencyChoice { degree2: Some(vec![0]), degree3: None, degree4: None },
        ])
        .sample_ball(V3::zeros(), 1.0, 3, 11)
        .initial_states([V3::new(0.5, -0.5, 0.2)])
        .settings(
            SimSettings::new()
                .integrator(Integrator::Rk4 { steps_per_period: Some(32) })
                .norm_bound(5.0),
        )
}

fn csv<const N: usize>(t: &SweepTable<N>) -> String {
    let mut out = Vec::new();
    t.write_csv(&mut out).unwrap();
    String::from_utf8(out).unwrap()
}

#[test]
fn shards_merge_into_the_whole_sweep_row_for_row() {
    let whole = hovercraft_sweep().run().unwrap();
    assert_eq!(whole.rows.len(), 3 * 3 * 2 * 4);
    assert!(whole.rows.iter().enumerate().all(|(k, r)| r.index == k));
    for n in [2, 3, 5] {
        let shards: Vec<SweepTable<3>> = (0..n)
            .map(|k| {
                let text = csv(&hovercraft_sweep().shard(k, n).threads(1).run().unwrap());
                SweepTable::read_csv(text.as_bytes()).unwrap()
            })
            .collect();
        let merged = SweepTable::merge(shards).unwrap();
        // Row for row (as text: invalid runs carry NaN, which no float comparison equals).
        assert_eq!(merged.rows.len(), whole.rows.len());
        assert!(csv(&merged) == csv(&whole), "{n} shards differ from the whole sweep");
    }
}

#[test]
fn bad_shards_and_merges_are_typed_errors() {
    for (k, n) in [(4, 4), (0, 0)] {
        let e = hovercraft_sweep().shard(k, n).run().unwrap_err();
        assert_eq!(e, SweepError::InvalidShard { k, n });
    }
    let shard = |k| hovercraft_sweep().shard(k, 3).run().unwrap();
    let e = SweepTable::merge([shard(0), shard(1), shard(1)]).unwrap_err();
    assert_eq!(e, SweepError::DuplicateRun { index: 1 });
    let mut other = shard(2);
    other.state_names[0] = "q".to_string();
    let e = SweepTable::merge([shard(0), other]).unwrap_err();
    assert!(matches!(e, SweepError::DifferentStates { .. }), "{e}");
}

#[test]
fn failing_runs_are_rows() {
    let table = hovercraft_sweep().run().unwrap();
    let invalid: Vec<_> =
        table.rows.iter().filter(|r| matches!(r.outcome, RunOutcome::Invalid(_))).collect();
    // kappa = 0 in every cell of the second frequency choice.
    assert_eq!(invalid.len(), 3 * 3 * 4);
    for r in &invalid {
        assert_eq!(r.frequencies, "0; auto");
        let RunOutcome::Invalid(m) = &r.outcome else { unreachable!() };
        assert!(m.starts_with("kappa = 0 is not positive for column [thrust, turn]"), "{m}");
        assert!(r.final_error.is_nan() && r.steps == 0);
    }
    // gamma * eps = 4 diverges and hits the norm bound: a stopped row with the partial run.
    let stopped: Vec<_> =
        table.rows.iter().filter(|r| matches!(r.outcome, RunOutcome::Stopped(_))).collect();
    assert!(!stopped.is_empty());
    for r in &stopped {
        assert!(r.gamma * r.eps >= 1.0, "{} {}", r.gamma, r.eps);
        let RunOutcome::Stopped(m) = &r.outcome else { unreachable!() };
        assert!(m.contains("exceeded the bound 5"), "{m}");
        assert!(r.steps > 0);
    }
}

#[test]
fn cell_summaries_agree_with_the_rows() {
    let table = hovercraft_sweep().run().unwrap();
    let cells = table.cells();
    assert_eq!(cells.len(), 3 * 3 * 2);
    for c in &cells {
        let rows: Vec<_> = table
            .rows
            .iter()
            .filter(|r| r.eps == c.eps && r.gamma == c.gamma && r.frequencies == c.frequencies)
            .collect();
        assert_eq!(c.runs, 4);
        let mut finals: Vec<f64> = rows
            .iter()
            .map(|r| {
                if matches!(r.outcome, RunOutcome::Finished(_)) {
                    r.final_error
                } else {
                    f64::INFINITY
                }
            })
            .collect();
        finals.sort_by(f64::total_cmp);
        assert_eq!(c.median_final_error, 0.5 * (finals[1] + finals[2]));
        assert_eq!(c.worst_final_error, finals[3]);
        let converged = rows
            .iter()
            .filter(|r| matches!(&r.outcome, RunOutcome::Finished(v) if v.converged()))
            .count();
        assert_eq!(c.fraction_converged, converged as f64 / 4.0);
        let failed = rows
            .iter()
            .filter(|r| match &r.outcome {
                RunOutcome::Finished(v) => v.diverged(),
                _ => true,
            })
            .count();
        assert_eq!(c.fraction_failed, failed as f64 / 4.0);
    }
    // gamma = 1 with eps < 1/gamma converges from every start in 6 s; gamma = 20 with
    // gamma * eps >= 1 never does.
    for c in cells.iter().filter(|c| c.frequencies == "auto") {
        match c.gamma {
            1.0 => assert_eq!(c.fraction_converged, 1.0, "{c:?}"),
            20.0 if c.eps >= 0.1 => assert_eq!(c.fraction_converged, 0.0, "{c:?}"),
            _ => {}
        }
    }
}

#[test]
fn the_practical_radius_shrinks_with_eps() {
    // A bounded drift: the radius of practical stability shrinks as eps does (Theorem 1).
    let drift = |t: f64, _x: &SVector<f64, 4>| SVector::from([0.05 * t.sin(), 0.05, 0.0, 0.0]);
    let eps = [0.2, 0.1, 0.05, 0.025];
    let table = Sweep::new(Controller::builder(RollingPenny { r: 0.5 }), 30.0)
        .eps(eps)
        .gamma([1.0])
        .initial_states([SVector::from([0.5, -0.5, 0.5, 0.5])])
        .drift(drift)
        .settings(SimSettings::new().feedback(Feedback::Sampled))
        .run()
        .unwrap();
    let radii: Vec<f64> = table.rows.iter().map(|r| r.practical_radius).collect();
    let pts: Vec<(f64, f64)> = eps.iter().zip(&radii).map(|(e, r)| (e.ln(), r.ln())).collect();
    let n = pts.len() as f64;
    let (mx, my) = pts.iter().fold((0.0, 0.0), |(a, b), (x, y)| (a + x / n, b + y / n));
    let slope = pts.iter().map(|(x, y)| (x - mx) * (y - my)).sum::<f64>()
        / pts.iter().map(|(x, _)| (x - mx).powi(2)).sum::<f64>();
    // About a cube root (the third-order bracket's amplitude scales as eps^(1/3)); measured:
    // radii 0.63, 0.49, 0.38, 0.30 and exponent 0.36 (README).
    assert!(slope > 0.25 && slope < 0.5, "radius ~ eps^{slope}: {radii:?}");
}

#[test]
fn sampled_states_lie_in_the_ball_or_on_the_sphere_and_repeat_with_the_seed() {
    let center = V3::new(1.0, -2.0, 0.5);
    let starts = |sweep: Sweep<'static, Hovercraft, liestab::NoDrift, 3, 2>| {
        sweep.run().unwrap().rows.into_iter().map(|r| r.x0).collect::<Vec<V3>>()
    };
    let ball =
        starts(Sweep::new(Controller::builder(Hovercraft), 0.1).sample_ball(center, 2.0, 50, 3));
    assert_eq!(ball.len(), 50);
    assert!(ball.iter().all(|x| (x - center).norm() <= 2.0));
    // Uniform in the ball: about (1/2)^3 of the points within half the radius.
    let inner = ball.iter().filter(|x| (*x - center).norm() < 1.0).count();
    assert!(inner < 20, "{inner} of 50 within half the radius");
    assert_eq!(
        ball,
        starts(Sweep::new(Controller::builder(Hovercraft), 0.1).sample_ball(center, 2.0, 50, 3))
    );
    assert_ne!(
        ball,
        starts(Sweep::new(Controller::builder(Hovercraft), 0.1).sample_ball(center, 2.0, 50, 4))
    );
    let sphere =
        starts(Sweep::new(Controller::builder(Hovercraft), 0.1).sample_sphere(center, 2.0, 20, 3));
    assert!(sphere.iter().all(|x| ((x - center).norm() - 2.0).abs() < 1e-12));
    let lo = V3::new(-1.0, 0.0, 2.0);
    let hi = V3::new(1.0, 0.5, 3.0);
    let boxed = starts(Sweep::new(Controller::builder(Hovercraft), 0.1).sample_box(lo, hi, 30, 9));
    assert!(boxed.iter().all(|x| (0..3).all(|k| x[k] >= lo[k] && x[k] <= hi[k])));
}

#[test]
fn unreadable_csv_is_a_typed_error() {
    let e = SweepTable::<3>::read_csv("index,eps\n0,0.1\n".as_bytes()).unwrap_err();
    assert_eq!(e.to_string(), "the header has 2 columns, expected 20");
    let table = Sweep::new(Controller::builder(Hovercraft), 1.0)
        .initial_states([V3::new(0.3, 0.0, 0.0)])
        .run()
        .unwrap();
    let text = csv(&table).replace(",0.1,", ",zero point one,");
    let e = SweepTable::<3>::read_csv(text.as_bytes()).unwrap_err();
    assert_eq!(e.to_string(), "line 2: cannot read column eps: \"zero point one\"");
}

/// Column gain factors, unchecked frequencies and the condition bound reach every run: the
/// sweep's row for the paper's printed car law (gains `gamma * (1, 1, 1/7, 1/4)`, frequencies
/// (7; 3, 1), which break the rules) equals a direct simulation of that controller, the same
/// sweep without `unchecked_frequencies` has only invalid rows, and a bound below the car's
/// frame condition makes every run invalid at the target.
#[test]
fn gain_factors_unchecked_frequencies_and_the_condition_bound_reach_every_run() {
    use liestab::models::FrontWheelCar;
    use liestab::ControllerBuilder;
    type V4 = SVector<f64, 4>;
    let x0 = V4::new(0.5, -0.3, 0.2, 0.1);
    let paper =
        FrequencyChoice { degree2: Some(vec![7]), degree3: Some(vec![(3, 1)]), degree4: None };
    let sweep = |template: ControllerBuilder<FrontWheelCar, 4, 2>| {
        Sweep::new(template, 2.0)
            .eps([0.1])
            .gamma([2.0, 4.0])
            .frequencies([paper.clone()])
            .initial_states([x0])
            .column_gain_factors([1.0, 1.0, 1.0 / 7.0, 0.25])
            .settings(SimSettings::new().integrator(Integrator::Rk4 { steps_per_period: Some(64) }))
    };
    let table = sweep(Controller::builder(FrontWheelCar).unchecked_frequencies()).run().unwrap();
    assert_eq!(table.rows.len(), 2);
    for row in &table.rows {
        let g = row.gamma;
        let direct = Controller::builder(FrontWheelCar)
            .column_gains([g, g, g / 7.0, g / 4.0])
            .eps(0.1)
            .degree2_frequencies([7])
            .degree3_frequencies([(3, 1)])
            .unchecked_frequencies()
            .build()
            .unwrap()
            .simulate(x0, 2.0)
            .integrator(Integrator::Rk4 { steps_per_period: Some(64) })
            .run()
            .unwrap();
        assert!(matches!(row.outcome, RunOutcome::Finished(_)), "{:?}", row.outcome);
        assert_eq!(row.final_error, direct.final_error(), "gamma = {g}");
        assert_eq!(row.steps, direct.steps);
    }
    // The two gammas give different runs, so the factors scale with gamma.
    assert_ne!(table.rows[0].final_error, table.rows[1].final_error);

    let checked = sweep(Controller::builder(FrontWheelCar)).run().unwrap();
    for row in &checked.rows {
        let RunOutcome::Invalid(m) = &row.outcome else { panic!("{:?}", row.outcome) };
        assert!(m.starts_with("kappa4 = -2 is not positive"), "{m}");
    }

    // The car's frame is orthonormal at the origin (condition 1) but not along the run: a
    // bound of 1.01 stops every run at its first state past it.
    let bounded =
        sweep(Controller::builder(FrontWheelCar).unchecked_frequencies().max_condition(1.01))
            .run()
            .unwrap();
    for row in &bounded.rows {
        let RunOutcome::Stopped(m) = &row.outcome else { panic!("{:?}", row.outcome) };
        assert!(m.contains("above max_condition = 1.0e0"), "{m}");
        assert!(row.steps < 64, "stopped after {} steps", row.steps);
    }
}

#[test]
fn degree4_frequencies_vary_per_cell() {
    use liestab::models::Chained5;
    use liestab::ColumnFrequency;
    let x0 = SVector::from([0.1, -0.1, 0.05, 0.02, -0.02]);
    let given = |k| FrequencyChoice {
        degree4: Some(vec![ColumnFrequency::Degree4Thrice(k)]),
        ..FrequencyChoice::automatic()
    };
    let settings = SimSettings::new().integrator(Integrator::Rk4 { steps_per_period: Some(400) });
    let table = Sweep::new(Controller::builder(Chained5).eps(0.1), 2.0)
        .frequencies([FrequencyChoice::automatic(), given(13), given(0)])
        .initial_states([x0])
        .settings(settings)
        .run()
        .unwrap();
    let labels: Vec<&str> = table.rows.iter().map(|r| r.frequencies.as_str()).collect();
    assert_eq!(labels, ["auto", "auto; auto; 13", "auto; auto; 0"]);
    // Each cell ran with its own frequencies: the same final state as a direct simulation.
    for (row, k) in table.rows.iter().zip([None, Some(13)]) {
        let b = Controller::builder(Chained5).eps(0.1);
        let b = match k {
            Some(k) => b.degree4_frequencies([ColumnFrequency::Degree4Thrice(k)]),
            None => b,
        };
        let direct = b.build().unwrap().simulate(x0, 2.0).settings(settings).run();
        assert_eq!(row.final_error, direct.unwrap().final_error(), "{k:?}");
    }
    assert_ne!(table.rows[0].final_error, table.rows[1].final_error);
    assert!(matches!(table.rows[2].outcome, RunOutcome::Invalid(_)), "{:?}", table.rows[2].outcome);
}
