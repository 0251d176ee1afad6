//! `twistcar meanacc`: the exact mean acceleration at each amplitude, its truncated series and
//! (with `--simulate`) the simulated value.

use super::super::options::MeanaccOptions;
use super::terminal::{print_warnings, progress, progress_done};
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
    print_warnings(&r.warnings);
    if let Some(path) = &o.plot {
        write_plot(path, &o, &r)?;
    }
    if o.json {
        println!("{}", crate::output::json(&r)?);
        return Ok(());
    }
    println!(
        "{}",
        crate::output::text::directions(r.rows.iter().map(|row| (
            row.eps,
            row.direction,
            row.v1.exact,
            row.v.exact
        )))
    );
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
            "      simulated  friction K"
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
                    .map_or("undefined".to_string(), |k| format!("{k:.3e}"))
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
            "friction K: the no-skid motion needs the friction coefficient mu = K l1 omega^2 / g over the simulated periods (from the full DAE; undefined where an axle would tip or the run failed); wheels whose friction coefficient is below mu would skid"
        );
    }
    Ok(())
}

/// The picture and, beside it, the curve's CSV with its sidecar.
fn write_plot(
    path: &std::path::Path,
    o: &MeanaccOptions,
    r: &MeanAccelerationResult,
) -> anyhow::Result<()> {
    use crate::results::curve::MeanAccelerationCurve;
    let eps_max = o.amplitudes.iter().copied().fold(0.0, f64::max);
    anyhow::ensure!(eps_max > 0.0, "`--plot` needs an amplitude above 0");
    let curve = MeanAccelerationCurve::compute(
        &o.parameters,
        o.phi0,
        o.velocity,
        eps_max,
        &r.series_coefficients,
    )?;
    let simulated: Vec<(f64, f64)> = r
        .rows
        .iter()
        .filter_map(|row| row.simulated.map(|s| (row.eps, s)))
        .collect();
    let marks = [(
        r.radius_of_convergence,
        format!(
            "radius of convergence {:.4}: the series diverge beyond",
            r.radius_of_convergence
        ),
    )];
    crate::figures::plot_mean_acceleration(
        path,
        &curve,
        &simulated,
        &marks,
        &format!("mean acceleration of {} against the amplitude", o.velocity),
        (&o.parameters, o.phi0),
    )?;
    super::curve::write_curve(path, &curve, &o.parameters, o.phi0, o.velocity)
}
