//! A branch of the hybrid model's steady periodic motions followed in one parameter
//! (`twistcar continue`): pseudo-arclength continuation of the shooting problem from the run
//! from rest at the interval's start, with each point's Floquet multipliers and the located
//! bifurcations (folds, multiplier crossings) and grazings.
//!
//! ```
//! use twistcar::params::{Preset, Rolling};
//! use twistcar::results::branch::{BranchRequest, Parameter, follow};
//! use twistcar::results::{Friction, Steering, Variant, Vehicle};
//!
//! let preset = Preset::RobotHybrid;
//! let vehicle = Vehicle {
//!     p: preset.physical().unwrap(),
//!     steering: Steering::from_input(&preset.input(), 2.0),
//!     rolling: Rolling::NONE,
//! };
//! let friction = Friction { mu: 0.4, d: 0.03, gravity: 9.81, normal_forces: Variant::Vector };
//! let request = BranchRequest { vehicle, friction, parameter: Parameter::Omega, from: 2.0, to: 2.2 };
//! let branch = follow(&request).unwrap();
//! // every point of this stretch is stable: its largest Floquet multiplier lies inside the unit circle
//! assert!(branch.points.iter().all(|p| p.stability.largest_modulus < 1.0));
//! ```

use crate::simulation::continuation::{Settings, follow_from_rest};
use crate::simulation::hybrid::Friction;
use crate::simulation::noskid::Vehicle;

pub use crate::simulation::continuation::{Branch, BranchPoint, Parameter};
pub use crate::simulation::floquet::body_frame::Verdict;
pub use crate::simulation::floquet::shooting::SHOOTING_TOLERANCES;

/// The vehicle and friction (the followed parameter's value replaced along the branch), the
/// parameter and the interval to follow it over.
#[derive(Clone, Copy, Debug)]
pub struct BranchRequest {
    pub vehicle: Vehicle,
    pub friction: Friction,
    pub parameter: Parameter,
    pub from: f64,
    pub to: f64,
}

impl BranchRequest {
    /// The step sizes and tolerances this interval is followed with.
    pub fn settings(&self) -> Settings {
        Settings::for_span((self.to - self.from).abs())
    }
}

/// The branch from the steady motion the run from rest reaches at `from`, to `to` or to where
/// it stops (the branch says why).
pub fn follow(request: &BranchRequest) -> Result<Branch, String> {
    let make = |p: f64| {
        request
            .parameter
            .model_at(&request.vehicle, &request.friction, p)
    };
    follow_from_rest(
        &make,
        request.parameter,
        request.from,
        request.to,
        request.settings(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The steps scale with the interval's length, whichever way it is followed: a span of 2
    /// starts at a hundredth of it ([`Settings::for_span`]).
    #[test]
    fn the_settings_follow_the_interval_length() {
        let preset = crate::params::Preset::RobotHybrid;
        let vehicle = Vehicle {
            p: preset.physical().unwrap(),
            steering: crate::simulation::input::Steering::from_input(&preset.input(), 3.0),
            rolling: crate::params::Rolling::NONE,
        };
        let friction = Friction {
            mu: 0.4,
            d: 0.03,
            gravity: 9.81,
            normal_forces: crate::simulation::normal_forces::Variant::Vector,
        };
        let request = |from, to| BranchRequest {
            vehicle,
            friction,
            parameter: Parameter::Omega,
            from,
            to,
        };
        for (from, to) in [(3.0, 1.0), (1.0, 3.0)] {
            let s = request(from, to).settings();
            assert!((s.initial_step - 0.02).abs() < 1e-15, "{from} -> {to}");
            assert!((s.max_step - 0.08).abs() < 1e-15, "{from} -> {to}");
        }
    }
}
