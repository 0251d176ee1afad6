//! The agreement of our model with Bizyaev, Borisov and Mamaev's published roller-racer
//! equations ([`crate::crosscheck::roller_racer`]) over a seeded sample, as
//! `figures/summary.json` reports it (`roller_racer`) and the README quotes it.
//!
//! ```
//! use twistcar::results::roller_racer::RollerRacerAgreement;
//!
//! // their equations integrated by another integrator agree with ours to rounding
//! let agreement = RollerRacerAgreement::compute().unwrap();
//! assert!(agreement.cases >= 8);
//! assert!(agreement.v1_from_rest < 1e-9 && agreement.mean_acceleration < 1e-9);
//! ```

use crate::crosscheck::roller_racer::{self as rr, LABELINGS};
use std::f64::consts::PI;

/// The sample's seed and size: a few cases per comparison keep `twistcar figures` fast; the
/// tests (tests/bizyaev_borisov_mamaev.rs) draw 20 or more on other seeds.
const SEED: u64 = 2018;
const CASES: usize = 8;
/// Periods of each run from rest.
const PERIODS: f64 = 4.0;

/// The largest relative difference of each comparison over [`CASES`] cases in both labelings.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct RollerRacerAgreement {
    pub cases: usize,
    pub periods_from_rest: f64,
    /// v1(t) and the heading from rest, relative to the run's largest |v1| and |theta - theta0|,
    /// without and with resistance.
    pub v1_from_rest: f64,
    pub heading_from_rest: f64,
    /// The mean acceleration of v1 without resistance.
    pub mean_acceleration: f64,
    /// Their C against our c, and D against our c, e (relative to D's scale), at the angles of
    /// the runs' inputs.
    pub drag_rate: f64,
    pub drag_phi_term: f64,
    /// With resistance: the steady mean of v1 and the Floquet multiplier.
    pub steady_mean_v1: f64,
    pub multiplier: f64,
}

fn rel((theirs, ours): rr::Pair) -> f64 {
    (theirs - ours).abs() / ours.abs()
}

impl RollerRacerAgreement {
    pub fn compute() -> anyhow::Result<Self> {
        let ideal = rr::cases(SEED, CASES, &[0.2, 0.5, 0.8], false);
        let resisted = rr::cases(SEED + 1, CASES, &[0.2, 0.5, 0.8], true);
        let mut a = RollerRacerAgreement {
            cases: CASES,
            periods_from_rest: PERIODS,
            v1_from_rest: 0.0,
            heading_from_rest: 0.0,
            mean_acceleration: 0.0,
            drag_rate: 0.0,
            drag_phi_term: 0.0,
            steady_mean_v1: 0.0,
            multiplier: 0.0,
        };
        for labeling in LABELINGS {
            for case in ideal.iter().chain(&resisted) {
                let d = rr::from_rest(case, labeling, PERIODS)?;
                a.v1_from_rest = a.v1_from_rest.max(d.v1);
                a.heading_from_rest = a.heading_from_rest.max(d.heading);
            }
            for case in &ideal {
                a.mean_acceleration = a
                    .mean_acceleration
                    .max(rel(rr::mean_acceleration(case, labeling)?));
            }
            for case in &resisted {
                let s = rr::steady(case, labeling)?;
                a.steady_mean_v1 = a.steady_mean_v1.max(rel(s.mean_v1));
                a.multiplier = a.multiplier.max(rel(s.multiplier));
                for j in 0..8 {
                    let t = PI * j as f64 / (4.0 * case.omega);
                    let (phi, dphi, _) = case.steering().at(t);
                    if let Some((c, d, scale)) =
                        rr::drag_terms(&case.p, &case.rolling, case.omega, (phi, dphi), labeling)
                    {
                        a.drag_rate = a.drag_rate.max(rel(c));
                        if scale > 0.0 {
                            a.drag_phi_term = a.drag_phi_term.max((d.0 - d.1).abs() / scale);
                        }
                    }
                }
            }
        }
        Ok(a)
    }
}
