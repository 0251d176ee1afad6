//! `twistcar periodic`: the steady periodic motion of the hybrid model from rest.

use super::super::options::PeriodicOptions;
use super::print_conversion_note;
use crate::simulation::hybrid::HybridModel;
use crate::simulation::periodic;
use anyhow::ensure;

pub fn run(o: PeriodicOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, o.json);
    let model = HybridModel::new(o.vehicle, o.friction);
    let (report, _) = periodic::periodic(&model, periodic::TOLERANCES)?;
    if o.json {
        let mut value = serde_json::to_value(&report)?;
        value["parameters"] =
            crate::report::run_inputs(&o.vehicle, Some(&o.friction), Some(periodic::TOLERANCES));
        println!("{}", serde_json::to_string_pretty(&value)?);
    } else {
        print!(
            "{}",
            crate::report::run_header(&o.vehicle, Some(&o.friction), Some(periodic::TOLERANCES))
        );
        print!("{}", crate::report::periodic_text(&report));
    }
    ensure!(
        report.converged,
        "not periodic after {} periods (tolerance {:e})",
        periodic::MAX_PERIODS,
        periodic::PERIODIC_TOLERANCE
    );
    Ok(())
}
