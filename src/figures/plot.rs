//! Line charts with plotters: panels of labelled series, PNG output with the bundled DejaVu Sans
//! (no system fonts needed).

use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::Path;

#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Stroke {
    Solid,
    Dashed,
    Dotted,
    LongDash,
}

impl Stroke {
    /// (dash, gap) in pixels; `None` for a solid line.
    fn pattern(self) -> Option<(u32, u32)> {
        match self {
            Stroke::Solid => None,
            Stroke::Dashed => Some((8, 5)),
            Stroke::Dotted => Some((2, 4)),
            Stroke::LongDash => Some((16, 5)),
        }
    }
}

pub struct Series {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub color: RGBColor,
    pub stroke: Stroke,
}

impl Series {
    pub fn new(
        label: impl Into<String>,
        points: Vec<(f64, f64)>,
        color: RGBColor,
        stroke: Stroke,
    ) -> Self {
        Series {
            label: label.into(),
            points,
            color,
            stroke,
        }
    }
}

pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    /// Vertical marker lines (x, label).
    pub vlines: Vec<(f64, String)>,
    /// Abscissae with no value (a failed or unconverged run), marked by crosses on the x axis.
    pub failures: Vec<f64>,
}

impl Panel {
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
    ) -> Self {
        Panel {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series: vec![],
            vlines: vec![],
            failures: vec![],
        }
    }
}

/// Length of a legend's line swatch, px: long enough to show two periods of the longest dash.
const LEGEND_SWATCH: i32 = 40;

pub const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

pub fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("DejaVuSans.ttf"),
        )
        .unwrap_or_else(|_| panic!("bundled font is valid"));
    });
}

fn bounds(panel: &Panel) -> ((f64, f64), (f64, f64)) {
    let pts = panel
        .series
        .iter()
        .flat_map(|s| s.points.iter())
        .filter(|p| p.0.is_finite() && p.1.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if !x0.is_finite() {
        return ((0.0, 1.0), (0.0, 1.0));
    }
    let pad = 0.05 * (y1 - y0).max(1e-12 * y1.abs().max(1.0));
    (
        (x0, if x1 > x0 { x1 } else { x0 + 1.0 }),
        (y0 - pad, y1 + pad),
    )
}

/// Draws the panels in a grid of `rows` x `cols` into a PNG of `size` pixels.
pub fn draw(
    path: &Path,
    size: (u32, u32),
    rows: usize,
    cols: usize,
    panels: &[Panel],
) -> anyhow::Result<()> {
    register_font();
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE)?;
    for (area, panel) in root.split_evenly((rows, cols)).iter().zip(panels) {
        let ((x0, x1), (y0, y1)) = bounds(panel);
        let mut chart = ChartBuilder::on(area)
            .caption(&panel.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(72)
            .build_cartesian_2d(x0..x1, y0..y1)?;
        chart
            .configure_mesh()
            .x_desc(&panel.x_label)
            .y_desc(&panel.y_label)
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 16))
            .light_line_style(WHITE.mix(0.0))
            .draw()?;
        for (x, label) in &panel.vlines {
            let style = ShapeStyle::from(&BLACK.mix(0.6)).stroke_width(1);
            chart
                .draw_series(DashedLineSeries::new(vec![(*x, y0), (*x, y1)], 6, 4, style))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], style));
        }
        let (top, bottom) = (y1 - 0.03 * (y1 - y0), y0 + 0.03 * (y1 - y0));
        for s in &panel.series {
            let style = ShapeStyle::from(&s.color).stroke_width(2);
            // a non-finite value breaks the line and is marked at the top edge, never joined over
            let mut segments: Vec<Vec<(f64, f64)>> = vec![vec![]];
            let mut non_finite = vec![];
            for &(x, y) in &s.points {
                if x.is_finite() && y.is_finite() {
                    segments.last_mut().unwrap().push((x, y));
                } else {
                    if x.is_finite() {
                        non_finite.push(x);
                    }
                    segments.push(vec![]);
                }
            }
            let mut labelled = s.label.is_empty();
            for segment in segments.into_iter().filter(|p| !p.is_empty()) {
                let drawn = match s.stroke.pattern() {
                    None => chart.draw_series(LineSeries::new(segment, style))?,
                    Some((dash, gap)) => {
                        chart.draw_series(DashedLineSeries::new(segment, dash, gap, style))?
                    }
                };
                if !labelled {
                    labelled = true;
                    let stroke = s.stroke;
                    // the swatch shows the line's own dash pattern (a solid line: one long dash)
                    let (dash, gap) = stroke.pattern().unwrap_or((100, 1));
                    drawn.label(s.label.as_str()).legend(move |(x, y)| {
                        DashedPathElement::new(
                            vec![(x, y), (x + LEGEND_SWATCH, y)],
                            dash,
                            gap,
                            style,
                        )
                    });
                }
            }
            if !non_finite.is_empty() {
                let label = format!("{}: non-finite value ({})", s.label, non_finite.len());
                chart
                    .draw_series(
                        non_finite
                            .iter()
                            .map(|&x| TriangleMarker::new((x, top), 6, style.filled())),
                    )?
                    .label(label)
                    .legend(move |(x, y)| TriangleMarker::new((x + 8, y), 6, style.filled()));
            }
        }
        if !panel.failures.is_empty() {
            let style = ShapeStyle::from(&BLACK).stroke_width(2);
            chart
                .draw_series(
                    panel
                        .failures
                        .iter()
                        .map(|&x| Cross::new((x, bottom), 5, style)),
                )?
                .label(format!(
                    "failed or not converged ({})",
                    panel.failures.len()
                ))
                .legend(move |(x, y)| Cross::new((x + 8, y), 5, style));
        }
        if panel.vlines.is_empty()
            && panel.failures.is_empty()
            && panel.series.iter().all(|s| s.label.is_empty())
        {
            continue;
        }
        chart
            .configure_series_labels()
            .label_font(("sans-serif", 14))
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.4))
            .legend_area_size(LEGEND_SWATCH + 8)
            .position(SeriesLabelPosition::UpperLeft)
            .draw()?;
    }
    root.present()?;
    Ok(())
}

/// Renders into a temporary file beside `path` and renames it: no partial picture on failure.
pub fn render_atomic(
    path: &Path,
    render: impl FnOnce(&Path) -> anyhow::Result<()>,
) -> anyhow::Result<()> {
    crate::io::with_temporary(path, render)
}
