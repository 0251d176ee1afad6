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
    draw_panel(&root, &map.spec, &shades, &series_legend(), markers, title)?;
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
            ExactMapKind::Reversal { eps_max, .. } => {
                let mut legend: Vec<(String, RGBColor)> = (0..RAMP.len())
                    .map(|k| {
                        let t = k as f64 / (RAMP.len() - 1) as f64;
                        (
                            format!("first reversal at eps = {:.2}", t * eps_max),
                            ramp(t),
                        )
                    })
                    .collect();
                legend.push((format!("no reversal in (0, {eps_max:.2}]"), NO_REVERSAL));
                legend.push(("quadrature failed".into(), FAILED));
                (
                    map.cells
                        .iter()
                        .map(|c| {
                            let colour = match c.exact {
                                Ok(Some(e)) => ramp(e / eps_max),
                                Ok(None) => NO_REVERSAL,
                                Err(()) => FAILED,
                            };
                            (c.x, c.y, colour)
                        })
                        .collect(),
                    legend,
                )
            }
        };
        draw_panel(&right, &map.spec, &shades, &legend, markers, title)?;
        root.present()?;
        Ok(())
    })
}

/// One map panel: cells shaded, a legend of the shades, markers.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    s: &MapSpec,
    shades: &[(f64, f64, RGBColor)],
    legend: &[(String, RGBColor)],
    markers: &[(f64, f64, String)],
    title: &str,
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
        .position(SeriesLabelPosition::UpperRight)
        .draw()?;
    Ok(())
}

const PALETTE_MARK: [RGBColor; 4] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(0, 0, 0),
    RGBColor(44, 160, 44),
];
