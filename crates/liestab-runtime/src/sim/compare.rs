//! Comparing a run with its finer reference ([`crate::Simulation::estimate_error`]).

use super::diagnostic::Diagnostic;
use super::estimate::ErrorEstimate;
use super::integrator::Integrator;
use super::norm::norm;
use super::trajectory::Trajectory;

/// Compares a run with its finer reference at the common recording times.
pub(crate) fn compare<const N: usize, const M: usize>(
    run: &Trajectory<N, M>,
    reference: Option<&Trajectory<N, M>>,
    integrator: Integrator,
) -> ErrorEstimate {
    let mut est = ErrorEstimate {
        reference: integrator,
        max_deviation: f64::INFINITY,
        final_deviation: f64::INFINITY,
        reference_final_error: f64::NAN,
    };
    let Some(r) = reference else { return est };
    // Walk both recordings by time: a record missing in one does not shift the pairing.
    let mut max: f64 = 0.0;
    let (mut i, mut k) = (0, 0);
    while i < run.times.len() && k < r.times.len() {
        let (t, tr) = (run.times[i], r.times[k]);
        if (t - tr).abs() <= 1e-9 * t.abs().max(1.0) {
            max = max.max(norm(&(run.states[i] - r.states[k])));
            i += 1;
            k += 1;
        } else if t < tr {
            i += 1;
        } else {
            k += 1;
        }
    }
    if let (Some(x), Some(xr)) = (run.states.last(), r.states.last()) {
        est.final_deviation = norm(&(x - xr));
        est.max_deviation = max.max(est.final_deviation);
        est.reference_final_error = r.final_error();
    }
    est
}

/// The note that a run's error estimate is large enough to change a conclusion, if it is.
pub(crate) fn inaccuracy<const N: usize, const M: usize>(
    estimate: &ErrorEstimate,
    run: &Trajectory<N, M>,
) -> Option<Diagnostic> {
    let scale = run.errors().into_iter().fold(0.0, f64::max);
    estimate.is_large(scale).then_some(Diagnostic::InaccurateIntegration {
        reference: estimate.reference,
        final_deviation: estimate.final_deviation,
        reference_final_error: estimate.reference_final_error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::trajectory::tests::recorded;

    #[test]
    fn error_estimates_pair_records_by_time() {
        let run = recorded(&[0.0, 1.0, 2.0, 3.0], |t| 1.0 + t);
        let mut reference = recorded(&[0.0, 0.5, 1.0, 2.0, 3.0], |t| 1.0 + t);
        reference.states[3][0] += 0.25; // at t = 2
        let est = compare(&run, Some(&reference), Integrator::rk4());
        assert_eq!(est.max_deviation, 0.25);
        assert_eq!(est.final_deviation, 0.0);
        assert_eq!(est.reference_final_error, 4.0);
        // 0.25 is more than 1% of a scale of 4, less than 1% of 30.
        assert!(est.is_large(4.0) && !est.is_large(30.0));
        let missing = compare(&run, None, Integrator::rk4());
        assert!(missing.final_deviation.is_infinite() && missing.is_large(4.0));
    }
}
