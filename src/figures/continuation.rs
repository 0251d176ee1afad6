//! The bifurcation diagram of `twistcar continue` and of `figures`: S, Delta theta and the
//! largest Floquet multiplier's modulus along followed branches, stable parts solid and
//! unstable parts dashed, each located bifurcation marked and labelled by its kind.

use super::plot::{Panel, Series};
use super::style::Stroke;
use crate::simulation::continuation::{Branch, BranchPoint, Parameter};
use crate::simulation::floquet::body_frame::Verdict;
use plotters::style::RGBColor;

/// One branch to draw, with its name in the legend and its colour.
pub struct Drawn<'a> {
    pub name: &'a str,
    pub branch: &'a Branch,
    pub color: RGBColor,
}

/// The points of `value` along the branch where the verdict is (or is not) stable; NaN breaks
/// the line elsewhere, so that each part is drawn in its own style.
fn split(branch: &Branch, value: fn(&BranchPoint) -> f64, stable: bool) -> Vec<(f64, f64)> {
    branch
        .points
        .iter()
        .map(|p| {
            let keep = (p.stability.verdict == Verdict::Stable) == stable;
            (p.parameter, if keep { value(p) } else { f64::NAN })
        })
        .collect()
}

/// Three panels: S, Delta theta and the largest |mu| against the parameter.
pub fn branch_panels(drawn: &[Drawn], parameter: Parameter) -> [Panel; 3] {
    let x_label = format!("{} [{}]", parameter.name(), parameter.unit());
    type Quantity = (&'static str, &'static str, fn(&BranchPoint) -> f64);
    let quantities: [Quantity; 3] = [
        (
            "(a) displacement per cycle S along the branch",
            "S [m]",
            |p| p.distance_per_cycle,
        ),
        (
            "(b) Delta theta = max theta − min theta over the period",
            "Delta theta [deg]",
            |p| p.delta_theta_deg,
        ),
        (
            "(c) largest Floquet multiplier |mu| (stable below 1)",
            "|mu|",
            |p| p.stability.largest_modulus,
        ),
    ];
    quantities.map(|(title, y_label, value)| {
        let mut panel = Panel::new(title, x_label.clone(), y_label);
        for d in drawn {
            for (stable, stroke, kind) in [
                (true, Stroke::Solid, "stable"),
                (false, Stroke::Dashed, "unstable"),
            ] {
                let points = split(d.branch, value, stable);
                if points.iter().any(|p| p.1.is_finite()) {
                    panel.series.push(Series::new(
                        format!("{}, {kind}", d.name),
                        points,
                        d.color,
                        stroke,
                    ));
                }
            }
            for b in &d.branch.bifurcations {
                let label = format!(
                    "{}{} at {:.4}",
                    b.kind.name(),
                    if b.located { "" } else { " (bracketed only)" },
                    b.parameter
                );
                panel.mark_coloured(b.parameter, label, d.color);
            }
        }
        panel
    })
}
