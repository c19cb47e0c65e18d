//! Sweeps and their CSV refuse what would silently give a wrong table: a header
//! with columns swapped or renamed, shards of different splits or missing shards, a sweep
//! without runs, a NaN `eps`; NaN rows read from a file form one cell.

use crate::common::Unicycle;
use liestab_runtime::{
    Controller, Integrator, NoDrift, Shard, SimSettings, Sweep, SweepCsvError, SweepError,
    SweepTable,
};
use nalgebra::SVector;

type V3 = SVector<f64, 3>;

/// 2 eps x 4 starts = 8 short RK4 runs.
fn sweep() -> Sweep<'static, Unicycle, NoDrift, 3, 2> {
    Sweep::new(Controller::builder(Unicycle), 0.5)
        .eps([0.1, 0.05])
        .initial_states((0..4).map(|k| V3::new(0.5, -0.2 * k as f64, 0.3)))
        .settings(SimSettings::new().integrator(Integrator::rk4()))
        .threads(1)
}

fn csv<const N: usize>(t: &SweepTable<N>) -> String {
    let mut out = Vec::new();
    t.write_csv(&mut out).unwrap();
    String::from_utf8(out).unwrap()
}

/// The text with its first line (the header) replaced.
fn with_header(text: &str, header: &str) -> String {
    let (_, rows) = text.split_once('\n').unwrap();
    format!("{header}\n{rows}")
}

const HEADER: &str = "index,shard,shards,runs,eps,gamma,frequencies,x_0,y_0,theta_0,\
                      initial_error,final_error,decay_rate,practical_radius,peak_inputs,steps,outcome,message,\
                      settling_tolerance,settling_time";

#[test]
fn the_header_must_name_every_column_in_order() {
    let table = sweep().run().unwrap();
    let text = csv(&table);
    assert_eq!(text.lines().next(), Some(HEADER));
    assert_eq!(SweepTable::<3>::read_csv(text.as_bytes()).unwrap(), table);

    let swapped = with_header(&text, &HEADER.replace("eps,gamma", "gamma,eps"));
    let e = SweepTable::<3>::read_csv(swapped.as_bytes()).unwrap_err();
    assert_eq!(e.to_string(), "column 5 of the header is \"gamma\", expected \"eps\"");
    assert!(matches!(e, SweepCsvError::Column { position: 5, .. }), "{e:?}");

    let renamed = with_header(&text, &HEADER.replace("final_error", "error_at_end"));
    let e = SweepTable::<3>::read_csv(renamed.as_bytes()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "column 12 of the header is \"error_at_end\", expected \"final_error\""
    );

    let state = with_header(&text, &HEADER.replace("y_0", "y"));
    let e = SweepTable::<3>::read_csv(state.as_bytes()).unwrap_err();
    assert_eq!(e.to_string(), "column 9 of the header is \"y\", expected \"<state>_0\"");

    let short = with_header(&text, &HEADER.replace(",message", ""));
    let e = SweepTable::<3>::read_csv(short.as_bytes()).unwrap_err();
    assert_eq!(e.to_string(), "the header has 19 columns, expected 20");
}

#[test]
fn every_row_of_a_file_is_from_the_shard_it_names() {
    let text = csv(&sweep().shard(1, 2).run().unwrap());
    let rows: Vec<&str> = text.lines().collect();
    assert!(rows[1].starts_with("1,1,2,8,"), "{}", rows[1]);
    // A row of shard 1 of 4 among rows of shard 1 of 2.
    let mixed = text.replacen("3,1,2,8,", "3,1,4,8,", 1);
    let e = SweepTable::<3>::read_csv(mixed.as_bytes()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "line 3 is from shard 1 of 4 (of a sweep of 8 runs), line 2 from shard 1 of 2 (of a \
         sweep of 8 runs)"
    );
    // A table of unknown shard writes the shard columns empty and reads back as written.
    let mut unknown = sweep().shard(1, 2).run().unwrap();
    unknown.shard = None;
    let written = csv(&unknown);
    assert!(written.lines().nth(1).unwrap().starts_with("1,,,,0.1,"), "{written}");
    assert_eq!(SweepTable::<3>::read_csv(written.as_bytes()).unwrap(), unknown);
    // But not mixed with rows that name one.
    let half = written.replacen("3,,,,", "3,1,2,8,", 1);
    let e = SweepTable::<3>::read_csv(half.as_bytes()).unwrap_err();
    assert_eq!(e.to_string(), "line 3: cannot read column shard: \"1\"");
    // Run 2 is in shard 0 of 2, not 1.
    let foreign = text.replacen("3,1,2,8,", "2,1,2,8,", 1);
    let e = SweepTable::<3>::read_csv(foreign.as_bytes()).unwrap_err();
    assert_eq!(
        e.to_string(),
        "line 3: run 2 does not belong to shard 1 of 2 (of a sweep of 8 runs)"
    );
}

#[test]
fn merges_refuse_mismatched_splits_and_missing_shards() {
    let shard = |k, n| sweep().shard(k, n).run().unwrap();
    let read = |t: &SweepTable<3>| SweepTable::<3>::read_csv(csv(t).as_bytes()).unwrap();
    let whole = sweep().run().unwrap();
    assert_eq!(whole.shard, Some(Shard { index: 0, count: 1, runs: 8 }));

    // Shard 0 of 2 with shard 1 of 4 leaves runs 3 and 7 out.
    let e = SweepTable::merge([shard(0, 2), shard(1, 4)]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "the tables do not come from one split of one sweep: shard 0 of 2 (of a sweep of 8 \
         runs) and shard 1 of 4 (of a sweep of 8 runs)"
    );
    // A sweep of another size.
    let other = Sweep::new(Controller::builder(Unicycle), 0.5)
        .initial_states([V3::new(0.5, 0.0, 0.0)])
        .shard(1, 2)
        .run()
        .unwrap();
    let e = SweepTable::merge([shard(0, 2), other]).unwrap_err();
    assert!(matches!(e, SweepError::DifferentSplits { .. }), "{e}");

    // Shard 1 of 3 is missing: runs 1, 4 and 7.
    let e = SweepTable::merge([read(&shard(0, 3)), read(&shard(2, 3))]).unwrap_err();
    assert_eq!(
        e,
        SweepError::MissingRuns { missing: 3, runs: 8, first: 1, shards: vec![1], count: 3 }
    );
    assert_eq!(
        e.to_string(),
        "3 of the sweep's 8 runs are missing (the first is run 1), from shards [1] of 3: merge \
         every shard"
    );
    // A shard that lost a row.
    let mut lossy = shard(1, 3);
    lossy.rows.pop();
    let e = SweepTable::merge([shard(0, 3), lossy, shard(2, 3)]).unwrap_err();
    assert!(matches!(e, SweepError::MissingRuns { missing: 1, first: 7, .. }), "{e}");
    // Twice the same shard.
    let e = SweepTable::merge([shard(0, 2), shard(1, 2), shard(1, 2)]).unwrap_err();
    assert_eq!(e, SweepError::DuplicateRun { index: 1 });
    // A row that its table's shard does not hold.
    let mut edited = shard(1, 2);
    edited.rows[0].index = 2;
    let e = SweepTable::merge([shard(0, 2), edited]).unwrap_err();
    assert_eq!(e.to_string(), "run 2 does not belong to shard 1 of 2 (of a sweep of 8 runs)");
    // A table with rows but no shard.
    let mut unknown = shard(1, 2);
    unknown.shard = None;
    let e = SweepTable::merge([shard(0, 2), unknown]).unwrap_err();
    assert_eq!(e, SweepError::UnknownShard { rows: 4 });

    // Every shard, through CSV, in any order: the whole sweep, row for row.
    let merged =
        SweepTable::merge([read(&shard(2, 3)), read(&shard(0, 3)), read(&shard(1, 3))]).unwrap();
    assert_eq!(csv(&merged), csv(&whole));
}

#[test]
fn an_empty_shard_merges_through_its_csv() {
    // 8 runs in 10 shards: shards 8 and 9 are empty; their files have only the header.
    let empty = sweep().shard(9, 10).run().unwrap();
    assert_eq!(empty.shard, Some(Shard { index: 9, count: 10, runs: 8 }));
    assert!(empty.rows.is_empty() && empty.shard.unwrap().is_empty());
    let text = csv(&empty);
    assert_eq!(text, format!("{HEADER}\n"));
    let read = SweepTable::<3>::read_csv(text.as_bytes()).unwrap();
    assert_eq!(read.shard, None);
    let mut shards: Vec<SweepTable<3>> =
        (0..8).map(|k| sweep().shard(k, 10).run().unwrap()).collect();
    shards.push(read);
    assert_eq!(csv(&SweepTable::merge(shards).unwrap()), csv(&sweep().run().unwrap()));
    // Without shard 7 (run 7):
    let shards = (0..7).map(|k| sweep().shard(k, 10).run().unwrap());
    let e = SweepTable::merge(shards).unwrap_err();
    assert_eq!(
        e,
        SweepError::MissingRuns { missing: 1, runs: 8, first: 7, shards: vec![7], count: 10 }
    );
    let s = Shard { index: 2, count: 3, runs: 8 };
    assert_eq!((s.len(), s.holds(5), s.holds(6), s.holds(8)), (2, true, false, false));
}

#[test]
fn a_sweep_without_runs_is_an_error() {
    let none = Sweep::new(Controller::builder(Unicycle), 1.0);
    assert!(none.is_empty());
    let e = none.run().unwrap_err();
    assert_eq!(
        e.to_string(),
        "the sweep has no runs: no initial states (add them with initial_states, sample_box, \
         sample_ball or sample_sphere)"
    );
    let e = sweep().eps([]).run().unwrap_err();
    assert_eq!(e.to_string(), "the sweep has no runs: the list of eps values is empty");
    let e = sweep().gamma(Vec::new()).run().unwrap_err();
    assert_eq!(e, SweepError::NoRuns { list: "the list of gamma values is empty" });
    let e = sweep().frequencies([]).run().unwrap_err();
    assert_eq!(e, SweepError::NoRuns { list: "the list of frequency choices is empty" });
}

#[test]
fn a_nan_eps_or_gamma_is_refused_and_nan_rows_of_a_file_form_one_cell() {
    let e = sweep().eps([0.1, f64::NAN]).run().unwrap_err();
    assert_eq!(e, SweepError::NotANumber { parameter: "eps", position: Some(1) });
    assert_eq!(
        e.to_string(),
        "eps = NaN at position 1 of the swept values: a cell is named by its parameters; give \
         numbers"
    );
    let e = sweep().gamma([f64::NAN]).run().unwrap_err();
    assert_eq!(e, SweepError::NotANumber { parameter: "gamma", position: Some(0) });
    let template = Sweep::new(Controller::builder(Unicycle).gamma(f64::NAN), 0.5)
        .initial_states([V3::new(0.5, 0.0, 0.0)]);
    let e = template.run().unwrap_err();
    assert_eq!(
        e.to_string(),
        "gamma = NaN in the template (not swept): a cell is named by its parameters; give numbers"
    );
    // Other invalid values are rows (a failing run is a row, never an abort).
    let table = sweep().eps([-0.1]).run().unwrap();
    assert_eq!(table.rows.len(), 4);
    assert_eq!(table.cells().len(), 1);

    // A file may still hold NaN parameters (written by hand, or by another tool): the NaN
    // rows of a cell form one cell.
    let mut table = sweep().run().unwrap();
    for r in table.rows.iter_mut().filter(|r| r.eps == 0.1) {
        r.eps = f64::NAN;
    }
    let read = SweepTable::<3>::read_csv(csv(&table).as_bytes()).unwrap();
    for t in [&table, &read] {
        let cells = t.cells();
        assert_eq!(cells.len(), 2, "{cells:?}");
        assert!(cells[0].eps.is_nan() && cells[0].runs == 4, "{cells:?}");
        assert!(cells[1].eps == 0.05 && cells[1].runs == 4, "{cells:?}");
    }
    // 0 and -0 are one cell too.
    for (r, eps) in table.rows.iter_mut().zip([0.0, -0.0].into_iter().cycle()) {
        r.eps = eps;
    }
    assert_eq!(table.cells().len(), 1);
}
