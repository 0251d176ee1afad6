//! `twistcar periodic`: the steady periodic motion of the hybrid model from rest (and with
//! `--starts N` the distinct steady motions reached from N seeded initial velocities too).

use super::super::options::PeriodicOptions;
use super::terminal::{print_conversion_note, print_warnings};
use crate::results::periodic::{MAX_PERIODS, PERIODIC_TOLERANCE, steady_periodic};
use anyhow::ensure;

pub fn run(o: PeriodicOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, o.json);
    let r = o.request;
    let result = steady_periodic(&r)?;
    print_warnings(&result.warnings);
    if o.json {
        let value = crate::output::inputs::WithParameters {
            result: &result,
            parameters: crate::output::inputs::run_inputs(
                &r.vehicle,
                Some(&r.friction),
                Some(r.tolerances),
            ),
        };
        println!("{}", crate::output::json(&value)?);
    } else {
        print!(
            "{}",
            crate::output::text::run_header(&r.vehicle, Some(&r.friction), Some(r.tolerances))
        );
        print!("{}", crate::output::text::periodic_text(&result.report));
        if let Some(orbit) = &result.orbit {
            print!("{}", crate::output::text::stability_text(orbit));
        }
        if let Some(m) = &result.starts {
            print!("{}", crate::output::text::motions_text(m));
        }
    }
    ensure!(
        result.report.converged,
        "not periodic after {MAX_PERIODS} periods (tolerance {PERIODIC_TOLERANCE:e})"
    );
    Ok(())
}
