//! `twistcar verify`: the series of the mean acceleration truncated at orders 2, 4, 6 and 8
//! against the exact formula (`asymptotics::exact`) and against the simulated mean acceleration,
//! with the errors' log-log slopes, which must approach 4, 6, 8 and 10 as eps -> 0.
//!
//! a2, a4, a6 are the closed forms of the build step, a8 the Cauchy integral of the exact formula
//! (no closed form). A slope is measured between the two smallest amplitudes whose errors stand
//! [`RESOLUTION`] times above the reference's own error: the quadrature's error estimate for the
//! exact formula (at least 1e-15 of it), and the simulation's distance from the exact formula for
//! the simulation, and where the truncation error is in its asymptotic regime: its next term
//! small beside its first, |a_(n+4)| eps^2 <= [`REGIME`] |a_(n+2)| with both coefficients resolved
//! (Cauchy integrals of the exact formula to order 12), so that the slope measured is n + 2 to
//! about 2 REGIME and not a pre-asymptotic value a correct series also shows. Where fewer than
//! two amplitudes qualify the slope is null (not resolved) and does not enter the pass/fail
//! check.

use super::mean_acceleration::{SIMULATED_PERIODS, friction_scale, numeric_mean_acceleration};
use crate::asymptotics::coefficients::{Coefficients, series_sum};
use crate::asymptotics::exact::{self, ExactError, ExactMean};
use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0};

pub const DEFAULT_EPS: [f64; 5] = [0.4, 0.2, 0.1, 0.05, 0.025];
/// How far above the reference's own error a truncation error must stand to enter a slope.
pub const RESOLUTION: f64 = 100.0;
/// How far a measured log-log error slope may lie from the predicted one (4, 6, 8, 10).
pub const SLOPE_TOLERANCE: f64 = 0.3;

/// The truncation orders checked.
pub const ORDERS: [usize; 4] = [2, 4, 6, 8];
/// The largest ratio of the truncation error's second term to its first at which a slope is
/// measured.
pub const REGIME: f64 = 0.05;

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
    /// By amplitude: whether the truncation error is in its asymptotic regime ([`REGIME`]).
    pub asymptotic: Vec<bool>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Convergence {
    pub eps: Vec<f64>,
    pub abar: Vec<f64>,
    pub series2: Vec<f64>,
    pub series4: Vec<f64>,
    pub err2: Vec<f64>,
    pub err4: Vec<f64>,
    /// Log-log slope of err2 between the two smallest amplitudes (expected 4), shown as the
    /// classic measure; the pass/fail check reads the regime-filtered slopes of `orders`.
    pub slope2: f64,
    /// Log-log slope of err4 between the two smallest amplitudes (expected 6), likewise.
    pub slope4: f64,
    /// The exact mean acceleration at each amplitude and its quadrature error estimate.
    pub exact: Vec<f64>,
    pub exact_error: Vec<f64>,
    pub orders: Vec<OrderCheck>,
}

impl Convergence {
    /// Whether every slope measured in its asymptotic regime is within `tolerance` of its
    /// expected value (the orders 2 and 4 against simulation are among them).
    pub fn slopes_ok(&self, tolerance: f64) -> bool {
        self.slopes_off(tolerance).is_empty()
    }

    /// Each resolved slope farther than `tolerance` from its expected one: (order, against
    /// "exact" or "simulation", slope). The slopes between the two smallest amplitudes
    /// (`slope2`, `slope4`) are shown, not judged: a correct series can be pre-asymptotic there.
    pub fn slopes_off(&self, tolerance: f64) -> Vec<(usize, &'static str, f64)> {
        let mut off = vec![];
        for o in &self.orders {
            for (against, slope) in [
                ("exact", o.slope_vs_exact),
                ("simulation", o.slope_vs_simulation),
            ] {
                if let Some(s) = slope.filter(|s| (s - o.expected_slope).abs() > tolerance) {
                    off.push((o.order, against, s));
                }
            }
        }
        off
    }
}

/// The log-log slope of `errors` between the two smallest amplitudes where they exceed
/// RESOLUTION times `floor` and are `asymptotic`.
fn resolved_slope(eps: &[f64], errors: &[f64], floor: &[f64], asymptotic: &[bool]) -> Option<f64> {
    let mut resolved: Vec<usize> = (0..eps.len())
        .filter(|&i| errors[i] > RESOLUTION * floor[i] && asymptotic[i])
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
    higher: &exact::SeriesCoefficients,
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
            // the truncation error's first two terms, a_(n+2) and a_(n+4)
            let term = |n: usize| {
                higher
                    .terms
                    .iter()
                    .find(|t| t.0 == n)
                    .filter(|t| exact::resolved(t.1, t.2))
                    .map(|t| t.1)
            };
            let asymptotic: Vec<bool> = eps
                .iter()
                .map(|&e| match (term(order + 2), term(order + 4)) {
                    (Some(first), Some(next)) => next.abs() * e * e <= REGIME * first.abs(),
                    _ => false,
                })
                .collect();
            OrderCheck {
                order,
                coefficient_source: coefficients[k].1,
                slope_vs_exact: resolved_slope(eps, &error_vs_exact, &exact_floor, &asymptotic),
                slope_vs_simulation: resolved_slope(
                    eps,
                    &error_vs_simulation,
                    &simulation_floor,
                    &asymptotic,
                ),
                asymptotic,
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
    higher: &exact::SeriesCoefficients,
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
        orders: order_checks(eps, &abar, &exact, coefficients, higher),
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
    /// By amplitude: K of the friction coefficient mu = K l1 omega^2 / g the no-skid motion
    /// needs over the simulated periods (full DAE; null where an axle would tip or the run failed).
    pub friction_per_l1_omega2_over_g: Vec<Option<f64>>,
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
    // a8 and, for the regime of each truncation error, the coefficients to a12
    let higher_v = exact::series_coefficients(p, phi0, Velocity::V, 12)?;
    let higher_v1 = exact::series_coefficients(p, phi0, Velocity::V1, 12)?;
    let a8 = |s: &exact::SeriesCoefficients| s.terms[3].1;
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
                (a8(&higher_v), cauchy),
            ],
            &higher_v,
        ),
        v1: convergence(
            eps,
            abar1,
            exact_v1,
            [
                (c.v1_a2, closed),
                (c.v1_a4, closed),
                (c.v1_a6, closed),
                (a8(&higher_v1), cauchy),
            ],
            &higher_v1,
        ),
        phi0: phi0.radians(),
        phi0_label: phi0.to_string(),
        parameters: *p,
        definition: crate::asymptotics::MEAN_ACCELERATION,
        friction_per_l1_omega2_over_g: eps
            .iter()
            .map(|&e| friction_scale(p, phi0, e, SIMULATED_PERIODS))
            .collect(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The regime-filtered slopes pass the correct series and fail one with a6 off by 1%.
    #[test]
    fn the_slope_check_fails_a_wrong_series_and_passes_the_right_one() {
        let p = crate::params::Preset::Robot
            .physical()
            .unwrap()
            .nondimensional();
        let phi0 = Phi0::Pi;
        let eps = DEFAULT_EPS;
        let report = verify(&p, phi0, &eps, |_, _| {}).unwrap();
        assert!(report.v.slopes_ok(0.3), "{:?}", report.v.orders);
        let c = Coefficients::new(&p, phi0);
        let higher = exact::series_coefficients(&p, phi0, Velocity::V, 12).unwrap();
        let exact: Vec<ExactMean> = eps
            .iter()
            .map(|&e| exact::mean_acceleration(&p, phi0, e, Velocity::V).unwrap())
            .collect();
        let wrong = convergence(
            &eps,
            report.v.abar.clone(),
            exact,
            [
                (c.a2, "closed form"),
                (c.a4, "closed form"),
                (c.a6 * 1.01, "perturbed"),
                (higher.terms[3].1, "Cauchy"),
            ],
            &higher,
        );
        assert!(!wrong.slopes_ok(0.3), "{:?}", wrong.orders);
    }
}
