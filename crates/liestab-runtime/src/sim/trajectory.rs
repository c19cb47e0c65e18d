//! Recorded trajectories and their figures of merit.

use std::io::{self, Write};

use nalgebra::SVector;

use super::simulate::Integrator;

/// A note about a run that did not stop it.
#[derive(Clone, Debug, PartialEq)]
pub enum Diagnostic {
    /// Sampled feedback with `gamma * eps >= 1`: Theorem 1 needs `eps < 1 / gamma`.
    SamplingConditionViolated {
        /// The product `gamma * eps`.
        gamma_eps: f64,
    },
    /// A bracket column's `gamma_j * eps` exceeds [`crate::BRACKET_GAIN_LIMIT`]: the column acts
    /// only through the average over one period, like a sampled loop, and overshoots.
    BracketGainTooLarge {
        /// The column, e.g. `[drive, steer]`.
        column: &'static str,
        /// Its `gamma_j * eps`.
        gamma_eps: f64,
        /// A gain with `gamma_j * eps = 1`, i.e. `1 / eps`.
        suggested_gain: f64,
    },
    /// A disturbance named with [`crate::Simulation::disturbance_frequencies`] oscillates at one
    /// of the controller's frequencies (`f = kappa / eps`), so its average over a period need
    /// not vanish and it can masquerade as a bracket input.
    DisturbanceResonance {
        /// The disturbance's frequency in Hz.
        frequency_hz: f64,
        /// The column whose frequency it meets.
        column: &'static str,
        /// `kappa`, `kappa1`, ... of that column.
        name: &'static str,
        /// The value.
        kappa: u32,
    },
    /// A finer integration ([`crate::Simulation::estimate_error`]) ends elsewhere: the
    /// trajectory is not accurate enough to draw conclusions from.
    InaccurateIntegration {
        /// The integrator that was compared with.
        reference: Integrator,
        /// `|x(t_end) - x_ref(t_end)|` (infinite if the finer run stopped early).
        final_deviation: f64,
        /// The final error `|x_ref(t_end) - x*|` of the finer run.
        reference_final_error: f64,
    },
    /// What the run did: converged, settled in a neighbourhood, or diverged (see [`Verdict`]).
    Verdict(Verdict),
}

impl std::fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Diagnostic::SamplingConditionViolated { gamma_eps } => write!(
                f,
                "sampled feedback with gamma*eps = {gamma_eps} >= 1: Theorem 1 needs eps < 1/gamma, \
                 so convergence is not guaranteed"
            ),
            Diagnostic::BracketGainTooLarge { column, gamma_eps, suggested_gain } => write!(
                f,
                "bracket column {column} has gamma_j*eps = {gamma_eps} > 2: it acts only through \
                 the average over a period and overshoots; try column_gains with {suggested_gain} \
                 (gamma_j*eps = 1) for it"
            ),
            Diagnostic::DisturbanceResonance { frequency_hz, column, name, kappa } => write!(
                f,
                "the disturbance at {frequency_hz} Hz oscillates at {name} = {kappa} of column \
                 {column} (f eps = kappa); choose other frequencies or another eps"
            ),
            Diagnostic::InaccurateIntegration {
                reference,
                final_deviation,
                reference_final_error,
            } => write!(
                f,
                "inaccurate integration: a finer run ({reference}) ends {final_deviation:.2e} \
                 away (its final |x - x*| is {reference_final_error:.3e}); refine the step or \
                 the tolerance before drawing conclusions"
            ),
            Diagnostic::Verdict(v) => write!(f, "{v}"),
        }
    }
}

/// What a run did, judged from its recorded errors `e(t) = |x(t) - x*|`.
///
/// With `e0` the first and `e_end` the last error, `m3` and `m4` the largest errors over the
/// third and the last quarter of the run:
/// - diverged if `e_end > e0 > 0`, or if the error grows over the last half: `m4 > 2 m3`, or
///   the largest errors of the second, third and last quarter rise steadily
///   (`m2 < m3 < m4` and `m4 > 1.25 m2`). A start inside the neighbourhood that a drift
///   allows therefore counts as diverged, so judge practical stability from starts farther
///   out;
/// - converged if `e_end <= 1e-9 e0`, or if `m4 < m3 / 2` (still falling) and
///   `e_end < 1e-2 e0`;
/// - settled in the practical neighbourhood of radius `max(m3, m4)` otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// The error fell by orders of magnitude and is still falling.
    Converged {
        /// `|x(0) - x*|`.
        initial_error: f64,
        /// `|x(t_end) - x*|`.
        final_error: f64,
    },
    /// The error stays in a neighbourhood of the target over the last half.
    Settled {
        /// `|x(0) - x*|`.
        initial_error: f64,
        /// The largest `|x - x*|` over the last half of the run.
        radius: f64,
    },
    /// The error ends above its start, or grows over the last half.
    Diverged {
        /// `|x(0) - x*|`.
        initial_error: f64,
        /// `|x(t_end) - x*|`.
        final_error: f64,
    },
}

impl Verdict {
    /// True for [`Verdict::Converged`].
    pub fn converged(&self) -> bool {
        matches!(self, Verdict::Converged { .. })
    }

    /// True for [`Verdict::Diverged`].
    pub fn diverged(&self) -> bool {
        matches!(self, Verdict::Diverged { .. })
    }

    /// A few words for a table: `converged`, `settled, r = 1.18`, `diverged`.
    pub fn short(&self) -> String {
        match self {
            Verdict::Converged { .. } => "converged".to_string(),
            Verdict::Settled { radius, .. } => format!("settled, r = {radius:.3}"),
            Verdict::Diverged { .. } => "diverged".to_string(),
        }
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Verdict::Converged { initial_error, final_error } => write!(
                f,
                "converged: |x - x*| fell from {initial_error:.3e} to {final_error:.3e} and is \
                 still falling"
            ),
            Verdict::Settled { initial_error, radius } => write!(
                f,
                "settled: |x - x*| stays within {radius:.3e} over the last half (it started at \
                 {initial_error:.3e})"
            ),
            Verdict::Diverged { initial_error, final_error } => write!(
                f,
                "diverged: |x - x*| went from {initial_error:.3e} to {final_error:.3e} and ends \
                 above its start or grows over the last half"
            ),
        }
    }
}

/// How far a run may be off: the difference to a finer run of the same closed loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ErrorEstimate {
    /// The finer integrator.
    pub reference: Integrator,
    /// The largest `|x(t) - x_ref(t)|` over the recorded times (infinite if the finer run
    /// stopped early).
    pub max_deviation: f64,
    /// `|x(t_end) - x_ref(t_end)|` (infinite if the finer run stopped early).
    pub final_deviation: f64,
    /// `|x_ref(t_end) - x*|` (NaN if the finer run stopped early).
    pub reference_final_error: f64,
}

impl ErrorEstimate {
    /// Compares a run with its finer reference at the common recording times.
    pub(crate) fn compare<const N: usize, const M: usize>(
        run: &Trajectory<N, M>,
        reference: Option<&Trajectory<N, M>>,
        integrator: Integrator,
    ) -> Self {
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
                max = max.max((run.states[i] - r.states[k]).norm());
                i += 1;
                k += 1;
            } else if t < tr {
                i += 1;
            } else {
                k += 1;
            }
        }
        if let (Some(x), Some(xr)) = (run.states.last(), r.states.last()) {
            est.final_deviation = (x - xr).norm();
            est.max_deviation = max.max(est.final_deviation);
            est.reference_final_error = r.final_error();
        }
        est
    }

    /// True when the deviation could change a conclusion: the final states differ by more
    /// than a tenth of the reference's final error (plus `1e-6 scale`), or the paths by more
    /// than 1% of `scale`, the largest `|x - x*|` of the run (its initial error when it
    /// decays).
    pub fn is_large(&self, scale: f64) -> bool {
        !(self.final_deviation <= 0.1 * self.reference_final_error + 1e-6 * scale
            && self.max_deviation <= 1e-2 * scale)
    }

    pub(crate) fn diagnostic<const N: usize, const M: usize>(
        &self,
        run: &Trajectory<N, M>,
    ) -> Option<Diagnostic> {
        let scale = run.errors().into_iter().fold(0.0, f64::max);
        self.is_large(scale).then_some(Diagnostic::InaccurateIntegration {
            reference: self.reference,
            final_deviation: self.final_deviation,
            reference_final_error: self.reference_final_error,
        })
    }
}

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
    /// Notes about the run; a complete run's last note is its [`Diagnostic::Verdict`].
    pub diagnostics: Vec<Diagnostic>,
}

impl<const N: usize, const M: usize> Trajectory<N, M> {
    /// `|x(t_k) - x*|` for every recorded time.
    pub fn errors(&self) -> Vec<f64> {
        self.states.iter().map(|x| (x - self.target).norm()).collect()
    }

    /// The last recorded time and state.
    pub fn last(&self) -> Option<(f64, &SVector<f64, N>)> {
        Some((*self.times.last()?, self.states.last()?))
    }

    /// `|x - x*|` at the last recorded time.
    pub fn final_error(&self) -> f64 {
        self.states.last().map_or(f64::NAN, |x| (x - self.target).norm())
    }

    /// The largest `|x - x*|` at recorded times `t >= after`.
    pub fn max_error_after(&self, after: f64) -> f64 {
        self.times
            .iter()
            .zip(&self.states)
            .filter(|(t, _)| **t >= after)
            .map(|(_, x)| (x - self.target).norm())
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
            .fold((0.0, 0usize), |(s, n), (_, x)| (s + (x - self.target).norm(), n + 1));
        if n == 0 {
            f64::NAN
        } else {
            sum / n as f64
        }
    }

    /// The practical radius: the largest `|x - x*|` over the last half of the run.
    pub fn practical_radius(&self) -> f64 {
        let t_end = self.times.last().copied().unwrap_or(0.0);
        self.max_error_after(0.5 * t_end)
    }

    /// The fitted exponential decay rate `lambda` of `|x - x*| ~ C e^{-lambda t}`.
    ///
    /// Fits a line to the logarithm of the upper envelope `max_{s >= t} |x(s) - x*|` (which
    /// smooths out the oscillations) while the envelope is above twice the practical radius, so
    /// that the plateau of practical stability does not flatten the fit. `None` when fewer than
    /// three points qualify.
    pub fn decay_rate(&self) -> Option<f64> {
        let errs = self.errors();
        let mut env = errs.clone();
        for k in (0..env.len().saturating_sub(1)).rev() {
            env[k] = env[k].max(env[k + 1]);
        }
        let floor = 2.0 * self.practical_radius();
        let pts: Vec<(f64, f64)> = self
            .times
            .iter()
            .zip(&env)
            .filter(|(_, e)| **e > floor && **e > 0.0)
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
            write!(w, ",{}", (x - self.target).norm())?;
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
mod tests {
    use super::*;

    /// A one-state trajectory with `x(t) = value(t)` at `times`.
    fn recorded(times: &[f64], value: impl Fn(f64) -> f64) -> Trajectory<1, 1> {
        Trajectory::<1, 1> {
            times: times.to_vec(),
            states: times.iter().map(|&t| SVector::<f64, 1>::new(value(t))).collect(),
            inputs: vec![],
            target: SVector::zeros(),
            state_names: ["x"],
            input_names: ["u"],
            steps: 0,
            rejected_steps: 0,
            rhs_evals: 0,
            integrator: Integrator::default(),
            error_estimate: None,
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

    #[test]
    fn error_estimates_pair_records_by_time() {
        let run = recorded(&[0.0, 1.0, 2.0, 3.0], |t| 1.0 + t);
        let mut reference = recorded(&[0.0, 0.5, 1.0, 2.0, 3.0], |t| 1.0 + t);
        reference.states[3][0] += 0.25; // at t = 2
        let est = ErrorEstimate::compare(&run, Some(&reference), Integrator::rk4());
        assert_eq!(est.max_deviation, 0.25);
        assert_eq!(est.final_deviation, 0.0);
        assert_eq!(est.reference_final_error, 4.0);
        // 0.25 is more than 1% of a scale of 4, less than 1% of 30.
        assert!(est.is_large(4.0) && !est.is_large(30.0));
        let missing = ErrorEstimate::compare(&run, None, Integrator::rk4());
        assert!(missing.final_deviation.is_infinite() && missing.is_large(4.0));
    }
}
