//! `twistcar verify`: the series a2 eps^2 (+ a4 eps^4) against the simulated mean acceleration,
//! with the errors' log-log slopes, which must approach 4 and 6 as eps -> 0.

use super::mean_acceleration::numeric_mean_acceleration;
use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0};

pub const DEFAULT_EPS: [f64; 5] = [0.4, 0.2, 0.1, 0.05, 0.025];
/// Periods over which the mean acceleration is fitted.
pub const PERIODS: usize = 10;

#[derive(Clone, Debug, serde::Serialize)]
pub struct Convergence {
    pub eps: Vec<f64>,
    pub abar: Vec<f64>,
    pub series2: Vec<f64>,
    pub series4: Vec<f64>,
    pub err2: Vec<f64>,
    pub err4: Vec<f64>,
    /// Log-log slope of err2 between the two smallest amplitudes (expected 4).
    pub slope2: f64,
    /// Log-log slope of err4 between the two smallest amplitudes (expected 6).
    pub slope4: f64,
}

impl Convergence {
    pub fn slopes_ok(&self, tolerance: f64) -> bool {
        (self.slope2 - 4.0).abs() <= tolerance && (self.slope4 - 6.0).abs() <= tolerance
    }
}

fn convergence(eps: &[f64], abar: Vec<f64>, a2: f64, a4: f64) -> Convergence {
    let series2: Vec<f64> = eps.iter().map(|e| a2 * e * e).collect();
    let series4: Vec<f64> = eps.iter().map(|e| a2 * e * e + a4 * e.powi(4)).collect();
    let err2: Vec<f64> = abar
        .iter()
        .zip(&series2)
        .map(|(a, s)| (a - s).abs())
        .collect();
    let err4: Vec<f64> = abar
        .iter()
        .zip(&series4)
        .map(|(a, s)| (a - s).abs())
        .collect();
    // the two smallest amplitudes
    let mut order: Vec<usize> = (0..eps.len()).collect();
    order.sort_by(|&i, &j| eps[i].total_cmp(&eps[j]));
    let (i, j) = (order[0], order[1]);
    let slope = |e: &[f64]| (e[j].ln() - e[i].ln()) / (eps[j].ln() - eps[i].ln());
    Convergence {
        slope2: slope(&err2),
        slope4: slope(&err4),
        eps: eps.to_vec(),
        abar,
        series2,
        series4,
        err2,
        err4,
    }
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct VerifyReport {
    #[serde(flatten)]
    pub v: Convergence,
    pub v1: Convergence,
    pub phi0: String,
    pub parameters: Nondimensional,
    pub definition: &'static str,
}

/// `progress(k, n)` is called after each amplitude.
pub fn verify(
    p: &Nondimensional,
    phi0: Phi0,
    eps: &[f64],
    mut progress: impl FnMut(usize, usize),
) -> VerifyReport {
    assert!(eps.len() >= 2, "verify needs at least two amplitudes");
    let c = Coefficients::new(p, phi0);
    let (mut abar, mut abar1) = (vec![], vec![]);
    for (k, &e) in eps.iter().enumerate() {
        abar.push(numeric_mean_acceleration(p, phi0, e, PERIODS, Velocity::V));
        abar1.push(numeric_mean_acceleration(p, phi0, e, PERIODS, Velocity::V1));
        progress(k + 1, eps.len());
    }
    VerifyReport {
        v: convergence(eps, abar, c.a2, c.a4),
        v1: convergence(eps, abar1, c.v1_a2, c.v1_a4),
        phi0: phi0.to_string(),
        parameters: *p,
        definition: crate::asymptotics::MEAN_ACCELERATION,
    }
}
