//! The vehicle drawn with its parameters and conventions (`figures/vehicle.svg`, `.png`), at
//! the Section 2 robot's proportions, with the drawn points in `vehicle.json`.
//!
//! The geometry is the model's (Section 1, eq 1-3; `derivation::lagrangian`): e1 = (cos theta,
//! sin theta) points from the rear axle p1 along link 1 to the joint, p1 = c1 - b1 e1, joint =
//! p1 + l1 e1; link 2 has heading theta + phi, e2 = (cos(theta + phi), sin(theta + phi)) points
//! from the front axle p2 to the joint, p2 = joint - l2 e2, c2 = joint - (l2 - b2) e2. So
//! phi = pi is the straight vehicle (e2 = -e1) and phi = 0 the folded one (link 2 lies back
//! along link 1). v1 = p1' . e1 is positive when the rear axle moves towards the joint.
//! `tests/figures.rs` checks these positions against the generated kinetic energy and no-skid
//! rows.

use super::render::{Area, Output, PanelLayout};
use super::style::{BLACK, FONT, GREY, PALETTE, math, px};
use crate::params::Physical;
use plotters::prelude::*;

type Point = [f64; 2];

/// The drawn points, m, in the plane.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct VehiclePoints {
    pub p1: Point,
    pub c1: Point,
    pub joint: Point,
    pub c2: Point,
    pub p2: Point,
    pub e1: Point,
    pub e2: Point,
}

/// The points of vehicle `p` with the rear axle at the origin, heading theta, steering phi.
pub fn points(p: &Physical, theta: f64, phi: f64) -> VehiclePoints {
    let e1 = [theta.cos(), theta.sin()];
    let e2 = [(theta + phi).cos(), (theta + phi).sin()];
    let along = |from: Point, e: Point, s: f64| [from[0] + s * e[0], from[1] + s * e[1]];
    let p1 = [0.0, 0.0];
    let joint = along(p1, e1, p.l1);
    VehiclePoints {
        p1,
        c1: along(p1, e1, p.b1),
        joint,
        c2: along(joint, e2, -(p.l2 - p.b2)),
        p2: along(joint, e2, -p.l2),
        e1,
        e2,
    }
}

/// The pose drawn: link 1 a little above the x axis, link 2 bent off straight so that phi
/// and theta can be read.
pub const DRAWN_THETA: f64 = 0.3;
pub const DRAWN_PHI: f64 = 2.5;

pub fn vehicle_drawing(out: &mut Output, p: &Physical, half_track: f64) -> anyhow::Result<()> {
    let drawn = points(p, DRAWN_THETA, DRAWN_PHI);
    out.json(
        "vehicle.json",
        &crate::output::inputs::figures::vehicle_drawing(
            p,
            half_track,
            (DRAWN_THETA, DRAWN_PHI),
            &drawn,
            &CONVENTIONS,
        ),
    )?;
    out.figure(
        "vehicle",
        (1000, 640),
        "The Twistcar's parameters and conventions, drawn at the Section 2 robot's proportions (theta = 0.3, phi = 2.5 rad)",
        |area| draw(area, &drawn, p, half_track),
    )
}

/// The conventions, one sentence each, as the drawing and the README state them.
pub const CONVENTIONS: [&str; 6] = [
    "link 1 (rear) runs from the rear axle p1 to the joint, length l1; link 2 (front) from the front axle p2 to the joint, length l2 < l1",
    "b1 is measured from the rear axle p1 to link 1's centre of mass c1, b2 from the front axle p2 to c2",
    "e1 points from p1 towards the joint; e2 from p2 towards the joint; theta is link 1's heading, link 2's is theta + phi",
    "phi = pi: the links in a straight line (e2 = -e1); phi = 0: folded, link 2 lying back along link 1 (e2 = e1)",
    "v1 = p1' . e1 > 0: the rear axle moves towards the joint; v (eq 13) is the body-frame velocity the reduction integrates",
    "the input phi(t) = phi0 + eps sin(omega t) (or eps cos, Section 5); the series are about phi0 = 0 or pi",
];

/// The drawing's area in world coordinates (m, y up), with the strokes it draws in.
struct Canvas<'a, 'b> {
    area: &'a Area<'b>,
    origin: Point,
    top: f64,
    scale: f64,
    height: f64,
}

impl Canvas<'_, '_> {
    fn at(&self, q: Point) -> (i32, i32) {
        (
            ((q[0] - self.origin[0]) * self.scale) as i32,
            ((self.top - q[1]) * self.scale + self.height * 0.02) as i32,
        )
    }

    fn font(size: f64, colour: &'static RGBColor) -> TextStyle<'static> {
        TextStyle::from((FONT, size * super::style::UNIT as f64).into_font()).color(colour)
    }

    fn label(
        &self,
        text: &str,
        q: Point,
        size: f64,
        colour: &'static RGBColor,
    ) -> anyhow::Result<()> {
        self.area
            .draw(&Text::new(math(text), self.at(q), Self::font(size, colour)))?;
        Ok(())
    }

    fn line(&self, points: &[Point], style: ShapeStyle) -> anyhow::Result<()> {
        let drawn: Vec<(i32, i32)> = points.iter().map(|&q| self.at(q)).collect();
        self.area.draw(&PathElement::new(drawn, style))?;
        Ok(())
    }

    fn arrow(&self, from: Point, e: Point, length: f64, colour: RGBColor) -> anyhow::Result<()> {
        let style = ShapeStyle::from(&colour).stroke_width(px(3) as u32);
        let tip = plus(from, e, length);
        let back = plus(tip, e, -0.016);
        self.line(&[from, tip], style)?;
        self.area.draw(&Polygon::new(
            vec![
                self.at(tip),
                self.at(plus(back, perp(e), 0.007)),
                self.at(plus(back, perp(e), -0.007)),
            ],
            colour.filled(),
        ))?;
        Ok(())
    }

    /// An arc about `centre` from angle `from` to `to`.
    fn arc(
        &self,
        centre: Point,
        radius: f64,
        from: f64,
        to: f64,
        style: ShapeStyle,
    ) -> anyhow::Result<()> {
        let points: Vec<Point> = (0..=40)
            .map(|k| {
                let a = from + (to - from) * k as f64 / 40.0;
                [centre[0] + radius * a.cos(), centre[1] + radius * a.sin()]
            })
            .collect();
        self.line(&points, style)
    }
}

fn plus(a: Point, b: Point, s: f64) -> Point {
    [a[0] + s * b[0], a[1] + s * b[1]]
}

fn perp(e: Point) -> Point {
    [-e[1], e[0]]
}

fn link_style() -> ShapeStyle {
    ShapeStyle::from(&BLACK).stroke_width(px(4) as u32)
}

fn thin_style() -> ShapeStyle {
    ShapeStyle::from(&GREY).stroke_width(px(1) as u32)
}

fn draw(
    area: &Area,
    v: &VehiclePoints,
    p: &Physical,
    half_track: f64,
) -> anyhow::Result<Vec<PanelLayout>> {
    let (width, height) = area.dim_in_pixel();
    // world (m) to drawing units: the vehicle's extent plus a margin, y up
    let xs = [v.p1[0], v.joint[0], v.p2[0]];
    let ys = [v.p1[1], v.joint[1], v.p2[1]];
    let (x0, x1) = (min(&xs) - 0.12, max(&xs) + 0.08);
    let (y0, y1) = (min(&ys) - 0.12, max(&ys) + 0.1);
    let canvas = Canvas {
        area,
        origin: [x0, y0],
        top: y1,
        scale: (width as f64 / (x1 - x0)).min(height as f64 * 0.8 / (y1 - y0)),
        height: height as f64,
    };
    draw_heading(&canvas, v, (x0, x1))?;
    draw_links(&canvas, v, half_track)?;
    draw_lengths(&canvas, v, p)?;
    draw_directions(&canvas, v, half_track)?;
    draw_conventions(&canvas)?;
    Ok(vec![])
}

/// The x axis and link 1's heading theta.
fn draw_heading(c: &Canvas, v: &VehiclePoints, (x0, x1): (f64, f64)) -> anyhow::Result<()> {
    c.line(&[[x0 + 0.02, 0.0], [x1 - 0.02, 0.0]], thin_style())?;
    c.label("x", [x1 - 0.05, -0.03], 15.0, &GREY)?;
    c.arc(v.p1, 0.09, 0.0, DRAWN_THETA, thin_style())?;
    c.label("theta", [v.p1[0] + 0.1, v.p1[1] + 0.005], 15.0, &GREY)
}

/// The links, the axles with their wheels, the joint and the centres of mass.
fn draw_links(c: &Canvas, v: &VehiclePoints, half_track: f64) -> anyhow::Result<()> {
    let wheel = ShapeStyle::from(&BLACK).stroke_width(px(9) as u32);
    c.line(&[v.p1, v.joint], link_style())?;
    c.line(&[v.p2, v.joint], link_style())?;
    for (axle, e, name) in [
        (v.p1, v.e1, "p1 (rear axle)"),
        (v.p2, v.e2, "p2 (front axle)"),
    ] {
        let (a, b) = (
            plus(axle, perp(e), half_track),
            plus(axle, perp(e), -half_track),
        );
        c.line(&[a, b], link_style())?;
        for w in [a, b] {
            c.line(&[plus(w, e, -0.03), plus(w, e, 0.03)], wheel)?;
        }
        // named beside its lower wheel, clear of the length labels
        let lower = if a[1] < b[1] { a } else { b };
        c.label(name, plus(lower, e, 0.045), 15.0, &BLACK)?;
    }
    c.area
        .draw(&Circle::new(c.at(v.joint), px(6), BLACK.filled()))?;
    c.label("joint", plus(v.joint, [0.0, 1.0], 0.03), 15.0, &BLACK)?;
    for (centre, name) in [(v.c1, "c1"), (v.c2, "c2")] {
        c.area
            .draw(&Circle::new(c.at(centre), px(6), PALETTE[1].filled()))?;
        c.label(name, plus(centre, [0.0, 1.0], 0.035), 15.0, &PALETTE[1])?;
    }
    Ok(())
}

/// The lengths: l along each link on one side, b on the other.
fn draw_lengths(c: &Canvas, v: &VehiclePoints, p: &Physical) -> anyhow::Result<()> {
    for (from, to, name, offset) in [
        (v.p1, v.joint, format!("l1 = {} m", p.l1), 0.05),
        (v.p1, v.c1, format!("b1 = {} m", p.b1), -0.06),
        (v.p2, v.joint, format!("l2 = {} m", p.l2), -0.06),
        (v.p2, v.c2, format!("b2 = {} m", p.b2), 0.05),
    ] {
        let e = [to[0] - from[0], to[1] - from[1]];
        let n = (e[0] * e[0] + e[1] * e[1]).sqrt();
        let s = plus([0.0, 0.0], perp([e[0] / n, e[1] / n]), offset);
        c.line(&[plus(from, s, 1.0), plus(to, s, 1.0)], thin_style())?;
        let mid = [
            0.5 * (from[0] + to[0]) + s[0],
            0.5 * (from[1] + to[1]) + s[1],
        ];
        c.label(&name, plus(mid, s, 0.4), 14.0, &GREY)?;
    }
    Ok(())
}

/// e1 and e2, the steering angle phi between them at the joint, and the sign of v1.
fn draw_directions(c: &Canvas, v: &VehiclePoints, half_track: f64) -> anyhow::Result<()> {
    for (axle, e, name) in [(v.p1, v.e1, "e1"), (v.p2, v.e2, "e2")] {
        c.arrow(axle, e, 0.08, PALETTE[0])?;
        c.label(
            name,
            plus(plus(axle, e, 0.06), perp(e), 0.025),
            15.0,
            &PALETTE[0],
        )?;
    }
    c.arrow(v.joint, v.e1, 0.07, PALETTE[2])?;
    c.arrow(v.joint, v.e2, 0.07, PALETTE[2])?;
    c.arc(
        v.joint,
        0.045,
        DRAWN_THETA,
        DRAWN_THETA + DRAWN_PHI,
        ShapeStyle::from(&PALETTE[2]).stroke_width(px(2) as u32),
    )?;
    c.label(
        "phi (from e1 to e2)",
        plus(v.joint, [0.3, 1.0], 0.06),
        15.0,
        &PALETTE[2],
    )?;
    c.arrow(
        plus(v.p1, perp(v.e1), half_track + 0.04),
        v.e1,
        0.1,
        PALETTE[3],
    )?;
    c.label(
        "v1 > 0",
        plus(plus(v.p1, perp(v.e1), half_track + 0.07), v.e1, 0.02),
        15.0,
        &PALETTE[3],
    )
}

/// The conventions, in two lines under the drawing.
fn draw_conventions(c: &Canvas) -> anyhow::Result<()> {
    let line_height = 17.0 * 1.4 * super::style::UNIT as f64;
    for (k, text) in [
        "phi = pi: straight (e2 = -e1); phi = 0: folded (link 2 back along link 1, e2 = e1)",
        "b1, b2 from each link's own axle; l1 > l2; v1 = p1' . e1 > 0 towards the joint",
    ]
    .iter()
    .enumerate()
    {
        c.area.draw(&Text::new(
            math(text),
            (px(12), (c.height * 0.86 + k as f64 * line_height) as i32),
            Canvas::font(16.0, &BLACK),
        ))?;
    }
    Ok(())
}

fn min(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::INFINITY, f64::min)
}

fn max(v: &[f64]) -> f64 {
    v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}
