//! The examples' pictures: closed-loop figures with the error on a log axis, top views of planar
//! robots and their animation, heatmaps with a colour bar, the basin plot.
//!
//! Only liestab and plotters are used here, so that `tests/it/pictures.rs` can draw every kind of
//! picture from a short run without the examples' command line.

#![allow(dead_code)]

use std::error::Error;
use std::path::Path;

use liestab::nalgebra::SVector;
use liestab::Trajectory;
use plotters::coord::cartesian::Cartesian2d;
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontStyle;

/// What drawing returns.
pub type Drawn = Result<(), Box<dyn Error>>;

/// Okabe and Ito's palette (blue, vermillion, bluish green, reddish purple, orange, sky blue):
/// distinguishable with every common colour-vision deficiency.
pub const PALETTE: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// The `k`-th colour of [`PALETTE`].
pub fn color(k: usize) -> RGBColor {
    PALETTE[k % PALETTE.len()]
}

const GREY: RGBColor = RGBColor(120, 120, 120);

/// Registers the embedded font (once).
pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // An embedded font: no system font library is needed.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../assets/DejaVuSans.ttf"),
        );
    });
}

/// A text style with the given anchor.
fn text(size: u32, color: RGBColor, h: HPos, v: VPos) -> TextStyle<'static> {
    ("sans-serif", size).into_font().color(&color).pos(Pos::new(h, v))
}

// ------------------------------------------------------------------------------------------
// Numbers on axes
// ------------------------------------------------------------------------------------------

/// A swept value as it was written: 2 to 3 significant digits, no trailing zeros
/// (`0.02`, `0.0381`, `5.47`, `20`).
pub fn short(v: f64) -> String {
    if v.abs() < 1e-12 {
        return "0".into(); // -0, and a tick at 0 that summing steps missed by 1e-17
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    significant(v, 3)
}

/// A value with two significant digits: plain from 0.01 to 1000, else `4.2e-3`.
pub fn two_digits(v: f64) -> String {
    if !(0.01..1000.0).contains(&v.abs()) {
        return format!("{v:.1e}");
    }
    significant(v, 2)
}

/// `v` with `digits` significant digits (at least the integer part), trailing zeros dropped.
fn significant(v: f64, digits: i32) -> String {
    let decimals = (digits - 1 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// The label of `10^p` on a log axis: plain numbers from 0.01 to 1000, else `1e-5`.
pub fn power_label(p: f64) -> String {
    let v = 10f64.powf(p);
    let k = p.floor();
    let m = (v / 10f64.powf(k)).round();
    if (-2.0..=3.0).contains(&k) {
        short(v)
    } else if m == 1.0 {
        format!("1e{k}")
    } else {
        format!("{m}e{k}")
    }
}

/// Round tick values in `[lo, hi]`: steps of 1, 2 or 5 times a power of ten, 4 to 10 of them.
pub fn nice_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let span = (hi - lo).abs().max(1e-12);
    let base = 10f64.powf((span / 5.0).log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * base)
        .find(|s| span / s <= 10.0)
        .unwrap_or(10.0 * base);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A linear axis with ticks exactly at the given values (swept values, decades). plotters'
/// own `WithKeyPoints` cannot take a label formatter in 0.3.7.
#[derive(Clone, Debug)]
pub struct Ticked {
    lo: f64,
    hi: f64,
    ticks: Vec<f64>,
}

impl Ticked {
    /// The range `[lo, hi]` with ticks at `ticks`.
    pub fn new(lo: f64, hi: f64, ticks: Vec<f64>) -> Ticked {
        Ticked { lo, hi, ticks }
    }
}

impl Ranged for Ticked {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        let s = if self.hi > self.lo { (v - self.lo) / (self.hi - self.lo) } else { 0.5 };
        limit.0 + (f64::from(limit.1 - limit.0) * s).round() as i32
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        // Only bold ticks: a light mesh would sit between the labels.
        if hint.weight().allow_light_points() {
            vec![]
        } else {
            self.ticks.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.lo..self.hi
    }
}

/// Tick positions (in `log10` units) for a log axis over `[lo, hi]`: the decades, thinned to
/// at most 8 labels, with 2 and 5 times each decade added when the range spans less than two
/// decades.
pub fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let (a, b) = (lo.ceil() as i32, hi.floor() as i32);
    let decades = (b - a + 1).max(0) as usize;
    let step = decades.div_ceil(8).max(1);
    let mut ticks: Vec<f64> = (a..=b).step_by(step).map(f64::from).collect();
    if decades < 3 {
        for k in (lo.floor() as i32)..=(hi.ceil() as i32) {
            for m in [2f64, 5.0] {
                let p = f64::from(k) + m.log10();
                if p >= lo - 1e-9 && p <= hi + 1e-9 {
                    ticks.push(p);
                }
            }
        }
        ticks.sort_by(f64::total_cmp);
    }
    ticks
}

// ------------------------------------------------------------------------------------------
// Closed-loop figures
// ------------------------------------------------------------------------------------------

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
fn quiet_corner<X, Y>(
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
fn error_panel<const N: usize, const M: usize>(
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

// ------------------------------------------------------------------------------------------
// Top views of planar robots
// ------------------------------------------------------------------------------------------

/// A pose in the plane: a position and a heading (radians from the x axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Position, first coordinate.
    pub x: f64,
    /// Position, second coordinate.
    pub y: f64,
    /// Heading.
    pub heading: f64,
}

impl Pose {
    /// A pose.
    pub fn new(x: f64, y: f64, heading: f64) -> Pose {
        Pose { x, y, heading }
    }

    /// A point given in this pose's frame (forward, left), in the plane.
    pub fn apply(&self, (u, v): (f64, f64)) -> (f64, f64) {
        let (s, c) = self.heading.sin_cos();
        (self.x + c * u - s * v, self.y + s * u + c * v)
    }

    /// A pose given in this pose's frame, in the plane (a wheel on a chassis, a hitch).
    pub fn then(&self, local: Pose) -> Pose {
        let (x, y) = self.apply((local.x, local.y));
        Pose::new(x, y, self.heading + local.heading)
    }
}

/// How an outline is painted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Paint {
    /// A body panel: filled with the run's colour, outlined.
    Body,
    /// A wheel or a mark: filled dark.
    Dark,
    /// An open line (a hitch bar, an axle).
    Line,
}

/// One outline of a rigid part, in the part's own frame (x forward, y to the left).
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// The corners, in order.
    pub points: Vec<(f64, f64)>,
    /// How it is painted.
    pub paint: Paint,
}

impl Outline {
    /// The rectangle `[x0, x1] x [y0, y1]`.
    pub fn rect(x0: f64, x1: f64, y0: f64, y1: f64, paint: Paint) -> Outline {
        Outline { points: vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1)], paint }
    }

    /// A rectangle `length x width` centred at `(x, y)`.
    pub fn centred(x: f64, y: f64, length: f64, width: f64, paint: Paint) -> Outline {
        let (a, b) = (0.5 * length, 0.5 * width);
        Outline::rect(x - a, x + a, y - b, y + b, paint)
    }

    /// A polygon or, with [`Paint::Line`], an open line.
    pub fn polygon(points: Vec<(f64, f64)>, paint: Paint) -> Outline {
        Outline { points, paint }
    }
}

/// A rigid part of a body (a chassis, a wheel, a trailer): its outlines at its pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Part {
    /// Where the part is.
    pub pose: Pose,
    /// Its outlines in its own frame.
    pub outlines: Vec<Outline>,
}

impl Part {
    /// The outlines' corners in the plane.
    pub fn placed(&self) -> impl Iterator<Item = (Paint, Vec<(f64, f64)>)> + '_ {
        self.outlines
            .iter()
            .map(|o| (o.paint, o.points.iter().map(|p| self.pose.apply(*p)).collect()))
    }
}

/// A robot seen from above: the point whose path is drawn, and its parts at a state. A robot
/// with trailers returns one more part per trailer, at the pose its hitch angle gives, with
/// the hitch bar as a [`Paint::Line`] outline.
pub trait Planar<const N: usize> {
    /// The point whose path is drawn.
    fn position(&self, x: &SVector<f64, N>) -> (f64, f64);
    /// The parts at `x`.
    fn parts(&self, x: &SVector<f64, N>) -> Vec<Part>;
    /// The names of the plane's axes.
    fn axes(&self) -> [&'static str; 2] {
        ["x", "y"]
    }
    /// A line under the title saying what is drawn.
    fn note(&self) -> String {
        String::new()
    }
}

/// A heading triangle at the front of a body of half-width `w`, tip at `x1`.
fn arrow(x0: f64, x1: f64, w: f64) -> Outline {
    Outline::polygon(vec![(x0, -w), (x1, 0.0), (x0, w)], Paint::Dark)
}

/// The front-wheel drive car: state `(x, y, theta, phi)`, `(x, y)` the middle of the rear
/// axle, wheelbase `wheelbase` (the model's `theta' = sin(phi)` per unit speed is wheelbase 1).
#[derive(Clone, Copy, Debug)]
pub struct Car {
    /// Distance between the axles.
    pub wheelbase: f64,
}

impl Planar<4> for Car {
    fn position(&self, x: &SVector<f64, 4>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 4>) -> Vec<Part> {
        let l = self.wheelbase;
        let (track, wheel, tyre) = (0.56 * l, 0.32 * l, 0.1 * l);
        let chassis = Pose::new(x[0], x[1], x[2]);
        let mut parts = vec![Part {
            pose: chassis,
            outlines: vec![
                Outline::rect(-0.25 * l, 1.25 * l, -0.36 * l, 0.36 * l, Paint::Body),
                Outline::centred(0.0, 0.5 * track, wheel, tyre, Paint::Dark),
                Outline::centred(0.0, -0.5 * track, wheel, tyre, Paint::Dark),
                arrow(0.55 * l, 0.95 * l, 0.12 * l),
            ],
        }];
        // The front wheels turn by the steering angle.
        for side in [0.5, -0.5] {
            parts.push(Part {
                pose: chassis.then(Pose::new(l, side * track, x[3])),
                outlines: vec![Outline::centred(0.0, 0.0, wheel, tyre, Paint::Dark)],
            });
        }
        parts
    }

    fn note(&self) -> String {
        "(x, y): the middle of the rear axle; the front wheels turned by the steering angle phi"
            .into()
    }
}

/// A disc rolling upright (the rolling penny): state `(x, y, theta, phi)` with the rolling
/// angle `theta` and the heading `phi`; from above it is a thin rectangle as long as its
/// diameter, and a mark on its rim shows `theta`.
#[derive(Clone, Copy, Debug)]
pub struct Disc {
    /// Radius.
    pub r: f64,
}

impl Planar<4> for Disc {
    fn position(&self, x: &SVector<f64, 4>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 4>) -> Vec<Part> {
        let r = self.r;
        // A point of the rim that touched the ground at theta = 0, seen from above.
        let mark = -r * x[2].sin();
        vec![Part {
            pose: Pose::new(x[0], x[1], x[3]),
            outlines: vec![
                Outline::centred(0.0, 0.0, 2.0 * r, 0.16 * r, Paint::Body),
                Outline::centred(mark, 0.0, 0.08 * r, 0.3 * r, Paint::Dark),
                arrow(r, 1.3 * r, 0.12 * r),
            ],
        }]
    }

    fn note(&self) -> String {
        "the disc from above, edge-on; the bar across it is a mark on its rim (theta)".into()
    }
}

/// A unicycle or differential-drive robot: state `(x, y, theta)`, drawn as a rectangle of the
/// given length with two wheels and its heading.
#[derive(Clone, Copy, Debug)]
pub struct Rover {
    /// Length of the drawn body.
    pub length: f64,
}

impl Planar<3> for Rover {
    fn position(&self, x: &SVector<f64, 3>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 3>) -> Vec<Part> {
        let l = self.length;
        vec![Part {
            pose: Pose::new(x[0], x[1], x[2]),
            outlines: vec![
                Outline::centred(0.0, 0.0, l, 0.7 * l, Paint::Body),
                Outline::centred(0.0, 0.4 * l, 0.45 * l, 0.12 * l, Paint::Dark),
                Outline::centred(0.0, -0.4 * l, 0.45 * l, 0.12 * l, Paint::Dark),
                arrow(0.1 * l, 0.45 * l, 0.15 * l),
            ],
        }]
    }
}

/// A differential-drive robot pulling off-hooked trailers: state `(x, y, theta, theta1, ...)`
/// with the robot's axle at `(x, y)`, its heading `theta` and each trailer's heading. Trailer
/// `k` is hitched `hitches[k].0` behind the axle in front of it and has its own axle
/// `hitches[k].1` behind the hitch (the models' `d` and `l`).
#[derive(Clone, Debug)]
pub struct Train {
    /// Length of the drawn robot.
    pub length: f64,
    /// `(hitch offset, trailer length)` per trailer, front to back.
    pub hitches: Vec<(f64, f64)>,
}

impl Train {
    fn parts_at(&self, x: &[f64]) -> Vec<Part> {
        let l = self.length;
        let robot = Pose::new(x[0], x[1], x[2]);
        let mut parts = Rover { length: l }.parts(&SVector::from([x[0], x[1], x[2]]));
        let mut front = robot;
        for (k, &(d, len)) in self.hitches.iter().enumerate() {
            let heading = x[3 + k];
            // The hitch, d behind the axle in front, on that body's axis.
            let hitch = front.apply((-d, 0.0));
            let (s, c) = heading.sin_cos();
            let axle = Pose::new(hitch.0 - len * c, hitch.1 - len * s, heading);
            parts.push(Part {
                pose: front,
                outlines: vec![Outline::polygon(vec![(0.0, 0.0), (-d, 0.0)], Paint::Line)],
            });
            let w = 0.6 * l;
            parts.push(Part {
                pose: axle,
                outlines: vec![
                    Outline::rect(
                        -0.3 * len.min(l),
                        0.3 * len.min(l),
                        -0.5 * w,
                        0.5 * w,
                        Paint::Body,
                    ),
                    Outline::centred(0.0, 0.55 * w, 0.3 * l, 0.1 * l, Paint::Dark),
                    Outline::centred(0.0, -0.55 * w, 0.3 * l, 0.1 * l, Paint::Dark),
                    // The drawbar, from the trailer's axle to its hitch.
                    Outline::polygon(vec![(0.0, 0.0), (len, 0.0)], Paint::Line),
                ],
            });
            front = axle;
        }
        parts
    }
}

impl Planar<4> for Train {
    fn position(&self, x: &SVector<f64, 4>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 4>) -> Vec<Part> {
        self.parts_at(x.as_slice())
    }

    fn note(&self) -> String {
        "(x, y): the robot's axle; the trailer on its drawbar, hitched behind the axle".into()
    }
}

impl Planar<5> for Train {
    fn position(&self, x: &SVector<f64, 5>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 5>) -> Vec<Part> {
        self.parts_at(x.as_slice())
    }

    fn note(&self) -> String {
        "(x, y): the robot's axle; each trailer on its drawbar, hitched behind the axle in front"
            .into()
    }
}

/// The underwater vehicle from above: position `(x1, x2)`, yaw `x6`; the hull is foreshortened
/// by the pitch `x5` (its length times `cos x5`), and the depth `x3` is not shown.
#[derive(Clone, Copy, Debug)]
pub struct Submarine {
    /// Hull length.
    pub length: f64,
}

impl Planar<6> for Submarine {
    fn position(&self, x: &SVector<f64, 6>) -> (f64, f64) {
        (x[0], x[1])
    }

    fn parts(&self, x: &SVector<f64, 6>) -> Vec<Part> {
        let a = 0.5 * self.length * x[4].cos().abs();
        let b = 0.14 * self.length;
        let hull = (0..16)
            .map(|k| {
                let s = std::f64::consts::TAU * k as f64 / 16.0;
                (a * s.cos(), b * s.sin())
            })
            .collect();
        vec![Part {
            pose: Pose::new(x[0], x[1], x[5]),
            outlines: vec![Outline::polygon(hull, Paint::Body), arrow(0.2 * a, 0.8 * a, 0.5 * b)],
        }]
    }

    fn axes(&self) -> [&'static str; 2] {
        ["x1", "x2"]
    }

    fn note(&self) -> String {
        "the (x1, x2) plane: heading x6, the hull shortened by cos(x5); depth x3 not shown".into()
    }
}

/// The region of the plane a top view shows; one extent for the runs of a comparison gives
/// them the same scale.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Extent {
    /// Range of the first coordinate.
    pub x: (f64, f64),
    /// Range of the second coordinate.
    pub y: (f64, f64),
}

impl Extent {
    /// Everything the runs' top views draw: every recorded position and body, and the body at
    /// the target, with a margin.
    pub fn of<B: Planar<N>, const N: usize, const M: usize>(
        body: &B,
        runs: &[&Trajectory<N, M>],
    ) -> Extent {
        let (mut x, mut y) =
            ((f64::INFINITY, f64::NEG_INFINITY), (f64::INFINITY, f64::NEG_INFINITY));
        let mut add = |(u, v): (f64, f64)| {
            if u.is_finite() && v.is_finite() {
                (x, y) = ((x.0.min(u), x.1.max(u)), (y.0.min(v), y.1.max(v)));
            }
        };
        for tr in runs {
            for s in tr.states.iter().chain([&tr.target]) {
                add(body.position(s));
                for part in body.parts(s) {
                    part.placed().flat_map(|(_, p)| p).for_each(&mut add);
                }
            }
        }
        if !x.0.is_finite() {
            return Extent { x: (-1.0, 1.0), y: (-1.0, 1.0) };
        }
        let m = 0.06 * (x.1 - x.0).max(y.1 - y.0).max(1e-6);
        Extent { x: (x.0 - m, x.1 + m), y: (y.0 - m, y.1 + m) }
    }

    /// Grown about its centre to the aspect ratio `height / width` of a plotting area, so that
    /// one unit has the same length on both axes.
    fn with_aspect(self, aspect: f64) -> Extent {
        let (w, h) = (self.x.1 - self.x.0, self.y.1 - self.y.0);
        let (cx, cy) = (0.5 * (self.x.0 + self.x.1), 0.5 * (self.y.0 + self.y.1));
        let (w, h) = if h / w > aspect { (h / aspect, h) } else { (w, w * aspect) };
        Extent { x: (cx - 0.5 * w, cx + 0.5 * w), y: (cy - 0.5 * h, cy + 0.5 * h) }
    }
}

/// The diameter of a body at `x`: the largest distance between two of its corners.
fn body_size<B: Planar<N>, const N: usize>(body: &B, x: &SVector<f64, N>) -> f64 {
    let pts: Vec<(f64, f64)> =
        body.parts(x).iter().flat_map(|p| p.placed().flat_map(|(_, q)| q)).collect();
    pts.iter()
        .flat_map(|a| pts.iter().map(move |b| (a.0 - b.0).hypot(a.1 - b.1)))
        .fold(0.0, f64::max)
}

/// Recording indices at which a top view draws the body: the start, then each time the body
/// is three quarters of its size (but between an eighth and a third of the path's extent) away
/// from where it was last drawn, and the end (replacing a snapshot too close to it); at most
/// 12. Equal time steps would bunch the bodies where the robot creeps towards the target.
pub fn snapshots<B: Planar<N>, const N: usize, const M: usize>(
    body: &B,
    tr: &Trajectory<N, M>,
) -> Vec<usize> {
    let n = tr.states.len();
    if n == 0 {
        return vec![];
    }
    let at: Vec<(f64, f64)> = tr.states.iter().map(|s| body.position(s)).collect();
    let span = |f: fn(&(f64, f64)) -> f64| {
        let v = at.iter().map(f).filter(|v| v.is_finite());
        v.clone().fold(f64::NEG_INFINITY, f64::max) - v.fold(f64::INFINITY, f64::min)
    };
    let extent = span(|p| p.0).max(span(|p| p.1));
    let gap = (0.75 * body_size(body, &tr.states[0])).clamp(extent / 8.0, extent / 3.0);
    let dist = |i: usize, j: usize| (at[i].0 - at[j].0).hypot(at[i].1 - at[j].1);
    let mut idx = vec![0];
    for i in 1..n {
        if dist(i, idx[idx.len() - 1]) >= gap {
            idx.push(i);
        }
    }
    if idx.len() > 1 && dist(n - 1, idx[idx.len() - 1]) < 0.5 * gap {
        idx.pop();
    }
    if idx[idx.len() - 1] != n - 1 {
        idx.push(n - 1);
    }
    // A run that wanders back and forth: at most 12, evenly chosen.
    const MOST: usize = 12;
    if idx.len() > MOST {
        idx = (0..MOST).map(|k| idx[k * (idx.len() - 1) / (MOST - 1)]).collect();
    }
    idx
}

/// A time for a label: two significant digits below 1, one decimal above.
fn time_label(t: f64) -> String {
    if t == 0.0 {
        "t = 0".into()
    } else if t < 1.0 {
        format!("t = {t:.2}")
    } else {
        format!("t = {t:.1}")
    }
}

/// The layout of a top view: the title height, the plotting area in pixels, the label areas.
struct TopLayout {
    width: u32,
    height: u32,
    extent: Extent,
}

const TOP_TITLE: u32 = 74;
const TOP_MARGIN: u32 = 12;
const TOP_XLABEL: u32 = 40;
const TOP_YLABEL: u32 = 52;

impl TopLayout {
    /// A canvas `width` wide whose plotting area has the extent's aspect ratio, its height
    /// between `min_h` and `max_h` (the extent grows in the other direction if it must).
    fn new(extent: Extent, width: u32, min_h: u32, max_h: u32) -> TopLayout {
        let pw = width - 2 * TOP_MARGIN - TOP_YLABEL;
        let aspect = (extent.y.1 - extent.y.0) / (extent.x.1 - extent.x.0);
        let ph = ((pw as f64 * aspect).round() as u32).clamp(min_h, max_h);
        let extent = extent.with_aspect(ph as f64 / pw as f64);
        TopLayout { width, height: TOP_TITLE + 2 * TOP_MARGIN + TOP_XLABEL + ph, extent }
    }
}

/// The polygon `pts`, closed for stroking.
fn closed(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if let Some(p) = pts.first().copied() {
        pts.push(p);
    }
    pts
}

/// Draws one run's top view into `area` (title and note included): the path up to recording
/// index `upto`, the body at `shots` (earlier lighter) and at `upto`, the start and the target.
#[allow(clippy::too_many_arguments)]
fn draw_top<B: Planar<N>, const N: usize, const M: usize>(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    title: &str,
    body: &B,
    tr: &Trajectory<N, M>,
    k: usize,
    extent: Extent,
    shots: &[usize],
    upto: usize,
) -> Drawn {
    let (head, plot) = area.split_vertically(TOP_TITLE);
    head.draw(&Text::new(title.to_string(), (12, 8), ("sans-serif", 19)))?;
    let grey = ("sans-serif", 13).into_font().color(&GREY);
    let legend = "o start, x target (dashed: the body there); the body lighter at earlier times";
    head.draw(&Text::new(body.note(), (12, 34), grey.clone()))?;
    head.draw(&Text::new(legend, (12, 52), grey))?;
    let mut chart = ChartBuilder::on(&plot)
        .margin(TOP_MARGIN)
        .x_label_area_size(TOP_XLABEL)
        .y_label_area_size(TOP_YLABEL)
        .build_cartesian_2d(extent.x.0..extent.x.1, extent.y.0..extent.y.1)?;
    let [ax, ay] = body.axes();
    chart
        .configure_mesh()
        .x_desc(ax)
        .y_desc(ay)
        .x_label_formatter(&|v| short(*v))
        .y_label_formatter(&|v| short(*v))
        .label_style(("sans-serif", 13))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.07))
        .draw()?;
    let c = color(k);
    let upto = upto.min(tr.states.len().saturating_sub(1));
    let shots: Vec<usize> = shots.iter().copied().filter(|i| *i < upto).chain([upto]).collect();
    for (j, &i) in shots.iter().enumerate() {
        let alpha = 0.3 + 0.6 * (j + 1) as f64 / shots.len() as f64;
        for part in body.parts(&tr.states[i]) {
            for (paint, pts) in part.placed() {
                match paint {
                    Paint::Body => {
                        chart.draw_series([Polygon::new(
                            pts.clone(),
                            c.mix(0.4 * alpha).filled(),
                        )])?;
                        chart.draw_series([PathElement::new(closed(pts), c.mix(alpha))])?;
                    }
                    Paint::Dark => {
                        chart.draw_series([Polygon::new(pts, BLACK.mix(0.8 * alpha).filled())])?;
                    }
                    Paint::Line => {
                        chart.draw_series([PathElement::new(
                            pts,
                            BLACK.mix(alpha).stroke_width(2),
                        )])?;
                    }
                }
            }
        }
    }
    let path: Vec<(f64, f64)> = tr.states[..=upto].iter().map(|s| body.position(s)).collect();
    chart.draw_series([PathElement::new(path, c.stroke_width(1))])?;
    // The target pose, dashed, over everything.
    for part in body.parts(&tr.target) {
        for (_, pts) in part.placed() {
            chart.draw_series([DashedPathElement::new(closed(pts), 4, 3, BLACK.mix(0.6))])?;
        }
    }
    // Time labels where they do not cover one another, the latest first (the start has its
    // own).
    let label = |s: String, at: (f64, f64), dx: i32, dy: i32| {
        let style = text(12, BLACK, HPos::Left, VPos::Top);
        let (w, h) = plot.estimate_text_size(&s, &style).unwrap_or((40, 12));
        let (w, h) = (w as i32, h as i32);
        EmptyElement::at(at)
            + Rectangle::new([(dx - 2, dy - 1), (dx + w + 2, dy + h + 1)], WHITE.mix(0.75).filled())
            + Text::new(s, (dx, dy), style)
    };
    let start = body.position(&tr.states[0]);
    let mut labelled = vec![chart.backend_coord(&start)];
    for &i in shots.iter().rev() {
        let at = body.position(&tr.states[i]);
        let px = chart.backend_coord(&at);
        if labelled.iter().all(|q| (q.0 - px.0).pow(2) + (q.1 - px.1).pow(2) > 50 * 50) {
            labelled.push(px);
            chart.draw_series([label(time_label(tr.times[i]), at, 8, 6)])?;
        }
    }
    chart.draw_series([Circle::new(start, 6, BLACK.stroke_width(2))])?;
    chart.draw_series([label("start".into(), start, 8, -20)])?;
    let goal = body.position(&tr.target);
    chart.draw_series([Cross::new(goal, 7, BLACK.stroke_width(2))])?;
    chart.draw_series([label("target".into(), goal, -48, -20)])?;
    Ok(())
}

/// One run's top view: the path, the body at a few instants, start and target, in `extent`
/// (the same for the runs of a comparison).
pub fn top_view<B: Planar<N>, const N: usize, const M: usize>(
    path: &Path,
    title: &str,
    body: &B,
    tr: &Trajectory<N, M>,
    k: usize,
    extent: Extent,
) -> Drawn {
    register_font();
    let layout = TopLayout::new(extent, 760, 300, 760);
    let root = BitMapBackend::new(path, (layout.width, layout.height)).into_drawing_area();
    root.fill(&WHITE)?;
    let shots = snapshots(body, tr);
    let last = tr.states.len().saturating_sub(1);
    draw_top(&root, title, body, tr, k, layout.extent, &shots, last)?;
    root.present()?;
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

/// An animated GIF of one run: its top view growing frame by frame beside `|x - x*|` on a log
/// axis with the current time marked. `frames` instants, `delay_ms` apart, spaced as the
/// cubes of `0 ..= 1` over the run (slow motion at the start); the last frame is held for
/// `hold` more frames.
#[allow(clippy::too_many_arguments)]
pub fn animation<B: Planar<N>, const N: usize, const M: usize>(
    path: &Path,
    title: &str,
    body: &B,
    tr: &Trajectory<N, M>,
    extent: Extent,
    frames: usize,
    delay_ms: u32,
    hold: usize,
) -> Drawn {
    register_font();
    let layout = TopLayout::new(extent, 380, 240, 380);
    let (w, h) = (layout.width + 270, layout.height);
    let root = BitMapBackend::gif(path, (w, h), delay_ms)?.into_drawing_area();
    let times = &tr.times;
    let (t0, t1) = (times.first().copied().unwrap_or(0.0), times.last().copied().unwrap_or(1.0));
    let errors: Vec<(f64, f64)> = times
        .iter()
        .zip(tr.errors())
        .filter(|(_, e)| e.is_finite() && *e > 0.0)
        .map(|(t, e)| (*t, e.log10()))
        .collect();
    let (lo, hi) = errors
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), (_, v)| (a.min(*v), b.max(*v)));
    let (lo, hi) =
        if lo.is_finite() { (lo.floor(), hi.ceil().max(lo.floor() + 1.0)) } else { (-1.0, 0.0) };
    let shots = snapshots(body, tr);
    let frames = frames.max(2);
    for f in 0..frames + hold {
        // Cubic in the frame number: slow motion while the body moves, faster once the error
        // has fallen (the title says the time).
        let s = f.min(frames - 1) as f64 / (frames - 1) as f64;
        let t = t0 + (t1 - t0) * s.powi(3);
        let upto = times.partition_point(|u| *u <= t).saturating_sub(1);
        root.fill(&WHITE)?;
        let (left, right) = root.split_horizontally(layout.width);
        draw_top(&left, &format!("{title}, t = {t:.2}"), body, tr, 0, layout.extent, &shots, upto)?;
        let (_, plot) = right.split_vertically(TOP_TITLE);
        let mut chart = ChartBuilder::on(&plot)
            .margin(TOP_MARGIN)
            .margin_right(18)
            .x_label_area_size(TOP_XLABEL)
            .y_label_area_size(50)
            .build_cartesian_2d(t0..t1, Ticked::new(lo, hi, log_ticks(lo, hi)))?;
        chart
            .configure_mesh()
            .x_labels(6)
            .x_desc("t")
            .x_label_formatter(&|v| short(*v))
            .y_desc("|x - x*|")
            .y_label_formatter(&|v| power_label(*v))
            .label_style(("sans-serif", 12))
            .light_line_style(WHITE.mix(0.0))
            .bold_line_style(BLACK.mix(0.08))
            .draw()?;
        chart.draw_series(LineSeries::new(errors.iter().copied(), color(0).mix(0.25)))?;
        chart.draw_series(LineSeries::new(
            errors.iter().copied().take_while(|(s, _)| *s <= t),
            color(0).stroke_width(2),
        ))?;
        chart.draw_series([PathElement::new(vec![(t, lo), (t, hi)], BLACK.mix(0.5))])?;
        root.present()?;
    }
    Ok(())
}

// ------------------------------------------------------------------------------------------
// Heatmaps and the basin plot
// ------------------------------------------------------------------------------------------

/// A heatmap over a grid of swept values.
pub struct Heatmap<'a> {
    /// Title.
    pub title: &'a str,
    /// A line under the title (what the line and the grey cells mean).
    pub note: &'a str,
    /// The horizontal axis: its name and the swept values, ascending.
    pub x: (&'a str, &'a [f64]),
    /// The vertical axis: its name and the swept values, ascending.
    pub y: (&'a str, &'a [f64]),
    /// The cells: `(x, y, value)`; a missing or non-finite value is grey.
    pub cells: &'a [(f64, f64, f64)],
    /// The quantity and its unit, for the colour bar.
    pub quantity: &'a str,
    /// Colours by the logarithm of the value.
    pub log: bool,
    /// Bright means large (else bright means small): bright is the better end.
    pub bright_is_large: bool,
    /// A curve `y = f(x)` drawn over the map, with its legend (the theorem's `gamma eps = 1`).
    pub curve: Option<(&'a str, &'a dyn Fn(f64) -> f64)>,
}

/// The position of `v` on an axis whose cells sit at `0, 1, ...` with the values `vals`:
/// linear in `ln v` between and beyond them (the sweeps are evenly spaced on a log scale).
fn cell_position(vals: &[f64], v: f64) -> f64 {
    if vals.len() < 2 {
        return 0.0;
    }
    let l: Vec<f64> = vals.iter().map(|a| a.ln()).collect();
    let lv = v.ln();
    let k = l.windows(2).position(|w| lv <= w[1]).unwrap_or(l.len() - 2);
    k as f64 + (lv - l[k]) / (l[k + 1] - l[k])
}

/// The swept value at cell position `v`.
fn swept_label(vals: &[f64], v: f64) -> String {
    vals.get(v.round().max(0.0) as usize).map_or(String::new(), |a| short(*a))
}

/// Relative luminance (0 to 255), for black or white text on a cell.
fn luminance(c: RGBColor) -> f64 {
    0.2126 * c.0 as f64 + 0.7152 * c.1 as f64 + 0.0722 * c.2 as f64
}

/// Draws a heatmap: cells coloured with viridis (perceptually uniform, readable with
/// colour-vision deficiencies and in grey), ticks at the swept values, the value printed in
/// each cell that is large enough, and a colour bar with the quantity and its unit.
pub fn heatmap(path: &Path, map: &Heatmap<'_>) -> Drawn {
    register_font();
    let (xs, ys) = (map.x.1, map.y.1);
    let root = BitMapBackend::new(path, (760, 780)).into_drawing_area();
    root.fill(&WHITE)?;
    let (top, rest) = root.split_vertically(60);
    let (main, bar) = rest.split_vertically(620);
    top.draw(&Text::new(map.title.to_string(), (12, 8), ("sans-serif", 20)))?;
    top.draw(&Text::new(map.note.to_string(), (12, 36), ("sans-serif", 13)))?;
    let scale = |v: f64| if map.log { v.log10() } else { v };
    let vals: Vec<f64> = map.cells.iter().map(|c| scale(c.2)).filter(|v| v.is_finite()).collect();
    let (mut lo, mut hi) =
        vals.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    if !lo.is_finite() {
        (lo, hi) = (0.0, 1.0);
    }
    if hi - lo < 1e-12 {
        (lo, hi) = (lo - 0.5, hi + 0.5);
    }
    let shade = |v: f64| {
        let s = ((scale(v) - lo) / (hi - lo)).clamp(0.0, 1.0);
        ViridisRGB::get_color(if map.bright_is_large { s } else { 1.0 - s })
    };
    let (nx, ny) = (xs.len() as f64, ys.len() as f64);
    let ticks = |n: usize| (0..n).map(|i| i as f64).collect::<Vec<_>>();
    let mut chart = ChartBuilder::on(&main)
        .margin(12)
        .margin_right(40)
        .x_label_area_size(44)
        .y_label_area_size(64)
        .build_cartesian_2d(
            Ticked::new(-0.5, nx - 0.5, ticks(xs.len())),
            Ticked::new(-0.5, ny - 0.5, ticks(ys.len())),
        )?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(format!("{} (log scale)", map.x.0))
        .y_desc(format!("{} (log scale)", map.y.0))
        .x_label_formatter(&|v| swept_label(xs, *v))
        .y_label_formatter(&|v| swept_label(ys, *v))
        .label_style(("sans-serif", 14))
        .draw()?;
    let index = |vals: &[f64], v: f64| {
        vals.iter().position(|a| (a / v - 1.0).abs() < 1e-9).map(|i| i as f64)
    };
    let cell_px = {
        let (a, b) = (chart.backend_coord(&(0.0, 0.0)), chart.backend_coord(&(1.0, 1.0)));
        ((b.0 - a.0).abs(), (b.1 - a.1).abs())
    };
    for &(x, y, v) in map.cells {
        let (Some(i), Some(j)) = (index(xs, x), index(ys, y)) else { continue };
        let fill = if scale(v).is_finite() { shade(v) } else { RGBColor(200, 200, 200) };
        chart.draw_series([Rectangle::new(
            [(i - 0.5, j - 0.5), (i + 0.5, j + 0.5)],
            fill.filled(),
        )])?;
        if cell_px.0 >= 44 && cell_px.1 >= 20 {
            let s = if !scale(v).is_finite() {
                "-".to_string()
            } else if map.log {
                two_digits(v)
            } else {
                format!("{v:.2}")
            };
            let ink = if luminance(fill) > 120.0 { BLACK } else { WHITE };
            chart.draw_series([Text::new(s, (i, j), text(13, ink, HPos::Center, VPos::Center))])?;
        }
    }
    if let Some((name, f)) = map.curve {
        // Sampled finely in x, kept inside the map.
        // One step of the sweep beyond each end: the map reaches half a step out.
        let step = if xs.len() > 1 { (xs[1] / xs[0]).ln() } else { 1.0 };
        let (x0, x1) = (xs[0].ln() - step, xs[xs.len() - 1].ln() + step);
        let pts: Vec<(f64, f64)> = (0..=400)
            .map(|k| (x0 + (x1 - x0) * k as f64 / 400.0).exp())
            .map(|x| (cell_position(xs, x), cell_position(ys, f(x))))
            .filter(|(u, v)| (-0.5..=nx - 0.5).contains(u) && (-0.5..=ny - 0.5).contains(v))
            .collect();
        // A white halo keeps the line visible on dark and bright cells.
        chart.draw_series([PathElement::new(pts.clone(), WHITE.stroke_width(6))])?;
        chart
            .draw_series([PathElement::new(pts, BLACK.stroke_width(3))])?
            .label(name)
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], BLACK.stroke_width(3)));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK.mix(0.4))
            .label_font(("sans-serif", 13))
            .draw()?;
    }
    // The colour bar.
    let mut cb = ChartBuilder::on(&bar)
        .margin(12)
        .margin_left(76)
        .margin_right(40)
        .x_label_area_size(44)
        .build_cartesian_2d(
            Ticked::new(lo, hi, if map.log { log_ticks(lo, hi) } else { nice_ticks(lo, hi) }),
            0.0..1.0,
        )?;
    let log = map.log;
    let format = move |v: &f64| if log { power_label(*v) } else { short(*v) };
    cb.configure_mesh()
        .disable_mesh()
        .disable_y_axis()
        .x_desc(map.quantity)
        .x_label_formatter(&format)
        .label_style(("sans-serif", 13))
        .draw()?;
    let steps = 200;
    cb.draw_series((0..steps).map(|k| {
        let (a, b) = (
            lo + (hi - lo) * k as f64 / steps as f64,
            lo + (hi - lo) * (k + 1) as f64 / steps as f64,
        );
        let v = if map.log { 10f64.powf(0.5 * (a + b)) } else { 0.5 * (a + b) };
        Rectangle::new([(a, 0.0), (b, 1.0)], shade(v).filled())
    }))?;
    root.present()?;
    Ok(())
}

/// The fraction of starts that converge against the radius of the ball they are drawn from,
/// one line per system, on a log axis with ticks at the radii.
pub fn basin_plot(path: &Path, title: &str, radii: &[f64], series: &[(&str, Vec<f64>)]) -> Drawn {
    register_font();
    let root = BitMapBackend::new(path, (760, 440)).into_drawing_area();
    root.fill(&WHITE)?;
    let (r0, r1) = (radii[0].log10(), radii[radii.len() - 1].log10());
    let pad = 0.06 * (r1 - r0).max(0.1);
    let ticks: Vec<f64> = radii.iter().map(|r| r.log10()).collect();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(12)
        .margin_right(24)
        .x_label_area_size(44)
        .y_label_area_size(56)
        .build_cartesian_2d(Ticked::new(r0 - pad, r1 + pad, ticks), 0.0f64..1.05)?;
    chart
        .configure_mesh()
        .x_desc("radius r of the ball of starts (log scale)")
        .y_desc("fraction converged")
        .x_label_formatter(&|v| short(10f64.powf(*v)))
        .y_label_formatter(&|v| format!("{:.0}%", 100.0 * v))
        .label_style(("sans-serif", 13))
        .light_line_style(WHITE.mix(0.0))
        .bold_line_style(BLACK.mix(0.08))
        .draw()?;
    for (k, (name, fr)) in series.iter().enumerate() {
        let c = color(k);
        let pts: Vec<(f64, f64)> =
            radii.iter().map(|r| r.log10()).zip(fr.iter().copied()).collect();
        chart
            .draw_series(LineSeries::new(pts.clone(), c.stroke_width(3)))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 22, y)], c.stroke_width(3)));
        // Markers: a circle and a square tell the lines apart without colour.
        if k % 2 == 0 {
            chart.draw_series(pts.iter().map(|p| Circle::new(*p, 5, c.filled())))?;
        } else {
            chart
                .draw_series(pts.iter().map(|p| {
                    EmptyElement::at(*p) + Rectangle::new([(-5, -5), (5, 5)], c.filled())
                }))?;
        }
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::LowerLeft)
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK.mix(0.3))
        .label_font(("sans-serif", 13))
        .draw()?;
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
