//! `twistcar steady`: the steady motion with rolling resistance, exactly.

use super::super::options::SteadyOptions;
use super::terminal::{print_conversion_note, print_warnings};
use crate::output::files::{Header, write_table};
use crate::output::tables::{self, SteadyNode};

pub fn run(o: SteadyOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, o.json);
    let report = crate::results::rolling::steady_report(&o.vehicle)?;
    print_warnings(&report.warnings);
    let inputs = crate::output::inputs::steady_inputs(&o.vehicle);
    if let Some(path) = &o.csv {
        let m = &report.motion;
        let rows: Vec<SteadyNode> = m
            .times()
            .iter()
            .zip(m.v.iter().zip(&m.v1))
            .map(|(t, (v, v1))| SteadyNode {
                t: *t,
                v: *v,
                v1: *v1,
                omega: o.vehicle.steering.omega,
                speed_unit: report.speed_unit,
            })
            .collect();
        write_table(
            path,
            &tables::steady_period(),
            &rows,
            Header::Written,
            inputs.clone(),
        )?;
    }
    if o.json {
        let value = crate::output::inputs::WithParameters {
            result: &report,
            parameters: inputs,
        };
        println!("{}", crate::output::json(&value)?);
        return Ok(());
    }
    print!(
        "{}",
        crate::output::text::run_header(&o.vehicle, None, None)
    );
    print!("{}", crate::output::text::steady_text(&report));
    Ok(())
}
