//! The degree-4 law, checked by its one-period displacement on the free nilpotent
//! system of rank 2 and step 4, where every Hall bracket up to degree 4 is a coordinate
//! direction at 0 and the brackets of degree 5 vanish (written by hand: the runtime has no
//! macro; the frame is SymPy's, see `bench/reference/degree4.py`):
//! `f1 = e1`, `f2 = e2 + x1 e3 + x1^2/2 e4 + x1 x2 e5 + x1^3/6 e6 + x1^2 x2/2 e7 + x1 x2^2/2 e8`.
//!
//! A single degree-4 column moves the state from 0 by exactly `eps a` times its bracket over
//! one period (up to the integrator's error); all columns together by `eps F(0) a` plus
//! terms of relative size `eps^(1/4)`; a resonant choice of frequencies grows instead.

use liestab_runtime::frequency::{ColumnFrequency, FrequencyError, ResonanceRule};
use liestab_runtime::integrate::rk4;
use liestab_runtime::{BuildError, ControlAffine, Controller, FrameColumn, Real};
use nalgebra::{SMatrix, SVector};

/// `FRAME` columns 6 and 7 as words (equal brackets up to the sign `$s7` of column 7).
macro_rules! nilpotent {
    ($name:ident, $w6:expr, $w7:expr, $s7:expr) => {
        #[derive(Clone, Copy, Debug)]
        struct $name;

        impl ControlAffine<8, 2> for $name {
            const STATE_NAMES: [&'static str; 8] = ["x1", "x2", "x3", "x4", "x5", "x6", "x7", "x8"];
            const PARAM_NAMES: &'static [&'static str] = &[];
            const FIELD_NAMES: [&'static str; 2] = ["f1", "f2"];
            const FRAME: [FrameColumn; 8] = [
                FrameColumn::field(0),
                FrameColumn::field(1),
                FrameColumn::bracket(0, 1),
                FrameColumn::word([0, 1, 0]),
                FrameColumn::word([0, 1, 1]),
                FrameColumn::word([0, 1, 0, 0]),
                FrameColumn::word($w6),
                FrameColumn::word($w7),
            ];
            const COLUMN_NAMES: [&'static str; 8] =
                ["f1", "f2", "[f1, f2]", "c3", "c4", "c5", "c6", "c7"];
            const FIELD_FORMULAS: [[&'static str; 8]; 2] = [[""; 8]; 2];
            const FRAME_FORMULAS: [[&'static str; 8]; 8] = [[""; 8]; 8];

            fn fields<T: Real>(&self, x: &SVector<T, 8>) -> SMatrix<T, 8, 2> {
                let f = |v: f64| -> T { nalgebra::convert(v) };
                let (x1, x2) = (x[0], x[1]);
                let mut m = SMatrix::<T, 8, 2>::zeros();
                m[(0, 0)] = T::one();
                let col = [
                    T::zero(),
                    T::one(),
                    x1,
                    x1 * x1 * f(0.5),
                    x1 * x2,
                    x1 * x1 * x1 / f(6.0),
                    x1 * x1 * x2 * f(0.5),
                    x1 * x2 * x2 * f(0.5),
                ];
                for (k, v) in col.into_iter().enumerate() {
                    m[(k, 1)] = v;
                }
                m
            }

            fn frame<T: Real>(&self, x: &SVector<T, 8>) -> SMatrix<T, 8, 8> {
                let s7: T = nalgebra::convert($s7);
                let fields = self.fields(x);
                let (x1, x2) = (x[0], x[1]);
                let (o, z) = (T::one(), T::zero());
                let h = |v: T| v * nalgebra::convert::<f64, T>(0.5);
                let cols: [[T; 8]; 6] = [
                    [z, z, o, x1, x2, h(x1 * x1), x1 * x2, h(x2 * x2)],
                    [z, z, z, -o, z, -x1, -x2, z],
                    [z, z, z, z, -o, z, -x1, -x2],
                    [z, z, z, z, z, o, z, z],
                    [z, z, z, z, z, z, o, z],
                    [z, z, z, z, z, z, z, s7],
                ];
                let mut m = SMatrix::<T, 8, 8>::zeros();
                for k in 0..8 {
                    m[(k, 0)] = fields[(k, 0)];
                    m[(k, 1)] = fields[(k, 1)];
                    for (j, c) in cols.iter().enumerate() {
                        m[(k, j + 2)] = c[k];
                    }
                }
                m
            }
        }
    };
}

// [[[f1,f2],f1],f2], [[[f1,f2],f2],f2] as the Hall basis writes them.
nilpotent!(Nil, [0, 1, 0, 1], [0, 1, 1, 1], 1.0);
// The same brackets as [[[f1,f2],f2],f1] (equal by Jacobi) and [[[f2,f1],f2],f2] (negated).
nilpotent!(NilSwapped, [0, 1, 1, 0], [1, 0, 1, 1], -1.0);

const THRICE: ColumnFrequency = ColumnFrequency::Degree4Thrice(1);

/// `x(eps) - eps F(0) a` from `x(0) = 0` under the inputs for frozen `a`, over one period.
fn one_period_error<S: ControlAffine<8, 2> + Copy>(
    system: S,
    eps: f64,
    a: SVector<f64, 8>,
    degree4: Option<[ColumnFrequency; 3]>,
    unchecked: bool,
) -> SVector<f64, 8> {
    let mut b = Controller::builder(system).eps(eps);
    if let Some(f) = degree4 {
        b = b.degree4_frequencies(f);
    }
    if unchecked {
        b = b.unchecked_frequencies();
    }
    displacement_error(system, &b.build().unwrap(), a)
}

/// `x(eps) - eps F(0) a` from `x(0) = 0` under `c`'s inputs for frozen `a`.
fn displacement_error<S: ControlAffine<8, 2> + Copy>(
    system: S,
    c: &Controller<S, 8, 2>,
    a: SVector<f64, 8>,
) -> SVector<f64, 8> {
    let eps = c.eps();
    let rhs = |t: f64, x: &SVector<f64, 8>| -> Result<SVector<f64, 8>, ()> {
        Ok(system.fields(x) * c.inputs_from_coefficients(t, &a))
    };
    // 200 RK4 steps per period of the highest harmonic: errors near 1e-10 of the displacement.
    let steps = 200 * c.max_kappa() as usize;
    let x = rk4(rhs, 0.0, eps, SVector::zeros(), steps).unwrap();
    x - system.frame(&SVector::zeros()) * a * eps
}

fn e(k: usize, v: f64) -> SVector<f64, 8> {
    let mut a = SVector::zeros();
    a[k] = v;
    a
}

/// The fitted exponent `q` of `r ~ eps^q` by least squares on the logarithms.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = points.iter().map(|(x, y)| (x.ln(), y.ln())).unzip();
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

#[test]
fn each_degree4_word_alone_moves_by_exactly_eps_a_times_its_bracket() {
    let choices = [
        [THRICE, ColumnFrequency::Degree4Twice(5, 2), ColumnFrequency::Degree4Thrice(4)],
        [ColumnFrequency::Degree4Thrice(2), ColumnFrequency::Degree4Twice(7, 3), THRICE],
        [ColumnFrequency::Degree4Thrice(3), ColumnFrequency::Degree4Twice(4, 1), THRICE],
    ];
    for eps in [0.1, 0.02] {
        for column in 5..8 {
            for alpha in [0.7, -0.45] {
                for f in choices {
                    // Each column alone: the other columns' coefficients are zero, so any
                    // frequencies do (they are checked all the same).
                    for (name, err) in [
                        ("Nil", one_period_error(Nil, eps, e(column, alpha), Some(f), true)),
                        (
                            "Swapped",
                            one_period_error(NilSwapped, eps, e(column, alpha), Some(f), true),
                        ),
                    ] {
                        let rel = err.norm() / (eps * alpha.abs());
                        assert!(
                            rel < 1e-8,
                            "{name} column {column} a = {alpha} eps {eps} {f:?}: {rel:e} {err:?}"
                        );
                    }
                }
            }
        }
    }
}

#[test]
fn amplitude_weights_keep_each_words_motion_exactly() {
    // Weights 13 to 1 (a robot's speed and turn-rate limits) and the reverse: every column of
    // degree 1 to 4 alone, and the weights do change its amplitudes by w_i / G. A column of
    // degree d alone is exact on the system truncated to step d, which is the system's first
    // coordinates (of degree <= d: the system is triangular); higher words err like eps.
    let f = [THRICE, ColumnFrequency::Degree4Twice(5, 2), ColumnFrequency::Degree4Thrice(4)];
    let eps = 0.05;
    // Each column alone: any frequencies do (unchecked, as above).
    let plain = Controller::builder(Nil).eps(eps).degree4_frequencies(f).unchecked_frequencies();
    let plain = plain.build().unwrap();
    for w in [[0.22, 2.84], [3.0, 0.5]] {
        let c = Controller::builder(Nil)
            .eps(eps)
            .degree4_frequencies(f)
            .unchecked_frequencies()
            .amplitude_weights(w)
            .build()
            .unwrap();
        for column in 0..8 {
            let letters = Nil::FRAME[column].letters();
            let g = letters.iter().map(|&l| w[l]).product::<f64>().powf(1.0 / letters.len() as f64);
            for alpha in [0.7, -0.45] {
                let step = [2, 2, 3, 5, 5, 8, 8, 8][column];
                let err = displacement_error(Nil, &c, e(column, alpha));
                let rel = err.rows(0, step).norm() / (eps * alpha.abs());
                assert!(rel < 1e-8, "weights {w:?} column {column} a = {alpha}: {rel:e}");
                let (peaks, plain_peaks) =
                    (c.input_peaks(&e(column, alpha)), plain.input_peaks(&e(column, alpha)));
                for i in 0..2 {
                    let rho = if letters.len() == 1 { 1.0 } else { w[i] / g };
                    let want = rho * plain_peaks[i];
                    assert!(
                        (peaks[i] - want).abs() <= 1e-12 * want.max(1.0),
                        "column {column} input {i}: {} against {want}",
                        peaks[i]
                    );
                }
            }
        }
    }
}

/// `S` with its fields scaled, `f_i -> w_i f_i`: each frame column scales by the product of the
/// weights over its word's letters.
#[derive(Clone, Copy, Debug)]
struct Scaled<S>(S, [f64; 2]);

impl<S: ControlAffine<8, 2>> Scaled<S> {
    fn column_scale(&self, j: usize) -> f64 {
        S::FRAME[j].letters().iter().map(|&l| self.1[l]).product()
    }
}

impl<S: ControlAffine<8, 2>> ControlAffine<8, 2> for Scaled<S> {
    const STATE_NAMES: [&'static str; 8] = S::STATE_NAMES;
    const PARAM_NAMES: &'static [&'static str] = S::PARAM_NAMES;
    const FIELD_NAMES: [&'static str; 2] = S::FIELD_NAMES;
    const FRAME: [FrameColumn; 8] = S::FRAME;
    const COLUMN_NAMES: [&'static str; 8] = S::COLUMN_NAMES;
    const FIELD_FORMULAS: [[&'static str; 8]; 2] = S::FIELD_FORMULAS;
    const FRAME_FORMULAS: [[&'static str; 8]; 8] = S::FRAME_FORMULAS;

    fn fields<T: Real>(&self, x: &SVector<T, 8>) -> SMatrix<T, 8, 2> {
        let mut f = self.0.fields(x);
        for i in 0..2 {
            f.column_mut(i).scale_mut(nalgebra::convert(self.1[i]));
        }
        f
    }

    fn frame<T: Real>(&self, x: &SVector<T, 8>) -> SMatrix<T, 8, 8> {
        let mut m = self.0.frame(x);
        for j in 0..8 {
            m.column_mut(j).scale_mut(nalgebra::convert(self.column_scale(j)));
        }
        m
    }
}

/// The weighted law is exactly the paper's law for the system with fields `w_i f_i` and inputs
/// `u_i / w_i` (so Theorem 1 covers it): the same coefficients up to the columns' scales, and
/// `u_i = w_i * (that law's input i)` at every instant, all eight columns together.
fn check_weights_are_a_rescaling<S: ControlAffine<8, 2> + Copy>(system: S) {
    let f = [THRICE, ColumnFrequency::Degree4Twice(5, 2), ColumnFrequency::Degree4Thrice(4)];
    let x = SVector::from([0.1, -0.2, 0.05, 0.3, -0.1, 0.2, -0.05, 0.15]);
    for w in [[0.22, 2.84], [3.0, 0.5]] {
        let weighted = Controller::builder(system)
            .eps(0.05)
            .degree4_frequencies(f)
            .unchecked_frequencies()
            .amplitude_weights(w)
            .build()
            .unwrap();
        let scaled = Scaled(system, w);
        let plain = Controller::builder(scaled)
            .eps(0.05)
            .degree4_frequencies(f)
            .unchecked_frequencies()
            .build()
            .unwrap();
        let (a, c) =
            (weighted.coefficients(0.0, &x).unwrap(), plain.coefficients(0.0, &x).unwrap());
        for j in 0..8 {
            let want = scaled.column_scale(j) * c[j];
            assert!((a[j] - want).abs() <= 1e-12 * a.norm(), "w {w:?} column {j}: {a} {c}");
        }
        for k in 0..200 {
            let t = 0.05 * k as f64 / 200.0;
            let (u, v) = (weighted.inputs(t, &x).unwrap(), plain.inputs(t, &x).unwrap());
            for i in 0..2 {
                let want = w[i] * v[i];
                assert!((u[i] - want).abs() <= 1e-12 * u.norm(), "w {w:?} t {t} input {i}");
            }
        }
    }
}

#[test]
fn weighted_law_is_the_papers_law_for_fields_scaled_by_the_weights() {
    check_weights_are_a_rescaling(Nil);
    // Words spelled [[[f1, f2], f2], f1] and [[[f2, f1], f2], f2]: letters, not positions.
    check_weights_are_a_rescaling(NilSwapped);
}

/// `|x(eps) - eps F(0) a| / eps` at each `eps`, for the automatic frequencies of `rule`.
fn relative_errors<S: ControlAffine<N, 2> + Copy, const N: usize>(
    system: S,
    a: SVector<f64, N>,
    epss: &[f64],
    rule: ResonanceRule,
) -> Vec<(f64, f64)> {
    epss.iter()
        .map(|&eps| {
            let c = Controller::builder(system).eps(eps).resonance_rule(rule).build().unwrap();
            let rhs = |t: f64, x: &SVector<f64, N>| -> Result<SVector<f64, N>, ()> {
                Ok(system.fields(x) * c.inputs_from_coefficients(t, &a))
            };
            let steps = 200 * c.max_kappa() as usize;
            let x = rk4(rhs, 0.0, eps, SVector::zeros(), steps).unwrap();
            (eps, (x - system.frame(&SVector::zeros()) * a * eps).norm() / eps)
        })
        .collect()
}

const DECADES: [f64; 3] = [0.1, 0.01, 0.001];

#[test]
fn the_chained_form_of_order_5_errs_like_eps_to_a_quarter() {
    // All five columns active. The relations the default rule accepts have p >= 7/6 here, so
    // the error relative to the displacement shrinks like eps^(1/6) or faster (0.22 measured
    // over 0.1 to 1e-5, SpoilsDisplacement: 0.16 at eps = 0.1, 0.027 at 1e-5).
    let a = SVector::from([0.3, -0.2, 0.7, -0.4, 0.9]);
    let r = relative_errors(Chained5, a, &DECADES, ResonanceRule::SpoilsDisplacement);
    let q = slope(&r);
    assert!((0.15..0.5).contains(&q) && r[0].1 < 0.25, "fitted exponent {q}: {r:?}");
}

#[test]
fn all_eight_columns_together_converge_and_a_resonance_grows() {
    let a = SVector::from([0.3, -0.2, 0.5, 0.7, -0.4, 0.9, -0.6, 0.35]);
    // Three degree-4 columns: the default rule leaves relations of p = 13/12 (a degree-3
    // and three degree-4 frequencies), whose terms shrink only like eps^(1/12) relative
    // (0.09 measured); the strictest rule leaves p >= 5/4, eps^(1/4) (0.24 measured).
    let r = relative_errors(Nil, a, &DECADES, ResonanceRule::SpoilsDisplacement);
    let q = slope(&r);
    assert!((0.05..0.5).contains(&q), "default rule: fitted exponent {q}: {r:?}");
    // kappa' = 3 of column 5 (a sine on f2) coincides with kappa1 = 3 of column 6 (a cosine
    // on f1): a relation of order 2 among degree-4 frequencies (p = 1/2, eps^(-1/2) relative
    // along [f1, f2]), which the rule rejects.
    let resonant = [THRICE, ColumnFrequency::Degree4Twice(3, 2), ColumnFrequency::Degree4Thrice(5)];
    let grows: Vec<(f64, f64)> = DECADES
        .iter()
        .map(|&eps| (eps, one_period_error(Nil, eps, a, Some(resonant), true).norm() / eps))
        .collect();
    let q = slope(&grows);
    assert!(q < -0.3, "fitted exponent {q}: {grows:?}");
    let err = Controller::builder(Nil).degree4_frequencies(resonant).build().unwrap_err();
    assert!(matches!(err, BuildError::Frequency(FrequencyError::NotDistinct { .. })), "{err}");
}

/// The strictest rule on the same eight columns (frequencies up to 1185: about 20 s in a
/// debug build, so run with `--ignored`).
#[test]
#[ignore]
fn all_eight_columns_under_the_strictest_rule_err_like_eps_to_a_quarter() {
    let a = SVector::from([0.3, -0.2, 0.5, 0.7, -0.4, 0.9, -0.6, 0.35]);
    let r = relative_errors(Nil, a, &DECADES, ResonanceRule::Order4);
    let q = slope(&r);
    assert!((0.15..0.5).contains(&q) && r[0].1 < 0.4, "Order4: fitted exponent {q}: {r:?}");
}

#[test]
fn degree4_frequencies_must_fit_the_word() {
    let err = Controller::builder(Nil)
        .degree4_frequencies([THRICE, THRICE, ColumnFrequency::Degree4Thrice(4)])
        .build()
        .unwrap_err();
    assert_eq!(
        err.to_string(),
        "column c6 takes Degree4Twice(kappa1, kappa2) (a degree-4 word with both fields twice), \
         but Degree4Thrice(1) was given"
    );
    let err = Controller::builder(Nil).degree4_frequencies([THRICE]).build().unwrap_err();
    assert_eq!(
        err.to_string(),
        "degree-4 brackets: the frame has 3 such column(s) but 1 value(s) were given"
    );
}

/// The chained form of order 5: `f1 = (1, 0, x2, x3, x4)`, `f2 = e2`; the frame
/// `(f1, f2, [f1, f2], [[f1, f2], f1], [[[f1, f2], f1], f1]) = (f1, e2, -e3, -e4, -e5)`.
#[derive(Clone, Copy, Debug)]
struct Chained5;

impl ControlAffine<5, 2> for Chained5 {
    const STATE_NAMES: [&'static str; 5] = ["x1", "x2", "x3", "x4", "x5"];
    const PARAM_NAMES: &'static [&'static str] = &[];
    const FIELD_NAMES: [&'static str; 2] = ["f1", "f2"];
    const FRAME: [FrameColumn; 5] = [
        FrameColumn::field(0),
        FrameColumn::field(1),
        FrameColumn::bracket(0, 1),
        FrameColumn::word([0, 1, 0]),
        FrameColumn::word([0, 1, 0, 0]),
    ];
    const COLUMN_NAMES: [&'static str; 5] = ["f1", "f2", "c2", "c3", "c4"];
    const FIELD_FORMULAS: [[&'static str; 5]; 2] = [[""; 5]; 2];
    const FRAME_FORMULAS: [[&'static str; 5]; 5] = [[""; 5]; 5];

    fn fields<T: Real>(&self, x: &SVector<T, 5>) -> SMatrix<T, 5, 2> {
        let (o, z) = (T::one(), T::zero());
        SMatrix::<T, 5, 2>::from_columns(&[
            SVector::from([o, z, x[1], x[2], x[3]]),
            SVector::from([z, o, z, z, z]),
        ])
    }

    fn frame<T: Real>(&self, x: &SVector<T, 5>) -> SMatrix<T, 5, 5> {
        let f = self.fields(x);
        let mut m = -SMatrix::<T, 5, 5>::identity();
        m.set_column(0, &f.column(0));
        m.set_column(1, &f.column(1));
        m
    }
}

#[test]
fn the_chained_form_of_order_5_parks_with_the_default_sampled_controller() {
    // Bounds fixed before the run: the sampled loop contracts about like exp(-gamma t), so
    // from |x0| <= 1 the error at t = 20 is below 1e-6 |x0| (e^-20 = 2e-9 leaves room for the
    // o(eps) remainder), and the verdict is "converged".
    let c = Controller::builder(Chained5).build().unwrap();
    for x0 in
        [[0.1, -0.1, 0.1, 0.05, -0.05], [0.5, 0.3, -0.4, 0.2, 0.6], [-0.3, 0.0, 0.0, 0.0, 0.8]]
    {
        let x0 = SVector::from(x0);
        let tr = c.simulate(x0, 20.0).run().unwrap();
        let (start, end) = (x0.norm(), tr.final_error());
        assert!(end < 1e-6 * start, "{x0:?}: |x(20)| = {end:e}");
        assert!(tr.verdict().to_string().starts_with("converged"), "{}", tr.verdict());
    }
}

/// The extreme frequencies of every degree, unchecked and checked: a typed error naming the
/// column and the frequency, never an overflow of the derived ones (`kappa3 = kappa1 +
/// kappa2`, `kappa' = 3 kappa`, `kappa' = 2 kappa1 - kappa2`). The test profile
/// checks integer overflow, so an unchecked `2 * kappa1` would panic here.
#[test]
fn extreme_frequencies_of_every_degree_are_typed_errors() {
    const MAX: u32 = u32::MAX;
    let (d2, d3) = ([5u32], [(1u32, 3u32), (2, 7)]);
    let d4 = [THRICE, ColumnFrequency::Degree4Twice(5, 3), ColumnFrequency::Degree4Thrice(11)];
    type Case = ([u32; 1], [(u32, u32); 2], [ColumnFrequency; 3], &'static str);
    let cases: Vec<Case> = vec![
        ([MAX], d3, d4, "kappa = 4294967295 of column [f1, f2]"),
        (d2, [(MAX, MAX - 1), (2, 7)], d4, "kappa1 = 4294967295 of column c3"),
        (d2, [(1, MAX), (2, 7)], d4, "kappa2 = 4294967295 of column c3"),
        (
            d2,
            d3,
            [ColumnFrequency::Degree4Thrice(MAX), d4[1], d4[2]],
            "kappa = 4294967295 of column c5",
        ),
        (
            d2,
            d3,
            [THRICE, d4[1], ColumnFrequency::Degree4Thrice(MAX / 3 + 1)],
            "kappa = 1431655766 of column c7",
        ),
        (
            d2,
            d3,
            [THRICE, ColumnFrequency::Degree4Twice(MAX, MAX - 1), d4[2]],
            "kappa1 = 4294967295 of column c6",
        ),
        (
            d2,
            d3,
            [THRICE, ColumnFrequency::Degree4Twice(1 << 31, 1), d4[2]],
            "kappa1 = 2147483648 of column c6",
        ),
        (
            d2,
            d3,
            [THRICE, ColumnFrequency::Degree4Twice(MAX, 1), d4[2]],
            "kappa1 = 4294967295 of column c6",
        ),
        // kappa' = 2 kappa1 - kappa2 alone too large: kappa1 and kappa2 within range.
        (
            d2,
            d3,
            [THRICE, ColumnFrequency::Degree4Twice(9_000, 7_000), d4[2]],
            "kappa' = 11000 of column c6",
        ),
        (
            d2,
            d3,
            [THRICE, d4[1], ColumnFrequency::Degree4Thrice(3_334)],
            "kappa' = 10002 of column c7",
        ),
    ];
    for (two, three, four, want) in cases {
        for unchecked in [true, false] {
            let mut b = Controller::builder(Nil)
                .degree2_frequencies(two)
                .degree3_frequencies(three)
                .degree4_frequencies(four);
            if unchecked {
                b = b.unchecked_frequencies();
            }
            let err = b.build().unwrap_err();
            assert!(
                matches!(err, BuildError::Frequency(FrequencyError::TooLarge { max: 10_000, .. })),
                "{four:?} unchecked {unchecked}: {err:?}"
            );
            let msg = err.to_string();
            let full = format!("{want} exceeds the largest accepted value 10000");
            assert!(msg.starts_with(&full), "{four:?} unchecked {unchecked}: {msg}");
            if unchecked {
                assert_eq!(msg, full, "unchecked: no hint");
            }
        }
    }
    // kappa2 >= 2 kappa1 (kappa' <= 0) at the extremes: degenerate, named by column.
    for twice in [(1, MAX), ((1 << 31) - 1, MAX), (MAX / 2, MAX - 1)] {
        let four = [THRICE, ColumnFrequency::Degree4Twice(twice.0, twice.1), d4[2]];
        let err = Controller::builder(Nil)
            .degree2_frequencies(d2)
            .degree3_frequencies(d3)
            .degree4_frequencies(four)
            .unchecked_frequencies()
            .build()
            .unwrap_err();
        assert_eq!(err, BuildError::DegenerateFrequency { column: "c6" }, "{twice:?}");
        assert_eq!(
            err.to_string(),
            "column c6: the oscillation is undefined (kappa = 0, kappa1 = kappa2, or kappa' = 2 \
             kappa1 - kappa2 <= 0)"
        );
    }
    // In f32 the same errors (the frequencies are checked before any float).
    let err = Controller::builder(Nil)
        .degree4_frequencies([THRICE, ColumnFrequency::Degree4Twice(MAX, MAX - 1), d4[2]])
        .unchecked_frequencies()
        .build_in::<f32>()
        .unwrap_err();
    assert!(err.to_string().starts_with("kappa1 = 4294967295 of column c6 exceeds"), "{err}");
}
