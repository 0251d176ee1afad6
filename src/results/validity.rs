//! Where a result leaves the model's range of validity, said as warnings: `meanacc`,
//! `simulate`, `steady` and `periodic` print them on stderr and carry them under `warnings` in
//! their JSON.
//!
//! ```
//! use twistcar::params::Phi0;
//! use twistcar::results::validity::links_fold;
//!
//! // about pi (straight) the links pass each other from eps = pi on
//! assert!(links_fold(Phi0::Pi.radians(), &[0.5, 2.0]).is_none());
//! let warning = links_fold(Phi0::Pi.radians(), &[0.5, 4.0]).unwrap();
//! assert_eq!(warning.kind, "links_fold");
//! ```

/// One way a result leaves the model's validity.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Warning {
    /// A fixed name for programs (`links_fold`).
    pub kind: &'static str,
    /// The warning for people, with the values it concerns.
    pub message: String,
}

/// The warning for the amplitudes (rad) at which phi = phi0 + eps sin(omega t) passes 0 (mod
/// 2 pi), where the links lie over each other; None if none does. The model has no contact
/// between the links and lets them pass: its results there are those of links that cross.
pub fn links_fold(phi0: f64, amplitudes: &[f64]) -> Option<Warning> {
    let folding: Vec<f64> = amplitudes
        .iter()
        .copied()
        .filter(|&eps| crate::simulation::input::links_fold(phi0, eps))
        .collect();
    let smallest = folding.iter().copied().fold(f64::INFINITY, f64::min);
    let which = match (folding.len(), amplitudes.len()) {
        (0, _) => return None,
        (1, 1) => format!("the amplitude eps = {smallest} rad makes"),
        (1, n) => format!("1 of the {n} amplitudes (eps = {smallest} rad) makes"),
        (k, n) => format!("{k} of the {n} amplitudes (the smallest eps = {smallest} rad) make"),
    };
    Some(Warning {
        kind: "links_fold",
        message: format!(
            "{which} phi(t) pass 0 (mod 2 pi), where the links lie over each other (the front axle back along the rear link); the model has no contact between the links and lets them pass, so its results there are those of links that cross"
        ),
    })
}

/// The warnings of one steering input.
pub fn of_steering(s: &crate::simulation::input::Steering) -> Vec<Warning> {
    links_fold(s.phi0, &[s.eps]).into_iter().collect()
}
