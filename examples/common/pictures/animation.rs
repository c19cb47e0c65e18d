//! The animated GIF of one run's top view.

use std::path::Path;

use liestab::Trajectory;
use plotters::prelude::*;

use super::bodies::Planar;
use super::top_views::{draw_top, snapshots, Extent, TopLayout, TOP_MARGIN, TOP_TITLE, TOP_XLABEL};
use super::{color, log_ticks, power_label, register_font, short, Drawn, Ticked};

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
