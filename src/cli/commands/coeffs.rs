//! `twistcar coeffs`: the expansion coefficients of Table 1 and eqs (20)-(21) for one vehicle.

use super::super::options::CoeffsOptions;
use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::exact;
use crate::asymptotics::reversal::Velocity;

pub fn run(o: CoeffsOptions) -> anyhow::Result<()> {
    let p = o.parameters;
    let c = Coefficients::new(&p, o.phi0);
    let numeric = match o.order {
        Some(n) => Some((
            exact::series_coefficients(&p, o.phi0, Velocity::V, n)?,
            exact::series_coefficients(&p, o.phi0, Velocity::V1, n)?,
        )),
        None => None,
    };
    let listed = |s: &exact::SeriesCoefficients| -> Vec<serde_json::Value> {
        s.terms
            .iter()
            .map(|t| serde_json::json!({"order": t.0, "a": t.1, "error": t.2}))
            .collect()
    };
    if o.json {
        let value = serde_json::json!({
            "a2": c.a2, "b2": c.b2, "a4": c.a4, "b4": c.b4, "d4": c.d4,
            "v1_a2": c.v1_a2, "v1_a4": c.v1_a4, "a6": c.a6, "v1_a6": c.v1_a6,
            "eps0": c.critical_amplitude(),
            "v1_eps0": (c.v1_a2 * c.v1_a4 < 0.0).then(|| (c.v1_a2 / c.v1_a4).abs().sqrt()),
            "eps0_meaning": "eps0 = sqrt(|a2/a4|) (eq 25), where a2 eps^2 + a4 eps^4 changes sign; null where a2 a4 >= 0 (the 4th-order series keeps its sign). v1_eps0 the same with v1_a2, v1_a4. The exact sign changes: `twistcar reversal`",
            "reverses": {"v": c.a2 * c.a4 < 0.0, "v1": c.v1_a2 * c.v1_a4 < 0.0},
            "reverses_meaning": "a2 a4 < 0: by the 4th-order series the direction of motion reverses as the amplitude grows (Fig 5b)",
            "phi0": o.phi0.to_string(),
            "parameters": p,
            "velocity": "a2..d4, a6: v, the constraint-free velocity of eq (13); v1_*: rear-axle forward speed v1 = p1'.e1; units of l1 omega (time 1/omega)",
            "mean_acceleration": crate::asymptotics::MEAN_ACCELERATION,
            "series": numeric.as_ref().map(|(v, v1)| serde_json::json!({
                "v": listed(v),
                "v1": listed(v1),
                "method": "Cauchy integral of the exact mean acceleration over |eps| = circle; error: change against a circle 0.8 as large",
                "circle": v.circle,
            })),
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        print!("{}", crate::report::coefficient_table(&p, o.phi0, &c));
        if let Some((v, v1)) = &numeric {
            println!(
                "series of the exact mean acceleration (Cauchy integral over |eps| = {:.4}):",
                v.circle
            );
            println!(
                "{:>6} {:>24} {:>9} {:>24} {:>9}",
                "order", "of v", "error", "of v1", "error"
            );
            for (a, b) in v.terms.iter().zip(&v1.terms) {
                println!(
                    "{:>6} {:>24.15e} {:>9.1e} {:>24.15e} {:>9.1e}",
                    a.0, a.1, a.2, b.1, b.2
                );
            }
        }
    }
    Ok(())
}
