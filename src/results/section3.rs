//! Section 3.3's results: Figure 5a's reversal interval in beta1 and Figure 5c's reversal
//! amplitudes of the Landshark, exact, by the series and by simulation.
//!
//! ```
//! use twistcar::results::section3::Fig5a;
//!
//! // Figure 5a: v1_a2 against beta1 for Section 3.3's cases, beside simulation at eps = 0.6
//! let fig = Fig5a::compute(&mut |_| {});
//! for case in &fig.cases {
//!     let scale = case.v1_a2.iter().fold(0.0f64, |m, a| m.max(a.abs()));
//!     for (k, &beta) in fig.simulated_betas.iter().enumerate() {
//!         let i = fig.betas.iter().position(|&b| (b - beta).abs() < 1e-12).unwrap();
//!         // away from its zero, the closed form's sign is the simulated direction of travel
//!         if case.v1_a2[i].abs() > 0.2 * scale {
//!             assert_eq!(case.simulated[k] > 0.0, case.v1_a2[i] > 0.0);
//!         }
//!     }
//! }
//! ```

use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::exact;
use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0, Preset};
use crate::scenarios::{section3_text_vehicle, section3_vehicles};
use crate::simulation::mean_motion::numeric_mean_acceleration;

/// The Landshark of Figures 5b-5e: its parameters at (alpha, kappa), its phi0, its kappa and
/// the three alphas of Figure 5c (the reversing one's index).
pub use crate::scenarios::{
    LANDSHARK_ALPHAS, LANDSHARK_KAPPA, LANDSHARK_PHI0, LANDSHARK_REVERSING, landshark,
};
/// Periods of the reduced ODE behind each simulated mean acceleration.
pub use crate::simulation::mean_motion::SIMULATED_PERIODS;

/// `n + 1` points `step * i`, i = 0..=n (exact multiples, the same in every result).
pub fn grid(step: f64, from: usize, to: usize) -> Vec<f64> {
    (from..=to).map(|i| step * i as f64).collect()
}

/// One of Figure 5a's vehicles: v1_a2 on [`Fig5a::betas`] and the simulated mean acceleration
/// of v1 over eps^2 on [`Fig5a::simulated_betas`].
pub struct Fig5aCase {
    pub label: String,
    pub parameters: Nondimensional,
    pub v1_a2: Vec<f64>,
    pub simulated: Vec<f64>,
}

/// Figure 5a: the forward speed's leading coefficient v1_a2 against beta1 (phi0 = pi) for
/// Section 3.3's three vehicles, beside simulation at Section 2's amplitude.
pub struct Fig5a {
    /// Section 2's amplitude, rad.
    pub eps: f64,
    pub betas: Vec<f64>,
    pub simulated_betas: Vec<f64>,
    pub cases: Vec<Fig5aCase>,
    pub summary: Fig5aSummary,
}

/// Figure 5a's numbers for the README: case (iii)'s ratios and the beta1 range where its
/// forward speed reverses (v1_a2 > 0, scanned in steps of [`FIG5A_SCAN_STEP`]), and the
/// largest v1_a2 over beta1 for the ratios the text quotes ([`section3_text_vehicle`]).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5aSummary {
    pub disc: DiscRatios,
    pub disc_reversal_beta1: Option<[f64; 2]>,
    pub text_case_max_v1_a2: f64,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct DiscRatios {
    pub alpha: f64,
    pub eta1: f64,
    pub kappa: f64,
}

/// The beta1 step of Figure 5a's reversal interval.
pub const FIG5A_SCAN_STEP: f64 = 1e-4;

fn v1_a2(p: &Nondimensional, beta1: f64) -> f64 {
    Coefficients::new(&Nondimensional { beta1, ..*p }, Phi0::Pi).v1_a2
}

impl Fig5a {
    pub fn compute(progress: &mut dyn FnMut(&str)) -> Self {
        let eps = Preset::Robot.input().eps;
        let betas = grid(0.01, 0, 100);
        let simulated_betas = grid(0.05, 0, 20);
        let cases = section3_vehicles()
            .into_iter()
            .enumerate()
            .map(|(k, (label, p))| {
                let simulated = simulated_betas
                    .iter()
                    .map(|&beta1| {
                        let q = Nondimensional { beta1, ..p };
                        numeric_mean_acceleration(
                            &q,
                            Phi0::Pi,
                            eps,
                            SIMULATED_PERIODS,
                            Velocity::V1,
                        ) / (eps * eps)
                    })
                    .collect();
                progress(&format!("fig5a: case {} of 3", k + 1));
                Fig5aCase {
                    label,
                    parameters: p,
                    v1_a2: betas.iter().map(|&b| v1_a2(&p, b)).collect(),
                    simulated,
                }
            })
            .collect();
        Fig5a {
            eps,
            betas,
            simulated_betas,
            cases,
            summary: Fig5aSummary::compute(),
        }
    }
}

impl Fig5aSummary {
    pub fn compute() -> Self {
        let disc = Preset::Disc
            .physical()
            .expect("disc is dimensional")
            .nondimensional();
        let scan = grid(FIG5A_SCAN_STEP, 0, (1.0 / FIG5A_SCAN_STEP).round() as usize);
        let reversing: Vec<f64> = scan
            .iter()
            .copied()
            .filter(|&b| v1_a2(&disc, b) > 0.0)
            .collect();
        let text = section3_text_vehicle();
        Fig5aSummary {
            disc: DiscRatios {
                alpha: disc.alpha,
                eta1: disc.eta1,
                kappa: disc.kappa,
            },
            disc_reversal_beta1: reversing
                .first()
                .map(|lo| [*lo, *reversing.last().unwrap()]),
            text_case_max_v1_a2: scan
                .iter()
                .map(|&b| v1_a2(&text, b))
                .fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

/// The highest series order of Figure 5c's estimates.
pub const FIG5C_ORDER: usize = 10;
/// Tolerance in eps of the simulated sign change of Figure 5c.
pub const SIGN_CHANGE_TOLERANCE: f64 = 1e-4;
/// Largest amplitude of Figure 5c, rad.
pub const FIG5C_EPS_MAX: f64 = 1.2;

/// One simulated amplitude of Figure 5c with the exact value and the series there.
#[derive(Clone, Copy, Debug)]
pub struct Fig5cPoint {
    pub eps: f64,
    pub exact: f64,
    pub series4: f64,
    pub series6: f64,
    pub simulated: f64,
}

/// One of Figure 5c's vehicles (kappa = [`LANDSHARK_KAPPA`], alpha of [`LANDSHARK_ALPHAS`]).
pub struct Fig5cVehicle {
    pub alpha: f64,
    pub kappa: f64,
    /// On [`Fig5c::eps_fine`]: the exact mean acceleration and the series to eps^4 and eps^6.
    pub exact: Vec<f64>,
    pub series4: Vec<f64>,
    pub series6: Vec<f64>,
    pub simulated: Vec<Fig5cPoint>,
    /// eps0 = sqrt(|a2/a4|), if a2 a4 < 0.
    pub eps0: Option<f64>,
}

/// Figure 5c: the Landshark's mean acceleration of v against eps, and where the reversing
/// vehicle's direction of motion reverses by each method.
pub struct Fig5c {
    pub eps_fine: Vec<f64>,
    pub vehicles: Vec<Fig5cVehicle>,
    pub summary: Fig5cSummary,
}

/// What Figure 5c shows about the reversing Landshark ([`LANDSHARK_REVERSING`]).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5cSummary {
    pub alpha: f64,
    pub kappa: f64,
    /// Amplitude at which the simulated mean acceleration changes sign (bisection to
    /// [`SIGN_CHANGE_TOLERANCE`]), if it does below [`FIG5C_EPS_MAX`].
    pub simulated_sign_change_eps: Option<f64>,
    /// The first sign change of the exact mean acceleration (`asymptotics::exact`), to 1e-12.
    pub exact_reversal_eps: Option<f64>,
    /// eps0 = sqrt(|a2/a4|) with the derived a2, a4 (`None` if a2 a4 >= 0).
    pub series_eps0: Option<f64>,
    /// The smallest positive root of the series truncated at orders 4, 6, .., [`FIG5C_ORDER`].
    pub series_estimates: Vec<(usize, Option<f64>)>,
    /// eps0 with eq (26)'s a2 and a4 as printed.
    pub printed_eq26_eps0: f64,
    /// The series' radius of convergence: the distance from phi0 to the nearest zero of
    /// w_v^T M_b w_v (`exact::convergence_radius`).
    pub radius_of_convergence: f64,
}

fn simulated(p: &Nondimensional, eps: f64) -> f64 {
    numeric_mean_acceleration(p, LANDSHARK_PHI0, eps, SIMULATED_PERIODS, Velocity::V)
}

/// The first eps of `points` after which the simulated mean acceleration changes sign,
/// refined by bisection.
fn simulated_sign_change(p: &Nondimensional, points: &[Fig5cPoint]) -> Option<f64> {
    let pair = points
        .windows(2)
        .find(|w| w[0].simulated * w[1].simulated < 0.0)?;
    let (mut lo, mut hi) = (pair[0].eps, pair[1].eps);
    let sign_lo = pair[0].simulated.signum();
    while hi - lo > SIGN_CHANGE_TOLERANCE {
        let mid = 0.5 * (lo + hi);
        if simulated(p, mid).signum() == sign_lo {
            lo = mid
        } else {
            hi = mid
        }
    }
    Some(0.5 * (lo + hi))
}

impl Fig5c {
    pub fn compute(progress: &mut dyn FnMut(&str)) -> anyhow::Result<Self> {
        let eps_fine = grid(0.01, 1, 120);
        let eps_simulated = grid(0.05, 1, 24);
        let mut vehicles = vec![];
        for (k, &alpha) in LANDSHARK_ALPHAS.iter().enumerate() {
            let p = landshark(alpha, LANDSHARK_KAPPA);
            let c = Coefficients::new(&p, LANDSHARK_PHI0);
            let exact_at = |e: f64| -> anyhow::Result<f64> {
                Ok(exact::mean_acceleration(&p, LANDSHARK_PHI0, e, Velocity::V)?.value)
            };
            let series = |order: usize| -> Vec<f64> {
                eps_fine
                    .iter()
                    .map(|&e| c.series(Velocity::V, e, order))
                    .collect()
            };
            let simulated = eps_simulated
                .iter()
                .map(|&eps| {
                    Ok(Fig5cPoint {
                        eps,
                        exact: exact_at(eps)?,
                        series4: c.series(Velocity::V, eps, 4),
                        series6: c.series(Velocity::V, eps, 6),
                        simulated: simulated(&p, eps),
                    })
                })
                .collect::<anyhow::Result<_>>()?;
            vehicles.push(Fig5cVehicle {
                alpha,
                kappa: LANDSHARK_KAPPA,
                exact: eps_fine
                    .iter()
                    .map(|&e| exact_at(e))
                    .collect::<anyhow::Result<_>>()?,
                series4: series(4),
                series6: series(6),
                simulated,
                eps0: c.critical_amplitude(),
            });
            progress(&format!("fig5c: vehicle {} of 3", k + 1));
        }
        let reversing = &vehicles[LANDSHARK_REVERSING];
        let (alpha, kappa) = (reversing.alpha, reversing.kappa);
        let p = landshark(alpha, kappa);
        let series = exact::series_coefficients(&p, LANDSHARK_PHI0, Velocity::V, FIG5C_ORDER)?;
        let coefficients: Vec<f64> = series.terms.iter().map(|t| t.1).collect();
        let summary = Fig5cSummary {
            alpha,
            kappa,
            simulated_sign_change_eps: simulated_sign_change(&p, &reversing.simulated),
            exact_reversal_eps: exact::reversal_amplitudes(
                &p,
                LANDSHARK_PHI0,
                Velocity::V,
                FIG5C_EPS_MAX,
            )?
            .first()
            .copied(),
            series_eps0: reversing.eps0,
            series_estimates: (2..=FIG5C_ORDER / 2)
                .map(|k| (2 * k, exact::truncated_root(&coefficients[..k])))
                .collect(),
            radius_of_convergence: exact::convergence_radius(&p, LANDSHARK_PHI0),
            printed_eq26_eps0: (crate::crosscheck::paper::eq26_a2(alpha, kappa)
                / crate::crosscheck::paper::eq26_a4(alpha, kappa))
            .abs()
            .sqrt(),
        };
        Ok(Fig5c {
            eps_fine,
            vehicles,
            summary,
        })
    }
}
