//! Resonant frequencies against valid ones, over one period with the coefficients frozen:
//! `|x(eps) - x0 - eps F(x0) a| / eps`, which must go to zero as `eps` does.
//!
//! Every bound below was fixed from a separate measurement (the numbers are quoted in each
//! test; 4000 RK4 steps per period, the same values at 8000).
//!
//! Which relations matter follows from the phases of the inputs as well as from the order: over
//! `[0, eps]` an input `cos(k theta)` is even and `sin(k theta)` odd in `theta = 2 pi t / eps`,
//! and an iterated integral of three of them has a non-zero mean only if an even number of them
//! is odd. The triple's frequencies carry fixed phases: `kappa1` even (`cos(w1 t)`), `kappa2`
//! odd (`sin(w2 t)`), `kappa3` and `kappa4` odd (`cos(w1 t) sin(w2 t)`). So
//! `2 kappa4 = kappa1` (odd, odd, even), e.g. `(2, 3)`, spoils the displacement, while
//! `2 kappa1 = kappa4` (even, even, odd), e.g. the car's `(1, 3)`, does not (measured below).

use liestab::integrate::rk4;
use liestab::models::{FrontWheelCar, ThreeInputNilpotent};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller, ControllerBuilder};

/// A nilpotent system with `[f1, f3] = (1/2 + x1) e5`, so that the product of `u1` and `u3`
/// reaches `x5` at second order and `u1 u1 u3` at third order; `[f1, f2] = e3 - 0.3 e5`,
/// `[[f1, f2], f3] = e5`.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = {
        f1: [1, 0, 0, 0, 0.3 * x2],
        f2: [0, 1, x1, 0, 0],
        f3: [0, 0, 0, 1, x3 + 0.5 * x1 + 0.5 * x1 * x1],
    },
    frame = [f1, f2, f3, [f1, f2], [[f1, f2], f3]],
)]
#[derive(Clone, Copy, Debug, Default)]
struct Probe;

/// A generic (not nilpotent) three-input system with the frame of `Probe`: every bracket of
/// every order is non-zero, so every resonance that can act does.
#[liestab::system(
    state = [x1, x2, x3, x4, x5],
    fields = {
        f1: [cos(x5), 0.2 * sin(x4), 0, 0, 0.3 * x2],
        f2: [0, 1, sin(x1) + 0.1 * x4, 0, 0.2 * x3],
        f3: [0.1 * x2, 0, 0, 1, x3 + 0.5 * sin(x1) + 0.5 * x1 * x1],
    },
    frame = [f1, f2, f3, [f1, f2], [[f1, f2], f3]],
)]
#[derive(Clone, Copy, Debug, Default)]
struct Generic;

/// `|x(eps) - x0 - eps F(x0) a| / eps` for one period with `a` frozen, no drift.
fn averaging_error<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    x0: SVector<f64, N>,
    a: SVector<f64, N>,
) -> f64 {
    let s = c.system().clone();
    let eps = c.eps();
    let f = |t: f64, x: &SVector<f64, N>| -> Result<SVector<f64, N>, ()> {
        Ok(s.fields(x) * c.inputs_from_coefficients(t, &a))
    };
    let x1 = rk4(f, 0.0, eps, x0, 4000).expect("no error");
    (x1 - x0 - s.frame(&x0) * a * eps).norm() / eps
}

/// The errors at each `eps`, for the frequencies `(kappa; kappa1, kappa2)`, past the frequency
/// rules. `rejected` says what the rules must say about them.
fn errors<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(
    s: S,
    (kappa, triple): (u32, (u32, u32)),
    rejected: Option<bool>,
    x0: SVector<f64, N>,
    a: SVector<f64, N>,
    eps: &[f64],
) -> Vec<f64> {
    let builder = |eps| -> ControllerBuilder<S, N, M> {
        Controller::builder(s.clone())
            .eps(eps)
            .degree2_frequencies([kappa])
            .degree3_frequencies([triple])
    };
    if let Some(rejected) = rejected {
        assert_eq!(builder(0.1).build().is_err(), rejected, "rules on ({kappa}; {triple:?})");
    }
    eps.iter()
        .map(|&e| averaging_error(&builder(e).unchecked_frequencies().build().unwrap(), x0, a))
        .collect()
}

#[test]
fn a_pair_kappa_equal_to_a_triple_kappa1_spoils_the_one_period_displacement() {
    let eps = [1e-2, 1e-3, 1e-4];
    // The car with both bracket columns active. Measured error / eps: (1; 1, 4) 8.08, 11.9,
    // 17.5 (grows as eps^(-1/6), a factor 1.47 per decade: u_drive's cos(w1 t) of the triple
    // meets the pair's sin(w t) in u_steer); (7; 1, 4) 0.154, 0.074, 0.042.
    let x0 = SVector::from([0.3, -0.2, 0.4, 0.2]);
    let a = SVector::from([0.0, 0.0, 1.0, 1.0]);
    let bad = errors(FrontWheelCar, (1, (1, 4)), Some(true), x0, a, &eps);
    let good = errors(FrontWheelCar, (7, (1, 4)), Some(false), x0, a, &eps);
    assert!(bad.iter().all(|e| *e > 5.0), "resonant {bad:?}");
    assert!(bad.windows(2).all(|w| w[1] > 1.2 * w[0]), "resonant {bad:?} must grow");
    assert!(good.windows(2).all(|w| w[1] < 0.75 * w[0]), "valid {good:?} must shrink");
    assert!(good[2] < 0.06, "valid {good:?}");
    // ThreeInputNilpotent, three distinct fields. Measured: (1; 1, 4) 7.44, 10.9, 15.9;
    // (9; 1, 4) 0.155, 0.085, 0.049.
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.5, -0.4]);
    let a = SVector::from([0.0, 0.0, 0.0, 0.7, -1.3]);
    let bad = errors(ThreeInputNilpotent, (1, (1, 4)), Some(true), x0, a, &eps);
    let good = errors(ThreeInputNilpotent, (9, (1, 4)), Some(false), x0, a, &eps);
    assert!(bad.iter().all(|e| *e > 5.0), "resonant {bad:?}");
    assert!(bad.windows(2).all(|w| w[1] > 1.2 * w[0]), "resonant {bad:?} must grow");
    assert!(good.windows(2).all(|w| w[1] < 0.75 * w[0]), "valid {good:?} must shrink");
    assert!(good[2] < 0.07, "valid {good:?}");
}

#[test]
fn kappa4_equal_to_kappa1_spoils_the_one_period_displacement() {
    // (1, 2): kappa4 = 1 = kappa1, so cos(w1 t) in u1 meets sin(w4 t) / 2 in u3 at second
    // order, through [f1, f3]. Measured error / eps at eps = 1e-1, 1e-2, 1e-3, for a = 1 and
    // a = -1 alike: 3.65, 7.86, 16.9 (grows as eps^(-1/3), a factor 2.15 per decade); (1, 4) is
    // exact (below 3e-12).
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.5, -0.4]);
    let eps = [1e-1, 1e-2, 1e-3];
    for a5 in [1.0, -1.0] {
        let a = SVector::from([0.0, 0.0, 0.0, 0.0, a5]);
        let bad = errors(Probe, (11, (1, 2)), Some(true), x0, a, &eps);
        let good = errors(Probe, (11, (1, 4)), Some(false), x0, a, &eps);
        assert!(bad[0] > 3.0, "resonant {bad:?}");
        for w in bad.windows(2) {
            let ratio = w[1] / w[0];
            assert!(ratio > 1.8 && ratio < 2.6, "resonant {bad:?}");
        }
        assert!(good.iter().all(|e| *e < 1e-9), "valid {good:?}");
    }
}

#[test]
fn twice_kappa4_equal_to_kappa1_spoils_the_one_period_displacement() {
    // (2, 3): kappa4 = 1, 2 kappa4 = kappa1, an order-3 resonance of two odd inputs and an
    // even one. In the generic system, measured error / eps at eps = 1e-2, 1e-3, 1e-4:
    // a = 1: 0.173, 0.172, 0.180; a = -1: 0.278, 0.224, 0.205 (does not go to zero);
    // the valid (3, 5): a = 1: 0.056, 0.027, 0.013; a = -1: 0.070, 0.029, 0.013.
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.5, -0.4]);
    let eps = [1e-2, 1e-3, 1e-4];
    for a5 in [1.0, -1.0] {
        let a = SVector::from([0.0, 0.0, 0.0, 0.0, a5]);
        let bad = errors(Generic, (11, (2, 3)), Some(true), x0, a, &eps);
        let good = errors(Generic, (11, (3, 5)), Some(false), x0, a, &eps);
        assert!(bad.iter().all(|e| *e > 0.12), "resonant {bad:?}");
        assert!(bad[2] > 0.6 * bad[0], "resonant {bad:?} must not shrink");
        assert!(good.windows(2).all(|w| w[1] < 0.6 * w[0]), "valid {good:?} must shrink");
        assert!(good[2] < 0.02, "valid {good:?}");
    }
}

#[test]
fn twice_kappa1_equal_to_kappa4_leaves_the_one_period_displacement_intact() {
    // The car's (1, 3) has 2 kappa1 = kappa4, which the frequency rules reject as an order-3
    // resonance. Its terms (cos w1, cos w1, sin w4) are even, even, odd: their iterated
    // integrals vanish over a period. Measured error / eps with only the triple active:
    // car at eps = 1e-3, 1e-4, 1e-5, a = 1: (1, 3) 0.0447, 0.0185, 0.0081, (1, 4) 0.0135,
    // 0.0057, 0.0025; a = -1: (1, 3) 0.0263, 0.0145, 0.0072, (1, 4) 0.0090, 0.0047, 0.0023
    // (both about (eps |a|)^(1/3), a factor 0.46 per decade).
    let x0 = SVector::from([0.3, -0.2, 0.4, 0.2]);
    for a4 in [1.0, -1.0] {
        let a = SVector::from([0.0, 0.0, 0.0, a4]);
        for triple in [(1, 3), (1, 4)] {
            let errs = errors(FrontWheelCar, (7, triple), None, x0, a, &[1e-3, 1e-4, 1e-5]);
            for w in errs.windows(2) {
                let ratio = w[1] / w[0];
                assert!(ratio > 0.3 && ratio < 0.65, "car {triple:?}, a = {a4}: {errs:?}");
            }
            assert!(errs[2] < 0.012, "car {triple:?}, a = {a4}: {errs:?}");
        }
    }
    // The generic system, where [[f1, f3], f1] and all other brackets are non-zero, at
    // eps = 1e-2, 1e-3, 1e-4: a = 1: (1, 3) 0.220, 0.097, 0.044, (1, 4) 0.259, 0.133, 0.065;
    // a = -1: (1, 3) 0.200, 0.093, 0.044, (1, 4) 0.369, 0.157, 0.070.
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.5, -0.4]);
    for a5 in [1.0, -1.0] {
        let a = SVector::from([0.0, 0.0, 0.0, 0.0, a5]);
        for triple in [(1, 3), (1, 4)] {
            let errs = errors(Generic, (11, triple), None, x0, a, &[1e-2, 1e-3, 1e-4]);
            for w in errs.windows(2) {
                let ratio = w[1] / w[0];
                assert!(ratio > 0.3 && ratio < 0.6, "generic {triple:?}, a = {a5}: {errs:?}");
            }
            assert!(errs[2] < 0.09, "generic {triple:?}, a = {a5}: {errs:?}");
        }
    }
}
