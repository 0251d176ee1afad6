//! The series checked against simulation and the exact formula (`twistcar verify`): at each
//! amplitude the mean acceleration of v and v1 from the reduced ODE, the exact formula and the
//! series truncated at orders 2 to 8, with the log-log slopes of their errors and one verdict.
//!
//! ```
//! use twistcar::params::{Phi0, Preset};
//! use twistcar::results::verification::{DEFAULT_EPS, VerifyRequest, verify};
//!
//! let robot = Preset::Robot.physical().unwrap().nondimensional();
//! let request = VerifyRequest { parameters: robot, phi0: Phi0::Pi, amplitudes: DEFAULT_EPS.to_vec() };
//! let result = verify(&request, |_, _| {}).unwrap();
//! assert!(result.slopes_off().is_empty());
//! ```

use crate::asymptotics::exact::ExactError;
use crate::params::{Nondimensional, Phi0};

pub use crate::crosscheck::verify::{
    DEFAULT_EPS, REGIME, RESOLUTION, SLOPE_TOLERANCE, VerifyReport,
};

/// The vehicle (eq 10), the expansion point and at least two amplitudes (rad).
#[derive(Clone, Debug)]
pub struct VerifyRequest {
    pub parameters: Nondimensional,
    pub phi0: Phi0,
    pub amplitudes: Vec<f64>,
}

/// `progress(k, n)` after each amplitude.
pub fn verify(
    request: &VerifyRequest,
    progress: impl FnMut(usize, usize),
) -> Result<VerifyReport, ExactError> {
    crate::crosscheck::verify::verify(
        &request.parameters,
        request.phi0,
        &request.amplitudes,
        progress,
    )
}

impl VerifyReport {
    /// Every slope off by more than [`SLOPE_TOLERANCE`] from its predicted order + 2, named
    /// ("v1 order 4 against simulation: 5.412"); empty when the series check passes.
    pub fn slopes_off(&self) -> Vec<String> {
        [("v", &self.v), ("v1", &self.v1)]
            .iter()
            .flat_map(|(name, c)| {
                c.slopes_off(SLOPE_TOLERANCE)
                    .into_iter()
                    .map(move |(order, against, s)| {
                        format!("{name} order {order} against {against}: {s:.3}")
                    })
            })
            .collect()
    }

    /// (measured, not resolved): how many of the slopes (both velocities, both references)
    /// could be measured.
    pub fn slope_counts(&self) -> (usize, usize) {
        let slopes: Vec<Option<f64>> = [&self.v, &self.v1]
            .iter()
            .flat_map(|c| c.orders.iter())
            .flat_map(|o| [o.slope_vs_exact, o.slope_vs_simulation])
            .collect();
        let measured = slopes.iter().filter(|s| s.is_some()).count();
        (measured, slopes.len() - measured)
    }
}
