//! A continuation's header and branch as text (`twistcar continue`).

use super::*;

/// " unit" after a value of `parameter`, nothing for a pure number.
fn unit_suffix(parameter: crate::simulation::continuation::Parameter) -> String {
    match parameter.unit() {
        "1" => String::new(),
        u => format!(" {u}"),
    }
}

/// The run header of a continuation: the followed parameter's range in place of its value.
pub fn continuation_header(
    vehicle: &crate::simulation::noskid::Vehicle,
    friction: &crate::simulation::hybrid::Friction,
    tolerances: Option<crate::simulation::integrator::Tolerances>,
    parameter: crate::simulation::continuation::Parameter,
    range: [f64; 2],
) -> String {
    use crate::simulation::continuation::Parameter;
    let unit = unit_suffix(parameter);
    let followed = format!(
        "{} followed from {} to {}{unit}",
        parameter.name(),
        human(range[0]),
        human(range[1]),
    );
    let mut out = String::new();
    for line in run_header(vehicle, Some(friction), tolerances).lines() {
        if parameter == Parameter::Omega && line.starts_with("input") {
            out += &format!("{}, {followed}\n", input_without_omega(&vehicle.steering));
        } else {
            out += line;
            out.push('\n');
        }
    }
    if parameter != Parameter::Omega {
        out += &format!("continuation: {followed} (its value above is the start)\n");
    }
    out
}

/// A followed branch of `twistcar continue`: its extent, stability and bifurcations.
pub fn branch_text(
    parameter: crate::simulation::continuation::Parameter,
    branch: &crate::simulation::continuation::Branch,
) -> String {
    let name = parameter.name();
    let unit = unit_suffix(parameter);
    let (first, last) = (
        branch.points.first().expect("a branch has its first point"),
        branch.points.last().expect("a branch has its first point"),
    );
    let mut out = format!(
        "branch through {}: {} points from {name} = {} to {}{unit}{}\n",
        branch.seed,
        branch.points.len(),
        first.parameter,
        last.parameter,
        branch
            .stopped
            .as_ref()
            .map_or(String::new(), |why| format!(" (stopped {why})"))
    );
    let unstable = branch.points.iter().filter(|p| !p.stable()).count();
    let largest = branch
        .points
        .iter()
        .map(|p| p.stability.largest_modulus)
        .fold(0.0, f64::max);
    out += &if unstable == 0 {
        format!("stable at every point (largest |mu| along the branch {largest:.6})\n")
    } else {
        format!(
            "{unstable} of {} points not stable (largest |mu| {largest:.6})\n",
            branch.points.len()
        )
    };
    out += &format!("{} bifurcations:\n", branch.bifurcations.len());
    for b in &branch.bifurcations {
        out += &format!(
            "  {} at {name} = {:.10}{unit} (bracket width {:.1e}{}), largest |mu| {:.6} -> {:.6}\n    {}\n -> {}\n",
            b.kind.name(),
            b.parameter,
            b.bracket[1] - b.bracket[0],
            if b.located {
                ""
            } else {
                ", not located to the tolerance"
            },
            b.largest_modulus[0],
            b.largest_modulus[1],
            b.sequence_before,
            b.sequence_after
        );
        if let Some(note) = &b.note {
            out += &format!("    note: {note}\n");
        }
    }
    out
}
