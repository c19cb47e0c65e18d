//! Closed-loop figures: the error on a log axis with the fitted rates and Theorem 1's
//! reference, and the inputs against their limits.

use std::path::Path;

use liestab::Trajectory;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::ranged1d::Ranged;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::{color, log_ticks, power_label, register_font, short, Drawn, Ticked, GREY};

/// The decay that Theorem 1's averaging predicts for sampled feedback with one gain `gamma`
/// and no drift at the target: each period moves the state by `-gamma eps (x - x*)`, so
/// `|x(t) - x*| ~ |x0 - x*| (1 - gamma eps)^(t / eps)`, close to `exp(-gamma t)` for small
/// `gamma eps`. Drawn beside the error only where those conditions hold.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reference {
    /// The gain.
    pub gamma: f64,
    /// The period.
    pub eps: f64,
}

impl Reference {
    /// Its rate, `-ln(1 - gamma eps) / eps`.
    pub fn rate(&self) -> f64 {
        -(1.0 - self.gamma * self.eps).ln() / self.eps
    }
}

/// One run in a closed-loop figure.
pub struct Run<'a, const N: usize, const M: usize> {
    /// Legend label (empty for a figure with one run).
    pub label: &'a str,
    /// The recorded run.
    pub trajectory: &'a Trajectory<N, M>,
    /// The theorem's rate, where it applies.
    pub reference: Option<Reference>,
}

impl<'a, const N: usize, const M: usize> Run<'a, N, M> {
    /// A run without a reference.
    pub fn new(label: &'a str, trajectory: &'a Trajectory<N, M>) -> Self {
        Run { label, trajectory, reference: None }
    }

    /// The same run with the theorem's reference.
    pub fn with_reference(mut self, reference: Reference) -> Self {
        self.reference = Some(reference);
        self
    }
}

/// The line that [`Trajectory::decay_rate`] fitted, as its two end points `(t, |x - x*|)`.
///
/// The rate is the library's; the window and the anchor repeat its fit (the logarithm of the
/// upper envelope where it is above twice the practical radius): a least-squares line passes
/// through the centroid of its points, so this is the fitted line itself.
pub fn fitted_line<const N: usize, const M: usize>(
    tr: &Trajectory<N, M>,
) -> Option<(f64, [(f64, f64); 2])> {
    let rate = tr.decay_rate()?;
    let mut env = tr.errors();
    for k in (0..env.len().saturating_sub(1)).rev() {
        env[k] = env[k].max(env[k + 1]);
    }
    let floor = 2.0 * tr.practical_radius();
    let pts: Vec<(f64, f64)> = tr
        .times
        .iter()
        .zip(&env)
        .filter(|(_, e)| **e > floor && **e > 0.0)
        .map(|(t, e)| (*t, e.ln()))
        .collect();
    if pts.len() < 3 {
        return None;
    }
    let n = pts.len() as f64;
    let (mt, my) = pts.iter().fold((0.0, 0.0), |(a, b), (t, y)| (a + t / n, b + y / n));
    let at = |t: f64| (t, (my - rate * (t - mt)).exp());
    Some((rate, [at(pts[0].0), at(pts[pts.len() - 1].0)]))
}

/// Every state component against time, one panel each, and below them `|x - x*|` on a log
/// axis with each run's fitted rate (dashed) and the theorem's reference where it applies
/// (dotted); the runs are overlaid, like the paper's figures.
pub fn closed_loop<const N: usize, const M: usize>(
    path: &Path,
    title: &str,
    runs: &[Run<'_, N, M>],
) -> Drawn {
    register_font();
    let (state_h, error_h) = (150u32, 300u32);
    let height = 50 + state_h * N as u32 + error_h;
    let root = BitMapBackend::new(path, (900, height)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(50);
    top.titled(title, ("sans-serif", 22))?;
    let (states, error) = body.split_vertically(state_h * N as u32);
    let names: Vec<String> = runs
        .first()
        .map(|r| r.trajectory.state_names.map(String::from).to_vec())
        .unwrap_or_default();
    let t_max = runs
        .iter()
        .filter_map(|r| r.trajectory.times.last().copied())
        .fold(0.0, f64::max)
        .max(1e-9);
    for (p, area) in states.split_evenly((N, 1)).iter().enumerate() {
        let series: Vec<Vec<(f64, f64)>> = runs
            .iter()
            .map(|r| {
                let tr = r.trajectory;
                tr.times
                    .iter()
                    .zip(&tr.states)
                    .map(|(t, x)| (*t, x[p]))
                    .filter(|(_, v)| v.is_finite())
                    .collect()
            })
            .collect();
        let (mut lo, mut hi) = series
            .iter()
            .flatten()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, v)| (lo.min(*v), hi.max(*v)));
        if !lo.is_finite() {
            (lo, hi) = (-1.0, 1.0);
        }
        let pad = ((hi - lo) * 0.08).max(1e-6);
        let mut chart = ChartBuilder::on(area)
            .margin(6)
            .margin_right(24)
            .x_label_area_size(28)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_max, (lo - pad)..(hi + pad))?;
        chart
            .configure_mesh()
            .y_desc(names.get(p).map(String::as_str).unwrap_or(""))
            .x_label_formatter(&|v| short(*v))
            .y_label_formatter(&|v| short(*v))
            .label_style(("sans-serif", 13))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        let all: Vec<(f64, f64)> = series.iter().flatten().copied().collect();
        for (k, s) in series.into_iter().enumerate() {
            let c = color(k);
            let line = chart.draw_series(LineSeries::new(s, c.stroke_width(2)))?;
            if runs.len() > 1 {
                line.label(runs[k].label).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                });
            }
        }
        if runs.len() > 1 && p == 0 {
            let labels: Vec<String> = runs.iter().map(|r| r.label.to_string()).collect();
            let corner = quiet_corner(&chart, &all, &labels);
            chart
                .configure_series_labels()
                .position(corner)
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK.mix(0.3))
                .label_font(("sans-serif", 13))
                .draw()?;
        }
    }
    error_panel(&error, runs, t_max)?;
    root.present()?;
    Ok(())
}

/// The corner of a chart where a legend with these labels covers the fewest of `points`.
pub(super) fn quiet_corner<X, Y>(
    chart: &ChartContext<'_, BitMapBackend<'_>, Cartesian2d<X, Y>>,
    points: &[(f64, f64)],
    labels: &[String],
) -> SeriesLabelPosition
where
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    // About 7 pixels a character at 13 px, the sample line, and 20 pixels a row.
    let longest = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as i32;
    let (w, h) = (7 * longest + 50, 20 * labels.len() as i32 + 12);
    let (x0, y0) = chart.plotting_area().get_base_pixel();
    let (pw, ph) = chart.plotting_area().dim_in_pixel();
    let (x1, y1) = (x0 + pw as i32, y0 + ph as i32);
    let px: Vec<(i32, i32)> = points.iter().map(|p| chart.backend_coord(p)).collect();
    let covered = |xa: i32, ya: i32| {
        px.iter().filter(|(x, y)| (xa..xa + w).contains(x) && (ya..ya + h).contains(y)).count()
    };
    [
        (SeriesLabelPosition::UpperRight, covered(x1 - w, y0)),
        (SeriesLabelPosition::LowerLeft, covered(x0, y1 - h)),
        (SeriesLabelPosition::UpperLeft, covered(x0, y0)),
        (SeriesLabelPosition::LowerRight, covered(x1 - w, y1 - h)),
    ]
    .into_iter()
    .min_by_key(|(_, n)| *n)
    .map_or(SeriesLabelPosition::UpperRight, |(p, _)| p)
}

/// `|x - x*|` on a log axis with the fitted rates and references.
pub(super) fn error_panel<const N: usize, const M: usize>(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    runs: &[Run<'_, N, M>],
    t_max: f64,
) -> Drawn {
    let series: Vec<Vec<(f64, f64)>> = runs
        .iter()
        .map(|r| {
            let tr = r.trajectory;
            tr.times
                .iter()
                .zip(tr.errors())
                .filter(|(_, e)| e.is_finite() && *e > 0.0)
                .map(|(t, e)| (*t, e.log10()))
                .collect()
        })
        .collect();
    let (mut lo, mut hi) = series
        .iter()
        .flatten()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (_, v)| (lo.min(*v), hi.max(*v)));
    if !lo.is_finite() {
        (lo, hi) = (-1.0, 0.0);
    }
    // Whole decades, at least one.
    let (lo, hi) = (lo.floor(), hi.ceil().max(lo.floor() + 1.0));
    let mut chart = ChartBuilder::on(area)
        .margin(6)
        .margin_right(24)
        .x_label_area_size(36)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..t_max, Ticked::new(lo, hi, log_ticks(lo, hi)))?;
    chart
        .configure_mesh()
        .x_desc("t")
        .y_desc("|x - x*| (log scale)")
        .x_label_formatter(&|v| short(*v))
        .y_label_formatter(&|v| power_label(*v))
        .label_style(("sans-serif", 13))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.08))
        .draw()?;
    let single = runs.len() == 1;
    let all: Vec<(f64, f64)> = series.iter().flatten().copied().collect();
    let mut labels = Vec::new();
    for (k, (run, s)) in runs.iter().zip(series).enumerate() {
        let c = color(k);
        let name = if single { "|x - x*|".to_string() } else { run.label.to_string() };
        labels.push(name.clone());
        chart
            .draw_series(LineSeries::new(s, c.stroke_width(2)))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], c.stroke_width(2)));
        if let Some((rate, [a, b])) = fitted_line(run.trajectory) {
            // Black for one run; the run's colour on a white halo for several.
            let ends = [(a.0, a.1.log10()), (b.0, b.1.log10())];
            let ink = if single { BLACK } else { c };
            if !single {
                chart.draw_series([PathElement::new(ends.to_vec(), WHITE.stroke_width(6))])?;
            }
            let name = format!("fitted: rate {rate:.2}/s");
            labels.push(name.clone());
            chart
                .draw_series(DashedLineSeries::new(ends, 9, 5, ink.stroke_width(3)))?
                .label(name)
                .legend(move |(x, y)| {
                    DashedPathElement::new(vec![(x, y), (x + 22, y)], 6, 3, ink.stroke_width(3))
                });
        }
        if let (Some(rf), Some(e0)) = (run.reference, run.trajectory.errors().first().copied()) {
            // Sampled at the periods and cut at the bottom of the panel.
            let (t0, step) = (run.trajectory.times[0], rf.eps);
            let pts: Vec<(f64, f64)> = (0..)
                .map(|j| t0 + j as f64 * step)
                .take_while(|t| *t <= t_max)
                .map(|t| (t, e0.log10() - rf.rate() * (t - t0) / std::f64::consts::LN_10))
                .take_while(|(_, v)| *v >= lo)
                .collect();
            // Vermillion beside one run (blue), else the run's own colour.
            let ink = if single { color(1) } else { c };
            let name = format!(
                "averaged law: |x0 - x*| (1 - γε)^(t/ε), rate {:.2}/s (γ = {}, ε = {})",
                rf.rate(),
                rf.gamma,
                rf.eps
            );
            labels.push(name.clone());
            chart
                .draw_series(DashedLineSeries::new(pts, 3, 4, ink.stroke_width(2)))?
                .label(name)
                .legend(move |(x, y)| {
                    DashedPathElement::new(vec![(x, y), (x + 22, y)], 3, 3, ink.stroke_width(2))
                });
        }
    }
    let corner = quiet_corner(&chart, &all, &labels);
    chart
        .configure_series_labels()
        .position(corner)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 13))
        .draw()?;
    Ok(())
}

/// `|x - x*|` alone on a log axis, with the fitted rates and references (a small picture of
/// the decay for README).
pub fn error_figure<const N: usize, const M: usize>(
    path: &Path,
    title: &str,
    runs: &[Run<'_, N, M>],
) -> Drawn {
    register_font();
    let root = BitMapBackend::new(path, (760, 400)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(40);
    top.draw(&Text::new(title.to_string(), (12, 10), ("sans-serif", 19)))?;
    let t_max = runs
        .iter()
        .filter_map(|r| r.trajectory.times.last().copied())
        .fold(0.0, f64::max)
        .max(1e-9);
    error_panel(&body, runs, t_max)?;
    root.present()?;
    Ok(())
}

/// Each input over time (one panel per input) with its limit `±u_max` dashed: one line per run,
/// from the recorded inputs (`record_inputs`).
pub fn inputs_against_limits<const N: usize, const M: usize>(
    path: &Path,
    title: &str,
    runs: &[(&str, &Trajectory<N, M>)],
    limits: &[f64; M],
    t_max: f64,
) -> Drawn {
    register_font();
    let panel = 220u32;
    let root = BitMapBackend::new(path, (900, 50 + panel * M as u32)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, body) = root.split_vertically(50);
    top.titled(title, ("sans-serif", 22))?;
    for (i, area) in body.split_evenly((M, 1)).iter().enumerate() {
        let peak = runs
            .iter()
            .flat_map(|(_, tr)| tr.inputs.iter().map(move |u| u[i].abs()))
            .fold(limits[i], f64::max);
        let hi = 1.1 * peak;
        let mut chart = ChartBuilder::on(area)
            .margin(6)
            .margin_right(24)
            .x_label_area_size(28)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t_max, -hi..hi)?;
        let name = runs.first().map_or("", |(_, tr)| tr.input_names[i]);
        chart
            .configure_mesh()
            .y_desc(name)
            .x_label_formatter(&|v| short(*v))
            .y_label_formatter(&|v| short(*v))
            .label_style(("sans-serif", 13))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        for (k, (label, tr)) in runs.iter().enumerate() {
            let c = color(k);
            let points = tr
                .times
                .iter()
                .zip(&tr.inputs)
                .filter(|(t, _)| **t <= t_max)
                .map(|(t, u)| (*t, u[i]));
            chart.draw_series(LineSeries::new(points, c.stroke_width(1)))?.label(*label).legend(
                move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2)),
            );
        }
        for sign in [1.0, -1.0] {
            let l = sign * limits[i];
            chart.draw_series(std::iter::once(DashedPathElement::new(
                vec![(0.0, l), (t_max, l)],
                6,
                4,
                BLACK.stroke_width(2),
            )))?;
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(GREY)
            .label_font(("sans-serif", 13))
            .draw()?;
    }
    root.present()?;
    Ok(())
}
