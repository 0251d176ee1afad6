//! The Landshark's (kappa, alpha) plane of Section 3.3 beyond the paper: Figure 5d's exact first
//! reversal amplitude and how the series' estimates fare against it, and Figure 5e's series
//! coefficients against the order.

use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::exact::{self, ExactMap, ExactMapKind, SeriesCoefficients};
use crate::asymptotics::reversal::{MapSpec, Velocity};
use crate::scenarios::{
    LANDSHARK_ALPHAS, LANDSHARK_KAPPA, LANDSHARK_PHI0, landshark, landshark_map,
};

/// Figure 5d's grid over the Landshark's (kappa, alpha) plane (Figure 5b's ranges).
pub const FIG5D_CELLS: usize = 120;
/// Amplitudes scanned per cell for the exact sign change (as `map --exact --reversal`).
pub const FIG5D_SCAN: usize = 64;
/// The end of Figure 5d's search, rad.
pub const FIG5D_EPS_MAX: f64 = std::f64::consts::PI;
/// The series orders whose first roots Figure 5d compares with the exact amplitude.
pub const FIG5D_ORDERS: [usize; 2] = [4, 6];

/// How a truncated series' first positive root compares with the exact first reversal.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum EstimateCell {
    /// Both reverse: |estimate - exact| / exact.
    RelativeError(f64),
    /// The series predicts a reversal the exact mean acceleration does not make in range.
    EstimateOnly,
    /// The exact mean acceleration reverses; the truncated series has no positive root in range.
    ExactOnly,
    /// Neither reverses.
    Neither,
    /// The exact quadrature failed.
    Failed,
}

impl EstimateCell {
    /// A series root beyond `eps_max`, the end of the exact search, counts as none in range.
    pub fn new(exact: Result<Option<f64>, ()>, estimate: Option<f64>, eps_max: f64) -> Self {
        match (exact, estimate.filter(|e| *e <= eps_max)) {
            (Err(()), _) => EstimateCell::Failed,
            (Ok(Some(e)), Some(s)) => EstimateCell::RelativeError((s - e).abs() / e),
            (Ok(None), Some(_)) => EstimateCell::EstimateOnly,
            (Ok(Some(_)), None) => EstimateCell::ExactOnly,
            (Ok(None), None) => EstimateCell::Neither,
        }
    }
}

/// One cell of Figure 5d: its coefficients, the exact first reversal and the series' roots at
/// the orders of [`FIG5D_ORDERS`].
#[derive(Clone, Copy, Debug)]
pub struct Fig5dCell {
    pub kappa: f64,
    pub alpha: f64,
    pub a2: f64,
    pub a4: f64,
    pub a6: f64,
    pub exact: Result<Option<f64>, ()>,
    pub roots: [Option<f64>; 2],
    pub classes: [EstimateCell; 2],
}

pub struct Fig5d {
    pub spec: MapSpec,
    pub map: ExactMap,
    pub cells: Vec<Fig5dCell>,
    pub summary: Fig5dSummary,
}

/// What Figure 5d shows, counted over its cells.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5dSummary {
    pub cells: usize,
    pub failed: usize,
    pub exact_reversing: usize,
    /// Per order of [`FIG5D_ORDERS`]: cells where both reverse, the median relative error
    /// there, and the cells where only the series or only the exact mean acceleration reverses.
    pub orders: Vec<Fig5dOrder>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5dOrder {
    pub order: usize,
    pub both_reverse: usize,
    pub median_relative_error: Option<f64>,
    pub estimate_only: usize,
    pub exact_only: usize,
}

impl Fig5d {
    pub fn compute() -> Self {
        let spec = MapSpec {
            nx: FIG5D_CELLS,
            ny: FIG5D_CELLS,
            ..landshark_map()
        };
        let map = exact::compute_map(
            &spec,
            ExactMapKind::Reversal {
                eps_max: FIG5D_EPS_MAX,
                scan: FIG5D_SCAN,
            },
            |_, _| {},
        );
        let cells: Vec<Fig5dCell> = map
            .cells
            .iter()
            .map(|c| {
                let mut p = spec.base;
                spec.x.set(&mut p, c.x);
                spec.y.set(&mut p, c.y);
                let k = Coefficients::new(&p, spec.phi0);
                let roots = [
                    exact::truncated_root(&[k.a2, k.a4]),
                    exact::truncated_root(&[k.a2, k.a4, k.a6]),
                ];
                Fig5dCell {
                    kappa: c.x,
                    alpha: c.y,
                    a2: k.a2,
                    a4: k.a4,
                    a6: k.a6,
                    exact: c.exact,
                    roots,
                    classes: roots.map(|r| EstimateCell::new(c.exact, r, FIG5D_EPS_MAX)),
                }
            })
            .collect();
        let summary = Fig5dSummary {
            cells: cells.len(),
            failed: cells.iter().filter(|c| c.exact.is_err()).count(),
            exact_reversing: cells
                .iter()
                .filter(|c| matches!(c.exact, Ok(Some(_))))
                .count(),
            orders: FIG5D_ORDERS
                .iter()
                .enumerate()
                .map(|(i, &order)| {
                    let mut errors: Vec<f64> = cells
                        .iter()
                        .filter_map(|c| match c.classes[i] {
                            EstimateCell::RelativeError(r) => Some(r),
                            _ => None,
                        })
                        .collect();
                    errors.sort_by(f64::total_cmp);
                    let count =
                        |kind: EstimateCell| cells.iter().filter(|c| c.classes[i] == kind).count();
                    Fig5dOrder {
                        order,
                        both_reverse: errors.len(),
                        median_relative_error: errors.get(errors.len() / 2).copied(),
                        estimate_only: count(EstimateCell::EstimateOnly),
                        exact_only: count(EstimateCell::ExactOnly),
                    }
                })
                .collect(),
        };
        Fig5d {
            spec,
            map,
            cells,
            summary,
        }
    }

    /// The cell classes of the order at `FIG5D_ORDERS[i]`, in the map's order.
    pub fn classes(&self, i: usize) -> Vec<EstimateCell> {
        self.cells.iter().map(|c| c.classes[i]).collect()
    }
}

/// The highest order of Figure 5e's coefficients.
pub const FIG5E_ORDER: usize = 30;
/// A coefficient is reliable when its error estimate is at most this fraction of its size.
pub const RELIABLE_FRACTION: f64 = 0.1;

/// One of Figure 5e's vehicles: the Taylor coefficients of its exact mean acceleration of v
/// and the series' radius of convergence.
pub struct Fig5eVehicle {
    pub alpha: f64,
    pub series: SeriesCoefficients,
    pub radius: f64,
}

/// Whether a coefficient (order, value, error estimate) is resolved ([`RELIABLE_FRACTION`]).
pub fn reliable(term: &(usize, f64, f64)) -> bool {
    term.2 <= RELIABLE_FRACTION * term.1.abs()
}

/// Figure 5e: Figure 5c's three vehicles' coefficients to [`FIG5E_ORDER`].
pub struct Fig5e {
    pub vehicles: Vec<Fig5eVehicle>,
}

impl Fig5e {
    pub fn compute() -> anyhow::Result<Self> {
        let vehicles = LANDSHARK_ALPHAS
            .iter()
            .map(|&alpha| {
                let p = landshark(alpha, LANDSHARK_KAPPA);
                Ok(Fig5eVehicle {
                    alpha,
                    series: exact::series_coefficients(
                        &p,
                        LANDSHARK_PHI0,
                        Velocity::V,
                        FIG5E_ORDER,
                    )?,
                    radius: exact::convergence_radius(&p, LANDSHARK_PHI0),
                })
            })
            .collect::<anyhow::Result<_>>()?;
        Ok(Fig5e { vehicles })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule as Figure 5e's legend states it: an error estimate up to a tenth of the
    /// coefficient's size, of either sign, and at any scale of the coefficients.
    #[test]
    fn a_coefficient_is_reliable_up_to_a_tenth_of_its_size() {
        for scale in [1e-6, 1.0, 1e6] {
            for value in [scale, -scale] {
                assert!(reliable(&(4, value, 0.1 * scale)), "{value}");
                assert!(reliable(&(4, value, 0.0)), "{value}");
                assert!(!reliable(&(4, value, 0.11 * scale)), "{value}");
                assert!(!reliable(&(4, value, 0.5 * scale)), "{value}");
            }
        }
        assert!(!reliable(&(4, 0.0, 1e-300)));
    }
}
