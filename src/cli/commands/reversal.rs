//! `twistcar reversal`: the amplitudes where the direction of motion reverses, by the exact mean
//! acceleration, beside the truncated series' estimates and the series' radius of convergence.

use super::super::options::ReversalOptions;
use crate::results::series::ReversalResult;

pub fn run(o: ReversalOptions) -> anyhow::Result<()> {
    let p = &o.parameters;
    let r = ReversalResult::compute(p, o.phi0, o.velocity, o.eps_max, o.order)?;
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
