//! Mean acceleration of the reduced ODE by simulation, and the expansion coefficients
//! recovered from it without the symbolic expansion.
//!
//! v' = F(v, phi, phi', phi'') with phi = phi0 + eps sin t from rest is integrated by the
//! classical fixed-step Runge-Kutta method: F is smooth and the forcing periodic, so a fixed
//! step of 2 pi / STEPS_PER_PERIOD gives errors far below what the fits need (O(h^4), checked
//! by halving the step in the tests), and integer-period windows fall exactly on the grid.
//!
//! **Mean acceleration** is the least-squares slope of the per-period averages
//! <v>_k = (1/2pi) int_{2pi k}^{2pi (k+1)} v dt (Simpson's rule) against the window midpoints.
//! Over such windows t^p cos(nt), t^p sin(nt) (n >= 1, p <= 1) average to zero, so for the
//! expansion v = eps^2 v2 + eps^4 v4 + ... the slope is exactly a2 eps^2 + a4 eps^4 + O(eps^6).

use crate::model::reduced;
use crate::params::{Nondimensional, Phi0};
use std::f64::consts::TAU;

pub const STEPS_PER_PERIOD: usize = 2000;

/// v(t) on the grid t_j = j h, h = 2 pi / steps_per_period, for `periods` periods from rest.
pub fn simulate_reduced(
    p: &Nondimensional,
    phi0: Phi0,
    eps: f64,
    periods: usize,
    steps_per_period: usize,
) -> Vec<f64> {
    let h = TAU / steps_per_period as f64;
    let rhs = |t: f64, v: f64| {
        let (s, c) = t.sin_cos();
        reduced::reduced_f(v, phi0.radians() + eps * s, eps * c, -eps * s, p)
    };
    let n = periods * steps_per_period;
    let mut out = Vec::with_capacity(n + 1);
    let mut v = 0.0;
    out.push(v);
    for j in 0..n {
        let t = j as f64 * h;
        let k1 = rhs(t, v);
        let k2 = rhs(t + h / 2.0, v + h / 2.0 * k1);
        let k3 = rhs(t + h / 2.0, v + h / 2.0 * k2);
        let k4 = rhs(t + h, v + h * k3);
        v += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        out.push(v);
    }
    out
}

/// Per-period averages of samples on a uniform grid with `steps` (even) intervals per period.
pub fn period_averages(samples: &[f64], steps: usize) -> Vec<f64> {
    assert!(
        steps.is_multiple_of(2),
        "Simpson's rule needs an even number of steps"
    );
    samples
        .windows(steps + 1)
        .step_by(steps)
        .map(|w| {
            let inner: f64 = (1..steps)
                .map(|i| w[i] * if i % 2 == 1 { 4.0 } else { 2.0 })
                .sum();
            (w[0] + w[steps] + inner) / (3.0 * steps as f64)
        })
        .collect()
}

/// Least-squares slope of `values` against the window midpoints 2 pi (k + 1/2), k = 0, 1, ...
pub fn slope_per_period(values: &[f64]) -> f64 {
    let n = values.len() as f64;
    let ts: Vec<f64> = (0..values.len()).map(|k| TAU * (k as f64 + 0.5)).collect();
    let (tm, vm) = (ts.iter().sum::<f64>() / n, values.iter().sum::<f64>() / n);
    let num: f64 = ts
        .iter()
        .zip(values)
        .map(|(t, v)| (t - tm) * (v - vm))
        .sum();
    let den: f64 = ts.iter().map(|t| (t - tm).powi(2)).sum();
    num / den
}

/// Numerical mean acceleration of v (nondimensional) over `periods` periods from rest.
pub fn mean_acceleration(p: &Nondimensional, phi0: Phi0, eps: f64, periods: usize) -> f64 {
    let v = simulate_reduced(p, phi0, eps, periods, STEPS_PER_PERIOD);
    slope_per_period(&period_averages(&v, STEPS_PER_PERIOD))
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
