//! No panic crosses the C boundary: with `std` a panic is caught and becomes
//! [`Status::Panic`]; without, the entry points contain no panicking operation of their own
//! (fixed-size arrays indexed within their sizes, no unwrap), and the firmware's panic
//! handler (abort) would stop the program rather than unwind into C.

use crate::status::Status;

/// Runs `f`, its error as the status.
#[inline]
pub(crate) fn guard(f: impl FnOnce() -> Result<(), Status>) -> Status {
    #[cfg(feature = "std")]
    let result =
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).unwrap_or(Err(Status::Panic));
    #[cfg(not(feature = "std"))]
    let result = f();
    match result {
        Ok(()) => Status::Ok,
        Err(status) => status,
    }
}
