//! `twistcar coeffs`: the expansion coefficients of Table 1 and eqs (20)-(21) for one vehicle.

use super::super::options::CoeffsOptions;
use crate::asymptotics::coefficients::Coefficients;

pub fn run(o: CoeffsOptions) -> anyhow::Result<()> {
    let p = o.parameters;
    let c = Coefficients::new(&p, o.phi0);
    if o.json {
        let value = serde_json::json!({
            "a2": c.a2, "b2": c.b2, "a4": c.a4, "b4": c.b4, "d4": c.d4,
            "v1_a2": c.v1_a2, "v1_a4": c.v1_a4,
            "eps0": c.critical_amplitude(),
            "phi0": o.phi0.to_string(),
            "parameters": p,
            "velocity": "a2..d4: v, the constraint-free velocity of eq (13); v1_*: rear-axle forward speed v1 = p1'.e1; units of l1 omega (time 1/omega)",
            "mean_acceleration": crate::asymptotics::MEAN_ACCELERATION,
        });
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        print!("{}", crate::report::coefficient_table(&p, o.phi0, &c));
    }
    Ok(())
}
