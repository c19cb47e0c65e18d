//! Recorded trajectories and their figures of merit.

use std::io::{self, Write};

use nalgebra::SVector;

use super::diagnostic::Diagnostic;
use super::estimate::ErrorEstimate;
use super::integrator::Integrator;
use super::norm::norm;
use super::verdict::Verdict;

/// Times, states and optionally inputs of a closed-loop run.
#[derive(Clone, Debug)]
pub struct Trajectory<const N: usize, const M: usize> {
    /// Recording times.
    pub times: Vec<f64>,
    /// States at those times.
    pub states: Vec<SVector<f64, N>>,
    /// Inputs `u(t)` at those times, if recorded.
    pub inputs: Vec<SVector<f64, M>>,
    /// The controller's target.
    pub target: SVector<f64, N>,
    /// The controller's period `eps` ([`Trajectory::decay_rate`] fits at its multiples).
    pub eps: f64,
    /// State names for CSV headers.
    pub state_names: [&'static str; N],
    /// Input names for CSV headers.
    pub input_names: [&'static str; M],
    /// Integrator steps taken (accepted).
    pub steps: usize,
    /// Rejected steps (adaptive integrator only).
    pub rejected_steps: usize,
    /// Right-hand side evaluations.
    pub rhs_evals: usize,
    /// The integrator that produced it.
    pub integrator: Integrator,
    /// The difference to a finer run, when requested with
    /// [`crate::Simulation::estimate_error`].
    pub error_estimate: Option<ErrorEstimate>,
    /// The largest `|u_i|` the controller commanded (without input errors): over every
    /// integrator stage with sampled feedback (there the inputs depend on time alone) or with
    /// [`crate::Simulation::saturation`]; with continuous feedback at the recorded instants
    /// when the inputs are recorded, else NaN (the fused path does not return them).
    pub peak_inputs: SVector<f64, M>,
    /// Notes about the run; a complete run's last note is its [`Diagnostic::Verdict`].
    pub diagnostics: Vec<Diagnostic>,
}

impl<const N: usize, const M: usize> Trajectory<N, M> {
    /// `|x(t_k) - x*|` for every recorded time.
    pub fn errors(&self) -> Vec<f64> {
        self.states.iter().map(|x| norm(&(x - self.target))).collect()
    }

    /// The last recorded time and state.
    pub fn last(&self) -> Option<(f64, &SVector<f64, N>)> {
        Some((*self.times.last()?, self.states.last()?))
    }

    /// `|x - x*|` at the last recorded time.
    pub fn final_error(&self) -> f64 {
        self.states.last().map_or(f64::NAN, |x| norm(&(x - self.target)))
    }

    /// The largest `|x - x*|` at recorded times `t >= after`.
    pub fn max_error_after(&self, after: f64) -> f64 {
        self.times
            .iter()
            .zip(&self.states)
            .filter(|(t, _)| **t >= after)
            .map(|(_, x)| norm(&(x - self.target)))
            .fold(f64::NAN, f64::max)
    }

    /// The mean of `|x - x*|` over the recorded times `t >= after` (a time average when the
    /// recording is uniform).
    pub fn mean_error_after(&self, after: f64) -> f64 {
        let (sum, n) = self
            .times
            .iter()
            .zip(&self.states)
            .filter(|(t, _)| **t >= after)
            .fold((0.0, 0usize), |(s, n), (_, x)| (s + norm(&(x - self.target)), n + 1));
        if n == 0 {
            f64::NAN
        } else {
            sum / n as f64
        }
    }

    /// The first recorded time after which `|x - x*|` stays below `tolerance` at every
    /// recorded time (the first time if it always does); `None` when the last recorded error
    /// is not below it (or nothing was recorded). Between recordings the error is not seen.
    pub fn settling_time(&self, tolerance: f64) -> Option<f64> {
        let errors = self.errors();
        let k = match errors.iter().rposition(|e| e.is_nan() || *e >= tolerance) {
            Some(k) => k + 1,
            None => 0,
        };
        self.times.get(k).copied()
    }

    /// The practical radius: the largest `|x - x*|` over the last half of the run (for a run
    /// that converges late, about the error at half time).
    pub fn practical_radius(&self) -> f64 {
        let t_end = self.times.last().copied().unwrap_or(0.0);
        self.max_error_after(0.5 * t_end)
    }

    /// The exponential decay rate `lambda` of `|x - x*| ~ C e^{-lambda t}`, fitted at the
    /// period boundaries `t = k eps`.
    ///
    /// Within a period the error swings with the oscillations, whose excursions shrink only like
    /// a root of the error (the amplitude of a degree-2 column is `sqrt(eps |a|)`); at the
    /// period boundaries it falls by the factor of the one-period map, the rate a control
    /// engineer means. The rate is the least-squares slope of `-ln |x(k eps) - x*|` against
    /// `k eps` over the recorded boundaries (times within `1e-6` periods of a multiple of
    /// `eps`: the default recording has every one, a `record_every` that does not divide `eps`
    /// fewer) whose error is above twice the largest boundary error over the last half of the
    /// run, so that the plateau of practical stability does not flatten the fit. For a run
    /// still far from the target at half time (one that drives at its input limits, say) that
    /// leaves only the early boundaries: the rate is the early approach's, not the final
    /// convergence's. An error
    /// `C e^{-r t} p(t / eps)` with `p` periodic gives `r` exactly; the averaged map of a scalar
    /// gain, `x - gamma eps (x - x*)` per period, gives `-ln(1 - gamma eps) / eps`. `None` when
    /// fewer than three boundaries qualify (or `eps` is not positive and finite).
    pub fn decay_rate(&self) -> Option<f64> {
        if !(self.eps > 0.0 && self.eps.is_finite()) {
            return None;
        }
        let mut boundaries: Vec<(f64, f64)> = Vec::new();
        for (t, x) in self.times.iter().zip(&self.states) {
            let phase = t / self.eps;
            let k = phase.round();
            let new = boundaries.last().is_none_or(|(s, _)| (s / self.eps).round() < k);
            if (phase - k).abs() <= 1e-6 && new {
                boundaries.push((*t, norm(&(x - self.target))));
            }
        }
        let t_end = self.times.last().copied().unwrap_or(0.0);
        let plateau = boundaries
            .iter()
            .filter(|(t, _)| *t >= 0.5 * t_end)
            .map(|(_, e)| *e)
            .fold(0.0, f64::max);
        let pts: Vec<(f64, f64)> = boundaries
            .iter()
            .filter(|(_, e)| *e > 2.0 * plateau && e.is_finite())
            .map(|(t, e)| (*t, e.ln()))
            .collect();
        fit_slope(&pts).map(|s| -s)
    }

    /// What the run did: converged, settled in a neighbourhood, or diverged (see [`Verdict`]).
    pub fn verdict(&self) -> Verdict {
        let errs = self.errors();
        let e0 = errs.first().copied().unwrap_or(f64::NAN);
        let e_end = errs.last().copied().unwrap_or(f64::NAN);
        let t_end = self.times.last().copied().unwrap_or(0.0);
        let max_over = |lo: f64, hi: f64| {
            self.times
                .iter()
                .zip(&errs)
                .filter(|(t, _)| **t >= lo && **t <= hi)
                .map(|(_, e)| *e)
                .fold(f64::NEG_INFINITY, f64::max)
        };
        let (m3, m4) = (max_over(0.5 * t_end, 0.75 * t_end), max_over(0.75 * t_end, t_end));
        let m2 = max_over(0.25 * t_end, 0.5 * t_end);
        let quarters = m3.is_finite() && m4.is_finite();
        let rising = m2.is_finite() && m2 < m3 && m3 < m4 && m4 > 1.25 * m2;
        let growing = quarters && (m4 > 2.0 * m3 || rising) && m4 > 1e-9 * e0;
        let above_start = e0 > 0.0 && e_end > e0;
        if !e_end.is_finite() || above_start || growing {
            return Verdict::Diverged { initial_error: e0, final_error: e_end };
        }
        let falling = quarters && m4 < 0.5 * m3;
        if e_end <= 1e-9 * e0 || (falling && e_end < 1e-2 * e0) {
            return Verdict::Converged { initial_error: e0, final_error: e_end };
        }
        Verdict::Settled { initial_error: e0, radius: self.practical_radius() }
    }

    /// Writes `t`, the state, `|x - x*|` and (if recorded) the inputs as CSV.
    pub fn write_csv(&self, mut w: impl Write) -> io::Result<()> {
        write!(w, "t")?;
        for n in self.state_names {
            write!(w, ",{n}")?;
        }
        write!(w, ",error")?;
        if !self.inputs.is_empty() {
            for n in self.input_names {
                write!(w, ",u_{n}")?;
            }
        }
        writeln!(w)?;
        for (k, (t, x)) in self.times.iter().zip(&self.states).enumerate() {
            write!(w, "{t}")?;
            for v in x.iter() {
                write!(w, ",{v}")?;
            }
            write!(w, ",{}", norm(&(x - self.target)))?;
            if let Some(u) = self.inputs.get(k) {
                for v in u.iter() {
                    write!(w, ",{v}")?;
                }
            }
            writeln!(w)?;
        }
        Ok(())
    }
}

/// Least-squares slope of `y` against `t`.
pub(crate) fn fit_slope(pts: &[(f64, f64)]) -> Option<f64> {
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (mt, my) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| (a + t / n, b + y / n));
    let (sty, stt) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), (t, y)| (a + (t - mt) * (y - my), b + (t - mt).powi(2)));
    (stt > 0.0).then(|| sty / stt)
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A one-state trajectory with `x(t) = value(t)` at `times` (also for `compare`'s tests).
    pub(crate) fn recorded(times: &[f64], value: impl Fn(f64) -> f64) -> Trajectory<1, 1> {
        Trajectory::<1, 1> {
            times: times.to_vec(),
            states: times.iter().map(|&t| SVector::<f64, 1>::new(value(t))).collect(),
            inputs: vec![],
            target: SVector::zeros(),
            eps: 0.1,
            state_names: ["x"],
            input_names: ["u"],
            steps: 0,
            rejected_steps: 0,
            rhs_evals: 0,
            integrator: Integrator::default(),
            error_estimate: None,
            peak_inputs: SVector::zeros(),
            diagnostics: vec![],
        }
    }

    #[test]
    fn decay_rate_of_a_pure_exponential() {
        let times: Vec<f64> = (0..=100).map(|k| k as f64 * 0.1).collect();
        let tr = recorded(&times, |t| 3.0 * (-0.7 * t).exp());
        let rate = tr.decay_rate().unwrap();
        assert!((rate - 0.7).abs() < 1e-9, "{rate}");
        assert!((tr.final_error() - 3.0 * (-7.0f64).exp()).abs() < 1e-12);
        let mut csv = Vec::new();
        tr.write_csv(&mut csv).unwrap();
        let text = String::from_utf8(csv).unwrap();
        assert_eq!(text.lines().next(), Some("t,x,error"));
        assert_eq!(text.lines().count(), 102);
    }

    /// `x(t) = value(t)` recorded every `eps / 8` over 10 s, period `eps = 0.1`.
    fn every_eighth(value: impl Fn(f64) -> f64) -> Trajectory<1, 1> {
        let times: Vec<f64> = (0..=800).map(|k| k as f64 * 0.0125).collect();
        recorded(&times, value)
    }

    #[test]
    fn decay_rate_of_an_exponential_times_a_periodic_factor() {
        let p = |t: f64| 1.5 + (2.0 * std::f64::consts::PI * t / 0.1 + 0.3).sin();
        let tr = every_eighth(|t| 3.0 * (-0.7 * t).exp() * p(t));
        let rate = tr.decay_rate().unwrap();
        assert!((rate - 0.7).abs() < 1e-9, "{rate}");
    }

    /// The closed loop's shape: at the period boundaries the error is `a(t) = e^{-r t}`, in
    /// between the oscillations add an excursion like `sqrt(a)`. The maxima per period fall at
    /// about `r / 2`; the boundaries give `r`.
    #[test]
    fn decay_rate_is_the_rate_at_the_period_boundaries_not_of_the_swings() {
        let r = -(1.0 - 0.1f64).ln() / 0.1; // gamma = 1, eps = 0.1: 1.0536 per second
        let a = |t: f64| (-r * t).exp();
        let swing = |t: f64| (std::f64::consts::PI * t / 0.1).sin().abs();
        let tr = every_eighth(|t| a(t) + 0.5 * a(t).sqrt() * swing(t));
        let rate = tr.decay_rate().unwrap();
        assert!((rate - r).abs() < 1e-9, "{rate} against {r}");
        // The maxima over each period fall at little more than half the rate (0.566 from 4 s
        // to 9 s).
        let peak = |k: usize| tr.errors()[8 * k..8 * (k + 1)].iter().copied().fold(0.0, f64::max);
        let slow = (peak(40).ln() - peak(90).ln()) / 5.0;
        assert!((slow - 0.566).abs() < 1e-3, "maxima fall at {slow}");
        // Recorded every 0.03 s, the boundaries are every third period (0.3 s): the same rate.
        let times: Vec<f64> = (0..=333).map(|k| k as f64 * 0.03).collect();
        let rate = recorded(&times, |t| a(t) + 0.5 * a(t).sqrt() * swing(t)).decay_rate();
        assert!((rate.unwrap() - r).abs() < 1e-9, "{rate:?}");
        // No recorded boundary after t = 0, or no period: no rate.
        let off: Vec<f64> = (0..100).map(|k| 0.0123 + k as f64 * 0.1).collect();
        assert_eq!(recorded(&off, a).decay_rate(), None);
        let mut no_period = every_eighth(a);
        no_period.eps = f64::NAN;
        assert_eq!(no_period.decay_rate(), None);
    }
}
