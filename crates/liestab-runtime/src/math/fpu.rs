//! The square root of Arm's FPU (`vsqrt.f32`), which Rust reaches only through `std` or
//! unstable intrinsics: `libm`'s `sqrtf` computes it in integer arithmetic on Arm.
#![allow(unsafe_code)]

/// `sqrt x` by `vsqrt.f32`, correctly rounded (IEEE 754). The operands pass in core registers:
/// Rust's `sreg` operands need the double-precision `vfp2` feature, which a Cortex-M4F lacks;
/// `s0` is saved and restored around it.
#[inline]
pub(super) fn sqrt(x: f32) -> f32 {
    let r: u32;
    // SAFETY: the instructions only read and write `s0`, which they restore, the operands'
    // core registers and FPSCR's cumulative exception flags; no memory, no stack.
    unsafe {
        core::arch::asm!(
            "vmov {saved}, s0",
            "vmov s0, {x}",
            "vsqrt.f32 s0, s0",
            "vmov {r}, s0",
            "vmov s0, {saved}",
            x = in(reg) x.to_bits(),
            r = lateout(reg) r,
            saved = out(reg) _,
            // Not `preserves_flags`: on Arm the flags it promises to keep include FPSCR's
            // exception flags, which `vsqrt` sets (invalid for a negative operand, inexact).
            options(pure, nomem, nostack),
        );
    }
    f32::from_bits(r)
}
