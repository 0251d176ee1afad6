//! Figure 5d: the exact first reversal amplitude over the Landshark's plane beside the errors of
//! the series' first roots.

use super::*;

/// Figure 5d's grid over the Landshark's (kappa, alpha) plane (Figure 5b's ranges).
pub const FIG5D_CELLS: usize = 120;
/// Amplitudes scanned per cell for the exact sign change (as `map --exact --reversal`).
pub const FIG5D_SCAN: usize = 64;

/// What Figure 5d shows, counted over its cells.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5dSummary {
    pub cells: usize,
    pub failed: usize,
    pub exact_reversing: usize,
    /// Per order (4, 6): cells where both reverse, the median relative error there, and the
    /// cells where only the series or only the exact mean acceleration reverses.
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

/// Figure 5d: the Landshark's true first reversal amplitude over (kappa, alpha) beside the
/// errors of the 4th- and 6th-order estimates (the first positive root of the truncated series
/// with the closed-form a2, a4, a6).
pub fn fig5d(out: &mut Output) -> anyhow::Result<Fig5dSummary> {
    use crate::figures::map::EstimateCell;
    let spec = crate::asymptotics::reversal::MapSpec {
        nx: FIG5D_CELLS,
        ny: FIG5D_CELLS,
        ..landshark_map()
    };
    let eps_max = std::f64::consts::PI;
    let map = exact::compute_map(
        &spec,
        exact::ExactMapKind::Reversal {
            eps_max,
            scan: FIG5D_SCAN,
        },
        |_, _| {},
    );
    let mut csv =
        String::from("kappa,alpha,a2,a4,a6,exact_reversal_eps,eps0_order4,eps0_order6,status\n");
    let mut estimates: Vec<(usize, Vec<EstimateCell>)> = vec![(4, vec![]), (6, vec![])];
    for c in &map.cells {
        let mut p = spec.base;
        spec.x.set(&mut p, c.x);
        spec.y.set(&mut p, c.y);
        let k = Coefficients::new(&p, spec.phi0);
        let roots = [
            exact::truncated_root(&[k.a2, k.a4]),
            exact::truncated_root(&[k.a2, k.a4, k.a6]),
        ];
        for ((_, cells), root) in estimates.iter_mut().zip(roots) {
            cells.push(EstimateCell::new(c.exact, root, eps_max));
        }
        let (exact_eps, status) = match c.exact {
            Ok(Some(e)) => (Some(e), "reverses"),
            Ok(None) => (None, "no_reversal"),
            Err(()) => (None, "failed"),
        };
        csv += &crate::csv_row!(
            c.x, c.y, k.a2, k.a4, k.a6, exact_eps, roots[0], roots[1], status
        );
        csv += "\n";
    }
    let summary = Fig5dSummary {
        cells: map.cells.len(),
        failed: map.cells.iter().filter(|c| c.exact.is_err()).count(),
        exact_reversing: map
            .cells
            .iter()
            .filter(|c| matches!(c.exact, Ok(Some(_))))
            .count(),
        orders: estimates
            .iter()
            .map(|(order, cells)| {
                let mut errors: Vec<f64> = cells
                    .iter()
                    .filter_map(|c| match c {
                        EstimateCell::RelativeError(r) => Some(*r),
                        _ => None,
                    })
                    .collect();
                errors.sort_by(f64::total_cmp);
                let count = |kind: EstimateCell| cells.iter().filter(|c| **c == kind).count();
                Fig5dOrder {
                    order: *order,
                    both_reverse: errors.len(),
                    median_relative_error: errors.get(errors.len() / 2).copied(),
                    estimate_only: count(EstimateCell::EstimateOnly),
                    exact_only: count(EstimateCell::ExactOnly),
                }
            })
            .collect(),
    };
    use crate::asymptotics::reversal::COEFFICIENT_UNIT;
    let mut inputs = spec.inputs();
    inputs["exact"] = serde_json::json!({"reversal_eps_max": eps_max, "scan": FIG5D_SCAN});
    let mut columns = spec.csv_columns();
    columns.extend([
        ("a6", COEFFICIENT_UNIT),
        (
            "exact_reversal_eps",
            "rad (first sign change in (0, pi], empty if none)",
        ),
        (
            "eps0_order4",
            "rad (first positive root of a2 eps^2 + a4 eps^4, empty if none)",
        ),
        (
            "eps0_order6",
            "rad (first positive root of the series to eps^6, empty if none)",
        ),
        ("status", "reverses, no_reversal or failed"),
    ]);
    out.csv("fig5d.csv", &csv, inputs, &columns)?;
    out.figure(
        "fig5d",
        crate::figures::map::size(1 + estimates.len()),
        &format!(
            "{}; exact: first sign change in (0, pi], {FIG5D_SCAN} amplitudes scanned per cell",
            landshark_subtitle(&spec)
        ),
        |area| {
            crate::figures::map::draw_reversal_estimates(
                area,
                &map,
                &estimates,
                &landshark_markers(),
                "(d) exact first reversal amplitude of v",
            )
        },
    )?;
    Ok(summary)
}
