//! Figure 5e: the Landshark vehicles' series coefficients against the order.

use super::*;

/// The highest order of Figure 5e's coefficients.
pub const FIG5E_ORDER: usize = 30;

/// Figure 5e: log10 |a_2k| of the exact mean acceleration against the order 2k for Figure 5c's
/// three vehicles, beside the slope -2k log10 R of the radius of convergence R
/// (through the first coefficient). Coefficients whose error estimate exceeds a tenth of their
/// size are drawn apart, as unreliable.
pub fn fig5e(out: &mut Output) -> anyhow::Result<()> {
    let mut panel = Panel::new(
        "(e) Landshark series coefficients and the radius of convergence",
        "order 2k",
        "log10 |a_2k|",
    );
    let mut csv = String::from("alpha,order,a,error,reliable,radius\n");
    for (k, (kappa, alpha, label)) in landshark_markers().iter().enumerate() {
        let p = landshark(*alpha, *kappa);
        let series = exact::series_coefficients(&p, LANDSHARK_PHI0, Velocity::V, FIG5E_ORDER)?;
        let radius = exact::convergence_radius(&p, LANDSHARK_PHI0);
        let reliable = |t: &(usize, f64, f64)| t.2 <= 0.1 * t.1.abs();
        for t in &series.terms {
            csv += &crate::csv_row!(*alpha, t.0, t.1, t.2, reliable(t), radius);
            csv += "\n";
        }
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
    let header: Vec<String> = ["alpha", "order", "a", "error", "reliable", "radius"]
        .map(String::from)
        .to_vec();
    let inputs = serde_json::json!({
        "kappa": LANDSHARK_KAPPA,
        "alphas": LANDSHARK_ALPHAS,
        "phi0": LANDSHARK_PHI0.radians(),
        "phi0_label": LANDSHARK_PHI0.to_string(),
        "highest_order": FIG5E_ORDER,
        "method": "Taylor coefficients of the exact mean acceleration of v by a Cauchy integral",
    });
    let data = Data::new(csv, inputs, &header, |name| match name {
        "alpha" => crate::asymptotics::reversal::PARAMETER_UNIT,
        "order" => "1 (power of eps)",
        "a" | "error" => "l1 omega^2 (coefficient of eps^order, nondimensional)",
        "reliable" => "true/false (error <= |a|/10)",
        _ => "rad (radius of convergence in eps)",
    });
    write_pair(
        out,
        "fig5e",
        data,
        &[panel],
        1,
        1,
        (1000, 760),
        &format!(
            "Landshark (eta = 1, beta = 0), kappa = {LANDSHARK_KAPPA}, phi0 = {LANDSHARK_PHI0}; a_2k: Taylor coefficients of the exact mean acceleration of v (Cauchy integral)"
        ),
    )
}
