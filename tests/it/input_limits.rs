//! Input limits (issue 22): the controller never commands `|u_i| > u_max_i`, sampled or
//! continuous, through the general and the fused path, in `f64` and `f32`; near the target
//! the limited law is the unlimited one; a limited robot still parks.

use liestab::models::{FrontWheelCar, UnderwaterVehicle, Unicycle};
use liestab::nalgebra::{SMatrix, SVector};
use liestab::{BuildError, ControlAffine, Controller, ControllerBuilder, Diagnostic};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

/// The inputs behind a control part `f(x) u` (the fields have full column rank here).
fn inputs_behind<S: ControlAffine<N, M>, const N: usize, const M: usize>(
    s: &S,
    x: &SVector<f64, N>,
    rhs: &SVector<f64, N>,
) -> SVector<f64, M> {
    let f: SMatrix<f64, N, M> = s.fields(x);
    (f.transpose() * f).try_inverse().unwrap() * f.transpose() * rhs
}

/// The largest `|u_i| / u_max_i` over random states and a densely sampled period, for the
/// sampled inputs, `Controller::inputs` and the fused `control_rhs`.
fn worst_ratio<S: ControlAffine<N, M> + Clone, const N: usize, const M: usize>(
    builder: ControllerBuilder<S, N, M>,
    limits: [f64; M],
    rng: &mut StdRng,
    scale: f64,
) -> f64 {
    let c = builder.input_limits(limits).build().unwrap();
    let eps = c.eps();
    let mut worst: f64 = 0.0;
    for _ in 0..20 {
        let x = SVector::<f64, N>::from_fn(|_, _| rng.random_range(-scale..scale));
        let t0 = eps * rng.random_range(0.0f64..50.0).floor();
        let s = c.sample(t0, &x).unwrap();
        for k in 0..400 {
            let t = t0 + eps * k as f64 / 400.0;
            let sampled = s.inputs(t);
            let continuous = c.inputs(t, &x).unwrap();
            let fused = inputs_behind(c.system(), &x, &c.control_rhs(t, &x).unwrap());
            for u in [sampled, continuous, fused] {
                for i in 0..M {
                    // The fused path's inputs are recovered through a least-squares solve.
                    worst = worst.max(u[i].abs() / limits[i]);
                }
            }
        }
    }
    worst
}

#[test]
fn no_input_exceeds_its_limit_at_any_instant() {
    let mut rng = StdRng::seed_from_u64(7);
    for _ in 0..4 {
        let gamma = rng.random_range(0.3..3.0);
        let eps = rng.random_range(0.02..0.5);
        let car = Controller::builder(FrontWheelCar).gamma(gamma).eps(eps);
        let w = worst_ratio(car, [0.5, 1.5], &mut rng, 1.0);
        // The bound is reached by the peak to within the sampling of the period.
        assert!(w <= 1.0 + 1e-9 && w > 0.8, "car: {w}");
        let car = Controller::builder(FrontWheelCar)
            .eps(eps)
            .degree2_frequencies([9])
            .degree3_frequencies([(2, 5)]);
        let w = worst_ratio(car, [0.3, 2.0], &mut rng, 2.0);
        assert!(w <= 1.0 + 1e-9, "car, explicit frequencies: {w}");
        let auv = Controller::builder(UnderwaterVehicle).gamma(gamma).eps(eps);
        let w = worst_ratio(auv, [1.0, 0.5, 2.0, 0.7], &mut rng, 0.8);
        assert!(w <= 1.0 + 1e-9 && w > 0.5, "vehicle: {w}");
        let uni = Controller::builder(Unicycle { r: 1.0 }).gamma(gamma).eps(eps);
        let w = worst_ratio(uni.clone(), [0.22, 2.84], &mut rng, 0.7);
        assert!(w <= 1.0 + 1e-9 && w > 0.8, "unicycle: {w}");
        // Amplitudes shared in proportion to the limits: the bound holds as tightly.
        let w = worst_ratio(uni.amplitude_weights([0.22, 2.84]), [0.22, 2.84], &mut rng, 0.7);
        assert!(w <= 1.0 + 1e-9 && w > 0.8, "unicycle, weighted: {w}");
        let car = Controller::builder(FrontWheelCar).gamma(gamma).eps(eps);
        let w = worst_ratio(car.amplitude_weights([0.5, 1.5]), [0.5, 1.5], &mut rng, 1.0);
        assert!(w <= 1.0 + 1e-9 && w > 0.8, "car, weighted: {w}");
        // kappa1 > kappa2 (the paper's own car values): the degree-3 amplitude constant is
        // negative, and its terms count all the same.
        let paper = Controller::builder(FrontWheelCar)
            .eps(eps)
            .degree2_frequencies([7])
            .degree3_frequencies([(3, 1)])
            .unchecked_frequencies();
        let w = worst_ratio(paper, [0.5, 1.5], &mut rng, 1.0);
        assert!(w <= 1.0 + 1e-9 && w > 0.8, "car, kappa1 > kappa2: {w}");
        // Shaped (h up to 1 near the target): the limits apply to the shaped coefficients.
        let shaped = Controller::builder(Unicycle { r: 1.0 })
            .gamma(gamma)
            .eps(eps)
            .gain_shaping(liestab::GainShaping::InverseNorm { delta: 0.05 })
            .amplitude_weights([0.22, 2.84]);
        let w = worst_ratio(shaped, [0.22, 2.84], &mut rng, 0.7);
        assert!(w <= 1.0 + 1e-9 && w > 0.5, "unicycle, shaped: {w}");
    }
}

#[test]
fn f32_inputs_stay_within_their_limits() {
    let limits = [0.5f32, 1.5];
    let c = Controller::builder(FrontWheelCar).input_limits([0.5, 1.5]).build_in::<f32>().unwrap();
    let weighted = Controller::builder(FrontWheelCar)
        .input_limits([0.5, 1.5])
        .amplitude_weights([0.5, 1.5])
        .build_in::<f32>()
        .unwrap();
    let mut rng = StdRng::seed_from_u64(11);
    let mut worst: f32 = 0.0;
    for c in [c, weighted] {
        for _ in 0..50 {
            let x = SVector::<f32, 4>::from_fn(|_, _| rng.random_range(-1.0f64..1.0) as f32);
            let s = c.sample(0.0, &x).unwrap();
            for k in 0..200 {
                let t = 0.1 * k as f32 / 200.0;
                for u in [s.inputs(t), c.inputs(t, &x).unwrap()] {
                    for i in 0..2 {
                        worst = worst.max(u[i].abs() / limits[i]);
                    }
                }
            }
        }
    }
    assert!(worst <= 1.0 + 4.0 * f32::EPSILON && worst > 0.8, "{worst}");
}

#[test]
fn near_the_target_the_limited_law_is_the_unlimited_one() {
    let free = Controller::builder(FrontWheelCar).build().unwrap();
    let limits = [2.0, 1.5];
    let limited = Controller::builder(FrontWheelCar).input_limits(limits).build().unwrap();
    // The degree-3 amplitude grows like |x|^(1/3): 1.8 at |x| = 1e-6.
    let x = SVector::from([1e-7, -2e-7, 1e-7, 5e-8]);
    let a = free.coefficients(0.0, &x).unwrap();
    let peaks = free.input_peaks(&a);
    assert!(peaks[0] < limits[0] && peaks[1] < limits[1], "{peaks:?}");
    for k in 0..50 {
        let t = 0.1 * k as f64 / 50.0;
        assert_eq!(free.inputs(t, &x).unwrap(), limited.inputs(t, &x).unwrap());
        assert_eq!(free.control_rhs(t, &x).unwrap(), limited.control_rhs(t, &x).unwrap());
    }
    // Far from it the coefficients are scaled down, in the same direction.
    let far = SVector::from([1.0, -0.8, 0.5, 0.3]);
    let (a, b) = (free.coefficients(0.0, &far).unwrap(), limited.coefficients(0.0, &far).unwrap());
    let s = b.norm() / a.norm();
    assert!(s < 0.5 && (b - a * s).norm() < 1e-12 * a.norm(), "{a:?} {b:?}");
    let peaks = limited.input_peaks(&b);
    // The binding limit is met to rounding.
    let binding = (peaks[0] / limits[0]).max(peaks[1] / limits[1]);
    assert!((1.0 - 1e-12..=1.0).contains(&binding), "{peaks:?}");
}

#[test]
fn input_peaks_are_the_closed_forms() {
    // The unicycle's frame [roll, turn, [roll, turn]] with r = 1: roll carries a1 and the
    // bracket's 2 sqrt(pi kappa |a3| / eps) cos, turn a2 and the same amplitude in sin.
    let c =
        Controller::builder(Unicycle { r: 1.0 }).eps(0.1).degree2_frequencies([3]).build().unwrap();
    let a = SVector::from([0.2, -0.1, 0.05]);
    let amp = 2.0 * (std::f64::consts::PI * 3.0 * 0.05 / 0.1).sqrt();
    let p = c.input_peaks(&a);
    assert!((p[0] - (0.2 + amp)).abs() < 1e-14 && (p[1] - (0.1 + amp)).abs() < 1e-14, "{p:?}");
}

#[test]
fn invalid_limits_are_refused() {
    for v in [0.0, -1.0, f64::NAN] {
        let e = Controller::builder(FrontWheelCar).input_limits([1.0, v]).build().unwrap_err();
        assert!(matches!(e, BuildError::InvalidSetting { name: "input_limits", .. }), "{e}");
        let shown = e.to_string();
        assert!(shown.ends_with("each limit must be positive (f64::INFINITY for none)"), "{shown}");
    }
    // No limit on one input.
    Controller::builder(FrontWheelCar).input_limits([1.0, f64::INFINITY]).build().unwrap();
}

#[test]
fn a_limited_unicycle_parks_from_half_a_metre() {
    // A TurtleBot3 Burger's limits (0.22 m/s, 2.84 rad/s), eps = 1 s, sampled at the period.
    // Bounds fixed before the run: the lateral part moves through the bracket alone, at most
    // u_max^2 eps^2 / (4 pi kappa) = 3.9 mm per period at kappa = 1, so 0.5 m takes about 130 s;
    // within 300 s the robot is within 1 cm, and no recorded input exceeds its limit.
    let limits = [0.22, 2.84];
    let c = Controller::builder(Unicycle { r: 1.0 })
        .gamma(0.5)
        .eps(1.0)
        .input_limits(limits)
        .build()
        .unwrap();
    for x0 in [[-0.5, -0.5, 0.0], [0.5, 0.0, 1.5], [0.0, 0.5, -0.5]] {
        let x0 = SVector::from(x0);
        let tr = c.simulate(x0, 300.0).record_inputs(true).record_every(0.01).run().unwrap();
        assert!(tr.final_error() < 1e-2, "{x0:?}: {}", tr.final_error());
        for u in &tr.inputs {
            assert!(u[0].abs() <= limits[0] && u[1].abs() <= limits[1], "{u:?}");
        }
    }
}

#[test]
fn weights_equal_to_the_limits_park_the_unicycle_within_60_s() {
    // As above with the amplitudes shared in proportion to the limits: the bracket moves the
    // robot sideways by up to u_max_1 u_max_2 eps^2 / (4 pi kappa) = 50 mm per period, 13 times
    // more, so 0.5 m takes about ten periods; bound fixed before the run: within 1 mm by 60 s
    // (the example measures 14 to 23 s to 1 cm and 1 degree), within the limits throughout.
    let limits = [0.22, 2.84];
    let c = Controller::builder(Unicycle { r: 1.0 })
        .gamma(0.5)
        .eps(1.0)
        .input_limits(limits)
        .amplitude_weights(limits)
        .build()
        .unwrap();
    for x0 in [[-0.5, -0.5, 0.0], [0.5, 0.0, 1.5], [0.0, 0.5, -0.5]] {
        let x0 = SVector::from(x0);
        let tr = c.simulate(x0, 60.0).record_inputs(true).record_every(0.01).run().unwrap();
        assert!(tr.final_error() < 1e-3, "{x0:?}: {}", tr.final_error());
        let peaks = tr.peak_inputs;
        assert!(peaks[0] <= limits[0] && peaks[1] <= limits[1], "{peaks:?}");
        // Both inputs work near their limits (equal weights leave the turn rate below 0.26).
        assert!(peaks[0] > 0.9 * limits[0] && peaks[1] > 0.5 * limits[1], "{peaks:?}");
    }
}

#[test]
fn the_peak_input_of_a_sampled_period_is_the_closed_form() {
    // One period of the unicycle (r = 1) with frozen a: turn = a2 + c sin(w t) with
    // c = 2 sqrt(pi kappa |a3| / eps) peaks at |a2| + c, at t = eps / 4 or 3 eps / 4, both RK4
    // step boundaries (32 steps per period).
    let c = Controller::builder(Unicycle { r: 1.0 }).eps(0.1).build().unwrap();
    let x0 = SVector::from([0.3, -0.4, 0.2]);
    let a = c.coefficients(0.0, &x0).unwrap();
    let kappa = match c.frequencies()[2] {
        liestab::ColumnFrequency::Degree2(k) => k as f64,
        f => panic!("{f:?}"),
    };
    let amp = 2.0 * (std::f64::consts::PI * kappa * a[2].abs() / 0.1).sqrt();
    let tr = c.simulate(x0, 0.1).integrator(liestab::Integrator::rk4()).run().unwrap();
    assert!((tr.peak_inputs[1] - (a[1].abs() + amp)).abs() < 1e-9, "{:?} {a:?}", tr.peak_inputs);
    // The bound the limits use is the same closed form.
    assert!((c.input_peaks(&a)[1] - (a[1].abs() + amp)).abs() < 1e-12);
}

#[test]
fn saturation_clips_what_the_plant_receives_and_says_so() {
    let free = Controller::builder(Unicycle { r: 1.0 }).gamma(0.5).eps(1.0).build().unwrap();
    let x0 = SVector::from([-0.5, -0.5, 0.0]);
    // Limits that are never reached change nothing, bit for bit (sampled feedback).
    let plain = free.simulate(x0, 5.0).run().unwrap();
    let wide = free.simulate(x0, 5.0).saturation([1e3, 1e3]).run().unwrap();
    assert_eq!(plain.states, wide.states);
    assert!(!wide.diagnostics.iter().any(|d| matches!(d, Diagnostic::InputsSaturated { .. })));
    // The TurtleBot's limits: the unlimited design commands more, the plant clips it.
    let clipped = free.simulate(x0, 5.0).saturation([0.22, 2.84]).run().unwrap();
    let notes: Vec<String> = clipped
        .diagnostics
        .iter()
        .filter(|d| matches!(d, Diagnostic::InputsSaturated { .. }))
        .map(|d| d.to_string())
        .collect();
    assert_eq!(notes.len(), 1, "{notes:?}");
    assert!(
        notes[0].starts_with("the controller commanded |roll| up to ")
            && notes[0].ends_with(", above the plant's limit 0.22: the plant clipped it; design the controller with input_limits"),
        "{}",
        notes[0]
    );
    assert!(clipped.peak_inputs[0] > 0.22 && clipped.states != plain.states);
    // A controller designed with the limits never triggers it.
    let limited = Controller::builder(Unicycle { r: 1.0 })
        .gamma(0.5)
        .eps(1.0)
        .input_limits([0.22, 2.84])
        .build()
        .unwrap();
    let run = limited.simulate(x0, 5.0).saturation([0.22, 2.84]).run().unwrap();
    assert!(!run.diagnostics.iter().any(|d| matches!(d, Diagnostic::InputsSaturated { .. })));
    assert!(run.peak_inputs[0] <= 0.22 && run.peak_inputs[0] > 0.2, "{:?}", run.peak_inputs);
}

#[test]
fn sweep_rows_carry_the_peak_inputs() {
    use liestab::{Sweep, SweepTable};
    let starts = [SVector::from([-0.5, -0.5, 0.0]), SVector::from([0.5, 0.0, 1.5])];
    let sweep = |limited: bool| {
        let b = Controller::builder(Unicycle { r: 1.0 });
        let b = if limited { b.input_limits([0.22, 2.84]) } else { b };
        Sweep::new(b, 10.0).eps([0.5, 1.0]).gamma([0.25, 0.5]).initial_states(starts).run().unwrap()
    };
    let (limited, free) = (sweep(true), sweep(false));
    for r in &limited.rows {
        assert!(r.peak_inputs[0] <= 0.22 && r.peak_inputs[1] <= 2.84, "{r:?}");
    }
    assert!(free.rows.iter().all(|r| r.peak_inputs[0] > 0.22), "{:?}", free.rows);
    // Per cell: the worst over the starts; and the CSV keeps them exactly.
    for cell in free.cells() {
        let rows = free.rows.iter().filter(|r| r.eps == cell.eps && r.gamma == cell.gamma);
        let worst = rows.map(|r| r.peak_inputs[0]).fold(0.0, f64::max);
        assert_eq!(cell.worst_peak_inputs[0], worst);
    }
    let mut csv = Vec::new();
    free.write_csv(&mut csv).unwrap();
    assert_eq!(SweepTable::<3>::read_csv(csv.as_slice()).unwrap(), free);
}

#[test]
fn continuous_peaks_come_from_the_recorded_inputs() {
    use liestab::Feedback;
    let c = Controller::builder(Unicycle { r: 1.0 }).build().unwrap();
    let x0 = SVector::from([0.3, -0.4, 0.2]);
    let unseen = c.simulate(x0, 1.0).feedback(Feedback::Continuous).run().unwrap();
    assert!(unseen.peak_inputs.iter().all(|p| p.is_nan()), "{:?}", unseen.peak_inputs);
    let seen =
        c.simulate(x0, 1.0).feedback(Feedback::Continuous).record_inputs(true).run().unwrap();
    for i in 0..2 {
        let max = seen.inputs.iter().map(|u| u[i].abs()).fold(0.0, f64::max);
        assert_eq!(seen.peak_inputs[i], max);
    }
}

#[test]
fn gain_shaping_multiplies_the_coefficients_by_h() {
    use liestab::GainShaping;
    let x = SVector::from([0.3, -0.4, 1.2]);
    let r2 = x.norm_squared();
    let plain = Controller::builder(Unicycle { r: 1.0 }).gamma(0.7).build().unwrap();
    let a = plain.coefficients(0.0, &x).unwrap();
    for (shaping, h) in [
        (GainShaping::Constant, 1.0),
        (GainShaping::Rational { c: 4.0 }, 1.0 / (1.0 + 4.0 * r2)),
        (GainShaping::InverseNorm { delta: 0.02 }, 0.02 / (r2 + 0.0004f64).sqrt()),
    ] {
        let c = Controller::builder(Unicycle { r: 1.0 }).gamma(0.7).gain_shaping(shaping);
        let b = c.build().unwrap().coefficients(0.0, &x).unwrap();
        assert!((b - a * h).norm() <= 1e-14 * (a * h).norm(), "{shaping:?}: {b:?} against {a:?}");
    }
    // Around a target: h depends on x - x*.
    let target = SVector::from([1.0, 2.0, 0.5]);
    let c = Controller::builder(Unicycle { r: 1.0 })
        .target(target)
        .gain_shaping(GainShaping::Rational { c: 1.0 })
        .build()
        .unwrap();
    let free = Controller::builder(Unicycle { r: 1.0 }).target(target).build().unwrap();
    let y = target + x;
    let (b, a) = (c.coefficients(0.0, &y).unwrap(), free.coefficients(0.0, &y).unwrap());
    assert!((b - a / (1.0 + r2)).norm() <= 1e-14 * a.norm(), "{b:?}");
    // h(x*) = 1: at the target the shaped law is the paper's, bit for bit.
    let near = SVector::from([1e-9, -2e-9, 1e-9]);
    let shaped = Controller::builder(Unicycle { r: 1.0 })
        .gain_shaping(GainShaping::InverseNorm { delta: 0.5 })
        .build()
        .unwrap();
    let (s, p) =
        (shaped.coefficients(0.0, &near).unwrap(), plain.coefficients(0.0, &near).unwrap());
    assert!((s - p / 0.7).norm() <= 1e-15 * p.norm() / 0.7, "{s:?} {p:?}");
}

#[test]
fn invalid_shaping_and_weights_are_refused() {
    use liestab::GainShaping;
    let b = || Controller::builder(Unicycle { r: 1.0 });
    for (shaping, name) in [
        (GainShaping::Rational { c: 0.0 }, "gain_shaping c"),
        (GainShaping::Rational { c: f64::NAN }, "gain_shaping c"),
        (GainShaping::InverseNorm { delta: -1.0 }, "gain_shaping delta"),
        (GainShaping::InverseNorm { delta: f64::INFINITY }, "gain_shaping delta"),
        // Its square underflows: h would be 0 / 0 at the target.
        (GainShaping::InverseNorm { delta: 1e-170 }, "gain_shaping delta"),
        (GainShaping::Rational { c: 1e200 }, "gain_shaping c"),
    ] {
        match b().gain_shaping(shaping).build() {
            Err(BuildError::InvalidSetting { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{shaping:?}: {other:?}"),
        }
    }
    let e = b().gain_shaping(GainShaping::InverseNorm { delta: 0.0 }).build().unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid setting gain_shaping delta = 0: it and its square must be positive and finite in the \
         controller's float type"
    );
    for w in [[0.0, 1.0], [1.0, -2.0], [f64::NAN, 1.0], [1.0, f64::INFINITY]] {
        let e = b().amplitude_weights(w).build().unwrap_err();
        assert!(
            e.to_string().starts_with("invalid setting amplitude_weights = ")
                && e.to_string().ends_with(": each weight must be positive and finite"),
            "{w:?}: {e}"
        );
    }
    // Factors that overflow (w2 / G = 1e400 for [[f1, f2], f1]); a product that would overflow
    // with factors that do not is fine (in logarithms).
    Controller::builder(FrontWheelCar).amplitude_weights([1e-200, 1e200]).build().unwrap();
    let car = Controller::builder(FrontWheelCar).amplitude_weights([1e-300, 1e300]).build();
    assert!(car.unwrap_err().to_string().ends_with("the weights' ratios overflow"));
}

#[test]
fn the_design_helper_ranks_feasible_cells_by_their_worst_error() {
    use liestab::{FrequencyChoice, Sweep};
    let limits = [0.22, 2.84];
    // A second choice with kappa = 0, which every run of its cells refuses: failed cells.
    let invalid = FrequencyChoice { degree2: Some(vec![0]), degree3: None, degree4: None };
    let starts = [SVector::from([-0.5, -0.5, 0.0]), SVector::from([0.0, 0.5, -0.5])];
    let robot = || Controller::builder(Unicycle { r: 1.0 });
    let sweep = |template: ControllerBuilder<Unicycle, 3, 2>| {
        Sweep::new(template, 40.0)
            .eps([0.5, 1.0])
            .gamma_times_eps([0.25, 0.5])
            .frequencies([FrequencyChoice::automatic(), invalid.clone()])
            .initial_states(starts)
            .run()
            .unwrap()
    };
    let table = sweep(robot().input_limits(limits).amplitude_weights(limits));
    let cells: Vec<(f64, f64)> = table.cells().iter().map(|c| (c.eps, c.gamma)).collect();
    let grid = [(0.5, 0.5), (0.5, 1.0), (1.0, 0.25), (1.0, 0.5)];
    assert_eq!(cells, grid.iter().flat_map(|c| [*c, *c]).collect::<Vec<_>>());
    let ranked = table.ranked_cells(Some(&limits));
    assert_eq!(ranked.len(), 4, "{ranked:?}");
    assert!(ranked.windows(2).all(|w| w[0].worst_final_error <= w[1].worst_final_error));
    // Not the sweep's order: the larger gamma * eps first.
    let order: Vec<(f64, f64)> = ranked.iter().map(|c| (c.eps, c.gamma)).collect();
    assert_eq!(order, [(0.5, 1.0), (1.0, 0.5), (0.5, 0.5), (1.0, 0.25)], "{ranked:?}");
    // Every cell runs at the speed limit: none fits a tighter one.
    assert!(table.ranked_cells(Some(&[0.21, 2.84])).is_empty());
    // The unlimited design exceeds the limits in every cell.
    let free = sweep(robot());
    assert!(free.ranked_cells(Some(&limits)).is_empty());
    assert_eq!(free.ranked_cells(None).len(), 4);
}

#[test]
fn equal_weights_are_the_paper_law_bit_for_bit() {
    let x = SVector::from([0.4, -0.3, 0.2, 0.1]);
    let plain = Controller::builder(FrontWheelCar).build().unwrap();
    let equal = Controller::builder(FrontWheelCar).amplitude_weights([2.5, 2.5]).build().unwrap();
    for k in 0..40 {
        let t = 0.1 * k as f64 / 40.0;
        assert_eq!(plain.inputs(t, &x).unwrap(), equal.inputs(t, &x).unwrap());
    }
}

#[test]
fn weights_follow_the_letters_of_a_three_field_word() {
    // [[f1, f2], f3] of three distinct fields alone: input i's term is w_i / G times the
    // unweighted one at every instant, G = (w1 w2 w3)^(1/3).
    use liestab::models::ThreeInputNilpotent;
    let w = [0.5f64, 2.0, 7.0];
    let g = (w[0] * w[1] * w[2]).powf(1.0 / 3.0);
    let plain = Controller::builder(ThreeInputNilpotent).build().unwrap();
    let weighted = Controller::builder(ThreeInputNilpotent).amplitude_weights(w).build().unwrap();
    let column = ThreeInputNilpotent::FRAME.iter().position(|c| c.degree() == 3).unwrap();
    let mut a = SVector::<f64, 5>::zeros();
    a[column] = -0.8;
    for k in 0..100 {
        let t = 0.1 * k as f64 / 100.0;
        let (u, v) =
            (plain.inputs_from_coefficients(t, &a), weighted.inputs_from_coefficients(t, &a));
        for i in 0..3 {
            assert!((v[i] - w[i] / g * u[i]).abs() <= 1e-12 * u.norm(), "t {t} input {i}");
        }
    }
}

#[test]
fn a_limited_law_too_slow_to_park_says_why() {
    let limits = [0.22, 2.84];
    let x0 = SVector::from([-0.5, -0.5, 0.0]);
    // The defaults (eps = 0.1) under a TurtleBot's limits: the oscillations spend the limits.
    let slow = Controller::builder(Unicycle { r: 1.0 }).input_limits(limits).build().unwrap();
    let run = slow.simulate(x0, 300.0).run().unwrap();
    assert!(!run.verdict().converged(), "{}", run.verdict());
    let note = run
        .diagnostics
        .iter()
        .find(|d| matches!(d, Diagnostic::LimitedLawSlow { .. }))
        .unwrap_or_else(|| panic!("no LimitedLawSlow among {:?}", run.diagnostics));
    let Diagnostic::LimitedLawSlow { scale, eps } = note else { unreachable!() };
    assert!(*scale < 0.1 && *eps == 0.1, "{note}");
    assert!(note.to_string().starts_with("the input limits scale the law down to"), "{note}");
    // eps = 1 with weights equal to the limits parks, and says nothing of the kind.
    let fast = Controller::builder(Unicycle { r: 1.0 })
        .gamma(0.5)
        .eps(1.0)
        .input_limits(limits)
        .amplitude_weights(limits)
        .build()
        .unwrap();
    let run = fast.simulate(x0, 60.0).run().unwrap();
    assert!(run.verdict().converged(), "{}", run.verdict());
    assert!(!run.diagnostics.iter().any(|d| matches!(d, Diagnostic::LimitedLawSlow { .. })));
}
