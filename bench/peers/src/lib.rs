//! C entry points to liestab's generated frames, so that a C harness times them exactly as it
//! times CasADi's generated code.

#![warn(missing_docs)]

use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::ControlAffine;

/// `F(x)` of the underwater vehicle, column-major, into `out[0..36]`.
///
/// # Safety
/// `x` must point to 6 readable and `out` to 36 writable `f64`s.
#[no_mangle]
pub unsafe extern "C" fn liestab_underwater_frame(x: *const f64, out: *mut f64) {
    let x = SVector::<f64, 6>::from_column_slice(unsafe { std::slice::from_raw_parts(x, 6) });
    let f = UnderwaterVehicle.frame(&x);
    unsafe { std::slice::from_raw_parts_mut(out, 36) }.copy_from_slice(f.as_slice());
}

/// `F(x)` of the front-wheel car, column-major, into `out[0..16]`.
///
/// # Safety
/// `x` must point to 4 readable and `out` to 16 writable `f64`s.
#[no_mangle]
pub unsafe extern "C" fn liestab_car_frame(x: *const f64, out: *mut f64) {
    let x = SVector::<f64, 4>::from_column_slice(unsafe { std::slice::from_raw_parts(x, 4) });
    let f = FrontWheelCar.frame(&x);
    unsafe { std::slice::from_raw_parts_mut(out, 16) }.copy_from_slice(f.as_slice());
}
