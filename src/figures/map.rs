//! The reversal-region map as a picture.

use super::plot::register_font;
use crate::asymptotics::exact::{ExactMap, ExactMapKind};
use crate::asymptotics::reversal::{MapSpec, ReversalMap};
use plotters::prelude::*;
use std::path::Path;

const BOTH_POSITIVE: RGBColor = RGBColor(198, 219, 239);
const BOTH_NEGATIVE: RGBColor = RGBColor(253, 208, 162);
const REVERSAL: RGBColor = RGBColor(120, 120, 120);

/// Markers: (x, y, label).
pub fn draw(
    path: &Path,
    map: &ReversalMap,
    markers: &[(f64, f64, String)],
    title: &str,
) -> anyhow::Result<()> {
    super::plot::render_atomic(path, |tmp| draw_into(tmp, map, markers, title))
}

fn draw_into(
    path: &Path,
    map: &ReversalMap,
    markers: &[(f64, f64, String)],
    title: &str,
) -> anyhow::Result<()> {
    register_font();
    let root = BitMapBackend::new(path, (900, 760)).into_drawing_area();
    root.fill(&WHITE)?;
    let shades: Vec<(f64, f64, RGBColor)> = map
        .cells
        .iter()
        .map(|&(x, y, a2, a4)| (x, y, series_colour(a2, a4)))
        .collect();
    draw_panel(
        &root,
        &map.spec,
        &shades,
        &series_legend(),
        markers,
        title,
        SeriesLabelPosition::UpperRight,
    )?;
    root.present()?;
    Ok(())
}

fn series_colour(a2: f64, a4: f64) -> RGBColor {
    if a2 * a4 < 0.0 {
        REVERSAL
    } else if a2 > 0.0 {
        BOTH_POSITIVE
    } else {
        BOTH_NEGATIVE
    }
}

fn series_legend() -> Vec<(String, RGBColor)> {
    vec![
        ("a2 > 0, a4 > 0".into(), BOTH_POSITIVE),
        ("a2 < 0, a4 < 0".into(), BOTH_NEGATIVE),
        ("a2 a4 < 0: reversal with amplitude".into(), REVERSAL),
    ]
}

/// A cell's centre and colour.
type Shade = (f64, f64, RGBColor);

const FAILED: RGBColor = RGBColor(0, 0, 0);
const NO_REVERSAL: RGBColor = RGBColor(235, 235, 235);
/// The reversal amplitude's colour ramp, low to high (viridis at five stops).
const RAMP: [RGBColor; 5] = [
    RGBColor(68, 1, 84),
    RGBColor(59, 82, 139),
    RGBColor(33, 145, 140),
    RGBColor(94, 201, 98),
    RGBColor(253, 231, 37),
];

fn ramp(t: f64) -> RGBColor {
    let x = t.clamp(0.0, 1.0) * (RAMP.len() - 1) as f64;
    let k = (x as usize).min(RAMP.len() - 2);
    let f = x - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + (b as f64 - a as f64) * f).round() as u8;
    let (a, b) = (RAMP[k], RAMP[k + 1]);
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// One legend entry per stop of the ramp, labelled at its position t in [0, 1].
fn ramp_legend(label: impl Fn(f64) -> String) -> Vec<(String, RGBColor)> {
    (0..RAMP.len())
        .map(|k| {
            let t = k as f64 / (RAMP.len() - 1) as f64;
            (label(t), ramp(t))
        })
        .collect()
}

/// The exact map beside the 4th-order one: signs of a_bar at one amplitude, or the first
/// reversal amplitude; failed cells black.
pub fn draw_exact(
    path: &Path,
    map: &ExactMap,
    markers: &[(f64, f64, String)],
    title: &str,
) -> anyhow::Result<()> {
    super::plot::render_atomic(path, |tmp| {
        register_font();
        let root = BitMapBackend::new(tmp, (1700, 760)).into_drawing_area();
        root.fill(&WHITE)?;
        let (left, right) = root.split_horizontally(850);
        let series: Vec<(f64, f64, RGBColor)> = map
            .cells
            .iter()
            .map(|c| (c.x, c.y, series_colour(c.a2, c.a4)))
            .collect();
        draw_panel(
            &left,
            &map.spec,
            &series,
            &series_legend(),
            markers,
            "4th-order series: signs of a2, a4",
            SeriesLabelPosition::UpperRight,
        )?;
        let (shades, legend): (Vec<Shade>, Vec<(String, RGBColor)>) = match map.kind {
            ExactMapKind::SignAt(eps) => (
                map.cells
                    .iter()
                    .map(|c| {
                        let colour = match c.exact {
                            Ok(Some(a)) if a > 0.0 => BOTH_POSITIVE,
                            Ok(_) => BOTH_NEGATIVE,
                            Err(()) => FAILED,
                        };
                        (c.x, c.y, colour)
                    })
                    .collect(),
                vec![
                    (format!("exact a_bar > 0 at eps = {eps}"), BOTH_POSITIVE),
                    (format!("exact a_bar <= 0 at eps = {eps}"), BOTH_NEGATIVE),
                    ("quadrature failed".into(), FAILED),
                ],
            ),
            ExactMapKind::Reversal { eps_max, .. } => reversal_shades(map, eps_max),
        };
        draw_panel(
            &right,
            &map.spec,
            &shades,
            &legend,
            markers,
            title,
            SeriesLabelPosition::UpperRight,
        )?;
        root.present()?;
        Ok(())
    })
}

/// The cells of a reversal map shaded by their first reversal amplitude in (0, eps_max], with
/// the legend of the shades.
fn reversal_shades(map: &ExactMap, eps_max: f64) -> (Vec<Shade>, Vec<(String, RGBColor)>) {
    let mut legend = ramp_legend(|t| format!("first reversal at eps = {:.2}", t * eps_max));
    legend.push((format!("no reversal in (0, {eps_max:.2}]"), NO_REVERSAL));
    legend.push(("quadrature failed".into(), FAILED));
    let shades = map
        .cells
        .iter()
        .map(|c| {
            let colour = match c.exact {
                Ok(Some(e)) => ramp(e / eps_max),
                Ok(None) => NO_REVERSAL,
                Err(()) => FAILED,
            };
            (c.x, c.y, colour)
        })
        .collect();
    (shades, legend)
}

/// One map panel: cells shaded, a legend of the shades, markers.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    s: &MapSpec,
    shades: &[(f64, f64, RGBColor)],
    legend: &[(String, RGBColor)],
    markers: &[(f64, f64, String)],
    title: &str,
    legend_at: SeriesLabelPosition,
) -> anyhow::Result<()>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 20))
        .margin(14)
        .x_label_area_size(46)
        .y_label_area_size(60)
        .build_cartesian_2d(s.x_range.0..s.x_range.1, s.y_range.0..s.y_range.1)?;
    chart
        .configure_mesh()
        .x_desc(s.x.name())
        .y_desc(s.y.name())
        .label_style(("sans-serif", 14))
        .axis_desc_style(("sans-serif", 16))
        .draw()?;
    let (dx, dy) = (
        (s.x_range.1 - s.x_range.0) / s.nx as f64,
        (s.y_range.1 - s.y_range.0) / s.ny as f64,
    );
    // draw at most ~400 x 400 cells: the CSV keeps the full resolution
    let (sx, sy) = (s.nx.div_ceil(400), s.ny.div_ceil(400));
    let mut rects = vec![];
    for j in (0..s.ny).step_by(sy) {
        for i in (0..s.nx).step_by(sx) {
            let (x, y, colour) = shades[j * s.nx + i];
            let (x0, y0) = (x - 0.5 * dx, y - 0.5 * dy);
            rects.push(Rectangle::new(
                [(x0, y0), (x0 + dx * sx as f64, y0 + dy * sy as f64)],
                colour.filled(),
            ));
        }
    }
    chart.draw_series(rects)?;
    for (label, colour) in legend {
        let colour = *colour;
        chart
            .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
            .label(label.as_str())
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 16, y + 6)], colour.filled()));
    }
    for (k, (x, y, label)) in markers.iter().enumerate() {
        let c = PALETTE_MARK[k % PALETTE_MARK.len()];
        chart
            .draw_series(std::iter::once(Cross::new(
                (*x, *y),
                7,
                ShapeStyle::from(&c).stroke_width(3),
            )))?
            .label(label.as_str())
            .legend(move |(x, y)| Cross::new((x + 8, y), 5, ShapeStyle::from(&c).stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .label_font(("sans-serif", 14))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK.mix(0.4))
        .position(legend_at)
        .draw()?;
    Ok(())
}

const PALETTE_MARK: [RGBColor; 4] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(0, 0, 0),
    RGBColor(44, 160, 44),
];

/// How one cell of Figure 5d compares a truncated series' reversal estimate with the exact one.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EstimateCell {
    /// Both reverse: |estimate - exact| / exact.
    RelativeError(f64),
    /// The series predicts a reversal the exact mean acceleration does not make in range.
    EstimateOnly,
    /// The exact mean acceleration reverses; the truncated series has no positive root in range.
    ExactOnly,
    /// Neither reverses.
    Neither,
    /// The exact quadrature failed.
    Failed,
}

impl EstimateCell {
    /// A series root beyond `eps_max`, the end of the exact search, counts as none in range.
    pub fn new(exact: Result<Option<f64>, ()>, estimate: Option<f64>, eps_max: f64) -> Self {
        match (exact, estimate.filter(|e| *e <= eps_max)) {
            (Err(()), _) => EstimateCell::Failed,
            (Ok(Some(e)), Some(s)) => EstimateCell::RelativeError((s - e).abs() / e),
            (Ok(None), Some(_)) => EstimateCell::EstimateOnly,
            (Ok(Some(_)), None) => EstimateCell::ExactOnly,
            (Ok(None), None) => EstimateCell::Neither,
        }
    }
}

/// The relative errors shaded on a log scale between these decades.
const ERROR_DECADES: (f64, f64) = (-4.0, 0.0);
const ESTIMATE_ONLY: RGBColor = RGBColor(230, 97, 1);
const EXACT_ONLY: RGBColor = RGBColor(178, 24, 43);

fn estimate_colour(c: EstimateCell) -> RGBColor {
    match c {
        EstimateCell::RelativeError(r) => {
            let (lo, hi) = ERROR_DECADES;
            ramp((r.max(1e-300).log10() - lo) / (hi - lo))
        }
        EstimateCell::EstimateOnly => ESTIMATE_ONLY,
        EstimateCell::ExactOnly => EXACT_ONLY,
        EstimateCell::Neither => NO_REVERSAL,
        EstimateCell::Failed => FAILED,
    }
}

fn estimate_legend() -> Vec<(String, RGBColor)> {
    let (lo, hi) = ERROR_DECADES;
    let mut legend = ramp_legend(|t| format!("relative error 1e{:.0}", lo + t * (hi - lo)));
    legend.extend([
        ("series reverses, exact does not".into(), ESTIMATE_ONLY),
        (
            "exact reverses, series has no root in range".into(),
            EXACT_ONLY,
        ),
        ("neither reverses in range".into(), NO_REVERSAL),
        ("quadrature failed".into(), FAILED),
    ]);
    legend
}

/// Figure 5d: the exact first reversal amplitude beside the relative errors of the series'
/// estimates at each order in `estimates` (order, one cell per map cell).
pub fn draw_reversal_estimates(
    path: &Path,
    map: &ExactMap,
    estimates: &[(usize, Vec<EstimateCell>)],
    markers: &[(f64, f64, String)],
    title: &str,
) -> anyhow::Result<()> {
    let ExactMapKind::Reversal { eps_max, .. } = map.kind else {
        anyhow::bail!("Figure 5d needs a reversal map");
    };
    super::plot::render_atomic(path, |tmp| {
        register_font();
        let panels = 1 + estimates.len();
        let root = BitMapBackend::new(tmp, (850 * panels as u32, 760)).into_drawing_area();
        root.fill(&WHITE)?;
        let areas = root.split_evenly((1, panels));
        let (exact, legend) = reversal_shades(map, eps_max);
        // the lower left of the Landshark's plane does not reverse: the legends go there
        let legend_at = || SeriesLabelPosition::LowerLeft;
        draw_panel(
            &areas[0],
            &map.spec,
            &exact,
            &legend,
            markers,
            title,
            legend_at(),
        )?;
        for ((order, cells), area) in estimates.iter().zip(&areas[1..]) {
            let shades: Vec<Shade> = map
                .cells
                .iter()
                .zip(cells)
                .map(|(c, e)| (c.x, c.y, estimate_colour(*e)))
                .collect();
            draw_panel(
                area,
                &map.spec,
                &shades,
                &estimate_legend(),
                markers,
                &format!("series to order {order}: error of its first root"),
                legend_at(),
            )?;
        }
        root.present()?;
        Ok(())
    })
}
