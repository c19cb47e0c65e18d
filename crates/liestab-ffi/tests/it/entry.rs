//! The entry points called from Rust as C would call them: the settings stand for the
//! builder's calls (the default settings give the default builder's controller, bit for bit),
//! pointers are checked before use, every error has its status, and messages are truncated
//! as `snprintf` truncates them.

use std::ffi::{c_char, c_void, CStr};

use liestab::models::{FrontWheelCar, UnderwaterVehicle};
use liestab::nalgebra::SVector;
use liestab::{BuildError, ControlError, Controller};
use liestab_ffi::{entry, Handle, Settings, Status};

type Car = Handle<FrontWheelCar, 4, 2, f64>;

fn car(settings: &Settings<4, 2>) -> Result<Box<Car>, Status> {
    let mut out: *mut Car = std::ptr::null_mut();
    // SAFETY: `settings` and `out` are valid for the call.
    match unsafe { entry::create(settings, &mut out, || FrontWheelCar) } {
        // SAFETY: `create` succeeded, so `out` is from `Box::into_raw`.
        Status::Ok => Ok(unsafe { Box::from_raw(out) }),
        refused => Err(refused),
    }
}

#[test]
fn default_settings_give_the_default_builders_controller_bit_for_bit() {
    let mut handle = car(&entry::default_settings()).expect("the defaults are valid");
    let rust = Controller::builder(FrontWheelCar).build().expect("valid");
    let x = [0.3, -0.2, 0.2, -0.1];
    // SAFETY: the handle and `x` are valid.
    assert_eq!(unsafe { entry::sample(&mut *handle, 0.25, x.as_ptr()) }, Status::Ok);
    let sample = rust.sample(0.25, &SVector::from(x)).expect("regular");
    let mut u = [0.0; 2];
    // SAFETY: the handle and `u` are valid.
    assert_eq!(unsafe { entry::inputs(&mut *handle, 0.31, u.as_mut_ptr()) }, Status::Ok);
    let want = sample.inputs(0.31);
    assert_eq!(u.map(f64::to_bits), [want[0].to_bits(), want[1].to_bits()]);
    assert_eq!(handle.controller().frequencies(), rust.frequencies());
}

#[test]
fn every_setting_reaches_the_builder() {
    let s = Settings::<4, 2> {
        column_gains: [1.0, 2.0, 0.5, 0.25],
        eps: 0.4,
        target: [0.1, 0.0, 0.0, 0.0],
        frequencies: [[0, 0], [0, 0], [7, 0], [1, 4]],
        input_limits: [1.0, 3.0],
        amplitude_weights: [1.0, 3.0],
        max_condition: 1e6,
        ..Settings::default()
    };
    let handle = car(&s).expect("valid");
    let c = handle.controller();
    assert_eq!(c.column_gains(), &[1.0, 2.0, 0.5, 0.25]);
    assert_eq!((c.eps(), c.target()[0], c.input_limits()), (0.4, 0.1, Some(&[1.0, 3.0])));
    let rust = Controller::builder(FrontWheelCar)
        .column_gains([1.0, 2.0, 0.5, 0.25])
        .eps(0.4)
        .target(SVector::from([0.1, 0.0, 0.0, 0.0]))
        .degree2_frequencies([7])
        .degree3_frequencies([(1, 4)])
        .input_limits([1.0, 3.0])
        .amplitude_weights([1.0, 3.0])
        .max_condition(1e6)
        .build()
        .expect("valid");
    assert_eq!(c.frequencies(), rust.frequencies());
    let x = SVector::from([2.0, -1.0, 0.5, 0.3]);
    assert_eq!(c.inputs(0.1, &x), rust.inputs(0.1, &x));
}

#[test]
fn invalid_settings_are_the_builders_errors_as_statuses() {
    type Change = fn(&mut Settings<4, 2>);
    let cases: [(Change, Status); 6] = [
        (|s| s.gamma = f64::NAN, Status::InvalidParameter),
        (|s| s.column_gains[1] = -1.0, Status::InvalidParameter),
        (|s| s.input_limits[0] = 0.0, Status::InvalidParameter),
        (|s| s.frequencies[3] = [2, 1], Status::InvalidFrequency),
        (|s| s.frequencies[2] = [0, 0], Status::Ok),
        (|s| s.target[3] = f64::INFINITY, Status::InvalidParameter),
    ];
    for (change, status) in cases {
        let mut s = Settings::default();
        change(&mut s);
        assert_eq!(car(&s).err().unwrap_or(Status::Ok), status, "{s:?}");
        let mut message = [0 as c_char; 1024];
        // SAFETY: `s` and `message` are valid.
        let checked = unsafe {
            entry::check_settings::<FrontWheelCar, 4, 2, f64>(
                &s,
                message.as_mut_ptr(),
                1024,
                || FrontWheelCar,
            )
        };
        assert_eq!(checked, status);
        // SAFETY: `check_settings` NUL-terminates.
        let text = unsafe { CStr::from_ptr(message.as_ptr()) }.to_str().expect("UTF-8");
        let want = s.build::<FrontWheelCar, f64>(FrontWheelCar).err().map(|e| e.to_string());
        assert_eq!(text, want.as_deref().unwrap_or("ok"));
    }
}

#[test]
fn null_misaligned_and_small_pointers_are_refused_before_use() {
    let s = Settings::<4, 2>::default();
    let mut handle = car(&s).expect("valid");
    let x = [0.0f64; 5];
    let odd = x.as_ptr().cast::<u8>().wrapping_add(1).cast::<f64>();
    // SAFETY: every pointer is NULL, misaligned (refused before use) or valid.
    unsafe {
        assert_eq!(entry::sample(&mut *handle, 0.0, std::ptr::null()), Status::NullPointer);
        assert_eq!(entry::sample(&mut *handle, 0.0, odd), Status::MisalignedPointer);
        assert_eq!(
            entry::sample::<FrontWheelCar, 4, 2, f64>(std::ptr::null_mut(), 0.0, x.as_ptr()),
            Status::NullPointer
        );
        let mut u = [0.0; 2];
        assert_eq!(entry::inputs(&mut *handle, 0.0, u.as_mut_ptr()), Status::NotSampled);
        let mut storage = [0u64; 8];
        let small = entry::init::<FrontWheelCar, 4, 2, f64>(
            storage.as_mut_ptr().cast::<c_void>(),
            64,
            &s,
            || FrontWheelCar,
        );
        assert_eq!(small, Status::StorageTooSmall);
        let mut out: *mut Car = std::ptr::null_mut();
        assert_eq!(
            entry::create(std::ptr::null(), &mut out, || FrontWheelCar),
            Status::NullPointer
        );
        assert!(out.is_null());
    }
}

#[test]
fn a_controller_lives_in_the_callers_storage() {
    let size = entry::controller_size::<Car>();
    assert!(entry::controller_align::<Car>() <= 16);
    #[repr(align(16))]
    struct Storage([u8; 4096]);
    let mut storage = Storage([0; 4096]);
    assert!(size <= storage.0.len(), "{size}");
    let s = Settings::<4, 2>::default();
    let p = storage.0.as_mut_ptr().cast::<c_void>();
    // SAFETY: the storage holds 4096 bytes aligned to 16.
    let status = unsafe { entry::init::<FrontWheelCar, 4, 2, f64>(p, 4096, &s, || FrontWheelCar) };
    assert_eq!(status, Status::Ok);
    let x = [0.1, 0.1, 0.0, 0.0];
    let mut a = [0.0; 4];
    // SAFETY: `init` put a handle there.
    unsafe {
        assert_eq!(entry::sample(p.cast::<Car>(), 0.0, x.as_ptr()), Status::Ok);
        assert_eq!(entry::coefficients(p.cast::<Car>(), a.as_mut_ptr()), Status::Ok);
    }
    let rust = Controller::builder(FrontWheelCar).build().expect("valid");
    assert_eq!(SVector::from(a), rust.coefficients(0.0, &SVector::from(x)).expect("regular"));
}

#[test]
fn the_frame_and_fields_are_the_systems_column_by_column() {
    let mut handle = car(&Settings::default()).expect("valid");
    let x = [0.5, -1.0, 0.7, 0.3];
    let (mut frame, mut fields) = ([0.0; 16], [0.0; 8]);
    // SAFETY: every pointer is valid for the lengths given.
    unsafe {
        assert_eq!(entry::frame(&mut *handle, x.as_ptr(), frame.as_mut_ptr()), Status::Ok);
        assert_eq!(entry::fields(&mut *handle, x.as_ptr(), fields.as_mut_ptr()), Status::Ok);
    }
    use liestab::ControlAffine;
    let xs = SVector::from(x);
    assert_eq!(frame.as_slice(), FrontWheelCar.frame(&xs).as_slice());
    assert_eq!(fields.as_slice(), FrontWheelCar.fields(&xs).as_slice());
    // Column 2 is [drive, steer] = (cos theta sin phi, sin theta sin phi, -cos phi, 0).
    let (t, p) = (x[2], x[3]);
    assert_eq!(frame[8..12], [t.cos() * p.sin(), t.sin() * p.sin(), -p.cos(), 0.0]);
}

#[test]
fn every_error_variant_has_its_own_status() {
    let x = SVector::from([0.0; 4]);
    let control: [(ControlError<4>, Status); 7] = [
        (
            ControlError::SingularFrame { t: 0.0, x, condition: 1.0, max_condition: 1.0 },
            Status::SingularFrame,
        ),
        (ControlError::NonFiniteState { t: 0.0, x }, Status::NonFiniteState),
        (ControlError::NonFiniteGradient { t: 0.0, x }, Status::NonFiniteGradient),
        (ControlError::InvalidTime { t: 0.0, eps: 1.0 }, Status::InvalidTime),
        (ControlError::Overflow { t: 0.0, x }, Status::Overflow),
        (ControlError::LimitsUnreachable { t: 0.0, x }, Status::LimitsUnreachable),
        (ControlError::InvalidSteps { steps: 0, max: 1.0 }, Status::InvalidSteps),
    ];
    for (e, status) in control {
        assert_eq!(Status::of_control(&e), status, "{e}");
    }
    let auv = Controller::builder(UnderwaterVehicle)
        .target(SVector::from([0.0, 0.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2, 0.0]))
        .build()
        .expect_err("det F = 1 / cos x5");
    assert!(matches!(auv, BuildError::SingularAtTarget { .. }));
    assert_eq!(Status::of_build(&auv), Status::SingularAtTarget);
    // Every code is distinct, found again from its number, and has a sentence.
    for s in Status::ALL {
        assert_eq!(Status::from_code(s as i32), Some(s));
        assert!(!s.message().is_empty());
    }
    let codes: std::collections::BTreeSet<i32> = Status::ALL.iter().map(|s| *s as i32).collect();
    assert_eq!(codes.len(), Status::ALL.len());
    assert_eq!(Status::from_code(7), None);
    // SAFETY: `status_message` returns static NUL-terminated strings.
    let unknown = unsafe { CStr::from_ptr(entry::status_message(7)) };
    assert_eq!(unknown.to_str(), Ok("unknown status code"));
}

#[test]
fn messages_are_truncated_and_always_terminated() {
    let mut handle = car(&Settings::default()).expect("valid");
    let x = [f64::NAN, 0.0, 0.0, 0.0];
    // SAFETY: the handle and `x` are valid.
    assert_eq!(unsafe { entry::sample(&mut *handle, 0.0, x.as_ptr()) }, Status::NonFiniteState);
    let full = "the state is not finite at t = 0: x = (NaN, 0, 0, 0)";
    for capacity in [0usize, 1, 5, full.len(), full.len() + 1, 200] {
        let mut buf = vec![b'#' as c_char; capacity.max(1)];
        let p = if capacity == 0 { std::ptr::null_mut() } else { buf.as_mut_ptr() };
        // SAFETY: `buf` holds `capacity` bytes (or is NULL with 0).
        let status = unsafe { entry::last_error(&mut *handle, p, capacity) };
        assert_eq!(status, Status::NonFiniteState);
        if capacity > 0 {
            // SAFETY: NUL-terminated within the capacity.
            let text = unsafe { CStr::from_ptr(buf.as_ptr()) }.to_str().expect("UTF-8");
            assert_eq!(text, &full[..full.len().min(capacity - 1)], "capacity {capacity}");
        }
    }
}

#[test]
fn a_panic_stops_at_the_boundary_as_a_status() {
    let s = Settings::<4, 2>::default();
    let mut out: *mut Car = std::ptr::null_mut();
    // The system value is the caller's code; a panic in it must not unwind into C.
    // SAFETY: `s` and `out` are valid.
    let status = unsafe {
        entry::create::<FrontWheelCar, 4, 2, f64>(&s, &mut out, || panic!("a system that panics"))
    };
    assert_eq!(status, Status::Panic);
    assert!(out.is_null());
}
