//! `twistcar dets`: the determinant of eq (31)'s matrix and its principal minors (Table 2).

use super::super::options::DetsOptions;
use crate::asymptotics::coefficients::{DETERMINANT_NAMES, determinants};

pub fn run(o: DetsOptions) -> anyhow::Result<()> {
    let d = determinants(o.phi, &o.parameters);
    if o.json {
        let mut map: serde_json::Map<String, serde_json::Value> = DETERMINANT_NAMES
            .iter()
            .zip(d)
            .map(|(k, v)| (k.to_string(), v.into()))
            .collect();
        map.insert("phi".into(), o.phi.into());
        map.insert("parameters".into(), serde_json::to_value(o.parameters)?);
        println!("{}", serde_json::Value::Object(map));
    } else {
        println!(
            "eq (31) at phi = {} rad; {}",
            crate::output::text::human(o.phi),
            crate::output::text::parameters_line(&o.parameters)
        );
        for (k, v) in DETERMINANT_NAMES.iter().zip(d) {
            println!("{k:>5} = {v:.12e}");
        }
    }
    Ok(())
}
