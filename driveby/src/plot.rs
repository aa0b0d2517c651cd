//! Figures as PNG and SVG: one panel per axle, profiles against position,
//! axes with units, a legend, and an optional shaded zone.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::Error;

/// One line of a panel.
pub struct Series {
    /// Legend text (empty: no legend entry).
    pub label: String,
    /// Colour.
    pub color: RGBColor,
    /// Stroke width, px; 0 draws every 25th point as a small circle
    /// instead (dense, noisy lines thicker than 1 px render with spikes).
    pub width: u32,
    /// (x, y) points.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A line of `label` (empty: no legend entry) in `color`, `width` px
    /// (0: every 25th point as a circle).
    pub fn new(label: &str, color: RGBColor, width: u32, points: Vec<(f64, f64)>) -> Self {
        Self {
            label: label.to_string(),
            color,
            width,
            points,
        }
    }
}

/// The colours the cases' figures share: the truth, the calculated line,
/// and a second calculated one (the healthy pass, the body's signal).
pub const TRUTH: RGBColor = RGBColor(30, 30, 30);
/// The calculated line.
pub const CALCULATED: RGBColor = RGBColor(220, 50, 40);
/// A second calculated line.
pub const SECOND: RGBColor = RGBColor(40, 110, 200);

/// One panel (one axle).
pub struct Panel {
    /// Caption above the panel.
    pub caption: String,
    /// Its lines.
    pub series: Vec<Series>,
}

/// A figure: panels stacked vertically over a shared x axis label.
pub struct Figure {
    /// x axis label, with unit.
    pub x_label: String,
    /// y axis label, with unit.
    pub y_label: String,
    /// The panels.
    pub panels: Vec<Panel>,
    /// An x range to shade (the damage zone), with its legend text.
    pub shade: Option<(f64, f64, String)>,
}

/// Writes `<stem>.png` and `<stem>.svg`.
pub fn save(figure: &Figure, stem: &Path) -> Result<(), Error> {
    let size = (1200, 420 * figure.panels.len() as u32);
    let png = stem.with_extension("png");
    let svg = stem.with_extension("svg");
    let fail = |path: &Path| {
        let path = path.to_path_buf();
        move |message: String| Error::Output {
            path,
            message: format!(
                "{message} (the figures need a TrueType font: install fonts-dejavu-core)"
            ),
        }
    };
    draw(BitMapBackend::new(&png, size).into_drawing_area(), figure).map_err(fail(&png))?;
    draw(SVGBackend::new(&svg, size).into_drawing_area(), figure).map_err(fail(&svg))?;
    Ok(())
}

fn draw<DB: DrawingBackend>(root: DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), String> {
    let e = |x: DrawingAreaErrorKind<DB::ErrorType>| x.to_string();
    root.fill(&WHITE).map_err(e)?;
    let areas = root.split_evenly((fig.panels.len(), 1));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        let pts = panel.series.iter().flat_map(|s| s.points.iter());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for &(x, y) in pts {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if x0 > x1 {
            continue;
        }
        let pad = ((y1 - y0) * 0.08).max(1e-9);
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.caption, ("sans-serif", 22))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(&fig.x_label)
            .y_desc(&fig.y_label)
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()
            .map_err(e)?;
        if let Some((a, b, label)) = &fig.shade {
            let shade = RGBColor(255, 170, 60).mix(0.25);
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(*a, y0 - pad), (*b, y1 + pad)],
                    shade.filled(),
                )))
                .map_err(e)?
                .label(label.as_str())
                .legend(move |(x, y)| {
                    Rectangle::new([(x, y - 6), (x + 20, y + 6)], shade.filled())
                });
        }
        for s in &panel.series {
            let color = s.color;
            if s.label.is_empty() {
                // No legend entry (the sections of a condition map).
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        color.stroke_width(s.width.max(1)),
                    ))
                    .map_err(e)?;
            } else if s.width == 0 {
                let marks = s
                    .points
                    .iter()
                    .step_by(25)
                    .map(|p| Circle::new(*p, 3, color.stroke_width(1)));
                chart
                    .draw_series(marks)
                    .map_err(e)?
                    .label(s.label.as_str())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.stroke_width(1)));
            } else {
                chart
                    .draw_series(LineSeries::new(
                        s.points.iter().copied(),
                        color.stroke_width(s.width),
                    ))
                    .map_err(e)?
                    .label(s.label.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new([(x, y), (x + 20, y)], color.stroke_width(3))
                    });
            }
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 15))
            .draw()
            .map_err(e)?;
    }
    root.present().map_err(e)?;
    Ok(())
}
