//! `twistcar simulate`: one run from rest, no-skid (Section 2) or hybrid (Section 4), as CSV,
//! a time plot and a final-state line.

use super::super::options::SimulateOptions;
use super::terminal::{print_conversion_note, print_warnings};
use crate::output::files::{Header, write_table};
use crate::output::tables;
use crate::results::run::simulate;

pub fn run(o: SimulateOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, o.json);
    let request = o.request;
    let report = simulate(&request)?;
    print_warnings(&report.warnings);
    let inputs = || {
        crate::output::inputs::run_inputs(
            &request.vehicle,
            request.friction.as_ref(),
            Some(request.tolerances),
        )
    };
    if let Some(h) = &report.hybrid {
        eprintln!(
            "{} skid-state switches; a rear wheel is lifted (flat model: a negative normal force, which depends on phi only) for {:.1}% of the period",
            h.switches,
            100.0 * h.lifted_fraction
        );
    }
    if let Some(path) = &o.csv {
        match &report.hybrid {
            None => write_table(
                path,
                &tables::samples(),
                &report.run.samples,
                Header::Written,
                inputs(),
            )?,
            Some(h) => write_table(
                path,
                &tables::hybrid_samples(),
                &h.samples,
                Header::Written,
                inputs(),
            )?,
        }
    }
    if let Some(path) = &o.plot {
        let subtitle = crate::output::text::run_header(
            &request.vehicle,
            request.friction.as_ref(),
            Some(request.tolerances),
        )
        .lines()
        .collect::<Vec<_>>()
        .join("; ");
        crate::figures::plot_run(path, &report.run, &subtitle)?;
    }
    if o.json {
        let summary = crate::output::inputs::WithParameters {
            result: report.summary(),
            parameters: inputs(),
        };
        println!("{}", crate::output::json(&summary)?);
    } else {
        print!("{}", crate::output::text::run_text(&report, &request));
    }
    Ok(())
}
