//! Compile-time behaviour of `#[liestab::system]`: valid systems compile and run, malformed
//! ones fail with the messages snapshotted in `tests/ui/fail/*.stderr`.
//!
//! The valid systems (`tests/ui/pass/*.rs`) are compiled into this test binary, each in its
//! own module, and their `main` is run as a test: that is what trybuild's `pass` did, without
//! a second build of every dependency (`cargo build` in trybuild's own target directory) and
//! one `cargo` invocation per file. With only `compile_fail` cases, trybuild checks all of them
//! in a single `cargo check --keep-going`.

macro_rules! pass_cases {
    ($($name:ident => $file:literal,)*) => {
        $(
            mod $name {
                include!($file);

                #[test]
                fn compiles_and_runs() {
                    main();
                }
            }
        )*

        /// Every file in `tests/ui/pass` is one of the modules above.
        #[test]
        fn every_pass_case_is_compiled() {
            let mut listed = vec![$($file.trim_start_matches("../ui/pass/")),*];
            listed.sort_unstable();
            let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/ui/pass");
            let mut found: Vec<String> = std::fs::read_dir(dir)
                .expect("tests/ui/pass")
                .map(|e| e.expect("a directory entry").file_name().into_string().expect("UTF-8"))
                .filter(|f| f.ends_with(".rs"))
                .collect();
            found.sort_unstable();
            assert_eq!(found, listed, "add new pass cases to `pass_cases!` in tests/it/ui.rs");
        }
    };
}

pass_cases! {
    pass_auto_frame => "../ui/pass/auto_frame.rs",
    pass_issue_examples => "../ui/pass/issue_examples.rs",
    pass_syntax_variants => "../ui/pass/syntax_variants.rs",
}

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.compile_fail("ui/fail/*.rs");
}
