//! The steady periodic motion of the hybrid model (`twistcar periodic`, Section 5): the run
//! from rest to its periodic motion, that motion's stability (shooting and Floquet multipliers),
//! and with seeded starts the distinct steady motions reached from other initial velocities.
//!
//! ```
//! use twistcar::params::Preset;
//! use twistcar::results::periodic::{PeriodicRequest, TOLERANCES, steady_periodic};
//! use twistcar::results::{Friction, Steering, Variant, Vehicle};
//!
//! // Section 5's robot at 2.5 rad/s (Figure 6)
//! let preset = Preset::RobotHybrid;
//! let vehicle = Vehicle {
//!     p: preset.physical().unwrap(),
//!     steering: Steering::from_input(&preset.input(), 2.5),
//!     rolling: twistcar::params::Rolling::NONE,
//! };
//! let friction = Friction { mu: 0.4, d: 0.03, gravity: 9.81, normal_forces: Variant::Vector };
//! let request = PeriodicRequest { vehicle, friction, starts: 0, tolerances: TOLERANCES };
//! let result = steady_periodic(&request).unwrap();
//! assert!(result.report.converged);
//! ```

use crate::simulation::floquet::shooting::{self, OrbitOutcome};
use crate::simulation::hybrid::{Friction, HybridModel};
use crate::simulation::integrator::Tolerances;
use crate::simulation::noskid::Vehicle;
use crate::simulation::periodic;
use crate::simulation::starts::{Motions, steady_motions_and_rest};

pub use crate::simulation::periodic::{
    MAX_PERIODS, PERIODIC_TOLERANCE, PeriodicReport, TOLERANCES,
};

/// The vehicle, its friction contact and the number of seeded starts besides rest (0: the run
/// from rest alone).
#[derive(Clone, Copy, Debug)]
pub struct PeriodicRequest {
    pub vehicle: Vehicle,
    pub friction: Friction,
    pub starts: usize,
    /// The integrator's tolerances of every run (default [`TOLERANCES`]).
    pub tolerances: Tolerances,
}

/// `periodic --json`: the run from rest's periodic report, its orbit's stability (absent when
/// the run did not settle) and the seeded starts' motions (with `starts > 0`).
#[derive(Clone, Debug, serde::Serialize)]
pub struct PeriodicResult {
    #[serde(flatten)]
    pub report: PeriodicReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub orbit: Option<OrbitOutcome>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub starts: Option<Motions>,
    /// Where the input leaves the model's validity ([`super::validity`]).
    pub warnings: Vec<super::validity::Warning>,
}

pub fn steady_periodic(request: &PeriodicRequest) -> anyhow::Result<PeriodicResult> {
    let model = HybridModel::new(request.vehicle, request.friction);
    // with starts the run from rest is start 0 of the seeded runs
    let (motions, rest) = if request.starts > 0 {
        let (m, rest) = steady_motions_and_rest(&model, request.tolerances, request.starts);
        (Some(m), rest)
    } else {
        (None, periodic::periodic(&model, request.tolerances))
    };
    let (report, run) = rest?;
    // the steady motion's stability, from the settled state of the run from rest
    let orbit = shooting::from_settled_run(&model, &run).map(OrbitOutcome::from);
    Ok(PeriodicResult {
        report,
        orbit,
        starts: motions,
        warnings: super::validity::of_steering(&request.vehicle.steering),
    })
}
