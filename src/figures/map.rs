//! The reversal-region map as a picture.

use super::plot::register_font;
use crate::asymptotics::reversal::ReversalMap;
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
    let s = &map.spec;
    let root = BitMapBackend::new(path, (900, 760)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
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
            let (x, y, a2, a4) = map.cells[j * s.nx + i];
            let color = if a2 * a4 < 0.0 {
                REVERSAL
            } else if a2 > 0.0 {
                BOTH_POSITIVE
            } else {
                BOTH_NEGATIVE
            };
            let (hx, hy) = (0.5 * dx * sx as f64, 0.5 * dy * sy as f64);
            let (x0, y0) = (x - 0.5 * dx, y - 0.5 * dy);
            rects.push(Rectangle::new(
                [(x0, y0), (x0 + 2.0 * hx, y0 + 2.0 * hy)],
                color.filled(),
            ));
        }
    }
    chart.draw_series(rects)?;
    for (label, color) in [
        ("a2 > 0, a4 > 0", BOTH_POSITIVE),
        ("a2 < 0, a4 < 0", BOTH_NEGATIVE),
        ("a2 a4 < 0: reversal with amplitude", REVERSAL),
    ] {
        chart
            .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())?
            .label(label)
            .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 16, y + 6)], color.filled()));
    }
    let marks = [
        PALETTE_MARK[0],
        PALETTE_MARK[1],
        PALETTE_MARK[2],
        PALETTE_MARK[3],
    ];
    for (k, (x, y, label)) in markers.iter().enumerate() {
        let c = marks[k % marks.len()];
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
    root.present()?;
    Ok(())
}

const PALETTE_MARK: [RGBColor; 4] = [
    RGBColor(214, 39, 40),
    RGBColor(31, 119, 180),
    RGBColor(0, 0, 0),
    RGBColor(44, 160, 44),
];
