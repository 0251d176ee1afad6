//! The closed-form coefficients of every preset with dimensional values, about both expansion
//! points (`figures/preset_coefficients.csv`).
//!
//! ```
//! use twistcar::results::presets::preset_coefficients;
//!
//! let rows = preset_coefficients();
//! // four presets, each about phi0 = 0 and pi
//! assert_eq!(rows.len(), 8);
//! // Section 3.3: with its inertias the robot moves backwards about pi (v1_a2 < 0)
//! let robot_pi = rows.iter().find(|r| r.preset.name() == "robot" && r.phi0.radians() > 3.0).unwrap();
//! assert!(robot_pi.coefficients.v1_a2 < 0.0);
//! ```

use crate::params::{Nondimensional, Phi0, Physical, Preset};

pub use crate::asymptotics::coefficients::Coefficients;

/// The presets with dimensional values.
pub const DIMENSIONAL_PRESETS: [Preset; 4] = [
    Preset::Robot,
    Preset::RobotHybrid,
    Preset::PointMass,
    Preset::Disc,
];

pub struct PresetCoefficients {
    pub preset: Preset,
    pub physical: Physical,
    pub phi0: Phi0,
    pub parameters: Nondimensional,
    pub coefficients: Coefficients,
}

/// Each of [`DIMENSIONAL_PRESETS`] about 0, then about pi.
pub fn preset_coefficients() -> Vec<PresetCoefficients> {
    DIMENSIONAL_PRESETS
        .into_iter()
        .flat_map(|preset| {
            let physical = preset.physical().expect("these presets are dimensional");
            let parameters = physical.nondimensional();
            [Phi0::Zero, Phi0::Pi].map(|phi0| PresetCoefficients {
                preset,
                physical,
                phi0,
                parameters,
                coefficients: Coefficients::new(&parameters, phi0),
            })
        })
        .collect()
}
