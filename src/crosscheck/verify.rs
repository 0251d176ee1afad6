//! `twistcar verify`: the series of the mean acceleration truncated at orders 2, 4, 6 and 8
//! against the exact formula (`asymptotics::exact`) and against the simulated mean acceleration,
//! with the errors' log-log slopes, which must approach 4, 6, 8 and 10 as eps -> 0.
//!
//! a2, a4, a6 are the closed forms of the build step, a8 the Cauchy integral of the exact formula
//! (no closed form). A slope is measured between the two smallest amplitudes whose errors stand
//! [`RESOLUTION`] times above the reference's own error: the quadrature's error estimate for the
//! exact formula (at least 1e-15 of it), and the simulation's distance from the exact formula for
//! the simulation. Where fewer than two amplitudes qualify the slope is null: f64 cannot resolve
//! it there.

use super::mean_acceleration::{SIMULATED_PERIODS, numeric_mean_acceleration};
use crate::asymptotics::coefficients::{Coefficients, series_sum};
use crate::asymptotics::exact::{self, ExactError, ExactMean};
use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0};

pub const DEFAULT_EPS: [f64; 5] = [0.4, 0.2, 0.1, 0.05, 0.025];
/// How far above the reference's own error a truncation error must stand to enter a slope.
pub const RESOLUTION: f64 = 100.0;
/// The truncation orders checked.
pub const ORDERS: [usize; 4] = [2, 4, 6, 8];

/// The series truncated at one order against both references.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OrderCheck {
    pub order: usize,
    /// Where the last coefficient comes from: "closed form" or "Cauchy integral".
    pub coefficient_source: &'static str,
    pub series: Vec<f64>,
    pub error_vs_exact: Vec<f64>,
    pub error_vs_simulation: Vec<f64>,
    /// Null where fewer than two amplitudes resolve the error.
    pub slope_vs_exact: Option<f64>,
    pub slope_vs_simulation: Option<f64>,
    pub expected_slope: f64,
}

impl OrderCheck {
    /// Whether every resolved slope lies within `tolerance` of the expected one.
    pub fn slopes_ok(&self, tolerance: f64) -> bool {
        [self.slope_vs_exact, self.slope_vs_simulation]
            .iter()
            .flatten()
            .all(|s| (s - self.expected_slope).abs() <= tolerance)
    }
}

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
    /// The exact mean acceleration at each amplitude and its quadrature error estimate.
    pub exact: Vec<f64>,
    pub exact_error: Vec<f64>,
    pub orders: Vec<OrderCheck>,
}

impl Convergence {
    pub fn slopes_ok(&self, tolerance: f64) -> bool {
        (self.slope2 - 4.0).abs() <= tolerance
            && (self.slope4 - 6.0).abs() <= tolerance
            && self.orders.iter().all(|o| o.slopes_ok(tolerance))
    }
}

/// The log-log slope of `errors` between the two smallest amplitudes where they exceed
/// RESOLUTION times `floor`.
fn resolved_slope(eps: &[f64], errors: &[f64], floor: &[f64]) -> Option<f64> {
    let mut resolved: Vec<usize> = (0..eps.len())
        .filter(|&i| errors[i] > RESOLUTION * floor[i])
        .collect();
    resolved.sort_by(|&i, &j| eps[i].total_cmp(&eps[j]));
    match resolved[..] {
        [i, j, ..] => Some((errors[j].ln() - errors[i].ln()) / (eps[j].ln() - eps[i].ln())),
        _ => None,
    }
}

/// The order checks for the coefficients a_2 .. a_8 (closed forms first).
fn order_checks(
    eps: &[f64],
    simulated: &[f64],
    exact: &[ExactMean],
    coefficients: [(f64, &'static str); 4],
) -> Vec<OrderCheck> {
    let exact_floor: Vec<f64> = exact
        .iter()
        .map(|e| e.error.max(1e-15 * e.value.abs()))
        .collect();
    let simulation_floor: Vec<f64> = exact
        .iter()
        .zip(simulated)
        .zip(&exact_floor)
        .map(|((e, s), floor)| (s - e.value).abs().max(*floor))
        .collect();
    ORDERS
        .iter()
        .enumerate()
        .map(|(k, &order)| {
            let a: Vec<f64> = coefficients.iter().map(|(a, _)| *a).collect();
            let series: Vec<f64> = eps.iter().map(|&e| series_sum(&a, e, order)).collect();
            let error_vs_exact: Vec<f64> = exact
                .iter()
                .zip(&series)
                .map(|(e, s)| (e.value - s).abs())
                .collect();
            let error_vs_simulation: Vec<f64> = simulated
                .iter()
                .zip(&series)
                .map(|(a, s)| (a - s).abs())
                .collect();
            OrderCheck {
                order,
                coefficient_source: coefficients[k].1,
                slope_vs_exact: resolved_slope(eps, &error_vs_exact, &exact_floor),
                slope_vs_simulation: resolved_slope(eps, &error_vs_simulation, &simulation_floor),
                expected_slope: (order + 2) as f64,
                series,
                error_vs_exact,
                error_vs_simulation,
            }
        })
        .collect()
}

fn convergence(
    eps: &[f64],
    abar: Vec<f64>,
    exact: Vec<ExactMean>,
    coefficients: [(f64, &'static str); 4],
) -> Convergence {
    let a: Vec<f64> = coefficients.iter().map(|(a, _)| *a).collect();
    let series2: Vec<f64> = eps.iter().map(|&e| series_sum(&a, e, 2)).collect();
    let series4: Vec<f64> = eps.iter().map(|&e| series_sum(&a, e, 4)).collect();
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
        orders: order_checks(eps, &abar, &exact, coefficients),
        exact: exact.iter().map(|e| e.value).collect(),
        exact_error: exact.iter().map(|e| e.error).collect(),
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
    /// rad
    pub phi0: f64,
    pub phi0_label: String,
    pub parameters: Nondimensional,
    pub definition: &'static str,
}

/// `progress(k, n)` is called after each amplitude. Fails where the exact formula or the
/// Cauchy integral for a8 does (an amplitude at a singular angle).
pub fn verify(
    p: &Nondimensional,
    phi0: Phi0,
    eps: &[f64],
    mut progress: impl FnMut(usize, usize),
) -> Result<VerifyReport, ExactError> {
    assert!(eps.len() >= 2, "verify needs at least two amplitudes");
    let c = Coefficients::new(p, phi0);
    let a8 = |velocity| -> Result<f64, ExactError> {
        Ok(exact::series_coefficients(p, phi0, velocity, 8)?.terms[3].1)
    };
    let closed = "closed form";
    let cauchy = "Cauchy integral of the exact formula (no closed form)";
    let (mut abar, mut abar1, mut exact_v, mut exact_v1) = (vec![], vec![], vec![], vec![]);
    for (k, &e) in eps.iter().enumerate() {
        abar.push(numeric_mean_acceleration(
            p,
            phi0,
            e,
            SIMULATED_PERIODS,
            Velocity::V,
        ));
        abar1.push(numeric_mean_acceleration(
            p,
            phi0,
            e,
            SIMULATED_PERIODS,
            Velocity::V1,
        ));
        exact_v.push(exact::mean_acceleration(p, phi0, e, Velocity::V)?);
        exact_v1.push(exact::mean_acceleration(p, phi0, e, Velocity::V1)?);
        progress(k + 1, eps.len());
    }
    Ok(VerifyReport {
        v: convergence(
            eps,
            abar,
            exact_v,
            [
                (c.a2, closed),
                (c.a4, closed),
                (c.a6, closed),
                (a8(Velocity::V)?, cauchy),
            ],
        ),
        v1: convergence(
            eps,
            abar1,
            exact_v1,
            [
                (c.v1_a2, closed),
                (c.v1_a4, closed),
                (c.v1_a6, closed),
                (a8(Velocity::V1)?, cauchy),
            ],
        ),
        phi0: phi0.radians(),
        phi0_label: phi0.to_string(),
        parameters: *p,
        definition: crate::asymptotics::MEAN_ACCELERATION,
    })
}
