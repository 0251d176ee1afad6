//! Legends: their entries, their layout in columns, and the inside spot where one covers no
//! plotted pixel.

use super::panel::Panel;
use crate::figures::render::{Area, Rect};
use crate::figures::style::BLACK;
use crate::figures::style::*;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

/// What a legend entry shows beside its label.
#[derive(Clone, Copy, Debug)]
pub enum Swatch {
    Line(RGBColor, Stroke),
    Fill(RGBColor),
    Cross(RGBColor),
    Circle(RGBColor),
    Triangle(RGBColor),
}

/// Legend entries in one or more columns, drawn in SVG pixels.
pub struct Legend {
    pub entries: Vec<(Swatch, String)>,
}

const LEGEND_PAD: i32 = px(8);
/// Long enough to show two periods of the longest dash.
const SWATCH_WIDTH: i32 = px(40);
const COLUMN_GAP: i32 = px(18);

impl Legend {
    /// The labels are set with [`math`].
    pub fn new(entries: Vec<(Swatch, String)>) -> Self {
        Legend {
            entries: entries.into_iter().map(|(s, l)| (s, math(&l))).collect(),
        }
    }

    fn row_height() -> i32 {
        (LEGEND_SIZE * 1.45).round() as i32
    }

    fn label_widths(&self, area: &Area) -> Vec<i32> {
        let font = TextStyle::from((FONT, LEGEND_SIZE).into_font());
        self.entries
            .iter()
            .map(|(_, l)| area.estimate_text_size(l, &font).map_or(0, |s| s.0 as i32))
            .collect()
    }

    /// Width and height of the box with `columns` columns.
    pub fn size(&self, area: &Area, columns: usize) -> (i32, i32) {
        let widths = self.label_widths(area);
        let rows = self.entries.len().div_ceil(columns.max(1));
        let column_width = widths.iter().copied().max().unwrap_or(0) + SWATCH_WIDTH + px(8);
        (
            2 * LEGEND_PAD + columns as i32 * column_width + (columns as i32 - 1) * COLUMN_GAP,
            2 * LEGEND_PAD + rows as i32 * Self::row_height() - px(4),
        )
    }

    /// The most columns (up to one per entry) whose box fits `width`.
    pub fn columns_within(&self, area: &Area, width: i32) -> usize {
        (1..=self.entries.len().max(1))
            .rev()
            .find(|&c| self.size(area, c).0 <= width)
            .unwrap_or(1)
    }

    /// Draws the box with its top left at `at` (absolute SVG pixels); returns the box.
    pub fn draw(&self, area: &Area, at: (i32, i32), columns: usize) -> anyhow::Result<Rect> {
        let (w, h) = self.size(area, columns);
        let rect = Rect {
            x0: at.0,
            y0: at.1,
            x1: at.0 + w,
            y1: at.1 + h,
        };
        let base = area.get_base_pixel();
        let local = |(x, y): (i32, i32)| (x - base.0, y - base.1);
        area.draw(&Rectangle::new(
            [local((rect.x0, rect.y0)), local((rect.x1, rect.y1))],
            WHITE.filled(),
        ))?;
        area.draw(&Rectangle::new(
            [local((rect.x0, rect.y0)), local((rect.x1, rect.y1))],
            BLACK.mix(0.35).stroke_width(UNIT as u32),
        ))?;
        let rows = self.entries.len().div_ceil(columns.max(1));
        let column_width =
            (w - 2 * LEGEND_PAD - (columns as i32 - 1) * COLUMN_GAP) / columns as i32;
        let font = TextStyle::from((FONT, LEGEND_SIZE).into_font());
        for (k, (swatch, label)) in self.entries.iter().enumerate() {
            let (col, row) = ((k / rows) as i32, (k % rows) as i32);
            let x = rect.x0 + LEGEND_PAD + col * (column_width + COLUMN_GAP);
            let y =
                rect.y0 + LEGEND_PAD + row * Self::row_height() + Self::row_height() / 2 - px(2);
            let (sx, sy) = local((x, y));
            match *swatch {
                Swatch::Line(color, stroke) => {
                    let style = color.stroke_width(LINE_WIDTH);
                    let (dash, gap) = stroke.pattern().unwrap_or((SWATCH_WIDTH as u32, 1));
                    area.draw(&DashedPathElement::new(
                        vec![(sx, sy), (sx + SWATCH_WIDTH, sy)],
                        dash,
                        gap,
                        style,
                    ))?;
                }
                Swatch::Fill(color) => area.draw(&Rectangle::new(
                    [
                        (sx + px(8), sy - px(7)),
                        (sx + SWATCH_WIDTH - px(8), sy + px(7)),
                    ],
                    color.filled(),
                ))?,
                Swatch::Cross(color) => area.draw(&Cross::new(
                    (sx + SWATCH_WIDTH / 2, sy),
                    px(6),
                    color.stroke_width(px(2) as u32),
                ))?,
                Swatch::Circle(color) => area.draw(&Circle::new(
                    (sx + SWATCH_WIDTH / 2, sy),
                    px(6),
                    color.stroke_width(px(2) as u32),
                ))?,
                Swatch::Triangle(color) => area.draw(&TriangleMarker::new(
                    (sx + SWATCH_WIDTH / 2, sy),
                    px(6),
                    color.filled(),
                ))?,
            }
            area.draw(&Text::new(
                label.as_str(),
                (sx + SWATCH_WIDTH + px(8), sy),
                font.clone().pos(plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Left,
                    plotters::style::text_anchor::VPos::Center,
                )),
            ))?;
        }
        Ok(rect)
    }
}

/// The legend entries of a panel, in drawing order.
pub(super) fn legend_of(panel: &Panel) -> Legend {
    let mut entries = vec![];
    for s in panel.series.iter().filter(|s| !s.label.is_empty()) {
        entries.push((Swatch::Line(s.color, s.stroke), s.label.clone()));
    }
    for s in &panel.series {
        let n = s.points.iter().filter(|p| !p.1.is_finite()).count();
        if n > 0 && !s.label.is_empty() {
            entries.push((
                Swatch::Triangle(s.color),
                format!("{}: non-finite value ({n})", s.label),
            ));
        }
    }
    for m in &panel.marks {
        entries.push((Swatch::Line(m.color, Stroke::Dashed), m.label.clone()));
    }
    if !panel.failures.is_empty() {
        entries.push((
            Swatch::Cross(BLACK),
            format!("failed or not converged ({})", panel.failures.len()),
        ));
    }
    Legend::new(entries)
}

/// Inside spots tried for a legend, in order of preference.
const INSIDE: [(&str, f64, f64); 8] = [
    ("upper right", 1.0, 0.0),
    ("upper left", 0.0, 0.0),
    ("lower right", 1.0, 1.0),
    ("lower left", 0.0, 1.0),
    ("upper centre", 0.5, 0.0),
    ("lower centre", 0.5, 1.0),
    ("middle right", 1.0, 0.5),
    ("middle left", 0.0, 0.5),
];

/// The first inside spot whose box covers no plotted pixel: (name, top left).
pub(super) fn free_spot(
    plot: Rect,
    (w, h): (i32, i32),
    data: &[(i32, i32)],
) -> Option<(&'static str, (i32, i32))> {
    const INSET: i32 = px(8);
    let (free_w, free_h) = (
        plot.x1 - plot.x0 - 2 * INSET - w,
        plot.y1 - plot.y0 - 2 * INSET - h,
    );
    if free_w < 0 || free_h < 0 {
        return None;
    }
    INSIDE.iter().find_map(|&(name, fx, fy)| {
        let at = (
            plot.x0 + INSET + (fx * free_w as f64) as i32,
            plot.y0 + INSET + (fy * free_h as f64) as i32,
        );
        let rect = Rect {
            x0: at.0 - px(2),
            y0: at.1 - px(2),
            x1: at.0 + w + px(2),
            y1: at.1 + h + px(2),
        };
        (crate::figures::render::covered(&rect, data) == 0).then_some((name, at))
    })
}
