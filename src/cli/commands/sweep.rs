//! `twistcar sweep`: the steady periodic motion at each point of a grid in omega (and in mu,
//! eps, d where they are ranged), in parallel, as CSV, with an optional JSON summary of the
//! skid-state transitions and optimal frequencies; a shard of the grid with `--shard` or in a
//! Slurm array task (`twistcar merge` joins the shards).

use super::super::options::SweepOptions;
use super::terminal::{print_conversion_note, progress, progress_done};
use crate::output::files::{write_atomic, write_table};
use crate::results::sweep::{SweepPoint, run_sweep, summarise};

/// The run header of the sweep's vehicle, contact and tolerances with `input` for its input
/// line (the run header's names one omega).
fn header(o: &SweepOptions, input: &str) -> Vec<String> {
    crate::output::text::run_header(
        &o.request.vehicle,
        Some(&o.request.friction),
        Some(o.request.tolerances),
    )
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

/// The sidecar's `parameters` of a sweep (or of this shard of it, `points`).
pub(super) fn sidecar_inputs(o: &SweepOptions, points: &[(usize, f64)]) -> serde_json::Value {
    let record = super::shards::record(o.shard, &o.shard_source, &o.command);
    crate::output::inputs::sweep_shard_inputs(&o.request, points, &record)
}

/// The summary of `points` (line index, point) as `sweep --summary` writes it.
pub(super) fn summary_json(
    o: &SweepOptions,
    points: &[(usize, SweepPoint)],
) -> anyhow::Result<String> {
    Ok(crate::output::json(&summarise(&o.request, points))?)
}

pub fn run(o: SweepOptions) -> anyhow::Result<()> {
    print_conversion_note(&o.conversion_note, false);
    let swept = format!(
        "{}, omega swept: {} frequencies from {} to {} rad/s",
        crate::output::text::input_without_omega(&o.request.vehicle.steering),
        o.request.frequencies.len(),
        crate::output::text::human(o.request.frequencies[0]),
        crate::output::text::human(
            *o.request
                .frequencies
                .last()
                .expect("a sweep has frequencies")
        ),
    );
    println!("{}", header(&o, &swept).join("\n"));
    let all = o.request.points();
    let points = o.shard.of(&all);
    print!("{}", crate::output::text::grid_lines(&o.request, points));
    let start = std::time::Instant::now();
    let rows = run_sweep(&o.request, points, |k| {
        progress(&format!("sweep: {k}/{} points", points.len()))
    });
    progress_done();
    let summary = match &o.summary {
        Some(_) => {
            progress("sweep: locating the skid-state transitions");
            let indexed: Vec<(usize, SweepPoint)> = points
                .iter()
                .zip(&rows)
                .map(|(p, r)| (p.0, r.point()))
                .collect();
            let s = summary_json(&o, &indexed)?;
            progress_done();
            Some(s)
        }
        None => None,
    };
    let inputs = sidecar_inputs(&o, points);
    // shards after the first omit the header so that the CSVs concatenate
    write_table(
        &o.csv,
        &crate::output::tables::sweep_on(&o.request.axes),
        &rows,
        o.shard.csv_header(),
        inputs,
    )?;
    if let (Some(path), Some(s)) = (&o.summary, &summary) {
        write_atomic(path, s.as_bytes())?;
    }
    if let Some(path) = &o.plot {
        use crate::figures::hybrid_figures::{sweep_panels, sweep_subtitle};
        // the subtitle counts the frequencies drawn (this shard's)
        let fixed = header(
            &o,
            &crate::output::text::input_without_omega(&o.request.vehicle.steering),
        );
        let subtitle = sweep_subtitle(&fixed.join("; "), &rows);
        let optima = crate::results::sweep::optima(&rows);
        let panels = sweep_panels(&rows, &optima, ["(a)", "(b)", "(c)", "(d)"]);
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
        "{} points (shard {}/{}) in {:.2} s: {} steady, {failed} failed, {unconverged} not converged; wrote {}{}{}",
        points.len(),
        o.shard.k,
        o.shard.n,
        start.elapsed().as_secs_f64(),
        points.len() - failed - unconverged,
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
