//! Figure 5d: the exact first reversal amplitude over the Landshark's plane beside the errors of
//! the series' first roots.

use super::*;
use crate::results::reversal_plane::{FIG5D_ORDERS, FIG5D_SCAN, Fig5dCell};
use crate::results::{COEFFICIENT_UNIT, PARAMETER_UNIT};

/// Figure 5d: the Landshark's true first reversal amplitude over (kappa, alpha) beside the
/// errors of the 4th- and 6th-order estimates (the first positive root of the truncated series
/// with the closed-form a2, a4, a6).
pub fn fig5d(out: &mut Output, fig: &Fig5d) -> anyhow::Result<()> {
    let spec = &fig.spec;
    let mut inputs = crate::output::inputs::map(spec);
    inputs["exact"] = crate::output::inputs::exact_kind(Some(fig.map.kind));
    let mut table = Table::new()
        .column(spec.x.name(), PARAMETER_UNIT, |c: &Fig5dCell| c.kappa)
        .column(spec.y.name(), PARAMETER_UNIT, |c: &Fig5dCell| c.alpha)
        .column("a2", COEFFICIENT_UNIT, |c: &Fig5dCell| c.a2)
        .column("a4", COEFFICIENT_UNIT, |c: &Fig5dCell| c.a4)
        .column("a6", COEFFICIENT_UNIT, |c: &Fig5dCell| c.a6)
        .column(
            "exact_reversal_eps",
            "rad (first sign change in (0, pi], empty if none)",
            |c: &Fig5dCell| c.exact.ok().flatten(),
        );
    for (i, order) in FIG5D_ORDERS.into_iter().enumerate() {
        let series = if order == 4 {
            "a2 eps^2 + a4 eps^4".to_string()
        } else {
            format!("the series to eps^{order}")
        };
        table.push(
            format!("eps0_order{order}"),
            format!("rad (first positive root of {series}, empty if none)"),
            move |c: &Fig5dCell| c.roots[i],
        );
    }
    let table = table.column(
        "status",
        "reverses, no_reversal or failed",
        |c: &Fig5dCell| crate::output::tables::exact_status(c.exact, "reverses"),
    );
    out.table("fig5d.csv", &table, &fig.cells, inputs)?;
    let estimates: Vec<_> = FIG5D_ORDERS
        .iter()
        .enumerate()
        .map(|(i, &order)| (order, fig.classes(i)))
        .collect();
    out.figure(
        "fig5d",
        crate::figures::map::size(1 + estimates.len()),
        &format!(
            "{}; exact: first sign change in (0, pi] from the expansion in the angle, {FIG5D_SCAN} amplitudes scanned where unresolved",
            landshark_subtitle(spec)
        ),
        |area| {
            crate::figures::map::draw_reversal_estimates(
                area,
                &fig.map,
                &estimates,
                &landshark_markers(),
                "(d) exact first reversal amplitude of v",
            )
        },
    )
}
