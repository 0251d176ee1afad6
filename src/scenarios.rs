//! The paper's scenarios, each built once from its preset and used by the figures, the errata,
//! the tests and the bench.
//!
//! Section 2: the robot of [`Preset::Robot`] and its variants, steered by
//! phi = phi0 + 0.6 sin(t) without skidding ([`section2_vehicle`], [`section2_robot`]).
//!
//! Section 5: the robot of [`Preset::RobotHybrid`], steered by phi = 0.6 cos(omega t) about
//! phi0 = 0, with the preset's Coulomb friction and contact geometry, swept over
//! omega = 0.3, 0.35, ..., 8.5 rad/s.

use crate::params::Physical;
use crate::params::Preset;
use crate::simulation::hybrid::{Friction, HybridError, HybridModel};
use crate::simulation::input::Steering;
use crate::simulation::normal_forces::Variant;
use crate::simulation::noskid::Vehicle;
use crate::simulation::periodic::{self, PeriodicReport, TOLERANCES};
use crate::simulation::sweep::{self, SweepRow, SweepSummary};

/// Section 2's no-skid runs: the vehicle `p` steered as the robot preset is
/// (phi = phi0 + eps sin(omega t), eps = 0.6, omega = 1 rad/s), about `phi0` (rad).
pub fn section2_vehicle(p: Physical, phi0: f64) -> Vehicle {
    let input = Preset::Robot.input();
    Vehicle {
        p,
        steering: Steering {
            phi0,
            ..Steering::from_input(&input, input.omega)
        },
    }
}

/// Section 2's robot as the paper runs it: the preset's vehicle and input (phi0 = pi).
pub fn section2_robot() -> Vehicle {
    let p = Preset::Robot.physical().expect("the robot is dimensional");
    section2_vehicle(p, Preset::Robot.input().phi0.radians())
}

/// Section 5.2's frequency grid (rad/s): minimum, maximum, step.
pub const SECTION5_SWEEP: (f64, f64, f64) = (0.3, 8.5, 0.05);

/// Section 5's robot at steering frequency `omega` (rad/s) with the given normal-force variant.
pub fn section5_model(omega: f64, normal_forces: Variant) -> HybridModel {
    let preset = Preset::RobotHybrid;
    let p = preset.physical().expect("robot-hybrid is dimensional");
    let c = preset.contact().expect("robot-hybrid has friction values");
    let input = preset.input();
    HybridModel::new(
        Vehicle {
            p,
            steering: Steering::from_input(&input, omega),
        },
        Friction {
            mu: c.mu,
            d: c.d,
            gravity: c.gravity,
            normal_forces,
        },
    )
}

/// Section 5's robot at the given frequencies: one row per frequency, failures included.
pub fn section5_sweep(omegas: &[f64], normal_forces: Variant) -> Vec<SweepRow> {
    sweep::sweep(
        |w| section5_model(w, normal_forces),
        omegas,
        TOLERANCES,
        |_, _| {},
    )
}

/// Section 5.2's sweep frequencies.
pub fn section5_frequencies() -> Vec<f64> {
    let (min, max, step) = SECTION5_SWEEP;
    crate::simulation::sweep::frequencies(min, max, step)
}

/// Section 5's results for one normal-force variant: the sweep, its summary, and the steady
/// motions at the two frequencies of Figures 6 and 7.
pub struct Section5Variant {
    pub normal_forces: Variant,
    pub rows: Vec<SweepRow>,
    pub summary: SweepSummary,
    /// Steady motion at omega = 2.5 rad/s (Figure 6).
    pub at_fig6: PeriodicReport,
    /// Steady motion at omega = 6 rad/s (Figure 7).
    pub at_fig7: PeriodicReport,
}

/// Steering frequencies of Figures 6 and 7, rad/s.
pub const FIG6_OMEGA: f64 = 2.5;
pub const FIG7_OMEGA: f64 = 6.0;

impl Section5Variant {
    pub fn compute(normal_forces: Variant) -> Result<Self, HybridError> {
        let make = |w: f64| section5_model(w, normal_forces);
        let rows = section5_sweep(&section5_frequencies(), normal_forces);
        let summary = SweepSummary::new(make, &rows, TOLERANCES, normal_forces);
        let at = |w: f64| periodic::periodic(&make(w), TOLERANCES).map(|(r, _)| r);
        Ok(Section5Variant {
            normal_forces,
            rows,
            summary,
            at_fig6: at(FIG6_OMEGA)?,
            at_fig7: at(FIG7_OMEGA)?,
        })
    }
}

/// Section 5 for both normal-force variants (eq 28 with the true positions, eq 29 as printed).
pub struct Section5 {
    pub vector: Section5Variant,
    pub printed: Section5Variant,
}

impl Section5 {
    pub fn compute() -> Result<Self, HybridError> {
        Ok(Section5 {
            vector: Section5Variant::compute(Variant::Vector)?,
            printed: Section5Variant::compute(Variant::Printed)?,
        })
    }

    pub fn variants(&self) -> [&Section5Variant; 2] {
        [&self.vector, &self.printed]
    }
}
