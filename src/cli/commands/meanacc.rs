//! `twistcar meanacc`: the exact mean acceleration at each amplitude, its truncated series and
//! (with `--simulate`) the simulated value.

use super::super::options::MeanaccOptions;
use super::{progress, progress_done};
use crate::output::text::human;
use crate::results::series::MeanAccelerationResult;

pub fn run(o: MeanaccOptions) -> anyhow::Result<()> {
    let r = MeanAccelerationResult::compute(
        &o.parameters,
        o.phi0,
        o.velocity,
        &o.amplitudes,
        o.order,
        o.simulate,
        |i, n| progress(&format!("meanacc: amplitude {i} of {n}")),
    )?;
    progress_done();
    if o.json {
        println!("{}", crate::output::json(&r)?);
        return Ok(());
    }
    println!(
        "exact mean acceleration of {} about phi0 = {} (nondimensional; {})\n{}",
        r.velocity,
        o.phi0,
        r.mean_acceleration,
        crate::output::text::parameters_line(&r.parameters)
    );
    let orders: Vec<String> = r
        .orders
        .iter()
        .map(|n| format!("{:>14}", format!("order {n}")))
        .collect();
    println!(
        "{:>10} {:>22} {:>9}  {}{}",
        "eps",
        "exact",
        "error",
        orders.join(" "),
        if o.simulate {
            "      simulated  mu needed"
        } else {
            ""
        }
    );
    for row in &r.rows {
        let series: Vec<String> = r
            .orders
            .iter()
            .map(|n| format!("{:>14.6e}", row.series[&n.to_string()]))
            .collect();
        println!(
            "{:>10} {:>22.15e} {:>9.1e}  {}{}{}",
            human(row.eps),
            row.exact,
            row.exact_error,
            series.join(" "),
            row.simulated.map_or(String::new(), |s| format!(
                " {s:>14.6e} {:>10}",
                row.friction_per_l1_omega2_over_g
                    .map_or("tips".to_string(), |k| format!("{k:.3e}"))
            )),
            if row.beyond_radius {
                format!(
                    "  <- eps beyond the radius of convergence {:.4}: the series diverge",
                    r.radius_of_convergence
                )
            } else {
                String::new()
            }
        );
    }
    if o.simulate {
        println!(
            "mu needed: K of the friction coefficient mu = K l1 omega^2 / g that the no-skid motion needs over the simulated periods (from the full DAE); wheels whose friction coefficient is below mu would skid"
        );
    }
    Ok(())
}
