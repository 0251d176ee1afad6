//! `twistcar map`: the reversal-region map over two nondimensional parameters, a picture
//! (SVG, PNG or PDF) and a CSV; a shard of its rows writes the CSV rows only (`twistcar merge`
//! draws the whole).

use super::super::options::MapOptions;
use super::terminal::{progress, progress_done};
use crate::output::files::write_table;
use crate::results::ExactMapKind;
use crate::results::map::{BRACKET_POINTS, MapRequest, MapResult, compute, share};

/// The inputs of a map, for its CSV's sidecar: the map, the shard and where it came from, and
/// the command line `merge` parses again.
pub(super) fn map_inputs(o: &MapOptions, exact: Option<ExactMapKind>) -> serde_json::Value {
    let record = super::shards::record(o.shard, &o.shard_source, &o.command);
    crate::output::inputs::map_shard_inputs(&o.spec, exact, &o.markers, &record)
}

/// The rows (y indices) this run computes.
fn rows_of(o: &MapOptions) -> std::ops::Range<usize> {
    o.shard.range(o.spec.ny)
}

/// A shard of several writes its rows only; the merge draws the whole.
fn shard_done(o: &MapOptions, seconds: f64) -> anyhow::Result<()> {
    println!(
        "shard {}/{}: rows {:?} of {} in {seconds:.3} s; wrote {} and {} (no picture: `twistcar merge` draws the whole map)",
        o.shard.k,
        o.shard.n,
        rows_of(o),
        o.spec.ny,
        o.csv.display(),
        crate::output::files::sidecar_path(&o.csv).display()
    );
    Ok(())
}

/// The fixed parameters and the grid, for the picture's subtitle.
fn map_subtitle(o: &MapOptions, exact: Option<ExactMapKind>) -> String {
    let s = &o.spec;
    let h = crate::output::text::human;
    let fixed: Vec<String> = crate::params::Nondimensional::NAMES
        .iter()
        .zip(s.base.values())
        .enumerate()
        .filter(|(k, _)| *k != s.x.0 && *k != s.y.0)
        .map(|(_, (name, v))| format!("{name} = {}", h(v)))
        .collect();
    let mut text = format!(
        "coefficients of {} about phi0 = {} over {} in [{}, {}] and {} in [{}, {}], {} x {} cells; fixed: {}",
        s.velocity,
        s.phi0,
        s.x.name(),
        h(s.x_range.0),
        h(s.x_range.1),
        s.y.name(),
        h(s.y_range.0),
        h(s.y_range.1),
        s.nx,
        s.ny,
        fixed.join(", ")
    );
    if let Some(ExactMapKind::Reversal { scan, .. }) = exact {
        text += &format!(
            "; first sign change from the expansion in the angle ({} amplitudes bracketed), the quadrature's scan of {scan} where unresolved",
            BRACKET_POINTS
        );
    }
    text
}

/// A marker outside the plotted range is said on stderr (the picture lists it, undrawn).
fn warn_markers_outside(layout: &crate::figures::render::FigureLayout) {
    let outside: std::collections::BTreeSet<&String> = layout
        .panels
        .iter()
        .flat_map(|p| &p.markers_outside)
        .collect();
    for m in outside {
        eprintln!("warning: marker at {m} lies outside the plotted range; it is not drawn");
    }
}

pub fn run(o: MapOptions) -> anyhow::Result<()> {
    println!("{}", map_subtitle(&o, o.exact));
    let request = MapRequest {
        spec: o.spec.clone(),
        exact: o.exact,
        rows: rows_of(&o),
    };
    let start = std::time::Instant::now();
    let m = match compute(&request, |done, total| {
        progress(&format!("map: row {done} of {total}"))
    }) {
        MapResult::Signs(m) => m,
        MapResult::Exact(m) => {
            progress_done();
            return exact(&o, &m, start.elapsed());
        }
    };
    let compute_time = start.elapsed();
    let table = crate::output::tables::reversal_map(&m.spec);
    write_table(
        &o.csv,
        &table,
        &m.cells,
        o.shard.csv_header(),
        map_inputs(&o, None),
    )?;
    if o.shard.n > 1 {
        return shard_done(&o, compute_time.as_secs_f64());
    }
    draw_plain(&o, &m)?;
    println!(
        "{} x {} cells in {:.3} s: a2 a4 < 0 on {:.2}% of the map; wrote {}, {} and {}",
        o.spec.nx,
        o.spec.ny,
        compute_time.as_secs_f64(),
        100.0 * m.reversal_fraction(),
        o.picture.display(),
        o.csv.display(),
        crate::output::files::sidecar_path(&o.csv).display()
    );
    Ok(())
}

/// The picture of the plain map.
pub(super) fn draw_plain(
    o: &MapOptions,
    m: &crate::results::map::ReversalMap,
) -> anyhow::Result<()> {
    let title = format!(
        "Signs of a2, a4 of {} about phi0 = {}",
        o.spec.velocity, o.spec.phi0
    );
    let layout = crate::figures::render::write_picture(
        &o.picture,
        crate::figures::map::size(1),
        &map_subtitle(o, None),
        |area| crate::figures::map::draw(area, m, &o.markers, &title),
    )?;
    warn_markers_outside(&layout);
    Ok(())
}

/// `--exact`: the exact map beside the 4th-order one.
fn exact(
    o: &MapOptions,
    m: &crate::results::map::ExactMap,
    compute_time: std::time::Duration,
) -> anyhow::Result<()> {
    let kind = m.kind;
    let table = crate::output::tables::exact_map(&m.spec, kind);
    write_table(
        &o.csv,
        &table,
        &m.cells,
        o.shard.csv_header(),
        map_inputs(o, Some(kind)),
    )?;
    if o.shard.n > 1 {
        return shard_done(o, compute_time.as_secs_f64());
    }
    let summary = draw_exact(o, kind, m)?;
    println!(
        "{} x {} cells in {:.3} s: {summary}; wrote {}, {} and {}",
        o.spec.nx,
        o.spec.ny,
        compute_time.as_secs_f64(),
        o.picture.display(),
        o.csv.display(),
        crate::output::files::sidecar_path(&o.csv).display()
    );
    Ok(())
}

/// The picture of the exact map; returns what it shows in one line.
pub(super) fn draw_exact(
    o: &MapOptions,
    kind: ExactMapKind,
    m: &crate::results::map::ExactMap,
) -> anyhow::Result<String> {
    let velocity = o.spec.velocity;
    let title = match kind {
        ExactMapKind::SignAt(eps) => format!(
            "exact mean acceleration of {velocity} at eps = {eps} (phi0 = {})",
            o.spec.phi0
        ),
        ExactMapKind::Reversal { eps_max, .. } => format!(
            "first reversal amplitude of {velocity} in (0, {eps_max:.2}] (phi0 = {})",
            o.spec.phi0
        ),
        ExactMapKind::SteadyAt { eps, resistance: r } => format!(
            "steady mean speed of {velocity} at eps = {eps}, rho = ({}, {}), delta = ({}, {}) (phi0 = {}), against a2 of the ideal model",
            r.rho1, r.rho2, r.delta1, r.delta2, o.spec.phi0
        ),
    };
    let layout = crate::figures::render::write_picture(
        &o.picture,
        crate::figures::map::size(2),
        &map_subtitle(o, Some(kind)),
        |area| crate::figures::map::draw_exact(area, m, &o.markers, &title),
    )?;
    warn_markers_outside(&layout);
    let share = share(kind, m);
    let summary = format!("{} {:.2}% of the map", share.shows, share.percent);
    let failed = match share.failed {
        0 => "no cell failed".to_string(),
        n => format!("{n} cells failed (shown black): {}", m.failure_summary()),
    };
    Ok(format!("{summary}; {failed}"))
}
