//! `f32`'s own kernels: the sine and cosine of any angle and of a phase in turns, and the cube
//! root, in `f32` arithmetic only, so that a single-precision FPU (a Cortex-M4F) needs no
//! software `f64`: libm's `sinf`, `cosf` and `cbrtf` compute in `f64`.
//!
//! Bounds against `f64`: `sin_cos` within 5.2e-8 of the exact values for every finite `f32`
//! (NaN for infinities and NaN), `sin_cos_turns` within 6.5e-8 on `[-1/2, 1/2]`, `cbrt`
//! within 1.2 ulp for every `f32`. The tests at the end sample one `f32` in 7 to 97 and dense
//! grids; every `f32` is checked by the ignored `every_f32_is_within_the_bounds`
//! (`cargo test --release -p liestab-runtime -- --ignored every_f32`).

use core::f32::consts::{FRAC_2_PI, TAU};

/// FreeBSD's `__kernel_sindf` coefficients (minimax for `sin` on `|x| <= pi / 4`), in `f32`.
const SIN: [f32; 4] = [
    -0.166_666_666_416_265_24_f64 as f32,
    0.008_333_329_385_889_463_f64 as f32,
    -0.000_198_393_348_360_966_3_f64 as f32,
    2.718_311_493_989_822e-6_f64 as f32,
];

/// FreeBSD's `__kernel_cosdf` coefficients (minimax for `cos` on `|x| <= pi / 4`), in `f32`
/// (the first rounds to `-1/2`).
const COS: [f32; 4] = [
    -0.499_999_997_251_031_f64 as f32,
    0.041_666_623_323_739_06_f64 as f32,
    -0.001_388_676_377_460_993_f64 as f32,
    2.439_044_879_627_741e-5_f64 as f32,
];

/// `pi / 2` in four parts (Cody and Waite): 8, 11 and 11 significant bits, so that `k P1`,
/// `k P2` and `k P3` are exact for `k < 2^12`, and the rest (`pi / 2 - P1 - ... - P4` is
/// 8.3e-20). As bits: 1.5703125, 4.837513e-4, 7.549534e-8 and 2.563344e-12.
const PIO2: [f32; 4] = [
    f32::from_bits(0x3fc9_0000),
    f32::from_bits(0x39fd_a000),
    f32::from_bits(0x33a2_2000),
    f32::from_bits(0x2c34_611a),
];

/// Below this `|x|` the reduction is Cody and Waite's (`k = round(2 |x| / pi) < 2^12`);
/// above it Payne and Hanek's, in integers.
const CODY_WAITE_LIMIT: f32 = 4096.0;

/// `pi / 2 * 2^31`, rounded: `pi / 2` in fixed point.
const PIO2_FIXED: u64 = 0xc90f_daa2;

/// The bits of `2 / pi` after the binary point, 32 to a word, after a word of zeros (the bits
/// before the point): the 96 that [`payne_hanek`] takes from bit `e - 1` on, for every finite
/// `f32` (`e <= 104`).
const TWO_OVER_PI: [u32; 8] =
    [0, 0xa2f9_836e, 0x4e44_1529, 0xfc27_57d1, 0xf534_ddc0, 0xdb62_9599, 0x3c43_9041, 0xfe51_63ab];

/// `2 pi - TAU`: what `2 pi` loses in `f32`.
const TAU_LO: f32 = (core::f64::consts::TAU - TAU as f64) as f32;

/// `2^23`: adding and subtracting it rounds an `f32` below it to an integer.
const ROUNDER: f32 = 8_388_608.0;

/// `v` rounded to the nearest integer (ties to even), exact; `v` itself from `2^23` on, where
/// every `f32` is an integer. Needs no `floor` call.
#[inline]
fn round(v: f32) -> f32 {
    if v.abs() < ROUNDER {
        if v >= 0.0 {
            (v + ROUNDER) - ROUNDER
        } else {
            (v - ROUNDER) + ROUNDER
        }
    } else {
        v
    }
}

/// `(sin(x + lo), cos(x + lo))` for `|x| <= pi / 4` (and a little beyond) and a small `lo` (a
/// remainder's rounding error): the minimax polynomials, `lo` to first order, and the cosine's
/// `1 - x^2 / 2` with its rounding error carried (`COS[0]` is `-1/2` in `f32`), each rounded
/// once at the end: within 0.76 and 0.78 ulp for `lo = 0`.
#[inline]
fn kernel(x: f32, lo: f32) -> (f32, f32) {
    let z = x * x;
    let half = 0.5 * z;
    let w = 1.0 - half;
    let sin = x + (x * z * (SIN[0] + z * (SIN[1] + z * (SIN[2] + z * SIN[3]))) + lo * w);
    let tail = z * z * (COS[1] + z * (COS[2] + z * COS[3]));
    let cos = w + ((((1.0 - w) - half) + tail) - lo * x);
    (sin, cos)
}

/// `(sin, cos)` of `x + q pi / 2` from `(sin x, cos x)` (`q` modulo 4).
#[inline]
fn quadrant(q: u32, (sin, cos): (f32, f32)) -> (f32, f32) {
    match q & 3 {
        0 => (sin, cos),
        1 => (cos, -sin),
        2 => (-sin, -cos),
        _ => (-cos, sin),
    }
}

/// `(sin 2 pi p, cos 2 pi p)` for a phase `p` in `[-1/2, 1/2]` (in turns): the quadrant
/// `q = round(4 p)` is split off exactly, and the kernel evaluated at `2 pi (p - q / 4)`.
#[inline]
pub(crate) fn sin_cos_turns(p: f32) -> (f32, f32) {
    let q = round(4.0 * p);
    // Exact: q / 4 is a multiple of 1/4 next to p; 2 pi's rounding to f32 is carried.
    let d = p - q / 4.0;
    // q is one of -2, -1, 0, 1, 2 (as u32 modulo 4: two's complement).
    quadrant(q as i32 as u32, kernel(TAU * d, TAU_LO * d))
}

/// `x^n` by repeated squaring (`1 / x^-n` for negative `n`).
pub(crate) fn powi(x: f32, n: i32) -> f32 {
    let (mut base, mut e, mut acc) = (x, n.unsigned_abs(), 1.0f32);
    while e > 0 {
        if e & 1 == 1 {
            acc *= base;
        }
        e >>= 1;
        if e > 0 {
            base *= base;
        }
    }
    if n < 0 {
        1.0 / acc
    } else {
        acc
    }
}

/// `(sin x, cos x)` for any `x`: `|x|` reduced to `[-pi / 4, pi / 4]` and a quadrant (Cody and
/// Waite's four-part `pi / 2` below 4096, whose products and first two subtractions are exact,
/// the third's rounding error and the fourth part carried to first order, so that the sines
/// near zero keep their relative accuracy; the integer Payne-Hanek reduction above), then the
/// kernel: within 0.81 ulp of the exact values from `pi / 4` to 8 (0.78 below), 5.2e-8
/// everywhere. NaN for infinities and NaN.
#[inline]
pub(crate) fn sin_cos(x: f32) -> (f32, f32) {
    let a = x.abs();
    let (q, r, lo) = if a < CODY_WAITE_LIMIT {
        let k = round(a * FRAC_2_PI);
        let (t, p) = ((a - k * PIO2[0]) - k * PIO2[1], k * PIO2[2]);
        let r = t - p;
        // r's rounding error (Fast2Sum: exact, and zero when |r| < 2^-10, where r is exact)
        // and the last part, carried to first order.
        (k as u32, r, ((t - r) - p) - k * PIO2[3])
    } else if a <= f32::MAX {
        payne_hanek(a)
    } else {
        return (f32::NAN, f32::NAN);
    };
    let (sin, cos) = quadrant(q, kernel(r, lo));
    (if x.is_sign_negative() { -sin } else { sin }, cos)
}

/// `a = q pi / 2 + r + lo` with `|r| <= pi / 4` and `lo` below an ulp of `r`, for a finite
/// `a >= 2^12`, in integer arithmetic: `a = m 2^e` (`m` the 24-bit significand) times the 96
/// bits of `2 / pi` that decide `a 2 / pi` modulo 4 (the bits before give multiples of 4,
/// those after less than 2^-70), kept to 62 bits after the point (2^-61 in `r`), then times
/// `pi / 2` to 2^-30 of `r`: the f32 nearest to a multiple of `pi / 2` (`r = 1.6e-9`) keeps
/// its sine's relative accuracy.
#[inline(never)]
fn payne_hanek(a: f32) -> (u32, f32, f32) {
    let bits = a.to_bits();
    let m = ((bits & 0x007f_ffff) | 0x0080_0000) as u64;
    // a = m 2^e with e = exponent - 150; the bits of 2 / pi needed start at its bit e - 1,
    // at position e + 30 of the table (its first word is the zeros before the point).
    let start = (bits >> 23).wrapping_sub(120);
    let (word, shift) = ((start >> 5) as usize, start & 31);
    let w = |i: usize| TWO_OVER_PI[(word + i) & 7] as u64;
    let part = |i: usize| ((((w(i) << 32) | w(i + 1)) << shift) >> 32) & 0xffff_ffff;
    // a 2 / pi modulo 4, as a fixed-point number with 62 bits after the point.
    let y = ((m * part(0)) << 32).wrapping_add(m * part(1)).wrapping_add((m * part(2)) >> 32);
    let q = y.wrapping_add(1 << 61) >> 62;
    let f = y.wrapping_sub(q << 62) as i64;
    let magnitude = f.unsigned_abs();
    if magnitude == 0 {
        return (q as u32, 0.0, 0.0);
    }
    // r = |f| 2^-62 pi / 2: the leading 32 bits of |f| times pi / 2 in 32 bits, in integers
    // (the truncations are below 2^-30 of r), normalised; then its leading 24 bits (exact in
    // f32) and the next 32 (rounded) as the remainder.
    let lz = magnitude.leading_zeros();
    let product = ((magnitude << lz) >> 32) * PIO2_FIXED;
    let lz2 = product.leading_zeros();
    let p = product << lz2;
    // r = p 2^(-61 - lz - lz2); lz <= 63 and lz2 <= 1 keep both scales normal.
    let scale = |shift: u32| f32::from_bits((127 + shift - 61 - lz - lz2) << 23);
    let hi = ((p >> 40) as u32 as f32) * scale(40);
    let lo = ((p >> 8) as u32 as f32) * scale(8);
    if f < 0 {
        (q as u32, -hi, -lo)
    } else {
        (q as u32, hi, lo)
    }
}

/// The real cube root of `x` (signed) in `f32`: a first guess from the exponent divided by 3
/// (musl's `cbrtf`), a Halley step on `u = t^3 / x` to about 15 bits and one in correction form
/// to the float's precision (within 1.2 ulp). Infinities, zeros and NaN are themselves.
#[inline]
pub(crate) fn cbrt(x: f32) -> f32 {
    // (127 - 127 / 3 - 0.03306235651) 2^23, and the same less 24 / 3 for subnormals, which are
    // scaled by 2^24 first.
    const B1: u32 = 709_958_130;
    const B2: u32 = 642_849_266;
    let bits = x.to_bits();
    let magnitude = bits & 0x7fff_ffff;
    if magnitude >= 0x7f80_0000 || magnitude == 0 {
        return x + x;
    }
    let a = f32::from_bits(magnitude);
    let mut t = if magnitude < 0x0080_0000 {
        f32::from_bits((a * 16_777_216.0).to_bits() / 3 + B2)
    } else {
        f32::from_bits(magnitude / 3 + B1)
    };
    // u = t^3 / a without overflow or underflow (t^3 alone would overflow near f32::MAX).
    let u = t * t * (t / a);
    t = t * (u + 2.0) / (u + u + 1.0);
    let u = t * t * (t / a);
    t -= t * (u - 1.0) / (u + u + 1.0);
    f32::from_bits(t.to_bits() | (bits & 0x8000_0000))
}

#[cfg(test)]
mod tests {
    use super::{cbrt, powi, sin_cos, sin_cos_turns, PIO2};

    #[test]
    fn integer_powers_are_within_n_roundings() {
        // Relative to the exact power (in f64), each of the at most 2 log2(n) products rounds
        // once: within |n| ulps, and exact for powers of two.
        for n in -6..=9i32 {
            for k in 1..2000 {
                let x = (k as f32 * 0.00731 - 7.3) * 1.37;
                let (got, exact) = (powi(x, n) as f64, (x as f64).powi(n));
                let bound = n.unsigned_abs().max(1) as f64 * f32::EPSILON as f64;
                assert!((got - exact).abs() <= bound * exact.abs(), "{x}^{n}: {got} {exact}");
            }
            assert_eq!(powi(2.0, n), 2f32.powi(n), "2^{n}");
        }
        assert_eq!(powi(0.0, 3), 0.0);
        assert_eq!(powi(-1.5, 0), 1.0);
        assert!(powi(f32::NAN, 2).is_nan());
    }

    #[test]
    fn the_parts_of_pi_over_2_are_exact_in_their_products() {
        // Significant bits: 8, 11 and 11, so that k P1, k P2 and k P3 are exact for k < 2^12;
        // the four are pi / 2 to 8.3e-20 (f64 sees 6e-17, its own rounding of pi / 2).
        let bits = |v: f32| 24 - ((v.to_bits() & 0x7f_ffff) | 0x80_0000).trailing_zeros();
        assert_eq!(PIO2[..3].iter().map(|&p| bits(p)).collect::<Vec<_>>(), [8, 11, 11]);
        let sum = PIO2.iter().map(|&p| p as f64).sum::<f64>();
        assert!((sum - std::f64::consts::FRAC_PI_2).abs() < 1e-16, "{sum:e}");
        for k in [1.0f32, 2607.0, 4095.0] {
            for p in &PIO2[..3] {
                assert_eq!((k * p) as f64, k as f64 * *p as f64);
            }
        }
    }

    #[test]
    fn sines_near_zero_keep_their_relative_accuracy() {
        // The floats next to k pi / 2 for every k of Cody and Waite's range, where sin or cos
        // is as small as 1e-9: within 0.81 ulp of the small value.
        let mut worst = 0.0f64;
        for k in 1..2608u32 {
            let near = (k as f64 * std::f64::consts::FRAC_PI_2) as f32;
            for x in [near, f32::from_bits(near.to_bits() + 1), f32::from_bits(near.to_bits() - 1)]
            {
                let ((s, c), (es, ec)) = (sin_cos(x), (x as f64).sin_cos());
                let (small, exact) = if es.abs() < ec.abs() { (s, es) } else { (c, ec) };
                let ulp = f32::EPSILON as f64 * 2f64.powi(exact.abs().log2().floor() as i32);
                worst = worst.max((small as f64 - exact).abs() / ulp);
            }
        }
        assert!(worst <= 0.81, "{worst} ulp");
    }

    /// The worst absolute difference of `(sin, cos)` from `f64`'s over `xs`.
    fn worst(xs: impl Iterator<Item = f32>) -> (f64, f32) {
        let mut worst = (0.0f64, 0.0f32);
        for x in xs {
            let (s, c) = sin_cos(x);
            let (es, ec) = (x as f64).sin_cos();
            let e = (s as f64 - es).abs().max((c as f64 - ec).abs());
            if e > worst.0 {
                worst = (e, x);
            }
        }
        worst
    }

    #[test]
    fn sines_are_within_5_2e_8_below_4096() {
        // One f32 in 29 in [0, 8), a dense grid to 4096, and both sides of the switch to
        // Payne-Hanek.
        let small = (0..0x4100_0000u32).step_by(29).map(f32::from_bits);
        let (e, at) = worst(small);
        assert!(e <= 5.2e-8, "{e:e} at {at:e}");
        let grid = (0..=4_000_000u32).map(|i| i as f32 * (4096.0 / 4e6));
        let (e, at) = worst(grid.flat_map(|x| [x, -x]));
        assert!(e <= 5.2e-8, "{e:e} at {at:e}");
        let edge = (0..100_000u32).map(|i| f32::from_bits(4096f32.to_bits() - 50_000 + i));
        let (e, at) = worst(edge);
        assert!(e <= 5.2e-8, "{e:e} at {at:e}");
        // In ulps of the result, one f32 in 7 from pi / 4 to 8 (every f32, run once: 0.805 and
        // 0.808 ulp), the zeros of sin and cos included.
        let ulp = |v: f64| f32::EPSILON as f64 * 2f64.powi(v.abs().log2().floor() as i32);
        let mut worst_ulp = 0.0f64;
        for bits in (core::f32::consts::FRAC_PI_4.to_bits()..8f32.to_bits()).step_by(7) {
            let x = f32::from_bits(bits);
            let ((s, c), (es, ec)) = (sin_cos(x), (x as f64).sin_cos());
            worst_ulp = worst_ulp.max((s as f64 - es).abs() / ulp(es));
            worst_ulp = worst_ulp.max((c as f64 - ec).abs() / ulp(ec));
        }
        assert!(worst_ulp <= 0.81, "{worst_ulp} ulp");
    }

    #[test]
    fn sines_are_within_5_2e_8_for_every_finite_float() {
        // One f32 in 61 from 2^12 to f32::MAX (16 million), negated too. Every f32, run once:
        // 5.11e-8 at most (at 1.35e19).
        let large = (4096f32.to_bits()..=f32::MAX.to_bits()).step_by(61).map(f32::from_bits);
        let (e, at) = worst(large.flat_map(|x| [x, -x]));
        assert!(e <= 5.2e-8, "{e:e} at {at:e}");
        // The f32 nearest to a multiple of pi / 2, 16367173 2^72 (1.6e-9 from it), keeps its
        // small sine's relative accuracy; so do the floats next to pi / 2 and pi.
        use core::f32::consts::{FRAC_PI_2, PI};
        for x in [16_367_173.0 * 2f32.powi(72), FRAC_PI_2, PI, f32::MAX] {
            let ((s, c), (es, ec)) = (sin_cos(x), (x as f64).sin_cos());
            let (small, exact) = if es.abs() < ec.abs() { (s, es) } else { (c, ec) };
            assert!(((small as f64 - exact) / exact).abs() < 1e-6, "{x:e}: {small:e} {exact:e}");
            assert!(worst([x, -x].into_iter()).0 <= 5.2e-8, "{x:e}");
        }
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        assert!(sin_cos(-0.0).0.is_sign_negative());
        for x in [f32::INFINITY, f32::NEG_INFINITY, f32::NAN] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
    }

    #[test]
    fn sines_of_turns_are_within_6_5e_8() {
        let mut worst = 0.0f64;
        let n = 2_000_000;
        for i in 0..=n {
            let p = (i as f64 / n as f64 - 0.5) as f32;
            let (s, c) = sin_cos_turns(p);
            let x = std::f64::consts::TAU * p as f64;
            worst = worst.max((s as f64 - x.sin()).abs()).max((c as f64 - x.cos()).abs());
        }
        // Every f32 in [-1/2, 1/2], run once: 6.40e-8 at +-0.1218 and +-0.1231.
        assert!(worst <= 6.5e-8, "{worst:e}");
        // The quadrants' signs and the ends of the range.
        assert_eq!(sin_cos_turns(0.25), (1.0, sin_cos_turns(0.25).1));
        assert!(sin_cos_turns(0.25).1.abs() < 1e-7);
        assert_eq!(sin_cos_turns(-0.5).1, -1.0);
        assert_eq!(sin_cos_turns(0.0), (0.0, 1.0));
    }

    #[test]
    fn cube_roots_are_within_1_2_ulp() {
        // Every 97th f32 bit pattern, both signs: subnormals, normals, the largest.
        let mut worst = 0.0f64;
        for bits in (1..0x7f80_0000u32).step_by(97).chain([0x7f7f_ffff]) {
            for x in [f32::from_bits(bits), -f32::from_bits(bits)] {
                let (got, want) = (cbrt(x) as f64, (x as f64).cbrt());
                // In ulps of the f32 result: 2^-23 relative at worst.
                let ulp = f32::EPSILON as f64 * 2f64.powi((want.abs().log2().floor()) as i32);
                worst = worst.max((got - want).abs() / ulp);
            }
        }
        // Every f32 (run once): 1.158 ulp at 7.08e-39, a subnormal.
        assert!(worst <= 1.2, "{worst} ulp");
        assert_eq!(cbrt(8.0), 2.0);
        assert_eq!(cbrt(-27.0), -3.0);
        assert_eq!(cbrt(0.0).to_bits(), 0);
        assert_eq!(cbrt(-0.0).to_bits(), (-0.0f32).to_bits());
        assert_eq!(cbrt(f32::INFINITY), f32::INFINITY);
        assert_eq!(cbrt(f32::NEG_INFINITY), f32::NEG_INFINITY);
        assert!(cbrt(f32::NAN).is_nan());
    }

    /// The worst errors of `sin_cos` (absolute), `cbrt` (ulp) and `sin_cos_turns` (absolute, on
    /// `[-1/2, 1/2]`) over every `stride`-th non-negative finite bit pattern and its negation.
    fn worst_over_every(stride: u32) -> (f64, f64, f64) {
        let ulp = |v: f64| f32::EPSILON as f64 * 2f64.powi(v.abs().log2().floor() as i32);
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get()) as u32;
        let chunk = 0x7f80_0000u32.div_ceil(threads);
        let part = |k: u32| {
            let (mut sin, mut root, mut turns) = (0.0f64, 0.0f64, 0.0f64);
            let end = (k * chunk).saturating_add(chunk).min(0x7f80_0000);
            // The multiples of `stride` in this part.
            let start = (k * chunk).next_multiple_of(stride);
            for bits in (start..end).step_by(stride as usize) {
                for x in [f32::from_bits(bits), -f32::from_bits(bits)] {
                    sin = sin.max(worst([x].into_iter()).0);
                    let want = (x as f64).cbrt();
                    if want != 0.0 {
                        root = root.max((cbrt(x) as f64 - want).abs() / ulp(want));
                    }
                    if x.abs() <= 0.5 {
                        let (s, c) = sin_cos_turns(x);
                        let t = std::f64::consts::TAU * x as f64;
                        turns =
                            turns.max((s as f64 - t.sin()).abs()).max((c as f64 - t.cos()).abs());
                    }
                }
            }
            (sin, root, turns)
        };
        std::thread::scope(|scope| {
            let parts: Vec<_> = (0..threads).map(|k| scope.spawn(move || part(k))).collect();
            parts
                .into_iter()
                .map(|p| p.join().expect("a part"))
                .fold((0.0f64, 0.0f64, 0.0f64), |a, b| (a.0.max(b.0), a.1.max(b.1), a.2.max(b.2)))
        })
    }

    #[test]
    fn a_sparse_pass_of_the_exhaustive_check_is_within_the_bounds() {
        let (sin, root, turns) = worst_over_every(10_007);
        assert!(sin <= 5.2e-8 && root <= 1.2 && turns <= 6.5e-8, "{sin:e} {root} {turns:e}");
        // It saw the whole range: the largest errors are not those of small arguments alone.
        assert!(sin > 1e-8 && root > 0.5, "{sin:e} {root}");
    }

    /// The module's claims for every `f32` (about 2^32 evaluations of each kernel).
    #[test]
    #[ignore = "every f32: run with --release -- --ignored"]
    fn every_f32_is_within_the_bounds() {
        let (sin, root, turns) = worst_over_every(1);
        assert!(sin <= 5.2e-8, "sin_cos: {sin:e}");
        assert!(root <= 1.2, "cbrt: {root} ulp");
        assert!(turns <= 6.5e-8, "sin_cos_turns: {turns:e}");
    }
}
