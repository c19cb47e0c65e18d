//! The front-wheel car's controller in `float`, `no_std` and allocation-free: the same
//! `carf` export as `examples/c` (so the same header, `examples/c/include/carf.h`), for a C
//! program on a Cortex-M4. `link.ld`, `startup.c` and the commands in
//! `docs/guide/src/c-abi.md` link it with `../carf.c` for QEMU's mps2-an386.

#![no_std]
// The panic handler calls C's `abort`; the export's functions need `no_mangle`.
#![allow(unsafe_code)]

liestab::export_c!(liestab::models::FrontWheelCar, prefix = "carf", float = f32);

extern "C" {
    /// newlib's `abort`: ends the program (under semihosting, QEMU with a failure status).
    fn abort() -> !;
}

/// A panic stops the program instead of unwinding into C (the entry points have no
/// panicking operation of their own; this is for a bug).
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // SAFETY: `abort` takes nothing and never returns; it is safe to call at any point.
    unsafe { abort() }
}
