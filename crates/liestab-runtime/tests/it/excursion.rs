//! The excursion bounds within one sampling period, against dense periods: the
//! input bound against the integral of the law's inputs at 4000 instants per period (Simpson
//! on the panels between them), for random coefficients, frequencies and weights on systems
//! of degree 2 to 4, tight for single terms; the state bounds against the closed loop over
//! one sampled period (RK4, 4000 steps) from random states near and far.
//!
//! The input checks use tables with `F(x) = I` (as `tests/amplitudes.rs`); the state checks
//! the unicycle, the front-wheel car and the chained form of order 5, written by hand (the
//! runtime has no macro).

use crate::common::Unicycle;
use liestab_runtime::frequency::ColumnFrequency;
use liestab_runtime::{ControlAffine, Controller, FrameColumn, Real};
use nalgebra::{SMatrix, SVector};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// A system whose frame is the identity, with the given columns; field `i` is `e_i`.
macro_rules! table {
    ($name:ident, $n:literal, $m:literal, [$($col:expr),*]) => {
        #[derive(Clone, Copy, Debug)]
        struct $name;

        impl ControlAffine<$n, $m> for $name {
            const STATE_NAMES: [&'static str; $n] = [""; $n];
            const PARAM_NAMES: &'static [&'static str] = &[];
            const FIELD_NAMES: [&'static str; $m] = [""; $m];
            const FRAME: [FrameColumn; $n] = [$($col),*];
            const COLUMN_NAMES: [&'static str; $n] = [""; $n];
            const FIELD_FORMULAS: [[&'static str; $n]; $m] = [[""; $n]; $m];
            const FRAME_FORMULAS: [[&'static str; $n]; $n] = [[""; $n]; $n];

            fn fields<T: Real>(&self, _: &SVector<T, $n>) -> SMatrix<T, $n, $m> {
                SMatrix::<T, $n, $m>::identity()
            }

            fn frame<T: Real>(&self, _: &SVector<T, $n>) -> SMatrix<T, $n, $n> {
                SMatrix::<T, $n, $n>::identity()
            }
        }
    };
}

use FrameColumn as C;

// Degrees 1 to 4 on two inputs: the Hall words, then the words that start with f2.
table!(
    Hall,
    7,
    2,
    [
        C::field(0),
        C::field(1),
        C::bracket(0, 1),
        C::word([0, 1, 0]),
        C::word([0, 1, 0, 0]),
        C::word([0, 1, 0, 1]),
        C::word([0, 1, 1, 1])
    ]
);
table!(
    Swapped,
    7,
    2,
    [
        C::field(0),
        C::field(1),
        C::bracket(1, 0),
        C::word([1, 0, 1]),
        C::word([1, 0, 1, 1]),
        C::word([1, 0, 0, 0]),
        C::word([1, 0, 0, 1])
    ]
);
// Three inputs: degree-3 words of three distinct fields (one term per input each).
table!(
    Three,
    6,
    3,
    [
        C::field(0),
        C::field(1),
        C::field(2),
        C::bracket(0, 1),
        C::word([0, 1, 2]),
        C::word([1, 2, 0])
    ]
);

/// The front-wheel car, frame `(f1, f2, [f1, f2], [[f1, f2], f1])` (det -1).
#[derive(Clone, Copy, Debug)]
struct Car;

impl ControlAffine<4, 2> for Car {
    const STATE_NAMES: [&'static str; 4] = ["x", "y", "theta", "phi"];
    const PARAM_NAMES: &'static [&'static str] = &[];
    const FIELD_NAMES: [&'static str; 2] = ["drive", "steer"];
    const FRAME: [FrameColumn; 4] =
        [C::field(0), C::field(1), C::bracket(0, 1), C::word([0, 1, 0])];
    const COLUMN_NAMES: [&'static str; 4] = ["drive", "steer", "[drive, steer]", "c3"];
    const FIELD_FORMULAS: [[&'static str; 4]; 2] = [[""; 4]; 2];
    const FRAME_FORMULAS: [[&'static str; 4]; 4] = [[""; 4]; 4];

    fn fields<T: Real>(&self, x: &SVector<T, 4>) -> SMatrix<T, 4, 2> {
        let (s3, c3) = x[2].sin_cos();
        let (s4, c4) = x[3].sin_cos();
        let z = T::zero();
        SMatrix::<T, 4, 2>::new(c3 * c4, z, s3 * c4, z, s4, z, z, T::one())
    }

    fn frame<T: Real>(&self, x: &SVector<T, 4>) -> SMatrix<T, 4, 4> {
        let (s3, c3) = x[2].sin_cos();
        let (s4, c4) = x[3].sin_cos();
        let z = T::zero();
        #[rustfmt::skip]
        let m = SMatrix::<T, 4, 4>::new(
            c3 * c4, z, s4 * c3, s3,
            s3 * c4, z, s3 * s4, -c3,
            s4, z, -c4, z,
            z, T::one(), z, z,
        );
        m
    }
}

/// The chained form of order 5: `f1 = (1, 0, x2, x3, x4)`, `f2 = e2`; the frame's brackets
/// are `-e3`, `-e4`, `-e5`.
#[derive(Clone, Copy, Debug)]
struct Chained5;

impl ControlAffine<5, 2> for Chained5 {
    const STATE_NAMES: [&'static str; 5] = ["x1", "x2", "x3", "x4", "x5"];
    const PARAM_NAMES: &'static [&'static str] = &[];
    const FIELD_NAMES: [&'static str; 2] = ["f1", "f2"];
    const FRAME: [FrameColumn; 5] =
        [C::field(0), C::field(1), C::bracket(0, 1), C::word([0, 1, 0]), C::word([0, 1, 0, 0])];
    const COLUMN_NAMES: [&'static str; 5] = ["f1", "f2", "c2", "c3", "c4"];
    const FIELD_FORMULAS: [[&'static str; 5]; 2] = [[""; 5]; 2];
    const FRAME_FORMULAS: [[&'static str; 5]; 5] = [[""; 5]; 5];

    fn fields<T: Real>(&self, x: &SVector<T, 5>) -> SMatrix<T, 5, 2> {
        let mut m = SMatrix::<T, 5, 2>::zeros();
        m[(0, 0)] = T::one();
        m[(2, 0)] = x[1];
        m[(3, 0)] = x[2];
        m[(4, 0)] = x[3];
        m[(1, 1)] = T::one();
        m
    }

    fn frame<T: Real>(&self, x: &SVector<T, 5>) -> SMatrix<T, 5, 5> {
        let mut m = -SMatrix::<T, 5, 5>::identity();
        m.set_column(0, &self.fields(x).column(0));
        m[(1, 1)] = T::one();
        m
    }
}

/// A controller with random `eps`, `gamma`, frequencies (automatic, checked or unchecked:
/// every kind the builder accepts), when `weights` random amplitude weights, and the input
/// limits `limits(eps)`.
fn random_controller<S: ControlAffine<N, M> + Copy, const N: usize, const M: usize>(
    s: S,
    rng: &mut StdRng,
    weights: bool,
    limits: &dyn Fn(f64) -> Option<[f64; M]>,
) -> Controller<S, N, M> {
    loop {
        let eps = 10f64.powf(rng.random_range(-1.5..0.5));
        let mut b = Controller::builder(s).eps(eps).gamma(rng.random_range(0.1..3.0));
        if rng.random_bool(0.8) {
            let (mut d2, mut d3, mut d4) = (vec![], vec![], vec![]);
            for c in S::FRAME {
                // A degree-4 word `[[[a, b], c], d]` has a field thrice when c = d.
                match *c.letters() {
                    [_, _] => d2.push(rng.random_range(1..=30)),
                    [_, _, _] => d3.push((rng.random_range(1..=20), rng.random_range(1..=20))),
                    [_, _, c, d] if c == d => {
                        d4.push(ColumnFrequency::Degree4Thrice(rng.random_range(1..=10)))
                    }
                    [_, _, _, _] => {
                        let k1 = rng.random_range(2..=15);
                        d4.push(ColumnFrequency::Degree4Twice(k1, rng.random_range(1..2 * k1)))
                    }
                    _ => {}
                }
            }
            if !d2.is_empty() {
                b = b.degree2_frequencies(d2);
            }
            if !d3.is_empty() {
                b = b.degree3_frequencies(d3);
            }
            if !d4.is_empty() {
                b = b.degree4_frequencies(d4);
            }
            if rng.random_bool(0.7) {
                b = b.unchecked_frequencies();
            }
        }
        if weights {
            b = b.amplitude_weights(core::array::from_fn(|_| {
                10f64.powf(rng.random_range(-1.0..1.0))
            }));
        }
        if let Some(l) = limits(eps) {
            b = b.input_limits(l);
        }
        if let Ok(c) = b.build() {
            return c;
        }
    }
}

/// Random coefficients: signs both ways, magnitudes from 1e-8 to 1e2, some exactly zero.
fn random_coefficients<const N: usize>(rng: &mut StdRng) -> SVector<f64, N> {
    SVector::from_fn(|_, _| {
        if rng.random_bool(0.1) {
            0.0
        } else {
            let m = 10f64.powf(rng.random_range(-8.0..2.0));
            if rng.random_bool(0.5) {
                m
            } else {
                -m
            }
        }
    })
}

const PANELS: usize = 4000;

/// `max over the panel ends tau of |integral_0^tau u_i|` for held `a` (Simpson per panel).
fn integral_peaks<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    a: &SVector<f64, N>,
) -> SVector<f64, M> {
    let h = c.eps() / PANELS as f64;
    let u = |t: f64| c.inputs_from_coefficients(t, a);
    let (mut acc, mut max) = (SVector::<f64, M>::zeros(), SVector::<f64, M>::zeros());
    let mut u0 = u(0.0);
    for p in 0..PANELS {
        let t0 = p as f64 * h;
        let u1 = u(t0 + h);
        acc += (u0 + u(t0 + 0.5 * h) * 4.0 + u1) * (h / 6.0);
        max = max.sup(&acc.abs());
        u0 = u1;
    }
    max
}

/// Checks the input bound on `cases` random controllers and coefficients; the largest
/// measured / bound ratio.
fn check_input_bound<S: ControlAffine<N, M> + Copy, const N: usize, const M: usize>(
    s: S,
    seed: u64,
    cases: usize,
) -> f64 {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut worst = 0.0f64;
    for n in 0..cases {
        let c = random_controller(s, &mut rng, n % 2 == 1, &|_| None);
        let a = random_coefficients::<N>(&mut rng);
        let bound = c.input_excursions(&a);
        let got = integral_peaks(&c, &a);
        for i in 0..M {
            // Simpson's error at 4000 panels is below 1e-7 of the integral here.
            assert!(
                got[i] <= bound[i] * (1.0 + 1e-6),
                "input {i}, {:?}, eps {}, a = {a:?}: {} above {}",
                c.frequencies(),
                c.eps(),
                got[i],
                bound[i]
            );
            if bound[i] > 0.0 {
                worst = worst.max(got[i] / bound[i]);
            }
        }
    }
    worst
}

#[test]
fn the_input_bound_holds_at_every_instant_of_dense_periods() {
    let worst = [
        check_input_bound(Unicycle, 1, 60),
        check_input_bound(Hall, 2, 60),
        check_input_bound(Swapped, 3, 60),
        check_input_bound(Three, 4, 60),
        check_input_bound(Car, 5, 60),
        check_input_bound(Chained5, 6, 60),
    ];
    println!("measured / bound, largest per system: {worst:?}");
    // Several terms on one input rarely peak together, but the fields' constants dominate
    // some draws.
    assert!(worst.iter().all(|w| *w > 0.5), "{worst:?}");
}

/// Each column alone, each input it drives: measured / bound at least `pure` where the input
/// has a single sine, cosine or constant, and at least `mixed` where it has two terms.
fn check_single_columns<S: ControlAffine<N, M> + Copy, const N: usize, const M: usize>(
    s: S,
    seed: u64,
    pure: f64,
    mixed: f64,
) -> (f64, f64) {
    let mut rng = StdRng::seed_from_u64(seed);
    let (mut worst_pure, mut worst_mixed) = (f64::INFINITY, f64::INFINITY);
    for n in 0..20 {
        let c = random_controller(s, &mut rng, n % 2 == 1, &|_| None);
        for (j, column) in S::FRAME.iter().enumerate() {
            let mut a = SVector::<f64, N>::zeros();
            a[j] = if n % 3 == 0 { -0.37 } else { 2.5e-3 };
            let bound = c.input_excursions(&a);
            let got = integral_peaks(&c, &a);
            let letters = column.letters();
            for i in 0..M {
                let terms = letters.iter().filter(|&&l| l == i).count();
                // Both-twice words put two terms on their second field.
                let two_terms = match *letters {
                    [_, _, _] => terms == 2 || (terms == 1 && letters[2] == i),
                    [a0, b0, l2, l3] => l2 != l3 && i == b0 && a0 != b0,
                    _ => false,
                };
                if terms == 0 {
                    assert_eq!(bound[i], 0.0);
                    continue;
                }
                let ratio = got[i] / bound[i];
                if two_terms {
                    worst_mixed = worst_mixed.min(ratio);
                } else {
                    worst_pure = worst_pure.min(ratio);
                }
            }
        }
    }
    assert!(worst_pure >= pure && worst_mixed >= mixed, "{worst_pure} {worst_mixed}");
    (worst_pure, worst_mixed)
}

#[test]
fn the_input_bound_is_tight_for_a_single_column() {
    // A single cosine, sine or constant reaches its bound (up to the grid); the product
    // cos(w1 t) sin(w2 t) and two terms on one input reach at least half of it.
    for (name, worst) in [
        ("unicycle", check_single_columns(Unicycle, 11, 0.999, 0.5)),
        ("hall", check_single_columns(Hall, 12, 0.999, 0.5)),
        ("swapped", check_single_columns(Swapped, 13, 0.999, 0.5)),
        ("three", check_single_columns(Three, 14, 0.999, 0.5)),
    ] {
        // Infinite: no input of that kind in the system.
        println!(
            "{name}: smallest measured / bound, single terms {:.4}, two terms {:.4}",
            worst.0, worst.1
        );
    }
}

/// The largest `|x_k(tau) - x_k(0)|` over a sampled period from `x0` (RK4 at 4000 steps),
/// with the held coefficients.
fn state_excursion<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    c: &Controller<S, N, M>,
    x0: &SVector<f64, N>,
) -> (SVector<f64, N>, f64, SVector<f64, N>) {
    let sample = c.sample(0.0, x0).unwrap();
    let rhs = |t: f64, x: &SVector<f64, N>| c.system().fields(x) * sample.inputs(t);
    let h = c.eps() / PANELS as f64;
    let (mut x, mut max, mut norm) = (*x0, SVector::<f64, N>::zeros(), 0.0f64);
    for p in 0..PANELS {
        let t = p as f64 * h;
        let k1 = rhs(t, &x);
        let k2 = rhs(t + 0.5 * h, &(x + k1 * (0.5 * h)));
        let k3 = rhs(t + 0.5 * h, &(x + k2 * (0.5 * h)));
        let k4 = rhs(t + h, &(x + k3 * h));
        x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        max = max.sup(&(x - x0).abs());
        norm = norm.max((x - x0).norm());
    }
    (max, norm, *sample.coefficients())
}

/// A random state with coordinates of magnitude `10^[-3, 1]` (angles any).
fn random_state<const N: usize>(rng: &mut StdRng) -> SVector<f64, N> {
    SVector::from_fn(|_, _| {
        let m = 10f64.powf(rng.random_range(-3.0..1.0));
        if rng.random_bool(0.5) {
            m
        } else {
            -m
        }
    })
}

/// The first-order bound in the Euclidean norm, `max |x(tau) - x(0)| / |E|`, and per
/// component, `max_k max |x_k(tau) - x_k(0)| / E_k`, the largest over random states and
/// controllers whose limits keep `eps` times every input's peak below `rho`.
fn first_order_ratios<S: ControlAffine<N, M> + Copy, const N: usize, const M: usize>(
    s: S,
    seed: u64,
    rho: f64,
) -> (f64, f64) {
    let mut rng = StdRng::seed_from_u64(seed);
    let (mut norm_worst, mut component_worst) = (0.0f64, 0.0f64);
    for n in 0..60 {
        let c = random_controller(s, &mut rng, n % 2 == 1, &|eps| Some([rho / eps; M]));
        let x0 = random_state::<N>(&mut rng);
        let (max, norm, a) = state_excursion(&c, &x0);
        let e = c.state_excursions(&x0, &a);
        let peaks = c.input_peaks(&a);
        assert!(peaks.max() * c.eps() <= rho * (1.0 + 1e-12), "{peaks:?}");
        norm_worst = norm_worst.max(norm / e.norm());
        for k in 0..N {
            component_worst = component_worst.max(max[k] / e[k]);
        }
    }
    (norm_worst, component_worst)
}

#[test]
fn the_first_order_state_estimate_holds_in_norm_for_small_amplitudes() {
    // Fixed before measuring: within 10% for eps P <= 1e-2, where the neglected terms are
    // about eps P |Df| / |f| of the bound. Larger amplitudes are measured, not asserted.
    for rho in [1e-2, 1e-1, 1.0] {
        for (name, (norm, component)) in [
            ("unicycle", first_order_ratios(Unicycle, 21, rho)),
            ("car", first_order_ratios(Car, 22, rho)),
            ("chained5", first_order_ratios(Chained5, 23, rho)),
        ] {
            println!(
                "{name}: first order, eps P <= {rho:e}: |dx| / |E| <= {norm:.4}; per component \
                 max |dx_k| / E_k = {component:.3e}"
            );
            if rho <= 1e-2 {
                assert!(norm <= 1.1, "{name}: {norm}");
            }
        }
    }
}

#[test]
fn the_first_order_state_estimate_misses_the_brackets_motion() {
    // The unicycle at heading 0 moves y only through [roll, turn]: E_y = 0, while y moves by
    // about eps |a|, what the bound with field bounds covers.
    let c = Controller::builder(Unicycle).eps(0.1).build().unwrap();
    let x0 = SVector::from([0.0, 0.5, 0.0]);
    let (max, _, a) = state_excursion(&c, &x0);
    let first = c.state_excursions(&x0, &a);
    let z = [[0.0; 2]; 2];
    let rigorous = c.state_excursions_with_field_bounds(
        &a,
        &[[1.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
        &[[[0.0, 1.0], [0.0; 2]], [[0.0, 1.0], [0.0; 2]], z],
    );
    println!(
        "heading 0: max |dy| = {:.3e}, E_y = {:.3e}, with field bounds {:.3e}",
        max[1], first[1], rigorous[1]
    );
    assert!(first[1] == 0.0 && max[1] > 1e-3 && max[1] <= rigorous[1], "{max:?} {rigorous:?}");
}

/// The bound with field bounds: its largest measured / bound ratio per component, over random states
/// near and far and random controllers (no limits: amplitudes of every size).
fn rigorous_ratio<S: ControlAffine<N, M> + Copy, const N: usize, const M: usize>(
    s: S,
    seed: u64,
    field_sup: &[[f64; M]; N],
    lie_sup: &[[[f64; M]; M]; N],
) -> SVector<f64, N> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut worst = SVector::<f64, N>::zeros();
    for n in 0..80 {
        let limit = 10f64.powf(rng.random_range(-2.0..1.0));
        let c = random_controller(s, &mut rng, n % 2 == 1, &|_| (n % 3 == 0).then_some([limit; M]));
        let x0 = random_state::<N>(&mut rng);
        let (max, _, a) = state_excursion(&c, &x0);
        let e = c.state_excursions_with_field_bounds(&a, field_sup, lie_sup);
        for k in 0..N {
            assert!(
                max[k] <= e[k] * (1.0 + 1e-6),
                "state {k} from {x0:?}, a = {a:?}, eps {}: {} above {}",
                c.eps(),
                max[k],
                e[k]
            );
            if e[k] > 0.0 {
                worst[k] = worst[k].max(max[k] / e[k]);
            }
        }
    }
    worst
}

#[test]
fn the_state_bound_with_field_bounds_holds_on_sampled_periods() {
    // Unicycle: |f_roll| <= 1 in x and y, |f_turn| = 1 in theta; Df_roll f_turn =
    // (-sin, cos, 0), every other Df_i f_l is 0.
    let z = [[0.0; 2]; 2];
    let uni = rigorous_ratio(
        Unicycle,
        31,
        &[[1.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
        &[[[0.0, 1.0], [0.0; 2]], [[0.0, 1.0], [0.0; 2]], z],
    );
    // Car: |f_drive| <= 1 in x, y, theta; Df_drive f_drive = (-s3 c4 s4, c3 c4 s4, 0, 0)
    // (at most 1/2), Df_drive f_steer = (-c3 s4, -s3 s4, c4, 0); Df_steer = 0.
    let car = rigorous_ratio(
        Car,
        32,
        &[[1.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
        &[[[0.5, 1.0], [0.0; 2]], [[0.5, 1.0], [0.0; 2]], [[0.0, 1.0], [0.0; 2]], z],
    );
    println!(
        "with field bounds: largest measured / bound per state, unicycle {:.4?}, car {:.4?}",
        uni.as_slice(),
        car.as_slice()
    );
    assert!(uni.min() > 0.1 && car.min() > 0.1, "{uni} {car}");
}

#[test]
fn the_state_excursions_are_the_fields_times_the_input_bounds() {
    let c = Controller::builder(Unicycle).eps(0.2).build().unwrap();
    let a = SVector::from([0.3, -0.2, 0.5]);
    let b = c.input_excursions(&a);
    let x = SVector::from([1.0, 2.0, 0.7]);
    let e = c.state_excursions(&x, &a);
    let (s, co) = 0.7f64.sin_cos();
    let want = [co.abs() * b[0], s.abs() * b[0], b[1]];
    for k in 0..3 {
        assert!((e[k] - want[k]).abs() <= 1e-15 * want[k], "{e:?} {want:?}");
    }
    assert_eq!(c.input_excursions(&SVector::zeros()), SVector::<f64, 2>::zeros());
}
