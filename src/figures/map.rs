//! The reversal-region maps: cells shaded by the signs of a2, a4 (with the two reversing sign
//! pairs apart), by the exact mean acceleration, or by a reversal amplitude; legends below the
//! map, where they cover no cell; markers outside the plotted range listed, not drawn.

use super::plot::{Legend, Swatch, axes, plot_rect};
use super::render::{Area, PanelLayout};
use super::style::{PALETTE, parameter_symbol, px};
use crate::results::map::{ExactMap, ReversalMap};
use crate::results::reversal_plane::EstimateCell;
use crate::results::{ExactMapKind, MapSpec};
use plotters::prelude::*;

/// One map panel's SVG size, px.
pub const PANEL_SIZE: (u32, u32) = (850, 860);

/// The SVG size of a figure of `panels` map panels side by side.
pub fn size(panels: usize) -> (u32, u32) {
    (PANEL_SIZE.0 * panels as u32, PANEL_SIZE.1)
}

const BOTH_POSITIVE: RGBColor = RGBColor(181, 221, 244);
const BOTH_NEGATIVE: RGBColor = RGBColor(245, 216, 153);
/// a2 < 0 < a4: the mean acceleration is negative for small eps and turns positive at eps0.
const NEGATIVE_THEN_POSITIVE: RGBColor = RGBColor(0, 158, 115);
/// a4 < 0 < a2: positive for small eps, negative beyond eps0.
const POSITIVE_THEN_NEGATIVE: RGBColor = RGBColor(204, 121, 167);

/// Markers: (x, y, label).
pub type Marker = (f64, f64, String);

/// The 4th-order map: one panel.
pub fn draw(
    area: &Area,
    map: &ReversalMap,
    markers: &[Marker],
    title: &str,
) -> anyhow::Result<Vec<PanelLayout>> {
    let shades: Vec<Shade> = map
        .cells
        .iter()
        .map(|&(x, y, a2, a4)| (x, y, series_colour(a2, a4)))
        .collect();
    Ok(vec![draw_panel(
        area,
        &map.spec,
        &shades,
        series_legend(),
        markers,
        title,
    )?])
}

fn series_colour(a2: f64, a4: f64) -> RGBColor {
    match (a2 > 0.0, a4 > 0.0) {
        (true, true) => BOTH_POSITIVE,
        (false, false) => BOTH_NEGATIVE,
        (false, true) => NEGATIVE_THEN_POSITIVE,
        (true, false) => POSITIVE_THEN_NEGATIVE,
    }
}

fn series_legend() -> Vec<(Swatch, String)> {
    vec![
        (Swatch::Fill(BOTH_POSITIVE), "a₂ > 0, a₄ > 0".into()),
        (Swatch::Fill(BOTH_NEGATIVE), "a₂ < 0, a₄ < 0".into()),
        (
            Swatch::Fill(NEGATIVE_THEN_POSITIVE),
            "a₂ < 0 < a₄: ā turns positive at ε₀".into(),
        ),
        (
            Swatch::Fill(POSITIVE_THEN_NEGATIVE),
            "a₄ < 0 < a₂: ā turns negative at ε₀".into(),
        ),
    ]
}

/// A cell's centre and colour.
type Shade = (f64, f64, RGBColor);

const FAILED: RGBColor = RGBColor(0, 0, 0);
/// A steady-speed map's cells whose direction differs from the ideal model's a2.
const STEADY_OPPOSES_A2: RGBColor = RGBColor(213, 94, 0);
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
fn ramp_legend(label: impl Fn(f64) -> String) -> Vec<(Swatch, String)> {
    (0..RAMP.len())
        .map(|k| {
            let t = k as f64 / (RAMP.len() - 1) as f64;
            (Swatch::Fill(ramp(t)), label(t))
        })
        .collect()
}

/// The exact map beside the 4th-order one: signs of a_bar at one amplitude, or the first
/// reversal amplitude; failed cells black.
pub fn draw_exact(
    area: &Area,
    map: &ExactMap,
    markers: &[Marker],
    title: &str,
) -> anyhow::Result<Vec<PanelLayout>> {
    let areas = area.split_evenly((1, 2));
    let series: Vec<Shade> = map
        .cells
        .iter()
        .map(|c| (c.x, c.y, series_colour(c.a2, c.a4)))
        .collect();
    let left = draw_panel(
        &areas[0],
        &map.spec,
        &series,
        series_legend(),
        markers,
        "4th-order series: signs of a₂, a₄",
    )?;
    let (shades, legend): (Vec<Shade>, Vec<(Swatch, String)>) = match map.kind {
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
                (
                    Swatch::Fill(BOTH_POSITIVE),
                    format!("exact ā > 0 at ε = {eps}"),
                ),
                (
                    Swatch::Fill(BOTH_NEGATIVE),
                    format!("exact ā ≤ 0 at ε = {eps}"),
                ),
                (Swatch::Fill(FAILED), "quadrature failed".into()),
            ],
        ),
        ExactMapKind::Reversal { eps_max, .. } => reversal_shades(map, eps_max),
        ExactMapKind::SteadyAt { eps, .. } => steady_shades(map, eps),
    };
    let right = draw_panel(&areas[1], &map.spec, &shades, legend, markers, title)?;
    Ok(vec![left, right])
}

/// The cells of a reversal map shaded by their first reversal amplitude in (0, eps_max], with
/// the legend of the shades.
fn reversal_shades(map: &ExactMap, eps_max: f64) -> (Vec<Shade>, Vec<(Swatch, String)>) {
    let mut legend = ramp_legend(|t| format!("first reversal at ε = {:.2}", t * eps_max));
    legend.push((
        Swatch::Fill(NO_REVERSAL),
        format!("no reversal in (0, {eps_max:.2}]"),
    ));
    legend.push((Swatch::Fill(FAILED), "quadrature failed".into()));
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

/// The cells of a steady-speed map: its sign where it agrees with a2's, marked where the
/// resisted vehicle's steady motion goes the other way.
fn steady_shades(map: &ExactMap, eps: f64) -> (Vec<Shade>, Vec<(Swatch, String)>) {
    let shades = map
        .cells
        .iter()
        .map(|c| {
            let colour = match c.exact {
                Ok(Some(v)) if (v > 0.0) != (c.a2 > 0.0) => STEADY_OPPOSES_A2,
                Ok(Some(v)) if v > 0.0 => BOTH_POSITIVE,
                Ok(_) => BOTH_NEGATIVE,
                Err(()) => FAILED,
            };
            (c.x, c.y, colour)
        })
        .collect();
    let legend = vec![
        (
            Swatch::Fill(BOTH_POSITIVE),
            format!("steady mean speed > 0 at ε = {eps}, as a₂"),
        ),
        (
            Swatch::Fill(BOTH_NEGATIVE),
            format!("steady mean speed ≤ 0 at ε = {eps}, as a₂"),
        ),
        (
            Swatch::Fill(STEADY_OPPOSES_A2),
            "steady motion opposite to the sign of a₂".into(),
        ),
        (Swatch::Fill(FAILED), "quadrature failed".into()),
    ];
    (shades, legend)
}

/// The shapes and colours of markers, in turn.
fn marker_swatch(k: usize) -> Swatch {
    let colours = [PALETTE[6], PALETTE[1], PALETTE[0], PALETTE[3]];
    let c = colours[k % colours.len()];
    [Swatch::Cross(c), Swatch::Circle(c), Swatch::Triangle(c)][k % 3]
}

/// One map panel: cells shaded (runs of equal colour in a row as one rectangle), markers, and
/// the legend in a band below the map.
fn draw_panel(
    area: &Area,
    s: &MapSpec,
    shades: &[Shade],
    mut entries: Vec<(Swatch, String)>,
    markers: &[Marker],
    title: &str,
) -> anyhow::Result<PanelLayout> {
    let in_range = |x: f64, y: f64| {
        (s.x_range.0..=s.x_range.1).contains(&x) && (s.y_range.0..=s.y_range.1).contains(&y)
    };
    let mut outside = vec![];
    for (k, (x, y, label)) in markers.iter().enumerate() {
        if in_range(*x, *y) {
            entries.push((marker_swatch(k), label.clone()));
        } else {
            entries.push((
                marker_swatch(k),
                format!("{label}: outside the plotted range, not drawn"),
            ));
            outside.push(format!("({x}, {y})"));
        }
    }
    let legend = Legend::new(entries);
    let (w, h) = area.dim_in_pixel();
    let columns = legend.columns_within(area, w as i32 - px(24)).min(2);
    let (lw, lh) = legend.size(area, columns);
    let (top, _) = area.split_vertically(h as i32 - lh - px(18));
    let mut chart = axes(
        &top,
        title,
        parameter_symbol(s.x.name()),
        parameter_symbol(s.y.name()),
        s.x_range,
        s.y_range,
        0,
    )?;
    let (dx, dy) = (
        (s.x_range.1 - s.x_range.0) / s.nx as f64,
        (s.y_range.1 - s.y_range.0) / s.ny as f64,
    );
    // draw at most ~400 x 400 cells: the CSV keeps the full resolution
    let (sx, sy) = (s.nx.div_ceil(400), s.ny.div_ceil(400));
    let mut rects = vec![];
    let mut data = vec![];
    for j in (0..s.ny).step_by(sy) {
        let row: Vec<&Shade> = (0..s.nx)
            .step_by(sx)
            .map(|i| &shades[j * s.nx + i])
            .collect();
        let mut start = 0;
        for k in 1..=row.len() {
            if k == row.len() || row[k].2 != row[start].2 {
                let (x0, y0) = (row[start].0 - 0.5 * dx, row[start].1 - 0.5 * dy);
                // each run reaches half a cell into the next run and row, which are drawn
                // after it: anti-aliased edges that merely touch leave faint seams
                let x1 = (row[k - 1].0 - 0.5 * dx + dx * sx as f64 + 0.5 * dx).min(s.x_range.1);
                let y1 = (y0 + dy * sy as f64 + 0.5 * dy).min(s.y_range.1);
                rects.push(Rectangle::new([(x0, y0), (x1, y1)], row[start].2.filled()));
                start = k;
            }
        }
        data.extend(row.iter().map(|c| chart.backend_coord(&(c.0, c.1))));
    }
    chart.draw_series(rects)?;
    for (k, (x, y, _)) in markers.iter().enumerate() {
        if !in_range(*x, *y) {
            continue;
        }
        let at = (*x, *y);
        match marker_swatch(k) {
            Swatch::Cross(c) => {
                chart.draw_series([Cross::new(at, px(8), c.stroke_width(px(3) as u32))])?
            }
            Swatch::Circle(c) => {
                chart.draw_series([Circle::new(at, px(8), c.stroke_width(px(3) as u32))])?
            }
            Swatch::Triangle(c) | Swatch::Fill(c) | Swatch::Line(c, _) => {
                chart.draw_series([TriangleMarker::new(at, px(9), c.filled())])?
            }
        };
        data.push(chart.backend_coord(&at));
    }
    let plot = plot_rect(&chart);
    let base = area.get_base_pixel();
    let at = (
        base.0 + (w as i32 - lw) / 2,
        base.1 + h as i32 - lh - px(10),
    );
    let rect = legend.draw(area, at, columns)?;
    let mut layout = PanelLayout::new(title, plot, Some(rect), "below the map", data);
    layout.markers_outside = outside;
    Ok(layout)
}

/// How one cell of Figure 5d compares a truncated series' reversal estimate with the exact one.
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

fn estimate_legend() -> Vec<(Swatch, String)> {
    let (lo, hi) = ERROR_DECADES;
    let mut legend = ramp_legend(|t| {
        format!(
            "relative error 10{}",
            super::style::superscript((lo + t * (hi - lo)).round() as i32)
        )
    });
    legend.extend([
        (
            Swatch::Fill(ESTIMATE_ONLY),
            "series reverses, exact does not".into(),
        ),
        (
            Swatch::Fill(EXACT_ONLY),
            "exact reverses, series has no root in range".into(),
        ),
        (
            Swatch::Fill(NO_REVERSAL),
            "neither reverses in range".into(),
        ),
        (Swatch::Fill(FAILED), "quadrature failed".into()),
    ]);
    legend
}

/// Figure 5d: the exact first reversal amplitude beside the relative errors of the series'
/// estimates at each order in `estimates` (order, one cell per map cell).
pub fn draw_reversal_estimates(
    area: &Area,
    map: &ExactMap,
    estimates: &[(usize, Vec<EstimateCell>)],
    markers: &[Marker],
    title: &str,
) -> anyhow::Result<Vec<PanelLayout>> {
    let ExactMapKind::Reversal { eps_max, .. } = map.kind else {
        anyhow::bail!("Figure 5d needs a reversal map");
    };
    let areas = area.split_evenly((1, 1 + estimates.len()));
    let (exact, legend) = reversal_shades(map, eps_max);
    let mut panels = vec![draw_panel(
        &areas[0], &map.spec, &exact, legend, markers, title,
    )?];
    for ((order, cells), area) in estimates.iter().zip(&areas[1..]) {
        let shades: Vec<Shade> = map
            .cells
            .iter()
            .zip(cells)
            .map(|(c, e)| (c.x, c.y, estimate_colour(*e)))
            .collect();
        panels.push(draw_panel(
            area,
            &map.spec,
            &shades,
            estimate_legend(),
            markers,
            &format!("series to order {order}: error of its first root"),
        )?);
    }
    Ok(panels)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The two reversing sign pairs are told apart, and apart from the non-reversing ones.
    #[test]
    fn each_sign_pair_has_its_own_colour() {
        let colours: Vec<RGBColor> = [(1.0, 1.0), (-1.0, -1.0), (-1.0, 1.0), (1.0, -1.0)]
            .iter()
            .map(|&(a2, a4)| series_colour(a2, a4))
            .collect();
        for i in 0..4 {
            for j in 0..i {
                assert_ne!(colours[i], colours[j], "pairs {j} and {i}");
            }
        }
    }
}
