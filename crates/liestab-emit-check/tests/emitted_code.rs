//! The compiled output of `#[liestab::system]` against num-dual, entry by entry, on the
//! systems that the build script generates and on those of the repository's DSL data files.

use liestab_emit_check::Report;

#[allow(dead_code, unused_variables, unused_parens, missing_docs, clippy::all, clippy::pedantic)]
mod generated {
    include!(concat!(env!("OUT_DIR"), "/generated.rs"));
}

/// Comparisons below which the test would not be worth its name, whatever the generator says.
const MIN_GENERATED_COMPARISONS: usize = 100_000;

#[test]
fn emitted_code_agrees_with_num_dual_on_generated_systems() {
    let mut report = Report::default();
    generated::check_generated(&mut report);
    println!("{report}");
    assert_eq!(report.failures, 0, "{report}");
    assert_eq!(report.systems, generated::GENERATED_SYSTEMS);
    assert!(report.systems >= 200, "{report}");
    assert_eq!(report.comparisons, generated::GENERATED_COMPARISONS);
    assert!(report.comparisons >= MIN_GENERATED_COMPARISONS, "{report}");
    assert_eq!(report.joint_comparisons * 2, report.comparisons);
    // The specialised solve covers every random frame: they have 2 to 5 states, so no block
    // exceeds the unrolled LU's 8 rows.
    assert_eq!(report.solve_systems, report.systems, "{report}");
    assert!(report.solve_comparisons >= 2_000, "{report}");
    assert!(report.path_comparisons >= 16 * 40, "{report}");
    assert!(report.path_well_conditioned * 2 >= report.path_comparisons, "{report}");
}

#[test]
fn emitted_code_agrees_with_num_dual_on_the_data_files() {
    let mut report = Report::default();
    generated::check_data_files(&mut report);
    println!("{report}");
    assert_eq!(report.failures, 0, "{report}");
    assert_eq!(report.systems, 6);
    assert_eq!(report.comparisons, generated::DATA_FILES_COMPARISONS);
    assert!(report.comparisons >= 2_000, "{report}");
    // Every data file: the car, the underwater vehicle, the syntax variants, the chained form
    // of order 5, and with the runtime's unrolled LU on the emitted entries the stress system
    // (one dense 8 x 8 block) and the two-trailer robot (a block whose determinant multiplies
    // out past the limit).
    assert_eq!(report.solve_systems, 6, "{report}");
    assert!(report.solve_comparisons >= 6 * 16 * 3, "{report}");
}

#[test]
fn generated_systems_cover_the_whole_dsl() {
    let expected = [
        "sin", "cos", "tan", "sec", "csc", "cot", "asin", "acos", "atan", "atan2", "sinh", "cosh",
        "tanh", "exp", "ln", "sqrt", "abs", "signum", "powi", "powf", "pow",
    ];
    let names: Vec<&str> = generated::FUNCTION_USES.iter().map(|(f, _)| *f).collect();
    assert_eq!(names, expected);
    for (f, uses) in generated::FUNCTION_USES {
        assert!(uses >= 20, "`{f}` occurs only {uses} times");
    }
    let [fields, degree2, degree3, degree4] = generated::COLUMN_KINDS;
    let minimums = [
        ("calls in method syntax", generated::METHOD_CALLS, 100),
        ("uses of pi", generated::PI_USES, 20),
        ("uses of parameters", generated::PARAM_USES, 50),
        ("fields as frame columns", fields, 200),
        ("degree-2 brackets", degree2, 100),
        ("degree-3 brackets", degree3, 50),
        ("degree-4 brackets", degree4, 8),
    ];
    for (what, count, min) in minimums {
        assert!(count >= min, "only {count} {what}");
    }
}
