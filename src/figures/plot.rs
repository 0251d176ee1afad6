//! Line charts: panels of labelled series in a grid, each legend placed where it covers no
//! plotted pixel (the emptiest inside spot, else beside the plot), ticks from [`Ticks`].

mod legend;
mod panel;

pub use legend::{Legend, Swatch};
use legend::{free_spot, legend_of};
pub use panel::{Mark, Panel, Series};

use super::render::{Area, PanelLayout, Rect};
use super::style::{
    AXIS_SIZE, BLACK, FONT, LINE_WIDTH, Stroke, TICK_SIZE, TITLE_SIZE, Ticks, UNIT, math, px,
};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

pub use super::style::PALETTE;

fn bounds(panel: &Panel) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for &(x, y) in panel.series.iter().flat_map(|s| s.points.iter()) {
        if x.is_finite() && y.is_finite() {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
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

/// A linear axis whose ticks are given ([`Ticks`]), not chosen by plotters.
pub struct TickedAxis {
    linear: RangedCoordf64,
    ticks: Vec<f64>,
}

impl Ranged for TickedAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;
    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        self.linear.map(value, limit)
    }
    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        // no light mesh lines: only the labelled ticks
        if hint.weight().allow_light_points() {
            vec![]
        } else {
            self.ticks.clone()
        }
    }
    fn range(&self) -> std::ops::Range<f64> {
        self.linear.range()
    }
}

pub type Chart<'a, 'b> = ChartContext<'a, SVGBackend<'b>, Cartesian2d<TickedAxis, TickedAxis>>;

/// The axes of a panel on `area`, with the mesh drawn; the y tick labels get at least
/// `y_ticks_width` (so that stacked panels align).
fn panel_axes<'a, 'b>(
    area: &'a Area<'b>,
    panel: &Panel,
    y_ticks_width: u32,
) -> anyhow::Result<Chart<'a, 'b>> {
    let (x, y) = bounds(panel);
    axes(
        area,
        &panel.title,
        &panel.x_label,
        &panel.y_label,
        x,
        y,
        y_ticks_width,
    )
}

fn y_ticks(area: &Area, (y0, y1): (f64, f64)) -> Ticks {
    let h = area.dim_in_pixel().1;
    Ticks::new(y0, y1, (h / px(70) as u32).clamp(3, 8) as usize)
}

/// The width of the widest y tick label.
fn y_ticks_width(area: &Area, ticks: &Ticks) -> u32 {
    let font = TextStyle::from((FONT, TICK_SIZE).into_font());
    ticks
        .values
        .iter()
        .map(|&v| {
            area.estimate_text_size(&ticks.label(v), &font)
                .map_or(0, |s| s.0)
        })
        .max()
        .unwrap_or(0)
}

/// Titled axes over [x0, x1] x [y0, y1] with [`Ticks`] on both, the mesh drawn.
pub fn axes<'a, 'b>(
    area: &'a Area<'b>,
    title: &str,
    x_label: &str,
    y_label: &str,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    min_y_ticks_width: u32,
) -> anyhow::Result<Chart<'a, 'b>> {
    let w = area.dim_in_pixel().0;
    let xt = Ticks::new(x0, x1, (w / px(100) as u32).clamp(3, 10) as usize);
    let yt = y_ticks(area, (y0, y1));
    let tick_font = TextStyle::from((FONT, TICK_SIZE).into_font());
    let widest = y_ticks_width(area, &yt).max(min_y_ticks_width);
    let mut chart = ChartBuilder::on(area)
        .caption(math(title), (FONT, TITLE_SIZE))
        .margin(px(12))
        .margin_right(px(28))
        .x_label_area_size(px(48))
        .y_label_area_size(widest + px(36) as u32)
        .build_cartesian_2d(
            TickedAxis {
                linear: (x0..x1).into(),
                ticks: xt.values.clone(),
            },
            TickedAxis {
                linear: (y0..y1).into(),
                ticks: yt.values.clone(),
            },
        )?;
    chart
        .configure_mesh()
        .x_desc(math(x_label))
        .y_desc(math(y_label))
        .x_label_formatter(&|v| xt.label(*v))
        .y_label_formatter(&|v| yt.label(*v))
        .label_style(tick_font.clone())
        .axis_desc_style((FONT, AXIS_SIZE))
        .set_all_tick_mark_size(px(5))
        .bold_line_style(BLACK.mix(0.08).stroke_width(UNIT as u32))
        .light_line_style(WHITE.mix(0.0))
        .axis_style(BLACK.mix(0.8).stroke_width(UNIT as u32))
        .draw()?;
    Ok(chart)
}

/// Every point (SVG units) the panel's lines, marks and markers occupy, lines sampled at
/// 2 px or finer.
fn data_pixels(chart: &Chart, panel: &Panel) -> Vec<(i32, i32)> {
    let plot = chart.plotting_area();
    let ((px0, px1), (py0, py1)) = {
        let (x, y) = plot.get_pixel_range();
        ((x.start, x.end), (y.start, y.end))
    };
    let inside = |p: &(i32, i32)| (px0..=px1).contains(&p.0) && (py0..=py1).contains(&p.1);
    let mut out = vec![];
    let mut line = |a: (i32, i32), b: (i32, i32)| {
        let n = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) / px(2)).clamp(1, 4000);
        for k in 0..=n {
            let t = k as f64 / n as f64;
            let p = (
                (a.0 as f64 + t * (b.0 - a.0) as f64).round() as i32,
                (a.1 as f64 + t * (b.1 - a.1) as f64).round() as i32,
            );
            if inside(&p) {
                out.push(p);
            }
        }
    };
    for s in &panel.series {
        let pixels: Vec<Option<(i32, i32)>> = s
            .points
            .iter()
            .map(|&(x, y)| (x.is_finite() && y.is_finite()).then(|| chart.backend_coord(&(x, y))))
            .collect();
        for w in pixels.windows(2) {
            if let (Some(a), Some(b)) = (w[0], w[1]) {
                line(a, b);
            }
        }
        if let [Some(only)] = pixels[..] {
            line(only, only);
        }
    }
    let y_range = chart.y_range();
    for m in &panel.marks {
        line(
            chart.backend_coord(&(m.x, y_range.start)),
            chart.backend_coord(&(m.x, y_range.end)),
        );
    }
    // markers on the top (non-finite values) and bottom (failures) edges, with their size
    let top = y_range.end - 0.03 * (y_range.end - y_range.start);
    let bottom = y_range.start + 0.03 * (y_range.end - y_range.start);
    let mut marker = |x: f64, y: f64| {
        let (cx, cy) = chart.backend_coord(&(x, y));
        let r = px(6);
        line((cx - r, cy - r), (cx + r, cy + r));
        line((cx - r, cy + r), (cx + r, cy - r));
    };
    for s in &panel.series {
        for &(x, y) in &s.points {
            if x.is_finite() && !y.is_finite() {
                marker(x, top);
            }
        }
    }
    for &x in &panel.failures {
        marker(x, bottom);
    }
    out
}

fn draw_data(chart: &mut Chart, panel: &Panel) -> anyhow::Result<()> {
    let y_range = chart.y_range();
    for m in &panel.marks {
        let style = m.color.mix(0.85).stroke_width(LINE_WIDTH / 2 + 1);
        let (dash, gap) = Stroke::Dashed.pattern().expect("dashed");
        chart.draw_series(DashedLineSeries::new(
            vec![(m.x, y_range.start), (m.x, y_range.end)],
            dash,
            gap,
            style,
        ))?;
    }
    let span = y_range.end - y_range.start;
    let (top, bottom) = (y_range.end - 0.03 * span, y_range.start + 0.03 * span);
    for s in &panel.series {
        let style = s.color.stroke_width(LINE_WIDTH);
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
        for segment in segments.into_iter().filter(|p| !p.is_empty()) {
            match s.stroke.pattern() {
                None => chart.draw_series(LineSeries::new(segment, style))?,
                Some((dash, gap)) => {
                    chart.draw_series(DashedLineSeries::new(segment, dash, gap, style))?
                }
            };
        }
        chart.draw_series(
            non_finite
                .iter()
                .map(|&x| TriangleMarker::new((x, top), px(6), style.filled())),
        )?;
    }
    chart.draw_series(
        panel
            .failures
            .iter()
            .map(|&x| Cross::new((x, bottom), px(6), BLACK.stroke_width(px(2) as u32))),
    )?;
    Ok(())
}

pub fn plot_rect(chart: &Chart) -> Rect {
    let (x, y) = chart.plotting_area().get_pixel_range();
    Rect {
        x0: x.start,
        y0: y.start,
        x1: x.end,
        y1: y.end,
    }
}

/// One panel on `area`: the legend inside where it covers nothing, else in a band below the
/// plot (so that stacked panels keep their x axes aligned).
fn draw_panel(area: &Area, panel: &Panel, y_width: u32) -> anyhow::Result<PanelLayout> {
    let legend = legend_of(panel);
    if legend.entries.is_empty() {
        let mut chart = panel_axes(area, panel, y_width)?;
        draw_data(&mut chart, panel)?;
        let data = data_pixels(&chart, panel);
        return Ok(PanelLayout::new(
            &panel.title,
            plot_rect(&chart),
            None,
            "none",
            data,
        ));
    }
    let (w, h) = area.dim_in_pixel();
    // where the legend fits, from a dry run of the same axes at the same size
    let spot = {
        let mut scratch = String::new();
        let dry = SVGBackend::with_string(&mut scratch, (w, h)).into_drawing_area();
        let chart = panel_axes(&dry, panel, y_width)?;
        free_spot(
            plot_rect(&chart),
            legend.size(area, 1),
            &data_pixels(&chart, panel),
        )
    };
    let base = area.get_base_pixel();
    let (chart_area, columns) = match spot {
        Some(_) => (area.clone(), 1),
        None => {
            let columns = legend.columns_within(area, w as i32 - px(24));
            let band = legend.size(area, columns).1 + px(8);
            (area.split_vertically(h as i32 - band).0, columns)
        }
    };
    let mut chart = panel_axes(&chart_area, panel, y_width)?;
    draw_data(&mut chart, panel)?;
    let plot = plot_rect(&chart);
    let data = data_pixels(&chart, panel);
    let (at, place) = match spot {
        Some((name, at)) => ((at.0 + base.0, at.1 + base.1), format!("inside {name}")),
        None => {
            let (lw, lh) = legend.size(area, columns);
            (
                (base.0 + (w as i32 - lw) / 2, base.1 + h as i32 - lh - px(4)),
                "below the plot".to_string(),
            )
        }
    };
    let rect = legend.draw(area, at, columns)?;
    Ok(PanelLayout::new(
        &panel.title,
        plot,
        Some(rect),
        &place,
        data,
    ))
}

/// Draws the panels in a grid of `rows` x `cols` on `area`.
pub fn draw(
    area: &Area,
    rows: usize,
    cols: usize,
    panels: &[Panel],
) -> anyhow::Result<Vec<PanelLayout>> {
    let areas = area.split_evenly((rows, cols));
    // one width for every panel's y tick labels, so that the plots line up
    let y_width = areas
        .iter()
        .zip(panels)
        .map(|(a, p)| y_ticks_width(a, &y_ticks(a, bounds(p).1)))
        .max()
        .unwrap_or(0);
    areas
        .iter()
        .zip(panels)
        .map(|(a, p)| draw_panel(a, p, y_width))
        .collect()
}
