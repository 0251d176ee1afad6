//! The inputs behind each output, for JSON results and CSV sidecars: numbers exact, angles also
//! named for people.

pub mod figures;

use crate::asymptotics::exact::ExactMapKind;
use crate::asymptotics::reversal::MapSpec;

/// What a run used, for JSON outputs and CSV sidecars: the vehicle in SI units and in the
/// nondimensional parameters of eq (10), the steering input, the contact model (hybrid runs) and
/// the tolerances. Numbers are exact; `phi0_label` names the angle for people.
pub fn run_inputs(
    vehicle: &crate::simulation::noskid::Vehicle,
    friction: Option<&crate::simulation::hybrid::Friction>,
    tolerances: Option<crate::simulation::integrator::Tolerances>,
) -> serde_json::Value {
    let s = &vehicle.steering;
    let mut value = serde_json::json!({
        "vehicle_si": vehicle.p,
        "nondimensional": vehicle.p.nondimensional(),
        "steering": {
            "phi0": s.phi0,
            "phi0_label": super::text::phi0_label(s.phi0),
            "eps": s.eps,
            "omega": s.omega,
            "phase": s.phase,
            "input": match s.phase {
                crate::simulation::input::Phase::Sin => "phi = phi0 + eps sin(omega t)",
                crate::simulation::input::Phase::Cos => "phi = phi0 + eps cos(omega t)",
            },
            "links_fold": s.links_fold(),
            "links_fold_meaning": super::text::LINKS_FOLD,
        },
        "contact": friction,
        "tolerances": tolerances.map(|t| serde_json::json!({"rtol": t.rtol, "atol": t.atol})),
        "units": "SI: m, kg, kg m^2, rad, rad/s, s; contact: mu (1), d (m), gravity (m/s^2)",
    });
    // only a resisted run records its resistance: the ideal model's files stay as they were
    if !vehicle.rolling.is_none() {
        value["rolling"] = rolling(&vehicle.rolling, &vehicle.p, s.omega);
    }
    value
}

/// The rolling resistance, SI and nondimensional.
pub fn rolling(
    r: &crate::params::Rolling,
    p: &crate::params::Physical,
    omega: f64,
) -> serde_json::Value {
    serde_json::json!({
        "si": r,
        "nondimensional": r.nondimensional(p, omega),
        "units": "k_i N s/m, d_i m; rho_i = k_i/(m1 omega), delta_i = d_i/l1",
    })
}

/// The inputs of a sweep over `frequencies` (rad/s): the run's inputs with omega swept and the
/// runs' tolerances.
pub fn sweep_inputs(
    vehicle: &crate::simulation::noskid::Vehicle,
    friction: &crate::simulation::hybrid::Friction,
    frequencies: &[f64],
    tolerances: crate::simulation::integrator::Tolerances,
) -> serde_json::Value {
    let mut inputs = run_inputs(vehicle, Some(friction), Some(tolerances));
    inputs["steering"]["omega"] = serde_json::json!({ "swept": frequencies });
    if let Some(rolling) = inputs.get_mut("rolling") {
        rolling["nondimensional"] =
            "rho_i = k_i/(m1 omega) and delta_i = d_i/l1 at each swept omega: rho_i varies along the sweep"
                .into();
    }
    inputs
}

/// A map's fixed parameters, expansion point, velocity and grid.
pub fn map(spec: &MapSpec) -> serde_json::Value {
    serde_json::json!({
        "fixed_parameters": spec.base,
        "phi0": spec.phi0.radians(),
        "phi0_label": spec.phi0.to_string(),
        "velocity": spec.velocity,
        "x": {"parameter": spec.x.name(), "range": [spec.x_range.0, spec.x_range.1], "cells": spec.nx},
        "y": {"parameter": spec.y.name(), "range": [spec.y_range.0, spec.y_range.1], "cells": spec.ny},
    })
}

/// What an exact map computed per cell: the sign at one amplitude or the first reversal.
pub fn exact_kind(kind: Option<ExactMapKind>) -> serde_json::Value {
    match kind {
        None => serde_json::Value::Null,
        Some(ExactMapKind::SignAt(eps)) => serde_json::json!({"sign_at_eps": eps}),
        Some(ExactMapKind::Reversal { eps_max, scan }) => {
            serde_json::json!({"reversal_eps_max": eps_max, "scan": scan})
        }
        Some(ExactMapKind::SteadyAt { eps, resistance }) => serde_json::json!({
            "steady_at_eps": eps,
            "rolling_nondimensional": resistance,
            "rolling_units": "rho_i = k_i/(m1 omega), delta_i = d_i/l1",
        }),
    }
}

/// A map's markers (x, y, label).
pub fn markers(markers: &[(f64, f64, String)]) -> serde_json::Value {
    markers
        .iter()
        .map(|(x, y, label)| serde_json::json!({"x": x, "y": y, "label": label}))
        .collect()
}

/// A continuation's own inputs, for its sidecars and JSON.
pub fn continuation_inputs(
    parameter: crate::simulation::continuation::Parameter,
    from: f64,
    to: f64,
    settings: &crate::simulation::continuation::Settings,
) -> serde_json::Value {
    serde_json::json!({
        "parameter": parameter,
        "from": from,
        "to": to,
        "settings": settings,
    })
}

/// A result's JSON with the inputs that produced it under `parameters`: the one way a command
/// puts its inputs beside its result.
#[derive(serde::Serialize)]
pub struct WithParameters<T: serde::Serialize> {
    #[serde(flatten)]
    pub result: T,
    pub parameters: serde_json::Value,
}

/// What a shard of a sweep or map records for `twistcar merge`: its shard "K/N", where that
/// came from, and the command line without its output and shard flags.
pub struct ShardRecord {
    pub shard: String,
    pub source: String,
    pub command: Vec<String>,
}

fn record_shard(inputs: &mut serde_json::Value, record: &ShardRecord) {
    inputs["shard"] = record.shard.clone().into();
    inputs["shard_source"] = record.source.clone().into();
    inputs["command"] = record.command.clone().into();
}

/// The sidecar's `parameters` of a sweep (or of the shard of it that runs `points`): the
/// inputs, the grid, the shard and where it came from, and the command line `merge` parses.
pub fn sweep_shard_inputs(
    request: &crate::results::sweep::SweepRequest,
    points: &[(usize, f64)],
    record: &ShardRecord,
) -> serde_json::Value {
    let r = request;
    let mut inputs = sweep_inputs(&r.vehicle, &r.friction, &r.frequencies, r.tolerances);
    inputs["steering"]["omega"]["this_shard"] = if r.axes.is_empty() {
        points.iter().map(|p| p.1).collect::<Vec<f64>>().into()
    } else {
        points
            .iter()
            .map(|&(line, w)| {
                let mut at = r.lines[line].clone();
                at.push(w);
                at
            })
            .collect::<Vec<_>>()
            .into()
    };
    if !r.axes.is_empty() {
        for axis in &r.axes {
            let swept = serde_json::json!({ "swept": axis.values });
            match axis.name {
                "eps" => inputs["steering"]["eps"] = swept,
                name => inputs["contact"][name] = swept,
            }
        }
        inputs["grid"] = serde_json::json!({
            "axes": r.axes.iter().map(|a| a.name).chain(["omega"]).collect::<Vec<_>>(),
            "order": crate::results::sweep::GRID_ORDER,
            "points": r.lines.len() * r.frequencies.len(),
        });
    }
    record_shard(&mut inputs, record);
    inputs
}

/// The inputs of a map, for its CSV's sidecar: the map, the exact kind, the markers, the shard
/// and where it came from, and the command line `merge` parses again.
pub fn map_shard_inputs(
    spec: &MapSpec,
    exact: Option<ExactMapKind>,
    marks: &[(f64, f64, String)],
    record: &ShardRecord,
) -> serde_json::Value {
    let mut all = map(spec);
    all["exact"] = exact_kind(exact);
    all["markers"] = markers(marks);
    record_shard(&mut all, record);
    all
}

/// A branch's inputs: the run's, with the continuation's own under `continuation`.
pub fn branch_inputs(
    request: &crate::results::branch::BranchRequest,
    settings: &crate::simulation::continuation::Settings,
) -> serde_json::Value {
    let r = request;
    let mut inputs = run_inputs(
        &r.vehicle,
        Some(&r.friction),
        Some(crate::results::branch::SHOOTING_TOLERANCES),
    );
    inputs["continuation"] = continuation_inputs(r.parameter, r.from, r.to, settings);
    inputs
}

/// The steady motion's inputs: the run's, with the settling criterion.
pub fn steady_inputs(vehicle: &crate::simulation::noskid::Vehicle) -> serde_json::Value {
    let mut inputs = run_inputs(vehicle, None, None);
    inputs["settle_factor"] = crate::results::rolling::SETTLE_FACTOR.into();
    inputs
}

/// The sidecar of a mean-acceleration curve's CSV.
pub fn curve_inputs(
    p: &crate::params::Nondimensional,
    phi0: crate::params::Phi0,
    velocity: crate::results::Velocity,
) -> serde_json::Value {
    serde_json::json!({
        "parameters": p,
        "phi0": phi0.radians(),
        "phi0_label": phi0.to_string(),
        "velocity": velocity,
        "exact": "asymptotics::exact",
        "series": "the Taylor coefficients of the exact mean acceleration (Cauchy integral), summed to each order",
    })
}

/// The presets' SI values, for the sidecar of their coefficients.
pub fn preset_inputs(
    rows: &[crate::results::presets::PresetCoefficients],
) -> serde_json::Result<serde_json::Value> {
    let mut vehicles = serde_json::Map::new();
    for r in rows {
        vehicles.insert(r.preset.name().into(), serde_json::to_value(r.physical)?);
    }
    Ok(serde_json::json!({
        "vehicles_si": vehicles,
        "input": "phi = phi0 + eps sin t, from rest (the expansion's input)",
    }))
}
