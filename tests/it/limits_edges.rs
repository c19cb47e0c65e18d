//! Input limits and saturation at the edges (issue 33): every limit-like setting checked by one
//! constructor (positive, finite or infinite for none, normal in the float type), the limits
//! held exactly (no tolerance) for tiny and huge normal limits, and a scale found for extreme
//! gains, or a typed error, never a silent zero.

use liestab::models::{FrontWheelCar, Unicycle};
use liestab::nalgebra::SVector;
use liestab::{BuildError, ControlAffine, ControlError, Controller, RunError, SettingsError};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

const SUBNORMAL: &str =
    "it is subnormal or zero in the controller's float type (below 2.2e-308 in f64, 1.2e-38 in f32)";
const POSITIVE: &str = "each limit must be positive (f64::INFINITY for none)";

fn setting(name: &'static str, value: f64, reason: &'static str) -> BuildError {
    BuildError::InvalidSetting { name, value, reason }
}

#[test]
fn saturation_limits_are_checked_when_the_run_starts() {
    let c = Controller::builder(Unicycle { r: 1.0 }).eps(1.0).build().unwrap();
    let x0 = SVector::from([-0.5, -0.5, 0.0]);
    for (l, value, reason) in [
        ([-0.22, -2.84], -0.22, POSITIVE),
        ([0.22, 0.0], 0.0, POSITIVE),
        ([f64::NAN, 2.84], f64::NAN, POSITIVE),
        ([f64::NEG_INFINITY, 2.84], f64::NEG_INFINITY, POSITIVE),
        ([5e-324, 2.84], 5e-324, SUBNORMAL),
        ([0.22, 1e-310], 1e-310, SUBNORMAL),
    ] {
        let got = c.simulate(x0, 1.0).saturation(l).run();
        let Err(RunError::Invalid(e)) = got else { panic!("{l:?}: {got:?}") };
        let SettingsError { name, value: v, reason: r } = &e;
        assert!(*name == "saturation" && *r == reason, "{e}");
        assert!(v.to_bits() == value.to_bits(), "{e}");
        assert!(e.to_string().starts_with("invalid setting saturation = "), "{e}");
    }
    assert_eq!(
        c.simulate(x0, 1.0).saturation([-0.22, 2.84]).run().unwrap_err().to_string(),
        format!("invalid setting saturation = -0.22: {POSITIVE}")
    );
    // No limit, and the smallest normal one, are accepted.
    c.simulate(x0, 1.0).saturation([f64::INFINITY, f64::MIN_POSITIVE]).run().unwrap();
}

#[test]
fn subnormal_input_limits_and_weights_are_refused() {
    let car = || Controller::builder(FrontWheelCar);
    assert_eq!(
        car().input_limits([5e-324, 1e-310]).build().unwrap_err(),
        setting("input_limits", 5e-324, SUBNORMAL)
    );
    assert_eq!(
        car().input_limits([1.0, 1e-310]).build().unwrap_err().to_string(),
        format!("invalid setting input_limits = {}: {SUBNORMAL}", 1e-310)
    );
    let f32_err = |l: [f64; 2]| car().input_limits(l).build_in::<f32>().map(|_| ()).unwrap_err();
    assert_eq!(f32_err([1e-40, 1e-44]), setting("input_limits", 1e-40, SUBNORMAL));
    assert_eq!(f32_err([1.0, 1e-44]), setting("input_limits", 1e-44, SUBNORMAL));
    // The smallest normal numbers of each type are limits.
    car().input_limits([f64::MIN_POSITIVE, 1.0]).build().unwrap();
    car().input_limits([f32::MIN_POSITIVE as f64, 1.0]).build_in::<f32>().unwrap();
    assert_eq!(
        car().amplitude_weights([1.0, 1e-310]).build().unwrap_err(),
        setting("amplitude_weights", 1e-310, SUBNORMAL)
    );
}

/// `|u_i(t)| <= limits[i]` exactly, sampled and continuous, at `n` times over two periods;
/// returns whether any input is nonzero.
fn check_within<S: ControlAffine<N, M>, const N: usize, const M: usize, T>(
    c: &Controller<S, N, M, T>,
    x: &SVector<T, N>,
    n: usize,
    what: &str,
) -> bool
where
    T: liestab::Real + Into<f64>,
{
    let limits = *c.input_limits().unwrap();
    let s = c.sample(T::zero(), x).unwrap_or_else(|e| panic!("{what}: {e}"));
    let eps = c.eps();
    let mut moved = false;
    for k in 0..n {
        let t = eps * liestab::nalgebra::convert::<f64, T>(2.0 * k as f64 / n as f64);
        let continuous = c.inputs(t, x).unwrap_or_else(|e| panic!("{what}: {e}"));
        for u in [s.inputs(t), continuous] {
            for i in 0..M {
                assert!(u[i].is_finite() && u[i].abs() <= limits[i], "{what}: u = {u:?}");
                moved |= u[i] != T::zero();
            }
        }
    }
    moved
}

#[test]
fn tiny_and_huge_normal_limits_hold_exactly_in_f64() {
    let mut rng = StdRng::seed_from_u64(33);
    for trial in 0..300 {
        // Below about 1e-150 a degree-2 column's coefficient would underflow.
        let l: [f64; 2] = core::array::from_fn(|_| 10f64.powf(rng.random_range(-140.0..300.0)));
        let gamma = 10f64.powf(rng.random_range(-3.0..3.0));
        let scale = 10f64.powf(rng.random_range(-6.0..6.0));
        let x = SVector::<f64, 3>::from_fn(|_, _| scale * rng.random_range(-1.0..1.0));
        let uni = Controller::builder(Unicycle { r: 1.0 }).gamma(gamma).eps(0.5);
        let c = uni.input_limits(l).build().unwrap();
        let what = format!("unicycle {trial}: limits {l:?}, gamma {gamma}, x {x:?}");
        assert!(check_within(&c, &x, 97, &what), "{what}: nothing moves");
        let x4 = SVector::<f64, 4>::from_fn(|_, _| scale * rng.random_range(-1.0..1.0));
        let c = Controller::builder(FrontWheelCar).gamma(gamma).input_limits(l).build().unwrap();
        let what = format!("car {trial}: limits {l:?}, gamma {gamma}, x {x4:?}");
        // Degree 3: 2 cbrt(c |a s|) within a limit below about 1e-102 needs |a s| below the
        // range of f64: the typed error.
        if l[0].min(l[1]) < 1e-100 {
            if let Err(e) = c.inputs(0.0, &x4) {
                assert!(matches!(e, ControlError::LimitsUnreachable { .. }), "{what}: {e}");
                continue;
            }
        }
        assert!(check_within(&c, &x4, 97, &what), "{what}: nothing moves");
    }
}

#[test]
fn tiny_and_huge_normal_limits_hold_exactly_in_f32() {
    let mut rng = StdRng::seed_from_u64(34);
    for trial in 0..300 {
        let l: [f64; 2] = core::array::from_fn(|_| 10f64.powf(rng.random_range(-15.0..37.0)));
        let gamma = 10f64.powf(rng.random_range(-3.0..3.0));
        let scale = 10f64.powf(rng.random_range(-3.0..3.0));
        let x = SVector::<f32, 3>::from_fn(|_, _| (scale * rng.random_range(-1.0..1.0)) as f32);
        let c = Controller::builder(Unicycle { r: 1.0 })
            .gamma(gamma)
            .eps(0.5)
            .input_limits(l)
            .build_in::<f32>()
            .unwrap();
        let what = format!("unicycle {trial}: limits {l:?}, gamma {gamma}, x {x:?}");
        assert!(check_within(&c, &x, 97, &what), "{what}: nothing moves");
        let x4 = SVector::<f32, 4>::from_fn(|_, _| (scale * rng.random_range(-1.0..1.0)) as f32);
        let c = Controller::builder(FrontWheelCar)
            .gamma(gamma)
            .amplitude_weights(l)
            .input_limits(l)
            .build_in::<f32>()
            .unwrap();
        let what = format!("car {trial}: limits {l:?}, gamma {gamma}, x {x4:?}");
        assert!(check_within(&c, &x4, 97, &what), "{what}: nothing moves");
    }
}

#[test]
fn extreme_gains_still_move_the_robot_within_the_limits() {
    let limits = [0.22, 2.84];
    for gamma in [1e30, 1e300] {
        for x in [[1e6, -1e6, 0.5], [-1e6, 2e5, -3.0], [1e-3, 1e6, 1.0]] {
            let x = SVector::from(x);
            let uni = Controller::builder(Unicycle { r: 1.0 }).gamma(gamma).eps(1.0);
            let c = uni.clone().input_limits(limits).build().unwrap();
            let a = c.coefficients(0.0, &x).unwrap();
            let peaks = c.input_peaks(&a);
            assert!(
                a.iter().all(|v| v.is_finite()) && a.iter().any(|v| *v != 0.0),
                "{gamma}: {a:?}"
            );
            assert!(peaks[0] <= 0.22 && peaks[1] <= 2.84, "{peaks:?}");
            // The largest scale: one input at its limit.
            assert!(peaks[0] > 0.22 * (1.0 - 1e-12) || peaks[1] > 2.84 * (1.0 - 1e-12));
            assert!(check_within(&c, &x, 200, &format!("{gamma} {x:?}")));
            let c = uni.amplitude_weights(limits).input_limits(limits).build().unwrap();
            assert!(check_within(&c, &x, 200, &format!("weighted {gamma} {x:?}")));
            if gamma <= 1e30 {
                let c32 = Controller::builder(Unicycle { r: 1.0 })
                    .gamma(gamma)
                    .eps(1.0)
                    .input_limits(limits)
                    .build_in::<f32>()
                    .unwrap();
                let x32 = x.map(|v| v as f32);
                let a = c32.coefficients(0.0, &x32).unwrap();
                assert!(a.iter().all(|v| v.is_finite()) && a.iter().any(|v| *v != 0.0), "{a:?}");
                assert!(check_within(&c32, &x32, 200, &format!("f32 {gamma} {x:?}")));
            }
        }
    }
    // f32 has no gain 1e300: a typed error, not a controller that does nothing.
    let e = Controller::builder(Unicycle { r: 1.0 })
        .gamma(1e300)
        .input_limits(limits)
        .build_in::<f32>()
        .map(|_| ())
        .unwrap_err();
    assert!(matches!(e, BuildError::InvalidSetting { name: "gamma", .. }), "{e}");
}

#[test]
fn limits_that_no_representable_scale_meets_are_an_error() {
    // The bracket's amplitude 2 sqrt(c |a s|) within 1e-300 needs |a s| near 1e-600.
    let c = Controller::builder(Unicycle { r: 1.0 })
        .eps(1.0)
        .input_limits([1e-300, 1e-300])
        .build()
        .unwrap();
    let x = SVector::from([0.5, -0.5, 0.1]);
    let e = c.inputs(0.0, &x).unwrap_err();
    assert!(matches!(e, ControlError::LimitsUnreachable { .. }), "{e}");
    assert_eq!(
        e.to_string(),
        "the input limits cannot be met at t = 0, x = (0.5, -0.5, 0.1): every positive scale \
         of a(x) small enough underflows to zero in the controller's float type; raise the \
         limits, lower the gains or use f64"
    );
    let run = c.simulate(x, 1.0).run();
    assert!(matches!(run, Err(RunError::Interrupted { .. })), "{run:?}");
}
