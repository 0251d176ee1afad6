//! `twistcar coeffs`: the expansion coefficients of Table 1 and eqs (20)-(21) for one vehicle.

use super::super::options::CoeffsOptions;
use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::exact;
use crate::asymptotics::reversal::Velocity;

/// The mean-acceleration coefficients in SI for a vehicle of rear length `l1`: a_k l1, in m,
/// so that a_bar = (a2 l1 eps^2 + a4 l1 eps^4 + ...) omega^2 is in m/s^2 at the input's omega.
fn si_coefficients(c: &Coefficients, l1: f64) -> Vec<(&'static str, f64)> {
    [
        ("a2_l1", c.a2),
        ("a4_l1", c.a4),
        ("a6_l1", c.a6),
        ("v1_a2_l1", c.v1_a2),
        ("v1_a4_l1", c.v1_a4),
        ("v1_a6_l1", c.v1_a6),
    ]
    .into_iter()
    .map(|(name, a)| (name, a * l1))
    .collect()
}

const SI_MEANING: &str = "a_k l1 in m: the mean acceleration in m/s^2 is (a2 l1 eps^2 + a4 l1 eps^4 + a6 l1 eps^6) omega^2 with omega in rad/s (v1_*: of the forward speed v1)";

pub fn run(o: CoeffsOptions) -> anyhow::Result<()> {
    let p = o.parameters;
    let c = Coefficients::new(&p, o.phi0);
    let si = o.physical.map(|v| (v, si_coefficients(&c, v.l1)));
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
            "phi0": o.phi0.radians(),
            "phi0_label": o.phi0.to_string(),
            "parameters": p,
            "parameters_si": o.physical,
            "si": si.as_ref().map(|(_, list)| {
                let mut m: serde_json::Map<String, serde_json::Value> = list
                    .iter()
                    .map(|(k, v)| (k.to_string(), serde_json::json!(v)))
                    .collect();
                m.insert("meaning".into(), SI_MEANING.into());
                m
            }),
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
        if let Some((v, _)) = &si {
            println!("vehicle: {}", crate::output::text::vehicle_si(v));
        }
        print!("{}", crate::output::text::coefficient_table(&p, o.phi0, &c));
        if let Some((v, list)) = &si {
            println!(
                "\nin SI for l1 = {} m ({SI_MEANING}):",
                crate::output::text::human(v.l1)
            );
            for (name, value) in list {
                println!("{name:<10} {value:>21.15e} m");
            }
        }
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
