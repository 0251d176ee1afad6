//! The mean acceleration of the nondimensional vehicle (eq 10, omega = 1) by simulation of the
//! reduced ODE from rest, and the friction its no-skid motion needs: what `meanacc --simulate`,
//! `verify` and Figures 5a and 5c report beside the series.
//!
//! **Mean acceleration** is the least-squares slope of the per-period averages
//! <v>_k = (1/t_p) int_{k t_p}^{(k+1) t_p} v dt against the window midpoints
//! ([`super::reduced::mean_acceleration`]).

use crate::params::{Nondimensional, Phi0};
use crate::simulation::input::{Phase, Steering};
use crate::simulation::integrator::Tolerances;
use crate::simulation::reduced::{self, ReducedRun};
use std::f64::consts::TAU;

/// Which velocity a mean motion is of: eq (13)'s body-frame v or the rear axle's forward v1.
pub use crate::asymptotics::reversal::Velocity;

/// Tolerances for the fits: tight, with an absolute floor far below v ~ eps^2 at eps = 0.02.
pub const FIT_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-13,
    atol: 1e-18,
};

pub fn input(phi0: Phi0, eps: f64) -> Steering {
    Steering {
        phi0: phi0.radians(),
        eps,
        omega: 1.0,
        phase: Phase::Sin,
    }
}

pub fn run(
    p: &Nondimensional,
    phi0: Phi0,
    eps: f64,
    periods: usize,
    steps_per_period: usize,
) -> ReducedRun {
    reduced::simulate(
        p,
        input(phi0, eps),
        TAU * periods as f64,
        TAU / steps_per_period as f64,
        FIT_TOLERANCES,
    )
    .expect("reduced ODE integrates")
}

/// Periods of the reduced ODE from rest behind a simulated mean acceleration (`meanacc
/// --simulate`, `verify`, Figures 5a and 5c, the errata's reversal checks).
pub const SIMULATED_PERIODS: usize = 10;

/// Numerical mean acceleration (nondimensional) of v or v1 over `periods` periods from rest.
pub fn numeric_mean_acceleration(
    p: &Nondimensional,
    phi0: Phi0,
    eps: f64,
    periods: usize,
    velocity: Velocity,
) -> f64 {
    let r = run(p, phi0, eps, periods, 16);
    let integrals = match velocity {
        Velocity::V => &r.v_integral_at_periods,
        Velocity::V1 => &r.v1_integral_at_periods,
    };
    reduced::mean_acceleration(integrals, TAU)
}

/// The friction coefficient the no-skid motion of [`numeric_mean_acceleration`]'s run needs,
/// in units of l1 omega^2 / g: K such that mu = K l1 omega^2 / g for the vehicle of link length
/// l1 steered at omega (the constraint forces scale with m1 l1 omega^2, the normal forces with
/// m1 g). From the full DAE over the same periods on the vehicle with l1 = 1 m, m1 = 1 kg,
/// omega = 1 rad/s, g = 1 m/s^2, sampled 200 times a period; None if an axle would tip or
/// the DAE run fails.
pub fn friction_scale(p: &Nondimensional, phi0: Phi0, eps: f64, periods: usize) -> Option<f64> {
    use crate::simulation::noskid::{self, Vehicle};
    let vehicle = Vehicle {
        p: p.to_physical_unit(),
        steering: input(phi0, eps),
        rolling: crate::params::Rolling::NONE,
    };
    let run = noskid::simulate(
        &vehicle,
        TAU * periods as f64,
        TAU / 200.0,
        Tolerances::default(),
    )
    .ok()?;
    noskid::required_friction(&run, &vehicle.p, 1.0).map(|f| f.mu)
}
