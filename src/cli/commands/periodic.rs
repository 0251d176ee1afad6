//! `twistcar periodic`: the steady periodic motion of the hybrid model from rest (and with
//! `--starts N` the distinct steady motions reached from N seeded initial velocities too).

use super::super::options::PeriodicOptions;
use super::print_conversion_note;
use crate::simulation::floquet::shooting;
use crate::simulation::hybrid::HybridModel;
use crate::simulation::periodic;
use crate::simulation::starts::steady_motions_and_rest;
use anyhow::ensure;

pub fn run(o: PeriodicOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, o.json);
    let model = HybridModel::new(o.vehicle, o.friction);
    // with --starts the run from rest is start 0 of the seeded runs
    let (motions, rest) = if o.starts > 0 {
        let (m, rest) = steady_motions_and_rest(&model, periodic::TOLERANCES, o.starts);
        (Some(m), rest)
    } else {
        (None, periodic::periodic(&model, periodic::TOLERANCES))
    };
    let (report, run) = rest?;
    // the steady motion's stability, from the settled state of the run from rest
    let orbit = shooting::from_settled_run(&model, &run).map(shooting::OrbitOutcome::from);
    if o.json {
        let mut value = serde_json::to_value(&report)?;
        value["parameters"] = crate::output::inputs::run_inputs(
            &o.vehicle,
            Some(&o.friction),
            Some(periodic::TOLERANCES),
        );
        if let Some(orbit) = &orbit {
            value["orbit"] = serde_json::to_value(orbit)?;
        }
        if let Some(m) = &motions {
            value["starts"] = serde_json::to_value(m)?;
        }
        println!("{}", crate::output::json(&value)?);
    } else {
        print!(
            "{}",
            crate::output::text::run_header(
                &o.vehicle,
                Some(&o.friction),
                Some(periodic::TOLERANCES)
            )
        );
        print!("{}", crate::output::text::periodic_text(&report));
        if let Some(orbit) = &orbit {
            print!("{}", crate::output::text::stability_text(orbit));
        }
        if let Some(m) = &motions {
            print!("{}", crate::output::text::motions_text(m));
        }
    }
    ensure!(
        report.converged,
        "not periodic after {} periods (tolerance {:e})",
        periodic::MAX_PERIODS,
        periodic::PERIODIC_TOLERANCE
    );
    Ok(())
}
