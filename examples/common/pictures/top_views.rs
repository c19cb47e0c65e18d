//! Top views of planar robots: the path, snapshots of the body and the error beside it.

use std::path::Path;

use liestab::nalgebra::SVector;
use liestab::Trajectory;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::bodies::{Paint, Planar};
use super::{color, register_font, short, text, Drawn, GREY};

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
pub(super) fn body_size<B: Planar<N>, const N: usize>(body: &B, x: &SVector<f64, N>) -> f64 {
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
pub(super) fn time_label(t: f64) -> String {
    if t == 0.0 {
        "t = 0".into()
    } else if t < 1.0 {
        format!("t = {t:.2}")
    } else {
        format!("t = {t:.1}")
    }
}

/// The layout of a top view: the title height, the plotting area in pixels, the label areas.
pub(super) struct TopLayout {
    pub(super) width: u32,
    pub(super) height: u32,
    pub(super) extent: Extent,
}

pub(super) const TOP_TITLE: u32 = 74;
pub(super) const TOP_MARGIN: u32 = 12;
pub(super) const TOP_XLABEL: u32 = 40;
pub(super) const TOP_YLABEL: u32 = 52;

impl TopLayout {
    /// A canvas `width` wide whose plotting area has the extent's aspect ratio, its height
    /// between `min_h` and `max_h` (the extent grows in the other direction if it must).
    pub(super) fn new(extent: Extent, width: u32, min_h: u32, max_h: u32) -> TopLayout {
        let pw = width - 2 * TOP_MARGIN - TOP_YLABEL;
        let aspect = (extent.y.1 - extent.y.0) / (extent.x.1 - extent.x.0);
        let ph = ((pw as f64 * aspect).round() as u32).clamp(min_h, max_h);
        let extent = extent.with_aspect(ph as f64 / pw as f64);
        TopLayout { width, height: TOP_TITLE + 2 * TOP_MARGIN + TOP_XLABEL + ph, extent }
    }
}

/// The polygon `pts`, closed for stroking.
pub(super) fn closed(mut pts: Vec<(f64, f64)>) -> Vec<(f64, f64)> {
    if let Some(p) = pts.first().copied() {
        pts.push(p);
    }
    pts
}

/// Draws one run's top view into `area` (title and note included): the path up to recording
/// index `upto`, the body at `shots` (earlier lighter) and at `upto`, the start and the target.
#[allow(clippy::too_many_arguments)]
pub(super) fn draw_top<B: Planar<N>, const N: usize, const M: usize>(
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
