//! Issue 33's edges of the control law: gain shaping far from the target, the sampled
//! feedback's inputs at times that lose the phase, and a non-finite frame at the target.

use crate::common::Unicycle;
use liestab_runtime::{
    BuildError, ControlAffine, ControlError, Controller, FrameColumn, GainShaping, Real,
};
use nalgebra::{SMatrix, SVector, Vector3};

/// `a = -gamma h F^{-1} (x - x*)` at `x = (3 s, 4 s, 0)` (`|x| = 5 s`, `|x|^2` overflows):
/// `F(x)^{-1} x = (3 s, 0, -4 s)`, so `a = gamma h (-3 s, 0, 4 s)` with the shaping's `h`
/// (`delta / sqrt(25 s^2 + delta^2)` or `1 / (1 + 25 c s^2)`), nonzero and within a few
/// roundings of the closed form.
#[test]
fn a_shaped_law_far_from_the_target_is_nonzero_and_right() {
    fn check<T: Real>(s: f64, tol: f64) {
        // h s (h alone may underflow: 4e-322 for the rational shaping at s = 1e160).
        for (shaping, hs) in [
            (GainShaping::InverseNorm { delta: 1.0 }, 1.0 / 5.0),
            (GainShaping::InverseNorm { delta: 0.5 }, 0.5 / 5.0),
            (GainShaping::Rational { c: 1.0 }, 1.0 / (25.0 * s)),
            (GainShaping::Rational { c: 2.0 }, 1.0 / (50.0 * s)),
        ] {
            let c = Controller::builder(Unicycle)
                .gamma(0.5)
                .gain_shaping(shaping)
                .build_in::<T>()
                .unwrap();
            let x: SVector<T, 3> = Vector3::new(3.0 * s, 4.0 * s, 0.0).map(nalgebra::convert);
            assert!(!x.norm_squared().is_finite());
            let a = c.coefficients(T::zero(), &x).unwrap();
            // gamma h (-3 s, 0, 4 s).
            let want = [-1.5 * hs, 0.0, 2.0 * hs];
            for (k, w) in want.iter().enumerate() {
                let got: f64 = nalgebra::try_convert(a[k]).unwrap();
                assert!((got - w).abs() <= tol * w.abs(), "{shaping:?} s = {s:e}: a = {a:?}");
            }
            assert!(a[0] < T::zero() && a[2] > T::zero(), "{shaping:?}: a = {a:?}");
        }
    }
    check::<f64>(1e160, 1e-14);
    check::<f64>(1e300, 1e-14);
    check::<f32>(1e19, 1e-6);
    check::<f32>(1e37, 1e-6);
}

/// `Sample::inputs` at `t = 1e308` (eps = 0.1): `t / eps` overflows and the unchecked inputs
/// are NaN; `Sample::try_inputs` refuses the time, as `Controller::inputs` does, and agrees
/// with `inputs` where the phase is kept.
#[test]
fn sampled_inputs_where_the_phase_is_lost_are_refused_by_try_inputs() {
    let msg = "the time t = 1e308 is not finite or too large for the period eps = 0.1: the phase \
               t / eps is lost; pass the time since the last sample (the law is eps-periodic in t)";
    let c = Controller::builder(Unicycle).eps(0.1).build().unwrap();
    let x = Vector3::new(0.3, -0.2, 0.1);
    let s = c.sample(0.0, &x).unwrap();
    assert!(s.inputs(1e308).iter().all(|u| u.is_nan()), "documented: NaN unchecked");
    let err = s.try_inputs(1e308).unwrap_err();
    assert_eq!(err, ControlError::InvalidTime { t: 1e308, eps: 0.1 });
    assert_eq!(err.to_string(), msg);
    assert_eq!(c.inputs(1e308, &x).unwrap_err(), err);
    for t in [f64::INFINITY, f64::NAN, -1e308, 4.6e14] {
        assert!(matches!(s.try_inputs(t), Err(ControlError::InvalidTime { .. })), "t = {t}");
    }
    for t in [0.0, 0.037, 1e3, 4e14] {
        assert_eq!(s.try_inputs(t).unwrap(), s.inputs(t), "t = {t}");
    }

    let c = Controller::builder(Unicycle).eps(0.1).build_in::<f32>().unwrap();
    let x = Vector3::new(0.3f32, -0.2, 0.1);
    let s = c.sample(0.0, &x).unwrap();
    assert!(s.inputs(1e38).iter().all(|u| u.is_nan()));
    // 0.1 in f32 is 0.10000000149011612.
    let err = s.try_inputs(1e38).unwrap_err();
    assert_eq!(err, ControlError::InvalidTime { t: 1e38f32 as f64, eps: 0.1f32 as f64 });
    for t in [f32::INFINITY, f32::NAN, 1e6, -8.5e5] {
        assert!(matches!(s.try_inputs(t), Err(ControlError::InvalidTime { .. })), "t = {t}");
    }
    for t in [0.0f32, 0.037, 1e3, 8e5] {
        assert_eq!(s.try_inputs(t).unwrap(), s.inputs(t), "t = {t}");
    }
}

/// A unicycle whose wheel radius `r` is a parameter (as `liestab::models::Unicycle`).
#[derive(Clone, Copy, Debug)]
struct Wheel {
    r: f64,
}

impl ControlAffine<3, 2> for Wheel {
    const STATE_NAMES: [&'static str; 3] = ["x", "y", "theta"];
    const PARAM_NAMES: &'static [&'static str] = &["r"];
    const FIELD_NAMES: [&'static str; 2] = ["roll", "turn"];
    const FRAME: [FrameColumn; 3] =
        [FrameColumn::field(0), FrameColumn::field(1), FrameColumn::bracket(0, 1)];
    const COLUMN_NAMES: [&'static str; 3] = ["roll", "turn", "[roll, turn]"];
    const FIELD_FORMULAS: [[&'static str; 3]; 2] =
        [["r*cos(theta)", "r*sin(theta)", "0"], ["0", "0", "1"]];
    const FRAME_FORMULAS: [[&'static str; 3]; 3] = [
        ["r*cos(theta)", "r*sin(theta)", "0"],
        ["0", "0", "1"],
        ["r*sin(theta)", "-r*cos(theta)", "0"],
    ];

    fn fields<T: Real>(&self, x: &SVector<T, 3>) -> SMatrix<T, 3, 2> {
        let r: T = nalgebra::convert(self.r);
        let (s, c) = x[2].sin_cos();
        SMatrix::<T, 3, 2>::new(r * c, T::zero(), r * s, T::zero(), T::zero(), T::one())
    }

    fn frame<T: Real>(&self, x: &SVector<T, 3>) -> SMatrix<T, 3, 3> {
        let r: T = nalgebra::convert(self.r);
        let (s, c) = x[2].sin_cos();
        let z = T::zero();
        SMatrix::<T, 3, 3>::new(r * c, z, r * s, r * s, z, -r * c, z, T::one(), z)
    }
}

#[test]
fn a_nan_parameter_is_a_non_finite_frame_not_a_singular_one() {
    let err = Controller::builder(Wheel { r: f64::NAN }).build().unwrap_err();
    // NaN != NaN: the fields one by one.
    let BuildError::NonFiniteFrameAtTarget { at_origin, column, state, value, params } = err else {
        panic!("{err:?}")
    };
    assert!(at_origin && value.is_nan());
    assert_eq!((column, state, params), ("roll", "x", &["r"][..]));
    assert_eq!(
        err.to_string(),
        "the frame F(x) is not finite at the target x* = 0: column roll has NaN in state x; is \
         the parameter r NaN or infinite? (else the system's formulas overflow or divide by \
         zero there)"
    );
    let err = Controller::builder(Wheel { r: f64::INFINITY })
        .target(Vector3::new(0.0, 0.0, 0.5))
        .build_in::<f32>()
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "the frame F(x) is not finite at the target x* given to `target`: column roll has inf in \
         state x; is the parameter r NaN or infinite? (else the system's formulas overflow or \
         divide by zero there)"
    );
    // In f32, a parameter beyond f32's range is infinite there.
    let err = Controller::builder(Wheel { r: 1e39 }).build_in::<f32>().unwrap_err();
    assert!(matches!(err, BuildError::NonFiniteFrameAtTarget { column: "roll", .. }), "{err:?}");
    // A zero radius is still a singular frame.
    let err = Controller::builder(Wheel { r: 0.0 }).build().unwrap_err();
    assert!(matches!(err, BuildError::SingularAtTarget { .. }), "{err:?}");
    assert!(Controller::builder(Wheel { r: 0.033 }).build().is_ok());
}
