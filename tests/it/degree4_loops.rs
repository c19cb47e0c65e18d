//! Degree 4 beyond the nilpotent case (issue 21): the one-period displacement of the law on
//! the two-trailer robot's true frame, and closed loops of the default sampled controller on
//! the chained form of order 5 and the two-trailer robot (both parameter sets), with bounds
//! fixed before the runs.

use liestab_tests::degree4;

use degree4::TwoTrailersAuto;
use liestab::integrate::rk4;
use liestab::models::{Chained5, TwoTrailers};
use liestab::nalgebra::SVector;
use liestab::{ControlAffine, Controller};

/// `|x(eps) - x0 - eps F(x0) a| / (eps |F(x0) a|)` over one period with `a` frozen.
fn relative_error<S: ControlAffine<5, 2> + Clone>(
    system: S,
    eps: f64,
    x0: SVector<f64, 5>,
    a: SVector<f64, 5>,
) -> f64 {
    let c = Controller::builder(system.clone()).eps(eps).build().unwrap();
    let rhs = |t: f64, x: &SVector<f64, 5>| -> Result<SVector<f64, 5>, ()> {
        Ok(system.fields(x) * c.inputs_from_coefficients(t, &a))
    };
    let x = rk4(rhs, 0.0, eps, x0, 200 * c.max_kappa() as usize).unwrap();
    let d = system.frame(&x0) * a * eps;
    (x - x0 - d).norm() / d.norm()
}

/// The fitted exponent of `r ~ eps^q`.
fn slope(points: &[(f64, f64)]) -> f64 {
    let n = points.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = points.iter().map(|(x, y)| (x.ln(), y.ln())).unzip();
    let (mx, my) = (lx.iter().sum::<f64>() / n, ly.iter().sum::<f64>() / n);
    let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    sxy / lx.iter().map(|x| (x - mx) * (x - mx)).sum::<f64>()
}

#[test]
fn the_trailers_move_by_eps_f_a_over_one_period() {
    // Away from 0, all five columns active: the error relative to the displacement must
    // shrink over two decades of eps (a wrong degree-4 term would leave it of order 1).
    let x0 = SVector::from([0.2, -0.1, 0.3, 0.1, -0.2]);
    for a in [[0.3, -0.2, 0.7, -0.4, 0.9], [-0.5, 0.4, -0.3, 0.6, -0.8]] {
        let a = SVector::from(a);
        // Only the degree-4 column: its term alone.
        let alone = SVector::from([0.0, 0.0, 0.0, 0.0, a[4]]);
        for (what, a) in [("all columns", a), ("degree 4 alone", alone)] {
            let r: Vec<(f64, f64)> = [0.1, 0.01, 0.001]
                .iter()
                .map(|&eps| (eps, relative_error(TwoTrailers::PAPER, eps, x0, a)))
                .collect();
            let q = slope(&r);
            assert!(q > 0.15 && r[2].1 < 0.1, "{what}, a = {a:?}: exponent {q}, {r:?}");
        }
    }
}

/// Starts at up to 0.6 from the target.
const STARTS: [[f64; 5]; 3] =
    [[0.1, -0.1, 0.1, 0.05, -0.05], [-0.3, 0.2, -0.2, 0.1, 0.3], [0.2, 0.3, 0.4, 0.2, -0.3]];

#[test]
fn the_chained_form_of_order_5_parks_with_the_default_controller() {
    // Bounds fixed before the runs: the sampled loop contracts about like exp(-gamma t)
    // (gamma = 1, eps = 0.1), so at t = 20 the error is below 1e-6 of the start.
    let c = Controller::builder(Chained5).build().unwrap();
    for x0 in STARTS {
        let x0 = SVector::from(x0);
        let tr = c.simulate(x0, 20.0).run().unwrap();
        assert!(tr.final_error() < 1e-6 * x0.norm(), "{x0:?}: {:e}", tr.final_error());
        assert!(tr.verdict().to_string().starts_with("converged"), "{}", tr.verdict());
    }
}

#[test]
fn the_two_trailer_robot_parks_with_the_default_controller_and_frame_auto() {
    // The paper's parameters and all lengths 1, frame = auto (which is the paper's frame).
    // Bounds fixed before the runs: below 1e-5 of the start at t = 20 (the notes give
    // |x| = 1.4e-10 from the first start with the published frequencies).
    for p in [TwoTrailers::PAPER, TwoTrailers::UNIT] {
        let system = TwoTrailersAuto { d0: p.d0, d1: p.d1, l1: p.l1, l2: p.l2 };
        let c = Controller::builder(system).build().unwrap();
        for x0 in STARTS {
            let x0 = SVector::from(x0);
            let tr = c.simulate(x0, 20.0).run().unwrap();
            assert!(tr.final_error() < 1e-5 * x0.norm(), "{p:?} {x0:?}: {:e}", tr.final_error());
        }
    }
}

#[test]
fn degree4_frames_work_fused_and_in_f32() {
    // The chained form's frame is fused (the emitted solve and right-hand side): they agree
    // with the general path, degree-4 terms included.
    const { assert!(Chained5::FUSED) };
    let c = Controller::builder(Chained5).build().unwrap();
    let c32 = Controller::builder(Chained5).build_in::<f32>().unwrap();
    for (k, x) in STARTS.iter().enumerate() {
        let x = SVector::from(*x);
        for i in 0..20 {
            let t = 0.1 * i as f64 / 20.0 + k as f64;
            let general = Chained5.fields(&x) * c.inputs(t, &x).unwrap();
            let fused = c.control_rhs(t, &x).unwrap();
            assert!((general - fused).norm() <= 1e-12 * general.norm(), "{x:?} {t}");
            // f32: the same inputs to its precision: the harmonics up to 33 (3 kappa of the
            // degree-4 column) multiply the phase's rounding, 2e-4 of the amplitude at t = 2.
            let u = c.inputs(t, &x).unwrap();
            let u32 = c32.inputs(t as f32, &x.cast::<f32>()).unwrap().cast::<f64>();
            assert!((u - u32).norm() <= 1e-3 * u.norm(), "{u:?} {u32:?}");
        }
    }
}
