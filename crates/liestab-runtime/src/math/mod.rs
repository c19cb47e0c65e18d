//! The elementary functions of the control law and of the generated code, in the working
//! float `T`: `f32`'s own kernels when `T` is `f32` (`f32` arithmetic only, `f32.rs`); in
//! `f64` the libm crate's: musl's sine and cosine (within an ulp of glibc's, the same on every
//! platform and faster than glibc's `sincos` on x86-64 Linux)
//! and CORE-MATH's correctly rounded cube root; `T`'s own (nalgebra's `ComplexField`) for
//! every other type.
//!
//! The choice is by type (`T` is `f32` or `f64` exactly, through `Any`), made at compile time.

mod f32;

use core::any::Any;

use crate::real::Real;

/// `v` as a `U` when `T` is `U`, else `None`; a constant after monomorphisation.
#[inline(always)]
fn same<T: Any + Copy, U: Any + Copy>(v: T) -> Option<U> {
    (&v as &dyn Any).downcast_ref::<U>().copied()
}

/// `f(v)` in `U` when `T` is `U`, else `None`. The test and the conversions stay at the call
/// site (no closure of the `Option` combinators between them), so that the optimiser sees
/// `Some` for `U` and drops `T`'s own function, whatever it inlines.
#[inline(always)]
fn in_type<T: Real, U: Any + Copy, R: Any + Copy, S: Any + Copy>(
    v: T,
    f: impl FnOnce(U) -> R,
) -> Option<S> {
    match same::<T, U>(v) {
        Some(v) => same(f(v)),
        None => None,
    }
}

/// `f(v)` in `f32` when `T` is `f32`, else `None`.
#[inline(always)]
fn in_f32<T: Real, R: Any + Copy, S: Any + Copy>(v: T, f: impl FnOnce(f32) -> R) -> Option<S> {
    in_type::<T, f32, R, S>(v, f)
}

/// `in_f32(v)`, else `in_f64(v)`, else `own(v)`: the kernel of `T`'s type.
#[inline(always)]
fn by_type<T: Real, A: Any + Copy, B: Any + Copy, S: Any + Copy>(
    v: T,
    in_f32: impl FnOnce(f32) -> A,
    in_f64: impl FnOnce(f64) -> B,
    own: impl FnOnce(T) -> S,
) -> S {
    if let Some(r) = in_type::<T, f32, A, S>(v, in_f32) {
        return r;
    }
    match in_type::<T, f64, B, S>(v, in_f64) {
        Some(r) => r,
        None => own(v),
    }
}

/// The smallest positive normal number of `T` (`f32`'s for `f32`, `f64`'s otherwise).
#[inline]
pub(crate) fn min_normal<T: Real>() -> T {
    by_type(
        T::one(),
        |_| f32::MIN_POSITIVE,
        |_| f64::MIN_POSITIVE,
        |_| nalgebra::convert(f64::MIN_POSITIVE),
    )
}

/// `(sin x, cos x)`; in `f32` within 5.2e-8 for every finite `x`, in `f64` within an ulp of
/// std's (glibc's on Linux).
#[inline]
pub fn sin_cos<T: Real>(x: T) -> (T, T) {
    by_type(x, f32::sin_cos, libm::sincos, |x| x.sin_cos())
}

/// `sin x`; in `f32` within 5.2e-8 for every finite `x`, in `f64` within an ulp of std's
/// (glibc's on Linux).
#[inline]
pub fn sin<T: Real>(x: T) -> T {
    by_type(x, |v| f32::sin_cos(v).0, libm::sin, |x| x.sin())
}

/// `cos x`; in `f32` within 5.2e-8 for every finite `x`, in `f64` within an ulp of std's
/// (glibc's on Linux).
#[inline]
pub fn cos<T: Real>(x: T) -> T {
    by_type(x, |v| f32::sin_cos(v).1, libm::cos, |x| x.cos())
}

/// `sqrt x`, correctly rounded; in `f32` on an Arm FPU its `vsqrt.f32` (libm's `sqrtf` is
/// software there).
#[inline]
pub fn sqrt<T: Real>(x: T) -> T {
    match in_f32(x, fpu::sqrt) {
        Some(r) => r,
        None => x.sqrt(),
    }
}

/// `x^n` for an integer `n`; in `f32` by repeated squaring in `f32` (`no_std` nalgebra takes
/// libm's `powf` for it, software `f64` on a single-precision FPU), within `|n|` roundings;
/// other types their own `powi`, `f64` bit for bit.
#[inline]
pub fn powi<T: Real>(x: T, n: i32) -> T {
    match in_f32(x, |v| f32::powi(v, n)) {
        Some(r) => r,
        None => x.powi(n),
    }
}

/// `(sin 2 pi p, cos 2 pi p)` for a phase `p` in `[-1/2, 1/2]` (in turns): in `f32` the quadrant
/// is split off exactly (within 6.5e-8); other types [`sin_cos`] of `T::two_pi() * p`.
#[inline]
pub(crate) fn sin_cos_turns<T: Real>(p: T) -> (T, T) {
    match in_f32(p, f32::sin_cos_turns) {
        Some(r) => r,
        None => sin_cos(T::two_pi() * p),
    }
}

/// The real cube root of `v` (signed), for the amplitude of a degree-3 bracket. In `f64` the
/// libm crate's (CORE-MATH's, correctly rounded, the same on every platform); in `f32` its own
/// (within 1.2 ulp, no `f64`); other types their own.
#[inline]
pub(crate) fn cbrt<T: Real>(v: T) -> T {
    by_type(v, f32::cbrt, libm::cbrt, |v| v.cbrt())
}

/// The `f32` square root of the FPU where Rust cannot reach it without `std` (Arm's hard-float
/// targets); elsewhere `f32`'s own (`std`'s or libm's, the hardware's where it has one).
#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
mod fpu;

#[cfg(not(all(target_arch = "arm", target_abi = "eabihf")))]
mod fpu {
    /// `f32`'s own square root.
    #[inline]
    pub(super) fn sqrt(x: f32) -> f32 {
        nalgebra::ComplexField::sqrt(x)
    }
}

#[cfg(test)]
mod tests {
    use super::{cbrt, cos, sin, sin_cos, sin_cos_turns, sqrt};

    /// The distance of `a` from `b` in units in the last place.
    fn ulps(a: f64, b: f64) -> u64 {
        let key = |v: f64| {
            let b = v.to_bits() as i64;
            if b < 0 {
                i64::MIN - b
            } else {
                b
            }
        };
        (key(a) - key(b)).unsigned_abs()
    }

    #[test]
    fn f64_takes_the_libm_crates_functions_within_an_ulp_of_std() {
        let mut worst = 0;
        for i in 0..200_000u32 {
            // Magnitudes from 1e-20 to 1e20, both signs (a Weyl sequence in [-1, 1)).
            let unit = (i as f64 * 0.754_877_666_246_692_7).fract() * 2.0 - 1.0;
            let x = unit * 10f64.powi((i % 41) as i32 - 20);
            let (s, c) = sin_cos(x);
            assert_eq!((s.to_bits(), c.to_bits()), {
                let (s, c) = libm::sincos(x);
                (s.to_bits(), c.to_bits())
            });
            assert_eq!((sin(x).to_bits(), cos(x).to_bits()), (s.to_bits(), c.to_bits()));
            worst = worst.max(ulps(s, x.sin())).max(ulps(c, x.cos()));
            assert_eq!(sqrt(x.abs()).to_bits(), x.abs().sqrt().to_bits());
            assert_eq!(cbrt(x).to_bits(), libm::cbrt(x).to_bits());
            let p = unit / 2.0;
            assert_eq!(sin_cos_turns(p), libm::sincos(std::f64::consts::TAU * p));
        }
        assert!(worst <= 1, "{worst} ulp from std's");
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::INFINITY).1.is_nan());
    }

    #[test]
    fn f32_takes_its_own_kernels() {
        for i in 0..10_000 {
            let x = (i as f32 - 5e3) * 0.0123;
            assert_eq!(sin_cos(x), super::f32::sin_cos(x));
            assert_eq!((sin(x), cos(x)), super::f32::sin_cos(x));
            assert_eq!(cbrt(x), super::f32::cbrt(x));
            assert_eq!(sqrt(x.abs()), x.abs().sqrt());
            let p = x / 61.5;
            assert_eq!(sin_cos_turns(p), super::f32::sin_cos_turns(p));
        }
    }

    #[test]
    fn f64_cube_roots_match_std_within_three_ulp() {
        let mut worst = 0.0f64;
        for i in 0..200_000 {
            // Signs, magnitudes from 1e-300 to 1e300, subnormals, integers.
            let x = (i as f64 - 1e5) * 1.37e-3 * 10f64.powi((i % 601) - 300);
            let (got, want) = (cbrt(x), x.cbrt());
            if want != 0.0 {
                worst = worst.max(((got - want) / want).abs());
            } else {
                assert_eq!(got, 0.0);
            }
        }
        assert!(worst <= 5.6e-16, "{worst:e}");
        assert_eq!(cbrt(-27.0f64), -3.0);
        assert_eq!(cbrt(5e-320f64), 5e-320f64.cbrt());
        assert!(cbrt(f64::NAN).is_nan() && cbrt(f64::NEG_INFINITY) == f64::NEG_INFINITY);
    }
}
