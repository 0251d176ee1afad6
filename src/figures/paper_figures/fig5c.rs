//! Figure 5c: the Landshark's mean acceleration against eps, exact, series and simulated.

use super::*;
use crate::results::section3::LANDSHARK_REVERSING;
use crate::results::section3::{FIG5C_EPS_MAX, Fig5cPoint, Fig5cVehicle};

/// Figure 5c: mean acceleration of v against eps for the three Landshark vehicles of Fig 5b
/// (exact, 4th-order series and simulation, eps0 of each marked), and the reversing one alone
/// with the 6th-order series too, the series' eps0 and the exact sign change marked.
pub fn fig5c(out: &mut Output, fig: &Fig5c) -> anyhow::Result<()> {
    use crate::results::section3::SIMULATED_PERIODS;
    let mut panel = Panel::new(
        format!(
            "(c) Landshark mean acceleration of v against the amplitude (kappa = {LANDSHARK_KAPPA})"
        ),
        "eps [rad]",
        "a_bar(v) [l1 omega^2]",
    );
    let on_fine = |values: &[f64]| -> Vec<(f64, f64)> {
        fig.eps_fine
            .iter()
            .copied()
            .zip(values.iter().copied())
            .collect()
    };
    let simulated = |v: &Fig5cVehicle| -> Vec<(f64, f64)> {
        v.simulated.iter().map(|p| (p.eps, p.simulated)).collect()
    };
    let label = |v: &Fig5cVehicle| format!("alpha = {}", v.alpha);
    for (k, v) in fig.vehicles.iter().enumerate() {
        let label = label(v);
        panel.series.push(Series::new(
            format!("{label}: exact"),
            on_fine(&v.exact),
            PALETTE[k],
            Stroke::Solid,
        ));
        panel.series.push(Series::new(
            format!("{label}: a2 eps^2 + a4 eps^4"),
            on_fine(&v.series4),
            PALETTE[k],
            Stroke::LongDash,
        ));
        panel.series.push(Series::new(
            format!("{label}: simulated"),
            simulated(v),
            PALETTE[k],
            Stroke::Dotted,
        ));
        if let Some(e0) = v.eps0 {
            panel.mark_coloured(
                e0,
                format!("eps0 = sqrt(|a2/a4|) = {e0:.3} (alpha = {})", v.alpha),
                PALETTE[k],
            );
        }
    }
    let zero_line = || {
        Series::new(
            "",
            vec![(0.0, 0.0), (FIG5C_EPS_MAX, 0.0)],
            plotters::style::RGBColor(0, 0, 0),
            Stroke::Solid,
        )
    };
    panel.series.push(zero_line());
    // the reversing vehicle alone, where its sign change is visible
    let summary = &fig.summary;
    let v = &fig.vehicles[LANDSHARK_REVERSING];
    let (alpha, label) = (v.alpha, label(v));
    let mut zoom = Panel::new(
        format!("(c') alpha = {alpha} alone: where the direction of motion reverses"),
        "eps [rad]",
        "a_bar(v) [l1 omega^2]",
    );
    let colour = PALETTE[LANDSHARK_REVERSING];
    zoom.series = vec![
        Series::new(
            format!("{label}: exact"),
            on_fine(&v.exact),
            colour,
            Stroke::Solid,
        ),
        Series::new(
            format!("{label}: series to eps^4"),
            on_fine(&v.series4),
            colour,
            Stroke::LongDash,
        ),
        Series::new(
            format!("{label}: series to eps^6"),
            on_fine(&v.series6),
            colour,
            Stroke::Dashed,
        ),
        Series::new(
            format!("{label}: simulated"),
            simulated(v),
            colour,
            Stroke::Dotted,
        ),
        zero_line(),
    ];
    if let Some(e0) = summary.series_eps0 {
        zoom.mark(e0, format!("series to eps^4: eps0 = {e0:.3}"));
    }
    if let Some(e) = summary.exact_reversal_eps {
        zoom.mark_coloured(e, format!("exact: sign change at eps = {e:.4}"), PALETTE[6]);
    }
    let inputs = crate::output::inputs::figures::fig5c(fig);
    let table = crate::output::tables::figures::fig5c();
    let rows: Vec<(f64, Fig5cPoint)> = fig
        .vehicles
        .iter()
        .flat_map(|v| v.simulated.iter().map(|p| (v.alpha, *p)))
        .collect();
    write_pair(
        out,
        "fig5c",
        (&table, &rows, inputs),
        &[panel, zoom],
        (2, 1),
        (1000, 1150),
        &format!(
            "Landshark (eta = 1, beta = 0), kappa = {LANDSHARK_KAPPA}, phi0 = {LANDSHARK_PHI0}; exact: asymptotics::exact; simulated: reduced ODE over {SIMULATED_PERIODS} periods"
        ),
    )
}
