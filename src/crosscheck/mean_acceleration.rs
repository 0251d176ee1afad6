//! Mean acceleration of the reduced ODE by simulation, and the expansion coefficients
//! recovered from it without the symbolic expansion.
//!
//! **Mean acceleration** is the least-squares slope of the per-period averages
//! <v>_k = (1/t_p) int_{k t_p}^{(k+1) t_p} v dt against the window midpoints (the integral is
//! part of the integrated state, so the averages are as accurate as the integration). Over such
//! windows t^p cos(nt), t^p sin(nt) (n >= 1, p <= 1) average to zero, so for the expansion
//! v = eps^2 v2 + eps^4 v4 + ... the slope is exactly a2 eps^2 + a4 eps^4 + O(eps^6).

use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0};
use crate::simulation::integrator::Tolerances;
use crate::simulation::mean_motion::run;
use crate::simulation::reduced;
use std::f64::consts::TAU;

pub use crate::simulation::mean_motion::{
    FIT_TOLERANCES, SIMULATED_PERIODS, friction_scale, input, numeric_mean_acceleration,
};

/// Output resolution of [`simulate_reduced`].
pub const STEPS_PER_PERIOD: usize = 2000;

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

/// As [`simulate_reduced`], at the integrator tolerances given instead of [`FIT_TOLERANCES`].
pub fn simulate_reduced_at(
    p: &Nondimensional,
    phi0: Phi0,
    eps: f64,
    periods: usize,
    steps_per_period: usize,
    tol: Tolerances,
) -> Vec<f64> {
    reduced::simulate(
        p,
        input(phi0, eps),
        TAU * periods as f64,
        TAU / steps_per_period as f64,
        tol,
    )
    .expect("reduced ODE integrates")
    .v
}

/// Numerical mean acceleration of v.
pub fn mean_acceleration(p: &Nondimensional, phi0: Phi0, eps: f64, periods: usize) -> f64 {
    numeric_mean_acceleration(p, phi0, eps, periods, Velocity::V)
}

/// Relative accuracy of the fits at the vehicles the checks use (alpha <= 0.7): a2 and b2 are
/// the leading terms of their fits, a4 the next. `tests/coefficients.rs` asserts the fits to these
/// tolerances against the closed forms at random vehicles; the errata verdicts use the same ones.
pub const FIT_A2_TOLERANCE: f64 = 1e-7;
pub const FIT_A4_TOLERANCE: f64 = 1e-4;
pub const FIT_B2_TOLERANCE: f64 = 1e-6;

/// a2 and a4 recovered from simulations alone: a_bar(eps)/eps^2 = c0 + c1 eps^2 + c2 eps^4 + c3
/// eps^6 fitted by least squares over small amplitudes; (c0, c1) estimate (a2, a4) of `velocity`.
pub fn fitted_coefficients(p: &Nondimensional, phi0: Phi0, velocity: Velocity) -> (f64, f64) {
    const AMPLITUDES: [f64; 6] = [0.02, 0.04, 0.06, 0.08, 0.1, 0.12];
    const PERIODS: usize = 4;
    let rows: Vec<(f64, f64)> = AMPLITUDES
        .iter()
        .map(|&e| {
            let a = numeric_mean_acceleration(p, phi0, e, PERIODS, velocity);
            (e * e, a / (e * e))
        })
        .collect();
    let x = nalgebra::DMatrix::from_fn(rows.len(), 4, |i, j| rows[i].0.powi(j as i32));
    let y = nalgebra::DVector::from_iterator(rows.len(), rows.iter().map(|r| r.1));
    let c = x.svd(true, true).solve(&y, 1e-300).expect("least squares");
    (c[0], c[1])
}

/// [`fitted_coefficients`] of v.
pub fn fitted_a2_a4(p: &Nondimensional, phi0: Phi0) -> (f64, f64) {
    fitted_coefficients(p, phi0, Velocity::V)
}

/// b2 recovered from simulations alone: (1/pi) int_0^{2 pi} (v/eps^2 - a2 t) sin 2t dt =
/// b2 + O(eps^2), with a2 from [`fitted_a2_a4`] (not the closed form), by Simpson's rule on the
/// simulated grid and Richardson extrapolation over eps = 0.02, 0.01.
pub fn fitted_b2(p: &Nondimensional, phi0: Phi0) -> f64 {
    let a2_numeric = fitted_a2_a4(p, phi0).0;
    let projection = |eps: f64| {
        let v = simulate_reduced(p, phi0, eps, 1, STEPS_PER_PERIOD);
        let h = TAU / STEPS_PER_PERIOD as f64;
        let f: Vec<f64> = v
            .iter()
            .enumerate()
            .map(|(j, x)| {
                (x / (eps * eps) - a2_numeric * j as f64 * h) * (2.0 * j as f64 * h).sin()
            })
            .collect();
        let inner: f64 = (1..STEPS_PER_PERIOD)
            .map(|i| f[i] * if i % 2 == 1 { 4.0 } else { 2.0 })
            .sum();
        (f[0] + f[STEPS_PER_PERIOD] + inner) * h / 3.0 / std::f64::consts::PI
    };
    (4.0 * projection(0.01) - projection(0.02)) / 3.0
}
