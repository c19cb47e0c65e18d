//! Compile-time behaviour of `#[liestab::system]`: valid systems compile and run, malformed
//! ones fail with the messages snapshotted in `tests/ui/fail/*.stderr`.

#[test]
fn ui() {
    let t = trybuild::TestCases::new();
    t.pass("tests/ui/pass/*.rs");
    t.compile_fail("tests/ui/fail/*.rs");
}
