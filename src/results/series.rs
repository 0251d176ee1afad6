//! The series commands' results (`coeffs`, `meanacc`; `reversal`'s in [`super::reversal`]): each
//! computed once into a typed value whose `Serialize` is the command's JSON and from which its text is printed.
//!
//! ```
//! use twistcar::params::{Phi0, Preset};
//! use twistcar::results::Velocity;
//! use twistcar::results::reversal::ReversalResult;
//! use twistcar::results::series::{CoefficientsResult, MeanAccelerationResult};
//!
//! // Section 2's robot about the straightened configuration (phi0 = pi)
//! let robot = Preset::Robot.physical().unwrap();
//! let p = robot.nondimensional();
//! let coeffs = CoefficientsResult::compute(&p, Phi0::Pi, Some(robot), None).unwrap();
//! // the SI mean acceleration is l1 omega^2 times the nondimensional one
//! assert!(coeffs.si.is_some() && coeffs.coefficients.v1_a2 < 0.0);
//!
//! // the exact mean acceleration of v1 beside a simulation of the reduced ODE (an independent
//! // path): at a small amplitude both are a2 eps^2 to leading order
//! let m = MeanAccelerationResult::compute(&p, Phi0::Pi, Velocity::V1, &[0.2], 4, true, |_, _| {})
//!     .unwrap();
//! let row = &m.rows[0];
//! assert!((row.simulated.unwrap() - row.exact).abs() < 1e-6 * row.exact.abs());
//!
//! // where v1's mean acceleration changes sign, the simulated one changes sign too
//! let r = ReversalResult::compute(&p, Phi0::Pi, Velocity::V1, 3.0, 8).unwrap();
//! for &root in &r.roots {
//!     let around = [0.98 * root, 1.02 * root];
//!     let m = MeanAccelerationResult::compute(&p, Phi0::Pi, Velocity::V1, &around, 4, true, |_, _| {})
//!         .unwrap();
//!     let (below, above) = (m.rows[0].simulated.unwrap(), m.rows[1].simulated.unwrap());
//!     assert!(below * above < 0.0);
//! }
//! ```

use super::direction::{DIRECTION_MEANING, Direction};
use crate::asymptotics::coefficients::{Coefficients, series_sum};
use crate::asymptotics::exact::{self, ExactError, SeriesCoefficients};
use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0, Physical};
use crate::simulation::mean_motion::{
    SIMULATED_PERIODS, friction_scale, numeric_mean_acceleration,
};
use std::collections::BTreeMap;

/// The expansion point as a number and as people name it.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ExpansionPoint {
    pub phi0: f64,
    /// `0` or `pi`.
    pub phi0_label: String,
}

impl From<Phi0> for ExpansionPoint {
    fn from(phi0: Phi0) -> Self {
        ExpansionPoint {
            phi0: phi0.radians(),
            phi0_label: phi0.to_string(),
        }
    }
}

/// One Taylor coefficient of the exact mean acceleration, with its error estimate.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Term {
    pub order: usize,
    pub a: f64,
    pub error: f64,
    /// Whether the error estimate is below a tenth of the value ([`exact::RESOLVED`]); an
    /// unresolved coefficient is not known to one digit and the ratio test skips it.
    pub resolved: bool,
}

pub(super) fn terms(s: &SeriesCoefficients) -> Vec<Term> {
    s.terms
        .iter()
        .map(|&(order, a, error)| Term {
            order,
            a,
            error,
            resolved: exact::resolved(a, error),
        })
        .collect()
}

/// Why a root of a truncated series says nothing about the motion, if it does not: a root
/// beyond the radius of convergence is an artefact of the truncation (the truncated series
/// diverge there as the order grows), and no steering amplitude beyond pi is one the
/// expansion was meant for.
pub fn series_root_caveat(eps: f64, radius: f64) -> Option<String> {
    if eps > radius {
        Some(format!(
            "beyond the series' radius of convergence {radius:.6}"
        ))
    } else if eps > std::f64::consts::PI {
        Some("beyond pi".to_string())
    } else {
        None
    }
}

/// Which of the two radius estimates to believe, in one sentence.
pub fn radius_verdict(radius: f64, ratio_test: Option<f64>, coefficients: &[Term]) -> String {
    let resolved = coefficients.iter().filter(|t| t.resolved).count();
    match ratio_test {
        None => format!(
            "use {radius:.6}: the ratio test has no two consecutive resolved coefficients ({resolved} of {} resolved)",
            coefficients.len()
        ),
        Some(r) if (r - radius).abs() <= 0.1 * radius => format!(
            "the ratio test ({r:.6}) agrees with the distance to the nearest zero of w_v^T M_b w_v ({radius:.6}) within 10%"
        ),
        Some(r) => format!(
            "use {radius:.6}, the distance to the nearest zero of w_v^T M_b w_v (computed, not estimated); the ratio test's {r:.6} rests on finitely many coefficients ({resolved} of {} resolved) and approaches the radius only as the order grows{}",
            coefficients.len(),
            if r > radius {
                " (a larger value can also mean that this singularity is weak or cancels in the mean)"
            } else {
                ""
            }
        ),
    }
}

/// The mean-acceleration coefficients in SI for a vehicle of rear length `l1`: a_k l1, in m,
/// so that a_bar = (a2 l1 eps^2 + a4 l1 eps^4 + ...) omega^2 is in m/s^2 at the input's omega.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SiCoefficients {
    pub a2_l1: f64,
    pub a4_l1: f64,
    pub a6_l1: f64,
    pub v1_a2_l1: f64,
    pub v1_a4_l1: f64,
    pub v1_a6_l1: f64,
    pub meaning: &'static str,
}

pub const SI_MEANING: &str = "a_k l1 in m: the mean acceleration in m/s^2 is (a2 l1 eps^2 + a4 l1 eps^4 + a6 l1 eps^6) omega^2 with omega in rad/s (v1_*: of the forward speed v1)";

impl SiCoefficients {
    pub fn new(c: &Coefficients, l1: f64) -> Self {
        SiCoefficients {
            a2_l1: c.a2 * l1,
            a4_l1: c.a4 * l1,
            a6_l1: c.a6 * l1,
            v1_a2_l1: c.v1_a2 * l1,
            v1_a4_l1: c.v1_a4 * l1,
            v1_a6_l1: c.v1_a6 * l1,
            meaning: SI_MEANING,
        }
    }

    /// (name, value in m) in the order printed.
    pub fn list(&self) -> [(&'static str, f64); 6] {
        [
            ("a2_l1", self.a2_l1),
            ("a4_l1", self.a4_l1),
            ("a6_l1", self.a6_l1),
            ("v1_a2_l1", self.v1_a2_l1),
            ("v1_a4_l1", self.v1_a4_l1),
            ("v1_a6_l1", self.v1_a6_l1),
        ]
    }
}

/// Whether the 4th-order series reverses, for v and for v1.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Reverses {
    pub v: bool,
    pub v1: bool,
}

/// `coeffs --order N`: the Taylor coefficients of the exact mean acceleration of v and v1.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CauchySeries {
    pub v: Vec<Term>,
    pub v1: Vec<Term>,
    pub method: &'static str,
    pub circle: f64,
}

/// `twistcar coeffs`: the closed-form coefficients of a vehicle about phi0.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CoefficientsResult {
    #[serde(flatten)]
    pub coefficients: Coefficients,
    pub eps0: Option<f64>,
    pub v1_eps0: Option<f64>,
    pub eps0_meaning: &'static str,
    /// Why eps0 means nothing, where it lies beyond the series' radius of convergence or pi.
    pub eps0_caveat: Option<String>,
    pub v1_eps0_caveat: Option<String>,
    /// The series' radius of convergence in eps (the nearest singular angle's distance).
    pub radius_of_convergence: f64,
    pub reverses: Reverses,
    pub reverses_meaning: &'static str,
    #[serde(flatten)]
    pub at: ExpansionPoint,
    pub parameters: Nondimensional,
    pub parameters_si: Option<Physical>,
    pub si: Option<SiCoefficients>,
    pub velocity: &'static str,
    pub mean_acceleration: &'static str,
    pub series: Option<CauchySeries>,
}

impl CoefficientsResult {
    /// The coefficients of `p` about `phi0`, in SI too for a dimensional vehicle, with the
    /// exact series to `order` if asked.
    pub fn compute(
        p: &Nondimensional,
        phi0: Phi0,
        physical: Option<Physical>,
        order: Option<usize>,
    ) -> Result<Self, ExactError> {
        let c = Coefficients::new(p, phi0);
        let radius = exact::convergence_radius(p, phi0);
        let eps0 = c.critical_amplitude();
        let v1_eps0 = (c.v1_a2 * c.v1_a4 < 0.0).then(|| (c.v1_a2 / c.v1_a4).abs().sqrt());
        let caveat = |e: Option<f64>| e.and_then(|e| series_root_caveat(e, radius));
        let cauchy = match order {
            Some(n) => Some((
                exact::series_coefficients(p, phi0, Velocity::V, n)?,
                exact::series_coefficients(p, phi0, Velocity::V1, n)?,
            )),
            None => None,
        };
        Ok(CoefficientsResult {
            coefficients: c,
            eps0,
            v1_eps0,
            eps0_meaning: "eps0 = sqrt(|a2/a4|) (eq 25), where a2 eps^2 + a4 eps^4 changes sign; null where a2 a4 >= 0 (the 4th-order series keeps its sign). v1_eps0 the same with v1_a2, v1_a4. eps0_caveat is set where eps0 lies beyond the radius of convergence or beyond pi: such a root means nothing. The exact sign changes: `twistcar reversal`",
            eps0_caveat: caveat(eps0),
            v1_eps0_caveat: caveat(v1_eps0),
            radius_of_convergence: radius,
            reverses: Reverses {
                v: c.a2 * c.a4 < 0.0,
                v1: c.v1_a2 * c.v1_a4 < 0.0,
            },
            reverses_meaning: "a2 a4 < 0: by the 4th-order series the direction of motion reverses as the amplitude grows (Fig 5b)",
            at: phi0.into(),
            parameters: *p,
            parameters_si: physical,
            si: physical.map(|v| SiCoefficients::new(&c, v.l1)),
            velocity: "a2..d4, a6: v, the constraint-free velocity of eq (13); v1_*: rear-axle forward speed v1 = p1'.e1; units of l1 omega (time 1/omega)",
            mean_acceleration: crate::asymptotics::MEAN_ACCELERATION,
            series: cauchy.as_ref().map(|(v, v1)| CauchySeries {
                v: terms(v),
                v1: terms(v1),
                method: "Cauchy integral of the exact mean acceleration over |eps| = circle; error: change against a circle 0.8 as large",
                circle: v.circle,
            }),
        })
    }
}

/// One amplitude of `twistcar meanacc`.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MeanAccelerationRow {
    pub eps: f64,
    pub exact: f64,
    pub exact_error: f64,
    /// The series truncated at each order, by order.
    pub series: BTreeMap<String, f64>,
    pub beyond_radius: bool,
    pub simulated: Option<f64>,
    /// With the simulation: K of the friction coefficient the no-skid motion needs over the
    /// same periods, mu = K l1 omega^2 / g (null where an axle would tip or the run failed).
    pub friction_per_l1_omega2_over_g: Option<f64>,
    /// The exact mean accelerations of both velocities (`exact` is the asked one's).
    pub v: ExactValue,
    pub v1: ExactValue,
    /// Which way the vehicle goes from rest at this amplitude: the sign of v1's.
    pub direction: Direction,
}

/// An exact mean acceleration and its error bound.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct ExactValue {
    pub exact: f64,
    pub error: f64,
}

/// `twistcar meanacc`: the exact mean acceleration at each amplitude beside its truncated
/// series and, if asked, simulation.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MeanAccelerationResult {
    pub velocity: Velocity,
    #[serde(flatten)]
    pub at: ExpansionPoint,
    pub parameters: Nondimensional,
    pub series_circle: f64,
    pub radius_of_convergence: f64,
    pub beyond_radius_meaning: &'static str,
    pub rows: Vec<MeanAccelerationRow>,
    pub direction_meaning: &'static str,
    /// The Taylor coefficients the series are summed from.
    pub series_coefficients: Vec<Term>,
    pub mean_acceleration: &'static str,
    /// Where the amplitudes leave the model's validity ([`super::validity`]).
    pub warnings: Vec<super::validity::Warning>,
    /// The series' orders, in the rows' `series`.
    #[serde(skip)]
    pub orders: Vec<usize>,
}

impl MeanAccelerationResult {
    /// `progress(i, n)` after amplitude i of n.
    pub fn compute(
        p: &Nondimensional,
        phi0: Phi0,
        velocity: Velocity,
        amplitudes: &[f64],
        order: usize,
        simulate: bool,
        mut progress: impl FnMut(usize, usize),
    ) -> Result<Self, ExactError> {
        let series = exact::series_coefficients(p, phi0, velocity, order)?;
        let radius = exact::convergence_radius(p, phi0);
        let coefficients: Vec<f64> = series.terms.iter().map(|&(_, a, _)| a).collect();
        let orders: Vec<usize> = series.terms.iter().map(|t| t.0).collect();
        let mut rows = vec![];
        for (i, &eps) in amplitudes.iter().enumerate() {
            progress(i + 1, amplitudes.len());
            let [v, v1] = [Velocity::V, Velocity::V1].map(|w| {
                exact::mean_acceleration(p, phi0, eps, w).map(|m| ExactValue {
                    exact: m.value,
                    error: m.error,
                })
            });
            let (v, v1) = (v?, v1?);
            let exact = if velocity == Velocity::V { v } else { v1 };
            rows.push(MeanAccelerationRow {
                eps,
                exact: exact.exact,
                exact_error: exact.error,
                series: orders
                    .iter()
                    .map(|&n| (n.to_string(), series_sum(&coefficients, eps, n)))
                    .collect(),
                beyond_radius: eps > radius,
                simulated: simulate
                    .then(|| numeric_mean_acceleration(p, phi0, eps, SIMULATED_PERIODS, velocity)),
                friction_per_l1_omega2_over_g: simulate
                    .then(|| friction_scale(p, phi0, eps, SIMULATED_PERIODS))
                    .flatten(),
                v,
                v1,
                direction: Direction::of_forward(v1.exact, v1.error),
            });
        }
        Ok(MeanAccelerationResult {
            velocity,
            at: phi0.into(),
            parameters: *p,
            series_circle: series.circle,
            radius_of_convergence: radius,
            beyond_radius_meaning: "eps beyond the series' radius of convergence (`twistcar reversal`): the truncated series diverge there as the order grows; the exact value holds",
            rows,
            direction_meaning: DIRECTION_MEANING,
            series_coefficients: terms(&series),
            mean_acceleration: crate::asymptotics::MEAN_ACCELERATION,
            warnings: super::validity::links_fold(phi0.radians(), amplitudes)
                .into_iter()
                .collect(),
            orders,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The verdict agrees with the zero's distance when the ratio test is within 10% of it,
    /// on either side, and says they differ beyond.
    #[test]
    fn the_radius_verdict_agrees_within_ten_percent() {
        let terms = [Term {
            order: 2,
            a: 1.0,
            error: 0.0,
            resolved: true,
        }];
        for radius in [0.02, 1.0, 50.0] {
            for ratio in [0.95, 1.05, 0.91, 1.09] {
                let verdict = radius_verdict(radius, Some(ratio * radius), &terms);
                assert!(verdict.contains("within 10%"), "{ratio}: {verdict}");
            }
            for ratio in [0.85, 1.2, 3.0] {
                let verdict = radius_verdict(radius, Some(ratio * radius), &terms);
                assert!(!verdict.contains("within 10%"), "{ratio}: {verdict}");
            }
        }
    }
}
