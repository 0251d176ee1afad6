//! The bifurcation diagram of `twistcar continue` and of `figures`: S, Delta theta and the
//! largest Floquet multiplier's modulus along followed branches, stable parts solid and
//! unstable parts dashed, each located bifurcation marked and labelled by its kind.

use super::plot::{Panel, Series};
use super::style::Stroke;
use crate::results::branch::{Branch, BranchPoint, BranchRequest, Parameter, Verdict};
use crate::results::section5::{SECTION5_SWEEP, Section5, section5_vehicle};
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

/// Three panels: S, Delta theta and the largest multiplier modulus against the parameter.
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
            "(c) largest Floquet multiplier modulus (stable below 1)",
            "largest modulus",
            |p| p.stability.largest_modulus,
        ),
    ];
    let [a, b, mut c] = quantities.map(|(title, y_label, value)| {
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
    });
    // the next multiplier, where the section has a second free direction
    for d in drawn {
        let second = d
            .branch
            .points
            .iter()
            .map(|p| {
                let m = p.stability.multipliers.get(1);
                (p.parameter, m.map_or(f64::NAN, |m| m.modulus))
            })
            .collect();
        c.series.push(Series::new(
            format!("{}, second multiplier modulus", d.name),
            second,
            d.color,
            Stroke::Dotted,
        ));
    }
    c.title = "(c) moduli of the two largest Floquet multipliers (stable below 1)".into();
    [a, b, c]
}

/// The bifurcation diagram of Section 5 for both normal-force variants (`bifurcation.*`) with
/// each branch's points beside it (`bifurcation_<variant>.csv`). A variant whose branch could
/// not be followed is named in the subtitle instead of drawn.
pub fn section5_bifurcation(out: &mut super::render::Output, s5: &Section5) -> anyhow::Result<()> {
    let mut drawn = vec![];
    let mut missing = vec![];
    for (k, v) in s5.variants().into_iter().enumerate() {
        match &v.branch {
            Ok(branch) => {
                let (min, max, _) = SECTION5_SWEEP;
                let (vehicle, friction) = section5_vehicle(min, v.normal_forces);
                let request = BranchRequest {
                    vehicle,
                    friction,
                    parameter: Parameter::Omega,
                    from: min,
                    to: max,
                };
                let inputs = crate::output::inputs::branch_inputs(&request, &branch.settings);
                out.table(
                    &format!("bifurcation_{}.csv", v.normal_forces.name()),
                    &crate::output::tables::branch(Parameter::Omega),
                    &branch.points,
                    inputs,
                )?;
                drawn.push(Drawn {
                    name: v.normal_forces.name(),
                    branch,
                    color: super::plot::PALETTE[k],
                });
            }
            Err(e) => missing.push(format!("{}: no branch ({e})", v.normal_forces.name())),
        }
    }
    let panels = branch_panels(&drawn, Parameter::Omega);
    let mut subtitle = format!(
        "Section 5's robot, phi = {} cos(omega t): the branch through the motion reached from rest at omega = {} rad/s, followed to {} rad/s by pseudo-arclength continuation; normal forces: vector and printed",
        super::style::significant(crate::params::Preset::RobotHybrid.input().eps, 4),
        SECTION5_SWEEP.0,
        SECTION5_SWEEP.1,
    );
    for m in &missing {
        subtitle += &format!("; {m}");
    }
    out.figure("bifurcation", (1000, 1500), &subtitle, |area| {
        super::plot::draw(area, 3, 1, &panels)
    })
}
