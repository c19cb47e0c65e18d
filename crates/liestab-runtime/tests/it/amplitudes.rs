//! The closed forms of the law, checked value by value (no integration): the degree-4
//! inputs of `inputs_from_coefficients`, the peaks of `input_peaks` for every kind of column,
//! the scaling of `a(x)` to the input limits against an independent bisection, and the
//! validation of the limits.
//!
//! The systems are tables written by hand with the frame `F(x) = I`, so that
//! `a(x) = -gamma (x - x*)`: the controller trusts the frame (it is not the fields' brackets
//! here, which these checks never need), and every coefficient is set by the state.

use std::f64::consts::PI;

use liestab_runtime::frequency::ColumnFrequency::{self, Degree4Thrice, Degree4Twice};
use liestab_runtime::{BuildError, ControlAffine, Controller, FrameColumn, Real};
use nalgebra::{SMatrix, SVector};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// A system with seven frame columns: the two fields, `[f1, f2]`, `[[f1, f2], f1]` and three
/// degree-4 words; `F(x) = I`.
macro_rules! table {
    ($name:ident, $w4:expr, $w5:expr, $w6:expr) => {
        #[derive(Clone, Copy, Debug)]
        struct $name;

        impl ControlAffine<7, 2> for $name {
            const STATE_NAMES: [&'static str; 7] = ["x1", "x2", "x3", "x4", "x5", "x6", "x7"];
            const PARAM_NAMES: &'static [&'static str] = &[];
            const FIELD_NAMES: [&'static str; 2] = ["f1", "f2"];
            const FRAME: [FrameColumn; 7] = [
                FrameColumn::field(0),
                FrameColumn::field(1),
                FrameColumn::bracket(0, 1),
                FrameColumn::word([0, 1, 0]),
                FrameColumn::word($w4),
                FrameColumn::word($w5),
                FrameColumn::word($w6),
            ];
            const COLUMN_NAMES: [&'static str; 7] = ["f1", "f2", "c2", "c3", "c4", "c5", "c6"];
            const FIELD_FORMULAS: [[&'static str; 7]; 2] = [[""; 7]; 2];
            const FRAME_FORMULAS: [[&'static str; 7]; 7] = [[""; 7]; 7];

            fn fields<T: Real>(&self, _: &SVector<T, 7>) -> SMatrix<T, 7, 2> {
                let mut m = SMatrix::<T, 7, 2>::zeros();
                m[(0, 0)] = T::one();
                m[(1, 1)] = T::one();
                m
            }

            fn frame<T: Real>(&self, _: &SVector<T, 7>) -> SMatrix<T, 7, 7> {
                SMatrix::<T, 7, 7>::identity()
            }
        }
    };
}

// The Hall words: f1 thrice, both twice, f2 thrice.
table!(Hall, [0, 1, 0, 0], [0, 1, 0, 1], [0, 1, 1, 1]);
// The first letter f2: f2 thrice ([[[f2, f1], f2], f2]), f1 thrice ([[[f2, f1], f1], f1]), and
// both twice as [[[f2, f1], f1], f2].
table!(Swapped, [1, 0, 1, 1], [1, 0, 0, 0], [1, 0, 0, 1]);

const EPS: f64 = 0.1;
const W: f64 = 2.0 * PI / EPS;

/// The controller with the automatic frequencies (read back by the checks).
fn controller<S: ControlAffine<7, 2>>(s: S, limits: Option<[f64; 2]>) -> Controller<S, 7, 2> {
    let b = Controller::builder(s).eps(EPS);
    match limits {
        Some(l) => b.input_limits(l).build().unwrap(),
        None => b.build().unwrap(),
    }
}

/// The two inputs `[u_1, u_2]` of a degree-4 column (word `letters`) with coefficient `a` at
/// time `t`, as the law's documentation writes them.
fn degree4_closed_form(letters: &[usize], f: ColumnFrequency, a: f64, t: f64) -> [f64; 2] {
    let s = a.signum();
    let mut u = [0.0; 2];
    match f {
        Degree4Thrice(k) => {
            let k = k as f64;
            let big_t = (k * W).powf(0.75) * a.abs().powf(0.25);
            let cos = 2.0 * big_t * (k * W * t).cos();
            let sin = 6.0 * big_t * (3.0 * k * W * t).sin();
            // [[[a, b], a], a]: (2 T cos, -6 s T sin); [[[a, b], b], b]: (6 s T sin, 2 T cos).
            let (pa, pb) = if letters[2] == letters[0] { (cos, -s * sin) } else { (s * sin, cos) };
            u[letters[0]] = pa;
            u[letters[1]] = pb;
        }
        Degree4Twice(k1, k2) => {
            let (k1, k2) = (k1 as f64, k2 as f64);
            let prime = 2.0 * k1 - k2;
            let amp = (8.0 * k1 * k2 * prime * W.powi(3) * a.abs()).powf(0.25);
            u[letters[0]] = amp * (k1 * W * t).cos();
            u[letters[1]] = amp * ((k2 * W * t).cos() + s * (prime * W * t).sin());
        }
        other => panic!("not a degree-4 kind: {other:?}"),
    }
    u
}

fn e(k: usize, v: f64) -> SVector<f64, 7> {
    let mut a = SVector::zeros();
    a[k] = v;
    a
}

fn close(got: f64, want: f64, scale: f64) -> bool {
    (got - want).abs() <= 1e-12 * scale
}

fn check_degree4_inputs<S: ControlAffine<7, 2>>(s: S) {
    let c = controller(s, None);
    let freqs = *c.frequencies();
    for (j, &f) in freqs.iter().enumerate().skip(4) {
        let letters = S::FRAME[j].letters();
        for a in [0.7, -0.45, 3.0] {
            // The larger amplitude (6 T or 2 A), for the tolerance.
            let peak = (0..1000)
                .map(|k| degree4_closed_form(letters, f, a, EPS * k as f64 / 1000.0))
                .fold(0.0f64, |m, u| m.max(u[0].abs()).max(u[1].abs()));
            for k in 0..97 {
                // Not only the grid of the period: odd fractions and beyond one period.
                let t = EPS * (k as f64 * 0.0137 - 0.3);
                let got = c.inputs_from_coefficients(t, &e(j, a));
                let want = degree4_closed_form(letters, f, a, t);
                for i in 0..2 {
                    assert!(
                        close(got[i], want[i], peak),
                        "{} {:?} a = {a} t = {t}: {got:?} vs {want:?}",
                        S::COLUMN_NAMES[j],
                        f
                    );
                }
            }
        }
    }
}

#[test]
fn degree4_inputs_are_the_closed_forms_of_each_word() {
    check_degree4_inputs(Hall);
    check_degree4_inputs(Swapped);
    // The kinds these checks ran with (a field thrice, or both fields twice, by the word).
    let kinds = |f: &[ColumnFrequency; 7]| f[4..].iter().map(|f| f.kind_name()).collect::<Vec<_>>();
    let (thrice, twice) = (Degree4Thrice(0).kind_name(), Degree4Twice(0, 0).kind_name());
    assert_eq!(kinds(controller(Hall, None).frequencies()), [thrice, twice, thrice]);
    assert_eq!(kinds(controller(Swapped, None).frequencies()), [thrice, thrice, twice]);
}

#[test]
fn degree4_columns_add_to_the_fields_and_to_each_other() {
    // All columns at once: the inputs are the sum of each column's terms, the fields' too.
    let c = controller(Hall, None);
    let freqs = *c.frequencies();
    let a = SVector::from([0.3, -0.2, 0.0, 0.0, 0.7, -0.4, 0.9]);
    for k in 0..31 {
        let t = EPS * k as f64 / 31.0;
        let mut want = [0.3, -0.2];
        for j in 4..7 {
            let u = degree4_closed_form(Hall::FRAME[j].letters(), freqs[j], a[j], t);
            want[0] += u[0];
            want[1] += u[1];
        }
        let got = c.inputs_from_coefficients(t, &a);
        let scale = peaks_closed_form::<Hall>(&freqs, &a);
        assert!(
            close(got[0], want[0], scale[0]) && close(got[1], want[1], scale[1]),
            "{t}: {got:?} vs {want:?}"
        );
    }
}

/// The peak bound of each input for coefficients `a`, from the closed forms: `|a_j|` for a
/// field, `2 sqrt(pi kappa |a| / eps)` on both fields of `[f1, f2]`,
/// `2 cbrt(2 pi^2 kappa3 kappa4 |a| / eps^2)` on each letter of `[[f1, f2], f1]`, and the
/// amplitudes of the degree-4 closed forms (`2 T` and `6 T`, or `A` and `2 A`).
fn peaks_closed_form<S: ControlAffine<7, 2>>(
    freqs: &[ColumnFrequency; 7],
    a: &SVector<f64, 7>,
) -> [f64; 2] {
    let mut p = [a[0].abs(), a[1].abs()];
    let ColumnFrequency::Degree2(k) = freqs[2] else { panic!("{freqs:?}") };
    let d2 = 2.0 * (PI * k as f64 * a[2].abs() / EPS).sqrt();
    p[0] += d2;
    p[1] += d2;
    let ColumnFrequency::Degree3(k1, k2) = freqs[3] else { panic!("{freqs:?}") };
    let (k1, k2) = (k1 as f64, k2 as f64);
    let d3 = 2.0 * (2.0 * PI * PI * (k1 + k2) * (k2 - k1) * a[3].abs() / (EPS * EPS)).cbrt();
    // [[f1, f2], f1]: f1 twice, f2 once.
    p[0] += 2.0 * d3;
    p[1] += d3;
    for j in 4..7 {
        let w = S::FRAME[j].letters();
        let aj = a[j].abs();
        match freqs[j] {
            Degree4Thrice(k) => {
                let t = (k as f64 * W).powf(0.75) * aj.powf(0.25);
                let (pa, pb) = if w[2] == w[0] { (2.0 * t, 6.0 * t) } else { (6.0 * t, 2.0 * t) };
                p[w[0]] += pa;
                p[w[1]] += pb;
            }
            Degree4Twice(k1, k2) => {
                let (k1, k2) = (k1 as f64, k2 as f64);
                let amp = (8.0 * k1 * k2 * (2.0 * k1 - k2) * W.powi(3) * aj).powf(0.25);
                p[w[0]] += amp;
                p[w[1]] += 2.0 * amp;
            }
            other => panic!("not a degree-4 kind: {other:?}"),
        }
    }
    p
}

fn check_peaks<S: ControlAffine<7, 2>>(s: S) {
    let c = controller(s, None);
    let freqs = *c.frequencies();
    // Each column alone, then all together (the sums over kinds and columns).
    let mut cases: Vec<SVector<f64, 7>> = (0..7).map(|j| e(j, 0.37 + 0.11 * j as f64)).collect();
    cases.push(SVector::from([0.3, -0.2, 0.5, -0.7, 0.4, -0.9, 0.6]));
    cases.push(SVector::from([-1.5, 2.0, -0.01, 0.2, -3.0, 1e-4, 0.05]));
    for a in cases {
        let got = c.input_peaks(&a);
        let want = peaks_closed_form::<S>(&freqs, &a);
        for i in 0..2 {
            assert!(
                (got[i] - want[i]).abs() <= 1e-13 * want[i],
                "input {i} for a = {a:?}: {} vs {}",
                got[i],
                want[i]
            );
        }
    }
    assert_eq!(c.input_peaks(&SVector::zeros()), SVector::<f64, 2>::zeros());
}

#[test]
fn input_peaks_are_the_closed_forms_of_every_kind_of_column() {
    check_peaks(Hall);
    check_peaks(Swapped);
}

#[test]
fn a_single_degree4_column_reaches_its_peaks() {
    // Where one term oscillates on an input the bound is its amplitude, reached in the
    // period: the field thrice at t = 0 (2 T), the other at 3 kappa w t = pi / 2 (6 T).
    let c = controller(Hall, None);
    let freqs = *c.frequencies();
    for (j, thrice, other) in [(4, 0, 1), (6, 1, 0)] {
        let Degree4Thrice(k) = freqs[j] else { panic!("{freqs:?}") };
        let a = e(j, -0.8);
        let peaks = c.input_peaks(&a);
        let at0 = c.inputs_from_coefficients(0.0, &a);
        let quarter = c.inputs_from_coefficients(EPS / (12.0 * k as f64), &a);
        assert!(close(at0[thrice].abs(), peaks[thrice], peaks[thrice]), "{at0:?} {peaks:?}");
        assert!(close(quarter[other].abs(), peaks[other], peaks[other]), "{quarter:?}");
        assert!(close(peaks[other], 3.0 * peaks[thrice], peaks[thrice]), "{peaks:?}");
    }
}

/// The largest `s` in `(0, 1]` with every closed-form peak of `s a` within its limit, by a
/// bisection on `s` itself (the controller bisects on `s^(1/12)`).
fn largest_scale<S: ControlAffine<7, 2>>(
    freqs: &[ColumnFrequency; 7],
    a: &SVector<f64, 7>,
    limits: [f64; 2],
) -> f64 {
    let ok = |s: f64| {
        let p = peaks_closed_form::<S>(freqs, &(a * s));
        p[0] <= limits[0] && p[1] <= limits[1]
    };
    if ok(1.0) {
        return 1.0;
    }
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

fn check_scaling<S: ControlAffine<7, 2> + Copy>(s: S) {
    let free = controller(s, None);
    let freqs = *free.frequencies();
    let mut rng = StdRng::seed_from_u64(21);
    // The same states under limits that bind on f1, on f2, and on either.
    for limits in [[2.0, 80.0], [80.0, 2.0], [30.0, 25.0], [f64::INFINITY, 9.0]] {
        let limited = controller(s, Some(limits));
        assert_eq!(limited.input_limits(), Some(&limits));
        let mut scaled = 0;
        for n in 0..150 {
            // Every column active; magnitudes from 1e-24 to 1 (the degree-4 peaks grow like
            // 4e3 |a|^(1/4): only the smallest are within).
            let m = 10f64.powf(-24.0 + 24.0 * (n as f64 / 150.0).sqrt());
            let x = SVector::<f64, 7>::from_fn(|_, _| m * rng.random_range(-1.0..1.0));
            let a = free.coefficients(0.0, &x).unwrap();
            assert_eq!(a, -x);
            let b = limited.coefficients(0.0, &x).unwrap();
            let want = largest_scale::<S>(&freqs, &a, limits);
            let peaks = limited.input_peaks(&b);
            // The contract: no peak bound above its limit.
            assert!(peaks[0] <= limits[0] && peaks[1] <= limits[1], "{limits:?} {x:?}: {peaks:?}");
            if want == 1.0 {
                // Within the limits: the unlimited law, bit for bit.
                assert_eq!(a, b, "{limits:?}");
                continue;
            }
            scaled += 1;
            // Scaled in the same direction, by the largest feasible s (up to the margin of a
            // few roundings), so that the binding limit is met.
            for j in 0..7 {
                let s = b[j] / a[j];
                assert!((s / want - 1.0).abs() < 1e-12, "{limits:?} {x:?}: {s} vs {want}");
            }
            let binding = (peaks[0] / limits[0]).max(peaks[1] / limits[1]);
            assert!((1.0 - 1e-12..=1.0).contains(&binding), "{limits:?}: {peaks:?}");
        }
        assert!(scaled > 20 && scaled < 145, "{limits:?}: {scaled}");
    }
    assert_eq!(free.input_limits(), None);
}

#[test]
fn coefficients_are_scaled_to_the_largest_feasible_multiple() {
    check_scaling(Hall);
    check_scaling(Swapped);
}

#[test]
fn the_scaled_inputs_stay_within_their_limits_over_the_period() {
    let limits = [1.5, 4.0];
    let c = controller(Hall, Some(limits));
    let x = SVector::from([0.3, -0.2, 0.5, -0.7, 0.4, -0.9, 0.6]);
    let mut worst = [0.0f64; 2];
    for k in 0..4000 {
        let u = c.inputs(EPS * k as f64 / 4000.0, &x).unwrap();
        for i in 0..2 {
            worst[i] = worst[i].max(u[i].abs() / limits[i]);
        }
    }
    // Several terms share each input, so the bound is not reached, but nearly (f2: 0.8).
    assert!(worst[0] <= 1.0 && worst[1] <= 1.0 && worst[0].max(worst[1]) > 0.7, "{worst:?}");
}

#[test]
fn f32_coefficients_are_scaled_within_the_limits() {
    let limits = [2.0f32, 3.0];
    let c = Controller::builder(Hall).eps(EPS).input_limits([2.0, 3.0]).build_in::<f32>().unwrap();
    let x = SVector::<f32, 7>::from([0.3, -0.2, 0.5, -0.7, 0.4, -0.9, 0.6]);
    let b = c.coefficients(0.0, &x).unwrap();
    let peaks = c.input_peaks(&b);
    let binding = (peaks[0] / limits[0]).max(peaks[1] / limits[1]);
    // Within the margin the scale leaves for the law's roundings (about 1e-5 in f32 here).
    assert!((1.0 - 1e-4..=1.0).contains(&binding), "{peaks:?}");
    let s = b[0] / -x[0];
    assert!((0.0..1.0).contains(&s) && (b + x * s).norm() < 1e-6, "{b:?}");
}

#[test]
fn invalid_limits_are_refused_with_their_value() {
    let build = |l: [f64; 2]| controller_result(l).map(|_| ()).map_err(|e| e.to_string());
    for (v, shown) in [(0.0, "0"), (-1.0, "-1"), (f64::NAN, "NaN"), (f64::NEG_INFINITY, "-inf")] {
        for l in [[v, 1.0], [1.0, v]] {
            assert_eq!(
                build(l).unwrap_err(),
                format!(
                    "invalid setting input_limits = {shown}: each limit must be positive \
                     (f64::INFINITY for none)"
                )
            );
        }
    }
    // The smallest positive values and no limit at all are accepted.
    assert_eq!(build([f64::MIN_POSITIVE, f64::INFINITY]), Ok(()));
    // f32: a limit that is subnormal or zero in f32 is refused, one that overflows is no limit.
    let f32_build = |l: [f64; 2]| Controller::builder(Hall).eps(EPS).input_limits(l).build_in();
    let err: BuildError =
        f32_build([1.0, 1e-50]).map(|c: Controller<Hall, 7, 2, f32>| c).unwrap_err();
    assert_eq!(
        err,
        BuildError::InvalidSetting {
            name: "input_limits",
            value: 1e-50,
            reason: "it is subnormal or zero in the controller's float type (below 2.2e-308 \
                     in f64, 1.2e-38 in f32)",
        }
    );
    let c: Controller<Hall, 7, 2, f32> = f32_build([1e300, 0.25]).unwrap();
    assert_eq!(c.input_limits(), Some(&[f32::INFINITY, 0.25]));
}

fn controller_result(l: [f64; 2]) -> Result<Controller<Hall, 7, 2>, BuildError> {
    Controller::builder(Hall).eps(EPS).input_limits(l).build()
}

#[test]
fn unchecked_degree4_frequencies_need_a_positive_kappa_prime() {
    let build = |f: ColumnFrequency| {
        Controller::builder(Hall)
            .eps(EPS)
            .unchecked_frequencies()
            .degree4_frequencies([Degree4Thrice(1), f, Degree4Thrice(4)])
            .build()
    };
    // kappa' = 2 kappa1 - kappa2 <= 0, kappa1 = kappa2 or a zero: no oscillation.
    for f in [(2, 4), (3, 6), (3, 7), (3, 3), (0, 2), (2, 0), (0, 0)] {
        let f = Degree4Twice(f.0, f.1);
        assert_eq!(build(f).map(|_| ()), Err(BuildError::DegenerateFrequency { column: "c5" }));
    }
    let zero = Controller::builder(Hall)
        .unchecked_frequencies()
        .degree4_frequencies([Degree4Thrice(0), Degree4Twice(4, 3), Degree4Thrice(4)])
        .build();
    assert_eq!(zero.map(|_| ()), Err(BuildError::DegenerateFrequency { column: "c4" }));
    // Up to kappa' = 1 (kappa2 = 2 kappa1 - 1): accepted, and the law is the closed form with
    // these values (kappa2 > kappa1 included).
    for (k1, k2) in [(3, 5), (5, 9), (4, 1), (2, 3)] {
        let f = Degree4Twice(k1, k2);
        let c = build(f).unwrap();
        assert_eq!(c.frequencies()[5], f);
        let letters = Hall::FRAME[5].letters();
        for a in [0.6, -1.3] {
            let scale = 2.0 * degree4_closed_form(letters, f, a, 0.0)[0].abs();
            for k in 0..40 {
                let t = EPS * k as f64 / 40.0;
                let got = c.inputs_from_coefficients(t, &e(5, a));
                let want = degree4_closed_form(letters, f, a, t);
                assert!(
                    close(got[0], want[0], scale) && close(got[1], want[1], scale),
                    "{f:?} a = {a} t = {t}: {got:?} vs {want:?}"
                );
            }
        }
    }
}
