//! What a chart panel holds: its titles, its series, its marker lines and its failed abscissae.

use crate::figures::style::{GREY, Stroke};
use plotters::style::RGBColor;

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

/// A vertical marker line (an optimum, eps0, a figure's frequency).
pub struct Mark {
    pub x: f64,
    pub label: String,
    pub color: RGBColor,
}

pub struct Panel {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub series: Vec<Series>,
    pub marks: Vec<Mark>,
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
            marks: vec![],
            failures: vec![],
        }
    }

    /// A grey dashed marker line.
    pub fn mark(&mut self, x: f64, label: impl Into<String>) {
        self.mark_coloured(x, label, GREY);
    }

    pub fn mark_coloured(&mut self, x: f64, label: impl Into<String>, color: RGBColor) {
        self.marks.push(Mark {
            x,
            label: label.into(),
            color,
        });
    }
}
