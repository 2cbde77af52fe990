//! [`LinePlot`]: one or more panels of lines on log-x axes (log or linear y), for figures that
//! have no dedicated plot: the cumulative accretion of Fig. `mdot` and the restructuring
//! thresholds of Fig. `rel-vel`. Colours are the other plots' series colours.

use super::{err, font, series_color, Figure};
use plotters::coord::Shift;
use plotters::prelude::*;

/// One line.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    /// Legend text.
    pub label: String,
    /// `(x, y)` points; `x` (and `y` on a log axis) positive.
    pub points: Vec<(f64, f64)>,
    /// Dashed instead of solid (log-y panels only).
    pub dashed: bool,
    /// Index into the series colours (as the other plots number their series).
    pub color: usize,
}

/// One panel: log-x axes with a logarithmic or linear y axis.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePanel {
    /// Caption above the axes.
    pub title: String,
    /// x axis description.
    pub x_desc: String,
    /// y axis description.
    pub y_desc: String,
    /// The lines.
    pub curves: Vec<Curve>,
    /// Linear y axis (for fractions; legend lower right) instead of logarithmic (legend upper
    /// left).
    pub linear_y: bool,
}

/// Panels side by side, 700 x 620 each.
#[derive(Clone, Debug, PartialEq)]
pub struct LinePlot {
    /// The panels, left to right.
    pub panels: Vec<LinePanel>,
}

/// An axis range over `values`: padded by a factor 1.5 on a log axis; from `min(lo, 0)` to
/// `1.05 max(hi, 1)` on a linear one (fractions).
fn range(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo > hi {
        return (1.0, 10.0);
    }
    if log {
        (lo / 1.5, hi * 1.5)
    } else {
        (lo.min(0.0), hi.max(1.0) * 1.05)
    }
}

/// A log-axis tick label at powers of ten only (`1e4`), empty elsewhere.
fn power_tick(v: &f64) -> String {
    let e = v.log10();
    if (e - e.round()).abs() < 1e-6 {
        format!("1e{}", e.round() as i64)
    } else {
        String::new()
    }
}

impl Figure for LinePlot {
    fn size(&self) -> (u32, u32) {
        (700 * self.panels.len().max(1) as u32, 620)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), String> {
        let areas = root.split_evenly((1, self.panels.len().max(1)));
        for (panel, area) in self.panels.iter().zip(&areas) {
            let xs = || {
                panel
                    .curves
                    .iter()
                    .flat_map(|l| l.points.iter().map(|p| p.0))
            };
            let ys = || {
                panel
                    .curves
                    .iter()
                    .flat_map(|l| l.points.iter().map(|p| p.1))
            };
            let (x0, x1) = range(xs(), true);
            let (y0, y1) = range(ys(), !panel.linear_y);
            let mut builder = ChartBuilder::on(area);
            builder
                .caption(&panel.title, font(22.0))
                .margin(15)
                .x_label_area_size(55)
                .y_label_area_size(70);
            let style = |k: usize| series_color(k).stroke_width(2);
            if panel.linear_y {
                let mut chart = builder
                    .build_cartesian_2d((x0..x1).log_scale(), y0..y1)
                    .map_err(err)?;
                chart
                    .configure_mesh()
                    .x_desc(&panel.x_desc)
                    .y_desc(&panel.y_desc)
                    .x_label_formatter(&power_tick)
                    .label_style(font(16.0))
                    .axis_desc_style(font(18.0))
                    .light_line_style(RGBColor(235, 235, 235))
                    .draw()
                    .map_err(err)?;
                for line in &panel.curves {
                    let s = style(line.color);
                    let series = chart
                        .draw_series(LineSeries::new(line.points.iter().copied(), s))
                        .map_err(err)?;
                    series
                        .label(&line.label)
                        .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], s));
                }
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::LowerRight)
                    .label_font(font(13.0))
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()
                    .map_err(err)?;
            } else {
                let mut chart = builder
                    .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
                    .map_err(err)?;
                chart
                    .configure_mesh()
                    .x_desc(&panel.x_desc)
                    .y_desc(&panel.y_desc)
                    .x_label_formatter(&power_tick)
                    .y_label_formatter(&power_tick)
                    .label_style(font(16.0))
                    .axis_desc_style(font(18.0))
                    .light_line_style(RGBColor(235, 235, 235))
                    .draw()
                    .map_err(err)?;
                for line in &panel.curves {
                    let s = style(line.color);
                    let points = line.points.iter().copied();
                    let series = if line.dashed {
                        chart
                            .draw_series(DashedLineSeries::new(points, 8, 6, s))
                            .map_err(err)?
                    } else {
                        chart.draw_series(LineSeries::new(points, s)).map_err(err)?
                    };
                    let dashed = line.dashed;
                    series.label(&line.label).legend(move |(x, y)| {
                        let end = if dashed { x + 10 } else { x + 24 };
                        PathElement::new(vec![(x, y), (end, y)], s)
                    });
                }
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::UpperLeft)
                    .label_font(font(13.0))
                    .background_style(WHITE.mix(0.85))
                    .border_style(BLACK)
                    .draw()
                    .map_err(err)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::{plot_bytes, PlotFormat};

    fn panel(linear_y: bool) -> LinePanel {
        LinePanel {
            title: "t".into(),
            x_desc: "x".into(),
            y_desc: "y".into(),
            curves: vec![
                Curve {
                    label: "solid".into(),
                    points: vec![(1.0, 0.1), (10.0, 0.5), (100.0, 0.9)],
                    dashed: false,
                    color: 0,
                },
                Curve {
                    label: "dashed".into(),
                    points: vec![(1.0, 0.2), (100.0, 0.4)],
                    dashed: true,
                    color: 1,
                },
            ],
            linear_y,
        }
    }

    #[test]
    fn panels_draw_side_by_side_in_both_formats() {
        let figure = LinePlot {
            panels: vec![panel(true), panel(false)],
        };
        assert_eq!(figure.size(), (1400, 620));
        let png = plot_bytes(&figure, PlotFormat::Png).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let svg = String::from_utf8(plot_bytes(&figure, PlotFormat::Svg).unwrap()).unwrap();
        assert!(svg.contains("dashed") && svg.contains("1e2"), "{svg}");
    }

    #[test]
    fn ranges_pad_log_axes_and_cover_fractions() {
        assert_eq!(range([2.0, 8.0].into_iter(), true), (2.0 / 1.5, 12.0));
        assert_eq!(range([0.2, 0.5].into_iter(), false), (0.0, 1.05));
        assert_eq!(range(std::iter::empty(), true), (1.0, 10.0));
        assert_eq!(power_tick(&1000.0), "1e3");
        assert_eq!(power_tick(&300.0), "");
    }
}
