//! `twistcar reversal`'s result: the exact sign changes of the mean acceleration, the direction
//! of travel between them, the truncated series' first roots and the series' radius of
//! convergence (an example is in [`super::series`]).

use super::direction::{self, DIRECTION_MEANING, Direction, DirectionOver};
use super::series::{ExpansionPoint, Term, radius_verdict, series_root_caveat, terms};
use crate::asymptotics::exact::{self, ExactError, SingularSource};
use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0};
use std::collections::BTreeMap;

/// A complex angle where f1, f2, f3 are singular.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Singularity {
    pub re: f64,
    pub im: f64,
    pub source: SingularSource,
}

/// `twistcar reversal`: the exact sign changes of the mean acceleration, the truncated
/// series' first roots and the series' radius of convergence.
#[derive(Clone, Debug, serde::Serialize)]
pub struct ReversalResult {
    #[serde(flatten)]
    pub at: ExpansionPoint,
    pub velocity: Velocity,
    pub eps_max: f64,
    pub parameters: Nondimensional,
    pub roots: Vec<f64>,
    /// The smallest positive root of the series truncated at each order (by order).
    pub estimates: BTreeMap<String, Option<f64>>,
    /// By order, where that root lies beyond the radius or beyond pi.
    pub estimate_caveats: BTreeMap<String, String>,
    /// The other velocity's exact sign changes in (0, eps_max] (v1 for v, v for v1): the
    /// direction of motion depends on which velocity is meant.
    pub other_velocity: Velocity,
    pub other_velocity_roots: Vec<f64>,
    /// Which way the vehicle goes from rest over (0, eps_max]: its direction at small amplitude
    /// (the sign of v1_a2) and where v1's exact mean acceleration changes sign.
    pub direction: Vec<DirectionOver>,
    pub direction_meaning: &'static str,
    pub radius: f64,
    pub radius_verdict: String,
    pub radius_source: &'static str,
    pub analytic_within: f64,
    pub radius_ratio_test: Option<f64>,
    pub singular_angles: Vec<Singularity>,
    pub coefficients: Vec<Term>,
    /// (order, estimate) in increasing order (for the text).
    #[serde(skip)]
    pub estimates_by_order: Vec<(usize, Option<f64>)>,
}

impl ReversalResult {
    pub fn compute(
        p: &Nondimensional,
        phi0: Phi0,
        velocity: Velocity,
        eps_max: f64,
        order: usize,
    ) -> Result<Self, ExactError> {
        let roots = exact::reversal_amplitudes(p, phi0, velocity, eps_max)?;
        let other_velocity = match velocity {
            Velocity::V => Velocity::V1,
            Velocity::V1 => Velocity::V,
        };
        let other_velocity_roots = exact::reversal_amplitudes(p, phi0, other_velocity, eps_max)?;
        let series = exact::series_coefficients(p, phi0, velocity, order)?;
        let (v1_series, v1_roots) = match velocity {
            Velocity::V1 => (series.clone(), &roots),
            Velocity::V => (
                exact::series_coefficients(p, phi0, Velocity::V1, 2)?,
                &other_velocity_roots,
            ),
        };
        let (_, v1_a2, v1_a2_error) = v1_series.terms[0];
        let direction =
            direction::intervals(Direction::of_forward(v1_a2, v1_a2_error), v1_roots, eps_max);
        let radius = exact::convergence_radius(p, phi0);
        let radius_ratio_test = exact::ratio_radius(&series);
        let coefficient_terms = terms(&series);
        let coefficients: Vec<f64> = series.terms.iter().map(|t| t.1).collect();
        let estimates_by_order: Vec<(usize, Option<f64>)> = (2..=order / 2)
            .map(|k| (2 * k, exact::truncated_root(&coefficients[..k])))
            .collect();
        Ok(ReversalResult {
            at: phi0.into(),
            velocity,
            eps_max,
            parameters: *p,
            roots,
            estimates: estimates_by_order
                .iter()
                .map(|(n, e)| (n.to_string(), *e))
                .collect(),
            estimate_caveats: estimates_by_order
                .iter()
                .filter_map(|(n, e)| Some((n.to_string(), series_root_caveat((*e)?, radius)?)))
                .collect(),
            other_velocity,
            other_velocity_roots,
            direction,
            direction_meaning: DIRECTION_MEANING,
            radius,
            radius_verdict: radius_verdict(radius, radius_ratio_test, &coefficient_terms),
            radius_source: "the nearest zero of w_v^T M_b w_v; the zeros of g were removable for the mean acceleration where checked (numerically): compare radius_ratio_test",
            analytic_within: exact::singular_distance(p, phi0),
            radius_ratio_test,
            singular_angles: exact::singular_angles(p, phi0)
                .iter()
                .map(|a| Singularity {
                    re: a.angle.re,
                    im: a.angle.im,
                    source: a.source,
                })
                .collect(),
            coefficients: coefficient_terms,
            estimates_by_order,
        })
    }
}
