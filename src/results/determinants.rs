//! The determinant of eq (31)'s constrained-dynamics matrix and its principal minors (Table 2)
//! at one angle (`twistcar dets`), from the generated closed forms.
//!
//! ```
//! use twistcar::params::Preset;
//! use twistcar::results::determinants::Determinants;
//!
//! let robot = Preset::Robot.physical().unwrap().nondimensional();
//! let d = Determinants::at(1.0, &robot);
//! let names: Vec<&str> = d.values.iter().map(|(name, _)| *name).collect();
//! assert_eq!(names, ["D", "D4", "D5", "D6", "D45", "D46", "D56", "D456"]);
//! assert!(d.values.iter().all(|(_, v)| v.is_finite()));
//! ```

use crate::asymptotics::coefficients::{DETERMINANT_NAMES, determinants};
use crate::params::Nondimensional;

/// `dets --json`: each determinant under its name (D, D4, ..., D456 in Table 2's order), then
/// the angle (rad) and the parameters.
pub struct Determinants {
    pub values: Vec<(&'static str, f64)>,
    pub phi: f64,
    pub parameters: Nondimensional,
}

impl Determinants {
    pub fn at(phi: f64, parameters: &Nondimensional) -> Self {
        Determinants {
            values: DETERMINANT_NAMES
                .into_iter()
                .zip(determinants(phi, parameters))
                .collect(),
            phi,
            parameters: *parameters,
        }
    }
}

impl serde::Serialize for Determinants {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.values.len() + 2))?;
        for (name, value) in &self.values {
            map.serialize_entry(name, value)?;
        }
        map.serialize_entry("phi", &self.phi)?;
        map.serialize_entry("parameters", &self.parameters)?;
        map.end()
    }
}
