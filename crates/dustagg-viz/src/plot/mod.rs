//! The paper's plots as PNG or SVG, drawn with plotters and the embedded DejaVu fonts:
//!
//! - [`ProfilePlot`]: density profiles `phi(r)` of several aggregates on one log-log axes set,
//!   with an inset of the fractal dimension (Figs. `density-shells-nr`, `CCAdensity-shells-nr`,
//!   `CCAdensity-shells-r`);
//! - [`TransitionPlot`]: profiles at growth stages with the core fit `1/r + phi0` and an inset of
//!   the relative transition-layer thickness (Fig. `transition`);
//! - [`FillingPlot`]: filling factor of aggregates (solid) and projectiles (dashed) versus
//!   projectile mass (Fig. `ff-vs-np`);
//! - [`ToothPlot`]: `phi / phi_p` against `phi_p` with the `0.15` line and the zeta fit, and the
//!   toothing radius (Fig. `tooth`);
//! - [`LinePlot`]: panels of lines on log-x axes, for the disk-model curves (Figs. `mdot`,
//!   `rel-vel`).
//!
//! Inputs are parsed by [`input`]: `StructureReport` JSON (what `dustagg analyze --json`
//! writes, or the report itself, [`input::report_of`]) for the profile and transition plots,
//! small CSV tables for the filling and toothing plots.

pub mod input;
mod lines;
mod profiles;
mod tables;

pub use lines::{Curve, LinePanel, LinePlot};
pub use profiles::{ProfilePlot, ProfileSeries, TransitionPlot};
pub use tables::{FillingPlot, FillingSeries, ToothPlot, ToothSeries};

use crate::VizError;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Output format of a plot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlotFormat {
    /// 8-bit RGB PNG.
    Png,
    /// SVG (text as `<text>` elements, one `<polyline>` per line series).
    Svg,
}

impl PlotFormat {
    /// The format implied by a file name (`.png` or `.svg`).
    pub fn from_path(path: &std::path::Path) -> Option<Self> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "png" => Some(PlotFormat::Png),
            "svg" => Some(PlotFormat::Svg),
            _ => None,
        }
    }
}

/// A figure that can be drawn on any plotters backend.
pub trait Figure {
    /// Size in pixels (PNG) or user units (SVG).
    fn size(&self) -> (u32, u32) {
        (900, 650)
    }
    /// Draws the figure on `root` (already filled white).
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String>;
}

/// Draws `figure` and returns the PNG or SVG bytes.
pub fn plot_bytes<F: Figure>(figure: &F, format: PlotFormat) -> Result<Vec<u8>, VizError> {
    crate::fonts::ensure_registered();
    let (w, h) = figure.size();
    match format {
        PlotFormat::Png => {
            let mut pixels = vec![255u8; w as usize * h as usize * 3];
            {
                let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(drawing)?;
                figure.draw(&root).map_err(VizError::Drawing)?;
                root.present().map_err(drawing)?;
            }
            crate::image::encode_png(&pixels, w as usize, h as usize)
        }
        PlotFormat::Svg => {
            let mut svg = String::new();
            {
                let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
                root.fill(&WHITE).map_err(drawing)?;
                figure.draw(&root).map_err(VizError::Drawing)?;
                root.present().map_err(drawing)?;
            }
            Ok(svg.into_bytes())
        }
    }
}

fn drawing(e: impl std::fmt::Display) -> VizError {
    VizError::Drawing(e.to_string())
}

/// Turns any plotters error into the `String` of [`Figure::draw`].
pub(crate) fn err(e: impl std::fmt::Display) -> String {
    e.to_string()
}

/// Series colours: dark, distinct, print-friendly (Tableau 10).
pub(crate) fn series_color(k: usize) -> RGBColor {
    const COLORS: [RGBColor; 10] = [
        RGBColor(31, 119, 180),
        RGBColor(214, 39, 40),
        RGBColor(44, 160, 44),
        RGBColor(255, 127, 14),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(80, 80, 80),
        RGBColor(188, 189, 34),
        RGBColor(23, 190, 207),
    ];
    COLORS[k % COLORS.len()]
}

/// The font of axis descriptions, ticks and legends.
pub(crate) fn font(size: f64) -> TextStyle<'static> {
    FontDesc::new(
        FontFamily::Name(crate::fonts::FAMILY),
        size,
        FontStyle::Normal,
    )
    .into()
}

/// A log-axis range covering the positive `values`, padded by `pad` decades each side.
pub(crate) fn log_range(values: impl IntoIterator<Item = f64>, pad: f64) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite() && *v > 0.0)
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    (lo <= hi).then(|| {
        let f = 10f64.powf(pad);
        if lo == hi {
            (lo / 2.0, hi * 2.0)
        } else {
            (lo / f, hi * f)
        }
    })
}

/// A linear range covering `values` with `pad` of the span each side.
pub(crate) fn linear_range(values: impl IntoIterator<Item = f64>, pad: f64) -> Option<(f64, f64)> {
    let (lo, hi) = values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    (lo <= hi).then(|| {
        let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
        (lo - pad * span, hi + pad * span)
    })
}

/// A tick label: `0.1`, `20`, `1e-5` style for powers of ten outside `[0.01, 10^4)`, otherwise
/// at most four significant digits without trailing zeros.
pub(crate) fn tick_label(v: &f64) -> String {
    let v = *v;
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let exponent = v.abs().log10().round();
    let power = 10f64.powf(exponent);
    if (v.abs() < 0.01 || v.abs() >= 1e4) && (v.abs() / power - 1.0).abs() < 1e-6 {
        let sign = if v < 0.0 { "-" } else { "" };
        return format!("{sign}1e{}", exponent as i64);
    }
    let decimals = (3.0 - v.abs().log10().floor()).clamp(0.0, 8.0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// How a legend entry is drawn.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Mark {
    /// A solid line.
    Line(RGBColor),
    /// A dashed line.
    Dashed(RGBColor),
    /// A filled circle.
    Dot(RGBColor),
}

/// Draws a legend in its own area (to the right of the axes), so that it never hides data.
pub(crate) fn side_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, Mark)],
) -> Result<(), String> {
    let row = 26;
    let top = 40;
    for (k, (text, mark)) in entries.iter().enumerate() {
        let y = top + row * k as i32;
        match *mark {
            Mark::Line(c) => area
                .draw(&PathElement::new(vec![(8, y), (38, y)], c.stroke_width(2)))
                .map_err(err)?,
            Mark::Dashed(c) => {
                for x in [8, 20, 32] {
                    area.draw(&PathElement::new(
                        vec![(x, y), (x + 7, y)],
                        c.stroke_width(2),
                    ))
                    .map_err(err)?;
                }
            }
            Mark::Dot(c) => area
                .draw(&Circle::new((23, y), 5, c.filled()))
                .map_err(err)?,
        }
        let style = font(15.0).pos(plotters::style::text_anchor::Pos::new(
            plotters::style::text_anchor::HPos::Left,
            plotters::style::text_anchor::VPos::Center,
        ));
        area.draw(&Text::new(text.clone(), (46, y), style))
            .map_err(err)?;
    }
    Ok(())
}

/// Splits `root` into the axes area and a legend column wide enough for `entries`.
pub(crate) fn with_legend_column<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    entries: &[(String, Mark)],
) -> (DrawingArea<DB, Shift>, DrawingArea<DB, Shift>) {
    let longest = entries
        .iter()
        .map(|e| e.0.chars().count())
        .max()
        .unwrap_or(0);
    let (w, _) = root.dim_in_pixel();
    let column = ((longest as u32 * 8 + 56).max(120)).min(w / 3);
    root.split_horizontally(w - column)
}

/// A tick label for log axes: only at 1, 2 and 5 times a power of ten (empty otherwise), so
/// that a narrow log range does not crowd its axis.
pub(crate) fn log_tick_label(v: &f64) -> String {
    if !(v.is_finite() && *v > 0.0) {
        return String::new();
    }
    let mantissa = v / 10f64.powf(v.log10().floor());
    if [1.0, 2.0, 5.0, 10.0]
        .iter()
        .any(|m| (mantissa - m).abs() < 1e-6 * m)
    {
        tick_label(v)
    } else {
        String::new()
    }
}
