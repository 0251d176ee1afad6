//! The maps' CSVs (`twistcar map`, Figures 5b and 5d): their columns and their rows read back
//! (`twistcar merge`).

use super::ReadRow;
use crate::asymptotics::exact::{ExactCell, ExactMapKind};
use crate::asymptotics::reversal::{COEFFICIENT_UNIT, MapSpec, PARAMETER_UNIT};
use crate::csv::Table;

/// The first columns of every map: the two axes, a2 and a4 of the map's velocity.
fn map_axes<'a, R: 'a>(spec: &MapSpec, axes: fn(&R) -> [f64; 4]) -> Table<'a, R> {
    let mut t = Table::new();
    for (k, name) in [spec.x.name(), spec.y.name(), "a2", "a4"]
        .into_iter()
        .enumerate()
    {
        let unit = if k < 2 {
            PARAMETER_UNIT
        } else {
            COEFFICIENT_UNIT
        };
        t.push(name, unit, move |r: &R| axes(r)[k]);
    }
    t
}

/// The sign map of a2, a4 (`twistcar map`, Figure 5b): cells (x, y, a2, a4).
pub fn reversal_map<'a>(spec: &MapSpec) -> Table<'a, (f64, f64, f64, f64)> {
    map_axes(spec, |c: &(f64, f64, f64, f64)| [c.0, c.1, c.2, c.3]).column(
        "reverses",
        "0/1 (a2 a4 < 0)",
        |c: &(f64, f64, f64, f64)| u8::from(c.2 * c.3 < 0.0),
    )
}

/// The exact map's value column for `kind`: (name, unit).
fn exact_column(kind: ExactMapKind) -> (&'static str, &'static str) {
    match kind {
        ExactMapKind::SignAt(_) => (
            "exact_mean_acceleration",
            "l1 omega^2 (nondimensional, asymptotics::exact)",
        ),
        ExactMapKind::Reversal { .. } => (
            "exact_reversal_eps",
            "rad (first sign change, empty if none)",
        ),
        ExactMapKind::SteadyAt { .. } => (
            "steady_mean_speed",
            "l1 omega (nondimensional, asymptotics::steady)",
        ),
    }
}

/// An exact cell's status: `found` (a value, or a reversal), `no_reversal` or `failed`.
pub fn exact_status(exact: Result<Option<f64>, ()>, found: &'static str) -> &'static str {
    match exact {
        Ok(Some(_)) => found,
        Ok(None) => "no_reversal",
        Err(()) => "failed",
    }
}

/// The exact map (`twistcar map --exact`): the series' sign map beside the exact sign or the
/// exact first reversal amplitude.
pub fn exact_map<'a>(spec: &MapSpec, kind: ExactMapKind) -> Table<'a, ExactCell> {
    let (name, unit) = exact_column(kind);
    map_axes(spec, |c: &ExactCell| [c.x, c.y, c.a2, c.a4])
        .column("series_reverses", "0/1 (a2 a4 < 0)", |c: &ExactCell| {
            u8::from(c.a2 * c.a4 < 0.0)
        })
        .column(name, unit, |c: &ExactCell| c.exact.ok().flatten())
        .column("status", "ok, no_reversal or failed", |c: &ExactCell| {
            exact_status(c.exact, "ok")
        })
}

/// A row of [`reversal_map`]'s CSV read back as its cell (x, y, a2, a4).
pub fn reversal_cell(
    spec: &MapSpec,
    header: &[String],
    line: &str,
) -> Result<(f64, f64, f64, f64), String> {
    ReadRow::new(header, line)?.map_axes(spec)
}

/// A row of [`exact_map`]'s CSV read back as its cell. The CSV keeps whether the quadrature
/// failed, not why: `failure` is None.
pub fn exact_cell(
    spec: &MapSpec,
    kind: ExactMapKind,
    header: &[String],
    line: &str,
) -> Result<ExactCell, String> {
    let row = ReadRow::new(header, line)?;
    let (x, y, a2, a4) = row.map_axes(spec)?;
    let value = exact_column(kind).0;
    let exact = match row.text("status")? {
        "failed" => Err(()),
        "no_reversal" => Ok(None),
        _ => Ok(Some(row.number(value)?)),
    };
    Ok(ExactCell {
        x,
        y,
        a2,
        a4,
        exact,
        failure: None,
    })
}
