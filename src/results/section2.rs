//! Section 2's no-skid runs from rest (Figures 2 and 4), phi = pi + 0.6 sin(t).
//!
//! ```
//! use twistcar::results::section2::Fig4;
//!
//! // Figure 4's three vehicles, each run from rest on the no-skid DAE
//! let fig = Fig4::compute().unwrap();
//! assert_eq!(fig.runs.len(), 3);
//! // the no-skid constraints hold along every run
//! assert!(fig.runs.iter().all(|r| r.samples.iter().all(|s| s.residual < 1e-9)));
//! ```

use crate::params::{Physical, Preset};
use crate::scenarios::section2_figure4_vehicles;

pub use crate::scenarios::section2_vehicle;
use crate::simulation::integrator::{RUN_TOLERANCES, Tolerances};
use crate::simulation::noskid;

pub use crate::simulation::noskid::Run;
use std::f64::consts::PI;

/// Tolerances of Section 2's runs: the paper's runs' ([`RUN_TOLERANCES`]).
pub const NO_SKID_TOLERANCES: Tolerances = RUN_TOLERANCES;
/// Length of Section 2's runs, s, and their output spacing, s.
pub const SECTION2_T_END: f64 = 80.0;
pub const SECTION2_DT: f64 = 0.05;
/// Figure 2's two positions of the rear link's centre of mass, m.
pub const FIG2_B1: [f64; 2] = [0.3, 0.05];

/// The run of Section 2's input with vehicle `p` about phi0 = pi.
pub fn section2_run(p: Physical) -> anyhow::Result<Run> {
    let vehicle = section2_vehicle(p, PI);
    Ok(noskid::simulate(
        &vehicle,
        SECTION2_T_END,
        SECTION2_DT,
        NO_SKID_TOLERANCES,
    )?)
}

/// Figure 2: the point-mass vehicle with b1 of [`FIG2_B1`].
pub struct Fig2 {
    pub base: Physical,
    /// (b1, run) per value of [`FIG2_B1`].
    pub runs: Vec<(f64, Run)>,
}

impl Fig2 {
    pub fn compute() -> anyhow::Result<Self> {
        let base = Preset::PointMass
            .physical()
            .expect("point mass is dimensional");
        let runs = FIG2_B1
            .iter()
            .map(|&b1| Ok((b1, section2_run(Physical { b1, ..base })?)))
            .collect::<anyhow::Result<_>>()?;
        Ok(Fig2 { base, runs })
    }
}

/// Figure 4: the three vehicles of [`section2_figure4_vehicles`] and their runs.
pub struct Fig4 {
    pub cases: [(String, Physical); 3],
    pub runs: Vec<Run>,
}

impl Fig4 {
    pub fn compute() -> anyhow::Result<Self> {
        let cases = section2_figure4_vehicles();
        let runs = cases
            .iter()
            .map(|(_, p)| section2_run(*p))
            .collect::<anyhow::Result<_>>()?;
        Ok(Fig4 { cases, runs })
    }
}
