//! `export_c!` in a Rust test: the exported functions called as C calls them, for a system
//! with a parameter (`system = ...`) in `float`.

use std::ffi::CStr;

use liestab::models::Unicycle;
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller};

liestab::export_c!(
    liestab::models::Unicycle,
    prefix = "uni",
    float = f32,
    system = liestab::models::Unicycle { r: 0.5 },
);

#[test]
fn the_exported_functions_use_the_given_system_value_in_float() {
    assert_eq!((UNI_STATES, UNI_INPUTS), (3, 2));
    let settings: uni_settings = uni_default_settings();
    let mut c: *mut uni_controller = std::ptr::null_mut();
    // SAFETY: every pointer is valid for the lengths the header states.
    unsafe {
        assert_eq!(uni_create(&settings, &mut c), uni_status::Ok);
        let x = [0.5f32, -0.25, 0.125];
        let mut f = [0.0f32; 6];
        assert_eq!(uni_fields(c, x.as_ptr(), f.as_mut_ptr()), uni_status::Ok);
        let want = Unicycle { r: 0.5 }.fields(&SVector::from(x));
        assert_eq!(f.as_slice(), want.as_slice());
        assert_eq!(uni_sample(c, 0.0, x.as_ptr()), uni_status::Ok);
        let mut u = [0.0f32; 2];
        assert_eq!(uni_inputs(c, 0.03, u.as_mut_ptr()), uni_status::Ok);
        let rust = Controller::builder(Unicycle { r: 0.5 }).build_in::<f32>().expect("valid");
        let sample = rust.sample(0.0, &SVector::from(x)).expect("regular");
        assert_eq!(SVector::from(u), sample.inputs(0.03));
        let name = |k| CStr::from_ptr(uni_column_name(k)).to_str().expect("UTF-8");
        assert_eq!([name(0), name(1), name(2)], ["roll", "turn", "[roll, turn]"]);
        assert!(uni_column_name(3).is_null());
        uni_free(c);
    }
}
