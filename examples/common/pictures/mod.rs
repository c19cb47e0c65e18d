//! The examples' pictures, one file per kind: closed-loop time series with the error on a log
//! axis (`time_series.rs`), the planar robots' bodies (`bodies.rs`) and their top views
//! (`top_views.rs`) and animation (`animation.rs`), heatmaps with a colour bar and the basin plot
//! (`heatmaps.rs`). This file holds what they share: the palette, the font, labels and ticks.
//!
//! Only liestab and plotters are used here, so that `tests/it/pictures.rs` can draw every kind of
//! picture from a short run without the examples' command line.

#![allow(dead_code)]

use std::error::Error;

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::FontStyle;

mod animation;
mod bodies;
mod heatmaps;
mod time_series;
mod top_views;

// The figures by kind, under one path (`pictures::top_view`); not every example uses every name.
#[allow(unused_imports)]
pub use animation::animation;
#[allow(unused_imports)]
pub use bodies::{Car, Disc, Outline, Paint, Part, Planar, Pose, Rover, Submarine, Train};
#[allow(unused_imports)]
pub use heatmaps::{basin_plot, heatmap, Heatmap};
#[allow(unused_imports)]
pub use time_series::{
    closed_loop, error_figure, fitted_line, inputs_against_limits, Reference, Run,
};
#[allow(unused_imports)]
pub use top_views::{snapshots, top_view, Extent};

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

pub(super) const GREY: RGBColor = RGBColor(120, 120, 120);

/// Registers the embedded font (once).
pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // An embedded font: no system font library is needed.
        let _ = plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../../assets/DejaVuSans.ttf"),
        );
    });
}

/// A text style with the given anchor.
pub(super) fn text(size: u32, color: RGBColor, h: HPos, v: VPos) -> TextStyle<'static> {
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
pub(super) fn significant(v: f64, digits: i32) -> String {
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
