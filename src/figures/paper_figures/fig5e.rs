//! Figure 5e: the Landshark vehicles' series coefficients against the order.

use super::*;
use crate::results::reversal_plane::reliable;

/// Figure 5e: log10 |a_2k| of the exact mean acceleration against the order 2k for Figure 5c's
/// three vehicles, beside the slope -2k log10 R of the radius of convergence R
/// (through the first coefficient). Coefficients whose error estimate exceeds a tenth of their
/// size are drawn apart, as unreliable.
pub fn fig5e(out: &mut Output, fig: &Fig5e) -> anyhow::Result<()> {
    let mut panel = Panel::new(
        "(e) Landshark series coefficients and the radius of convergence",
        "order 2k",
        "log10 |a_2k|",
    );
    for (k, v) in fig.vehicles.iter().enumerate() {
        let (series, radius) = (&v.series, v.radius);
        let label = format!("alpha = {}", v.alpha);
        let points = |keep: bool| -> Vec<(f64, f64)> {
            series
                .terms
                .iter()
                .filter(|t| reliable(t) == keep && t.1 != 0.0)
                .map(|t| (t.0 as f64, t.1.abs().log10()))
                .collect()
        };
        panel.series.push(Series::new(
            format!("{label}: |a_2k|"),
            points(true),
            PALETTE[k],
            Stroke::Solid,
        ));
        let unreliable = points(false);
        if !unreliable.is_empty() {
            panel.series.push(Series::new(
                format!("{label}: |a_2k| with error > |a_2k|/10"),
                unreliable,
                PALETTE[k],
                Stroke::Dotted,
            ));
        }
        let first = series.terms[0];
        panel.series.push(Series::new(
            format!("{label}: slope of R = {radius:.3} (radius of convergence)"),
            series
                .terms
                .iter()
                .map(|t| {
                    let order = t.0 as f64;
                    (
                        order,
                        first.1.abs().log10() - (order - 2.0) * radius.log10(),
                    )
                })
                .collect(),
            PALETTE[k],
            Stroke::Dashed,
        ));
    }
    let inputs = crate::output::inputs::figures::fig5e();
    let table = crate::output::tables::figures::fig5e();
    let rows: Vec<crate::output::tables::figures::Fig5eRow> = fig
        .vehicles
        .iter()
        .flat_map(|v| v.series.terms.iter().map(move |t| (v, *t)))
        .collect();
    write_pair(
        out,
        "fig5e",
        (&table, &rows, inputs),
        &[panel],
        (1, 1),
        (1000, 760),
        &format!(
            "Landshark (eta = 1, beta = 0), kappa = {LANDSHARK_KAPPA}, phi0 = {LANDSHARK_PHI0}; a_2k: Taylor coefficients of the exact mean acceleration of v (Cauchy integral)"
        ),
    )
}
