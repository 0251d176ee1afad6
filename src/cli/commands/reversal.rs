//! `twistcar reversal`: the amplitudes where the direction of motion reverses, by the exact mean
//! acceleration, beside the truncated series' estimates and the series' radius of convergence.

use super::super::options::ReversalOptions;
use crate::asymptotics::exact;

pub fn run(o: ReversalOptions) -> anyhow::Result<()> {
    let p = &o.parameters;
    let roots = exact::reversal_amplitudes(p, o.phi0, o.velocity, o.eps_max)?;
    let series = exact::series_coefficients(p, o.phi0, o.velocity, o.order)?;
    let coefficients: Vec<f64> = series.terms.iter().map(|t| t.1).collect();
    // (order, smallest positive root of the series truncated there)
    let estimates: Vec<(usize, Option<f64>)> = (2..=o.order / 2)
        .map(|k| (2 * k, exact::truncated_root(&coefficients[..k])))
        .collect();
    let analytic_within = exact::singular_distance(p, o.phi0);
    let radius = exact::convergence_radius(p, o.phi0);
    let ratio = exact::ratio_radius(&series);
    if o.json {
        let value = serde_json::json!({
            "phi0": o.phi0.radians(),
            "phi0_label": o.phi0.to_string(),
            "velocity": o.velocity,
            "eps_max": o.eps_max,
            "parameters": p,
            "roots": roots,
            "estimates": estimates
                .iter()
                .map(|(order, e)| (order.to_string(), serde_json::json!(e)))
                .collect::<serde_json::Map<_, _>>(),
            "radius": radius,
            "radius_source": "the nearest zero of w_v^T M_b w_v; the zeros of g were removable for the mean acceleration where checked (numerically): compare radius_ratio_test",
            "analytic_within": analytic_within,
            "radius_ratio_test": ratio,
            "singular_angles": exact::singular_angles(p, o.phi0)
                .iter()
                .map(|a| serde_json::json!({"re": a.angle.re, "im": a.angle.im, "source": a.source}))
                .collect::<Vec<_>>(),
            "coefficients": series.terms.iter().map(|t| serde_json::json!({"order": t.0, "a": t.1, "error": t.2})).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
        return Ok(());
    }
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
    for (order, e) in &estimates {
        match e {
            Some(e) => println!("  series to order {order:>2}: eps0 = {e:.6}"),
            None => println!("  series to order {order:>2}: no positive root"),
        }
    }
    println!(
        "series radius of convergence: {radius:.6} (nearest zero of w_v^T M_b w_v){}",
        ratio.map_or(String::new(), |r| format!("; ratio test {r:.6}"))
    );
    if analytic_within < radius {
        println!(
            "  (a zero of g, a pole of f1 and f2, lies nearer, at {analytic_within:.6}; such zeros were removable for the mean acceleration where checked: compare the ratio test)"
        );
    }
    Ok(())
}
