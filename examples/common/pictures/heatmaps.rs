//! Heatmaps over swept values with a colour bar, and the basin plot.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, VPos};

use super::{
    color, log_ticks, nice_ticks, power_label, register_font, short, text, two_digits, Drawn,
    Ticked,
};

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
pub(super) fn cell_position(vals: &[f64], v: f64) -> f64 {
    if vals.len() < 2 {
        return 0.0;
    }
    let l: Vec<f64> = vals.iter().map(|a| a.ln()).collect();
    let lv = v.ln();
    let k = l.windows(2).position(|w| lv <= w[1]).unwrap_or(l.len() - 2);
    k as f64 + (lv - l[k]) / (l[k + 1] - l[k])
}

/// The swept value at cell position `v`.
pub(super) fn swept_label(vals: &[f64], v: f64) -> String {
    vals.get(v.round().max(0.0) as usize).map_or(String::new(), |a| short(*a))
}

/// Relative luminance (0 to 255), for black or white text on a cell.
pub(super) fn luminance(c: RGBColor) -> f64 {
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
