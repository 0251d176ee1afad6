//! `twistcar meanacc`: the exact mean acceleration at each amplitude, its truncated series and
//! (with `--simulate`) the simulated value.

use super::super::options::MeanaccOptions;
use super::{progress, progress_done};
use crate::asymptotics::coefficients::series_sum;
use crate::asymptotics::exact;
use crate::crosscheck::mean_acceleration::SIMULATED_PERIODS;
use crate::crosscheck::mean_acceleration::numeric_mean_acceleration;

pub fn run(o: MeanaccOptions) -> anyhow::Result<()> {
    let p = &o.parameters;
    let series = exact::series_coefficients(p, o.phi0, o.velocity, o.order)?;
    let radius = exact::convergence_radius(p, o.phi0);
    let mut rows = vec![];
    for (i, &eps) in o.amplitudes.iter().enumerate() {
        progress(&format!(
            "meanacc: amplitude {} of {}",
            i + 1,
            o.amplitudes.len()
        ));
        let exact = exact::mean_acceleration(p, o.phi0, eps, o.velocity)?;
        let coefficients: Vec<f64> = series.terms.iter().map(|&(_, a, _)| a).collect();
        let truncated: serde_json::Map<String, serde_json::Value> = series
            .terms
            .iter()
            .map(|&(order, _, _)| {
                (
                    order.to_string(),
                    series_sum(&coefficients, eps, order).into(),
                )
            })
            .collect();
        let simulated = o
            .simulate
            .then(|| numeric_mean_acceleration(p, o.phi0, eps, SIMULATED_PERIODS, o.velocity));
        rows.push(serde_json::json!({
            "eps": eps,
            "exact": exact.value,
            "exact_error": exact.error,
            "series": truncated,
            "beyond_radius": eps > radius,
            "simulated": simulated,
        }));
    }
    progress_done();
    let velocity = o.velocity.name();
    if o.json {
        let value = serde_json::json!({
            "velocity": velocity,
            "phi0": o.phi0.radians(),
            "phi0_label": o.phi0.to_string(),
            "parameters": p,
            "series_circle": series.circle,
            "radius_of_convergence": radius,
            "beyond_radius_meaning": "eps beyond the series' radius of convergence (`twistcar reversal`): the truncated series diverge there as the order grows; the exact value holds",
            "rows": rows,
            "mean_acceleration": crate::asymptotics::MEAN_ACCELERATION,
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
    println!(
        "exact mean acceleration of {velocity} about phi0 = {} (nondimensional; {})\n{}",
        o.phi0,
        crate::asymptotics::MEAN_ACCELERATION,
        crate::output::text::parameters_line(p)
    );
    let orders: Vec<String> = series
        .terms
        .iter()
        .map(|t| format!("order {}", t.0))
        .collect();
    println!(
        "{:>10} {:>22} {:>9}  {}{}",
        "eps",
        "exact",
        "error",
        orders
            .iter()
            .map(|s| format!("{s:>14}"))
            .collect::<Vec<_>>()
            .join(" "),
        if o.simulate { "      simulated" } else { "" }
    );
    for row in &rows {
        let series: Vec<String> = series
            .terms
            .iter()
            .map(|t| {
                format!(
                    "{:>14.6e}",
                    row["series"][t.0.to_string()].as_f64().unwrap_or(f64::NAN)
                )
            })
            .collect();
        println!(
            "{:>10} {:>22.15e} {:>9.1e}  {}{}{}",
            crate::output::text::human(row["eps"].as_f64().unwrap_or(f64::NAN)),
            row["exact"].as_f64().unwrap_or(f64::NAN),
            row["exact_error"].as_f64().unwrap_or(f64::NAN),
            series.join(" "),
            row["simulated"]
                .as_f64()
                .map_or(String::new(), |s| format!(" {s:>14.6e}")),
            if row["beyond_radius"] == true {
                format!("  <- eps beyond the radius of convergence {radius:.4}: the series diverge")
            } else {
                String::new()
            }
        );
    }
    Ok(())
}
