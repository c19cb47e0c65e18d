//! The entry points that `export_c!` wraps in `extern "C"` functions: each checks its
//! pointers (in `raw.rs`), runs the Rust API behind a panic guard and returns a [`Status`].
//!
//! # Safety (every function here)
//! The C caller's contract, which the header repeats: a non-null pointer argument points to
//! as many valid, aligned values as the header states for it (`N` states, `M` inputs, `N * N`
//! frame entries, `capacity` message bytes), alive and not accessed by anyone else during
//! the call; a handle comes from `init` or `create` of the same export and is not freed; one
//! handle is used by one thread at a time. NULL and misaligned pointers are refused.
// The functions are `unsafe fn` for that contract; there is no unsafe block here (every
// pointer is read or written in `raw.rs`).
#![allow(unsafe_code)]

use core::ffi::{c_char, c_void};
use core::mem::{align_of, size_of};

use liestab_runtime::{ControlAffine, Real};

use crate::guard::guard;
use crate::handle::{Handle, StatusFmt};
use crate::raw;
use crate::settings::Settings;
use crate::status::Status;

/// The Rust builder's defaults.
pub fn default_settings<const N: usize, const M: usize>() -> Settings<N, M> {
    Settings::default()
}

/// The bytes `init` needs.
pub fn controller_size<H>() -> usize {
    size_of::<H>()
}

/// The alignment `init`'s storage needs.
pub fn controller_align<H>() -> usize {
    align_of::<H>()
}

/// Builds a controller into the caller's storage (no allocation).
///
/// # Safety
/// See the module: `storage` holds `size` writable bytes.
pub unsafe fn init<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    storage: *mut c_void,
    size: usize,
    settings: *const Settings<N, M>,
    system: impl FnOnce() -> S,
) -> Status {
    guard(|| {
        let settings = raw::read_one(settings)?;
        let handle =
            Handle::<S, N, M, T>::new(&settings, system()).map_err(|e| Status::of_build(&e))?;
        raw::init(storage, size, handle)
    })
}

/// Builds a controller on the heap and writes its handle to `*out` (`std` only).
///
/// # Safety
/// See the module: `out` has room for one pointer.
pub unsafe fn create<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    settings: *const Settings<N, M>,
    out: *mut *mut Handle<S, N, M, T>,
    system: impl FnOnce() -> S,
) -> Status {
    guard(|| {
        let settings = raw::read_one(settings)?;
        let handle =
            Handle::<S, N, M, T>::new(&settings, system()).map_err(|e| Status::of_build(&e))?;
        #[cfg(feature = "std")]
        return raw::create(out, handle);
        #[cfg(not(feature = "std"))]
        {
            let _ = (out, handle);
            Err(Status::NoAllocator)
        }
    })
}

/// Frees a handle from `create`; NULL is ignored.
///
/// # Safety
/// See the module: `handle` came from `create` and is freed once.
pub unsafe fn free<H>(handle: *mut H) {
    #[cfg(feature = "std")]
    let _ = guard(|| {
        raw::free(handle);
        Ok(())
    });
    #[cfg(not(feature = "std"))]
    let _ = handle;
}

/// Checks settings without keeping the controller; writes the build error's full message
/// (or `ok`) to `message`.
///
/// # Safety
/// See the module.
pub unsafe fn check_settings<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    settings: *const Settings<N, M>,
    message: *mut c_char,
    capacity: usize,
    system: impl FnOnce() -> S,
) -> Status {
    guard(|| {
        let settings = raw::read_one(settings)?;
        match settings.build::<S, T>(system()) {
            Ok(_) => raw::write_message(message, capacity, "ok").map(|_| ()),
            Err(e) => {
                raw::write_message(message, capacity, &e)?;
                Err(Status::of_build(&e))
            }
        }
    })
}

/// Samples the state `x` (`N` values) at `t` and holds `a(x)` for the period.
///
/// # Safety
/// See the module.
pub unsafe fn sample<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    handle: *mut Handle<S, N, M, T>,
    t: T,
    x: *const T,
) -> Status {
    guard(|| {
        let h = raw::handle(handle)?;
        let x = raw::read::<T, N>(x)?;
        match h.sample(t, x) {
            Status::Ok => Ok(()),
            refused => Err(refused),
        }
    })
}

/// Writes the inputs at `t` (`M` values) from the held coefficients.
///
/// # Safety
/// See the module.
pub unsafe fn inputs<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    handle: *mut Handle<S, N, M, T>,
    t: T,
    u: *mut T,
) -> Status {
    guard(|| {
        let h = raw::handle(handle)?;
        raw::write(u, h.inputs(t)?)
    })
}

/// Writes the held coefficients `a(x(t_j))` (`N` values).
///
/// # Safety
/// See the module.
pub unsafe fn coefficients<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    handle: *mut Handle<S, N, M, T>,
    a: *mut T,
) -> Status {
    guard(|| {
        let h = raw::handle(handle)?;
        raw::write(a, h.coefficients()?)
    })
}

/// Writes `F(x)` (`N * N` values, column `j` at `out[j * N ..]`).
///
/// # Safety
/// See the module.
pub unsafe fn frame<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    handle: *mut Handle<S, N, M, T>,
    x: *const T,
    out: *mut T,
) -> Status {
    guard(|| {
        let h = raw::handle(handle)?;
        let x = raw::read::<T, N>(x)?;
        raw::write_nested(out, h.frame(x)?)
    })
}

/// Writes the input fields at `x` (`M * N` values, field `i` at `out[i * N ..]`).
///
/// # Safety
/// See the module.
pub unsafe fn fields<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    handle: *mut Handle<S, N, M, T>,
    x: *const T,
    out: *mut T,
) -> Status {
    guard(|| {
        let h = raw::handle(handle)?;
        let x = raw::read::<T, N>(x)?;
        raw::write_nested(out, h.fields(x)?)
    })
}

/// Returns the last call's status and writes its full message (truncated to `capacity`
/// bytes, NUL included); a NULL handle gives `NullPointer` and its sentence.
///
/// # Safety
/// See the module.
pub unsafe fn last_error<S: ControlAffine<N, M>, const N: usize, const M: usize, T: Real>(
    handle: *mut Handle<S, N, M, T>,
    message: *mut c_char,
    capacity: usize,
) -> Status {
    guard(|| match raw::handle(handle) {
        Ok(h) => {
            raw::write_message(message, capacity, h.last_message())?;
            match h.last_status() {
                Status::Ok => Ok(()),
                last => Err(last),
            }
        }
        Err(refused) => {
            raw::write_message(message, capacity, StatusFmt(refused))?;
            Err(refused)
        }
    })
}

/// The static sentence of a status code (for any integer: an unknown code has one too).
pub fn status_message(code: i32) -> *const c_char {
    match Status::from_code(code) {
        Some(s) => s.message().as_ptr(),
        None => c"unknown status code".as_ptr(),
    }
}
