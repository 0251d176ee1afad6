//! `twistcar reversal`: the amplitudes where the direction of motion reverses, by the exact mean
//! acceleration, beside the truncated series' estimates and the series' radius of convergence.

use super::super::options::ReversalOptions;
use crate::results::reversal::ReversalResult;

pub fn run(o: ReversalOptions) -> anyhow::Result<()> {
    let p = &o.parameters;
    let r = ReversalResult::compute(p, o.phi0, o.velocity, o.eps_max, o.order)?;
    if let Some(path) = &o.plot {
        write_plot(path, &o, &r)?;
    }
    if o.json {
        println!("{}", crate::output::json(&r)?);
        return Ok(());
    }
    let (roots, estimates, radius, analytic_within, ratio) = (
        &r.roots,
        &r.estimates_by_order,
        r.radius,
        r.analytic_within,
        r.radius_ratio_test,
    );
    println!("{}", crate::output::text::direction_intervals(&r.direction));
    println!(
        "{} about phi0 = {}; {}",
        o.velocity,
        o.phi0,
        crate::output::text::parameters_line(p)
    );
    match roots.as_slice() {
        [] => println!(
            "the exact mean acceleration keeps its sign for eps in (0, {}]",
            o.eps_max
        ),
        r => println!(
            "the exact mean acceleration changes sign at eps = {} rad",
            r.iter()
                .map(|x| format!("{x:.12}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
    println!(
        "{} (for comparison): {}",
        r.other_velocity,
        match r.other_velocity_roots.as_slice() {
            [] => format!("keeps its sign for eps in (0, {}]", o.eps_max),
            roots => format!(
                "changes sign at eps = {} rad",
                roots
                    .iter()
                    .map(|x| format!("{x:.12}"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        }
    );
    for (order, e) in estimates {
        match (e, r.estimate_caveats.get(&order.to_string())) {
            (Some(e), None) => println!("  series to order {order:>2}: eps0 = {e:.6}"),
            (Some(e), Some(why)) => {
                println!("  series to order {order:>2}: eps0 = {e:.6}: meaningless, {why}")
            }
            (None, _) => println!("  series to order {order:>2}: no positive root"),
        }
    }
    println!(
        "series radius of convergence: {radius:.6} (nearest zero of w_v^T M_b w_v){}",
        ratio.map_or(String::new(), |r| format!("; ratio test {r:.6}"))
    );
    println!("  verdict: {}", r.radius_verdict);
    if analytic_within < radius {
        println!(
            "  (a zero of g, a pole of f1 and f2, lies nearer, at {analytic_within:.6}; such zeros were removable for the mean acceleration where checked: compare the ratio test)"
        );
    }
    Ok(())
}

/// The exact mean acceleration over (0, eps-max] with its sign changes, the series' roots
/// (marked meaningless where they are) and the radius; the curve's CSV beside it.
fn write_plot(
    path: &std::path::Path,
    o: &ReversalOptions,
    r: &ReversalResult,
) -> anyhow::Result<()> {
    use crate::results::curve::MeanAccelerationCurve;
    let curve = MeanAccelerationCurve::compute(
        &o.parameters,
        o.phi0,
        o.velocity,
        o.eps_max,
        &r.coefficients,
    )?;
    let mut marks: Vec<(f64, String)> = r
        .roots
        .iter()
        .map(|e| (*e, format!("exact: sign change at eps = {e:.4}")))
        .collect();
    for (order, estimate) in &r.estimates_by_order {
        if let Some(e) = estimate {
            let meaningless = r.estimate_caveats.contains_key(&order.to_string());
            marks.push((
                *e,
                format!(
                    "series to eps^{order}: root {e:.4}{}",
                    if meaningless { " (meaningless)" } else { "" }
                ),
            ));
        }
    }
    marks.push((r.radius, format!("radius of convergence {:.4}", r.radius)));
    crate::figures::plot_mean_acceleration(
        path,
        &curve,
        &[],
        &marks,
        &crate::output::text::reversal_title(o.velocity, &r.roots, o.eps_max),
        (&o.parameters, o.phi0),
    )?;
    super::curve::write_curve(path, &curve, &o.parameters, o.phi0, o.velocity)
}
