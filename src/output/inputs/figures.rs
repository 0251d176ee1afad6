//! The sidecars of the figures' data files and `vehicle.json`: what produced each figure.

use crate::params::Physical;
use crate::results::section2::{FIG2_B1, NO_SKID_TOLERANCES, section2_vehicle};
use crate::results::section3::{
    Fig5a, Fig5c, LANDSHARK_ALPHAS, LANDSHARK_KAPPA, LANDSHARK_PHI0, SIMULATED_PERIODS, landshark,
};
use serde_json::{Value, json};

/// The inputs of a no-skid run of Section 2 with vehicle `p` about `phi0`.
pub fn no_skid(p: Physical, phi0: f64) -> Value {
    super::run_inputs(&section2_vehicle(p, phi0), None, Some(NO_SKID_TOLERANCES))
}

/// Figure 2: the base vehicle's run inputs with the varied b1.
pub fn fig2(base: Physical) -> Value {
    let mut inputs = no_skid(base, std::f64::consts::PI);
    inputs["varied"] = json!({"b1": FIG2_B1, "unit": "m"});
    inputs
}

/// Figure 4: the first case's run inputs with every case's SI vehicle.
pub fn fig4(cases: &[(String, Physical)]) -> Value {
    let mut inputs = no_skid(cases[0].1, std::f64::consts::PI);
    inputs["cases"] = cases
        .iter()
        .map(|(label, p)| json!({"label": label, "vehicle_si": p}))
        .collect();
    inputs
}

/// Figure 5a: the cases, the beta1 grid and the simulated points' method.
pub fn fig5a(fig: &Fig5a) -> Value {
    let cases: Vec<Value> = fig
        .cases
        .iter()
        .enumerate()
        .map(|(k, c)| json!({"case": k + 1, "label": c.label, "parameters": c.parameters}))
        .collect();
    json!({
        "phi0": std::f64::consts::PI,
        "phi0_label": "pi",
        "cases": cases,
        "beta1": "0, 0.01, ..., 1 (each case's beta1 replaced)",
        "simulated": {"eps": fig.eps, "periods": SIMULATED_PERIODS, "beta1": "0, 0.05, ..., 1", "method": "reduced ODE v' = F"},
    })
}

/// Figure 5c: the Landshark vehicles and the methods behind each column.
pub fn fig5c(fig: &Fig5c) -> Value {
    json!({
        "vehicles": fig.vehicles
            .iter()
            .map(|v| json!({"alpha": v.alpha, "kappa": v.kappa, "parameters": landshark(v.alpha, v.kappa)}))
            .collect::<Vec<_>>(),
        "phi0": LANDSHARK_PHI0.radians(),
        "phi0_label": LANDSHARK_PHI0.to_string(),
        "method": {
            "exact": "asymptotics::exact",
            "series4": "a2 eps^2 + a4 eps^4 (closed forms)",
            "series6": "the series to eps^6 (closed forms)",
            "numeric": format!("reduced ODE over {SIMULATED_PERIODS} periods"),
        },
    })
}

/// Figure 5d: the map and its exact kind.
pub fn fig5d(fig: &crate::results::reversal_plane::Fig5d) -> Value {
    let mut inputs = super::map(&fig.spec);
    inputs["exact"] = super::exact_kind(Some(fig.map.kind));
    inputs
}

/// Figure 5e: the Landshark vehicles and the highest order computed.
pub fn fig5e() -> Value {
    json!({
        "kappa": LANDSHARK_KAPPA,
        "alphas": LANDSHARK_ALPHAS,
        "phi0": LANDSHARK_PHI0.radians(),
        "phi0_label": LANDSHARK_PHI0.to_string(),
        "highest_order": crate::results::reversal_plane::FIG5E_ORDER,
        "method": "Taylor coefficients of the exact mean acceleration of v by a Cauchy integral",
    })
}

/// The rolling figure: Section 2's robot and input, and the resistance levels.
pub fn rolling() -> Value {
    let robot = crate::params::Preset::Robot
        .physical()
        .expect("the robot is dimensional");
    let mut inputs = no_skid(robot, std::f64::consts::PI);
    inputs["rolling_levels_k"] = json!(crate::results::rolling::FIGURE_LEVELS);
    inputs
}

/// `vehicle.json`: the drawn vehicle, its pose and points, and the conventions.
pub fn vehicle_drawing(
    p: &Physical,
    half_track: f64,
    (theta, phi): (f64, f64),
    points: &impl serde::Serialize,
    conventions: &[&str],
) -> Value {
    json!({
        "vehicle": p,
        "half_track_d": half_track,
        "theta": theta,
        "phi": phi,
        "points_m": points,
        "conventions": conventions,
    })
}
