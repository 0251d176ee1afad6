//! Mean acceleration of the reduced ODE by simulation, and the expansion coefficients
//! recovered from it without the symbolic expansion.
//!
//! **Mean acceleration** is the least-squares slope of the per-period averages
//! <v>_k = (1/t_p) int_{k t_p}^{(k+1) t_p} v dt against the window midpoints (the integral is
//! part of the integrated state, so the averages are as accurate as the integration). Over such
//! windows t^p cos(nt), t^p sin(nt) (n >= 1, p <= 1) average to zero, so for the expansion
//! v = eps^2 v2 + eps^4 v4 + ... the slope is exactly a2 eps^2 + a4 eps^4 + O(eps^6).

use crate::params::{Nondimensional, Phi0};
use crate::reversal::Velocity;
use crate::simulation::input::{Phase, Steering};
use crate::simulation::integrator::Tolerances;
use crate::simulation::reduced::{self, ReducedRun};
use std::f64::consts::TAU;

/// Output resolution of [`simulate_reduced`].
pub const STEPS_PER_PERIOD: usize = 2000;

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

fn run(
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

/// v(t) on the grid t_j = j 2 pi / steps_per_period, from rest, nondimensional.
pub fn simulate_reduced(
    p: &Nondimensional,
    phi0: Phi0,
    eps: f64,
    periods: usize,
    steps_per_period: usize,
) -> Vec<f64> {
    run(p, phi0, eps, periods, steps_per_period).v
}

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

/// Numerical mean acceleration of v.
pub fn mean_acceleration(p: &Nondimensional, phi0: Phi0, eps: f64, periods: usize) -> f64 {
    numeric_mean_acceleration(p, phi0, eps, periods, Velocity::V)
}

/// a2 and a4 recovered from simulations alone: a_bar(eps)/eps^2 = c0 + c1 eps^2 + c2 eps^4 + c3
/// eps^6 fitted by least squares over small amplitudes; (c0, c1) estimate (a2, a4).
pub fn fitted_a2_a4(p: &Nondimensional, phi0: Phi0) -> (f64, f64) {
    const AMPLITUDES: [f64; 6] = [0.02, 0.04, 0.06, 0.08, 0.1, 0.12];
    const PERIODS: usize = 4;
    let rows: Vec<(f64, f64)> = AMPLITUDES
        .iter()
        .map(|&e| (e * e, mean_acceleration(p, phi0, e, PERIODS) / (e * e)))
        .collect();
    let x = nalgebra::DMatrix::from_fn(rows.len(), 4, |i, j| rows[i].0.powi(j as i32));
    let y = nalgebra::DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
    let c = x.svd(true, true).solve(&y, 1e-300).expect("least squares");
    (c[0], c[1])
}
