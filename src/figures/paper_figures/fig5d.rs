//! Figure 5d: the exact first reversal amplitude over the Landshark's plane beside the errors of
//! the series' first roots.

use super::*;
use crate::results::reversal_plane::{FIG5D_ORDERS, FIG5D_SCAN};

/// Figure 5d: the Landshark's true first reversal amplitude over (kappa, alpha) beside the
/// errors of the 4th- and 6th-order estimates (the first positive root of the truncated series
/// with the closed-form a2, a4, a6).
pub fn fig5d(out: &mut Output, fig: &Fig5d) -> anyhow::Result<()> {
    let spec = &fig.spec;
    let inputs = crate::output::inputs::figures::fig5d(fig);
    let table = crate::output::tables::figures::fig5d(spec);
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
