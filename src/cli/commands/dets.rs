//! `twistcar dets`: the determinant of eq (31)'s matrix and its principal minors (Table 2).

use super::super::options::DetsOptions;
use crate::results::determinants::Determinants;

pub fn run(o: DetsOptions) -> anyhow::Result<()> {
    let d = Determinants::at(o.phi, &o.parameters);
    if o.json {
        println!("{}", crate::output::json(&d)?);
    } else {
        println!(
            "eq (31) at phi = {} rad; {}",
            crate::output::text::human(o.phi),
            crate::output::text::parameters_line(&o.parameters)
        );
        for (k, v) in &d.values {
            println!("{k:>5} = {v:.12e}");
        }
    }
    Ok(())
}
