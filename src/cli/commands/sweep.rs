//! `twistcar sweep`: the steady periodic motion at each frequency, in parallel, as CSV, with
//! an optional JSON summary of the skid-state transitions and optimal frequencies.

use super::super::options::SweepOptions;
use super::{print_conversion_note, progress, progress_done};
use crate::output::files::{Header, write_atomic, write_table};
use crate::simulation::hybrid::HybridModel;
use crate::simulation::periodic;
use crate::simulation::sweep::{self, SweepSummary};

/// The run header of the sweep's vehicle, contact and tolerances with `input` for its input
/// line (the run header's names one omega).
fn header(o: &SweepOptions, input: &str) -> Vec<String> {
    crate::output::text::run_header(&o.vehicle, Some(&o.friction), Some(periodic::TOLERANCES))
        .lines()
        .map(|l| {
            if l.starts_with("input") {
                input.to_string()
            } else {
                l.to_string()
            }
        })
        .collect()
}

/// The sidecar's `parameters` of a sweep (or of this shard of it, `omegas`): the inputs, the
/// shard and where it came from, and the command line `merge` parses again.
pub(super) fn sidecar_inputs(o: &SweepOptions, omegas: &[f64]) -> serde_json::Value {
    let mut inputs = crate::output::inputs::sweep_inputs(&o.vehicle, &o.friction, &o.frequencies);
    inputs["steering"]["omega"]["this_shard"] = omegas.to_vec().into();
    inputs["steering"]["omega"]["shard"] = format!("{}/{}", o.shard.k, o.shard.n).into();
    inputs["shard_source"] = o.shard_source.text().into();
    if let super::super::options::ShardSource::Slurm { task_min, .. } = o.shard_source {
        inputs["slurm_array_task_min"] = task_min.into();
    }
    inputs["command"] = o.command.clone().into();
    inputs
}

pub fn run(o: SweepOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, false);
    let swept = format!(
        "{}, omega swept: {} frequencies from {} to {} rad/s",
        crate::output::text::input_without_omega(&o.vehicle.steering),
        o.frequencies.len(),
        crate::output::text::human(o.frequencies[0]),
        crate::output::text::human(*o.frequencies.last().expect("a sweep has frequencies")),
    );
    println!("{}", header(&o, &swept).join("\n"));
    let omegas = o.shard.of(&o.frequencies);
    let make = |omega: f64| {
        let mut vehicle = o.vehicle;
        vehicle.steering.omega = omega;
        HybridModel::new(vehicle, o.friction)
    };
    let start = std::time::Instant::now();
    let rows = sweep::sweep(
        make,
        omegas,
        periodic::TOLERANCES,
        o.starts,
        |done, total| progress(&format!("sweep: {done}/{total} frequencies")),
    );
    progress_done();
    let summary = match &o.summary {
        Some(_) => {
            progress("sweep: locating the skid-state transitions");
            let s = SweepSummary::new(
                make,
                &sweep::points(&rows),
                periodic::TOLERANCES,
                o.friction.normal_forces,
            );
            progress_done();
            Some(s)
        }
        None => None,
    };
    let inputs = sidecar_inputs(&o, omegas);
    // shards after the first omit the header so that the CSVs concatenate
    let csv_header = if o.shard.k == 1 {
        Header::Written
    } else {
        Header::Omitted
    };
    write_table(
        &o.csv,
        &crate::output::tables::sweep(),
        &rows,
        csv_header,
        inputs,
    )?;
    if let (Some(path), Some(s)) = (&o.summary, &summary) {
        write_atomic(path, crate::output::json(s)?.as_bytes())?;
    }
    if let Some(path) = &o.plot {
        use crate::figures::hybrid_figures::{sweep_panels, sweep_subtitle};
        // the subtitle counts the frequencies drawn (this shard's)
        let fixed = header(
            &o,
            &crate::output::text::input_without_omega(&o.vehicle.steering),
        );
        let subtitle = sweep_subtitle(&fixed.join("; "), &rows);
        let panels = sweep_panels(&rows, ["(a)", "(b)", "(c)", "(d)"]);
        crate::figures::render::write_picture(path, (1000, 1900), &subtitle, |area| {
            crate::figures::plot::draw(area, 4, 1, &panels)
        })?;
    }
    let failed = rows.iter().filter(|r| r.outcome.is_err()).count();
    let unconverged = rows
        .iter()
        .filter(|r| r.outcome.as_ref().is_ok_and(|r| !r.converged))
        .count();
    println!(
        "{} frequencies (shard {}/{}) in {:.2} s: {} steady, {failed} failed, {unconverged} not converged; wrote {}{}{}",
        omegas.len(),
        o.shard.k,
        o.shard.n,
        start.elapsed().as_secs_f64(),
        omegas.len() - failed - unconverged,
        o.csv.display(),
        o.summary
            .as_ref()
            .map_or(String::new(), |p| format!(" and {}", p.display())),
        o.plot
            .as_ref()
            .map_or(String::new(), |p| format!(" and {}", p.display()))
    );
    Ok(())
}
