//! `twistcar map`: the reversal-region map over two nondimensional parameters, PNG and CSV.

use super::super::options::MapOptions;
use super::{progress, progress_done};
use crate::asymptotics::exact::{self, ExactMapKind};
use crate::asymptotics::reversal::{self, Velocity};
use crate::io::write_atomic;

pub fn run(o: MapOptions) -> anyhow::Result<()> {
    if let Some(kind) = o.exact {
        return exact(&o, kind);
    }
    let start = std::time::Instant::now();
    let m = reversal::compute(&o.spec);
    let compute_time = start.elapsed();
    write_atomic(&o.csv, m.csv().as_bytes())?;
    let title = format!(
        "Signs of a2, a4 of {} about phi0 = {}",
        if o.spec.velocity == Velocity::V {
            "v"
        } else {
            "v1"
        },
        o.spec.phi0
    );
    crate::figures::map::draw(&o.png, &m, &o.markers, &title)?;
    println!(
        "{} x {} cells in {:.3} s: a2 a4 < 0 on {:.2}% of the map; wrote {} and {}",
        o.spec.nx,
        o.spec.ny,
        compute_time.as_secs_f64(),
        100.0 * m.reversal_fraction(),
        o.png.display(),
        o.csv.display()
    );
    Ok(())
}

/// `--exact`: the exact map beside the 4th-order one.
fn exact(o: &MapOptions, kind: ExactMapKind) -> anyhow::Result<()> {
    let start = std::time::Instant::now();
    let m = exact::compute_map(&o.spec, kind, |done, total| {
        progress(&format!("map: row {done} of {total}"))
    });
    progress_done();
    let compute_time = start.elapsed();
    write_atomic(&o.csv, m.csv().as_bytes())?;
    let velocity = if o.spec.velocity == Velocity::V {
        "v"
    } else {
        "v1"
    };
    let title = match kind {
        ExactMapKind::SignAt(eps) => format!(
            "exact mean acceleration of {velocity} at eps = {eps} (phi0 = {})",
            o.spec.phi0
        ),
        ExactMapKind::Reversal { eps_max, .. } => format!(
            "first reversal amplitude of {velocity} in (0, {eps_max:.2}] (phi0 = {})",
            o.spec.phi0
        ),
    };
    crate::figures::map::draw_exact(&o.png, &m, &o.markers, &title)?;
    let summary = match kind {
        ExactMapKind::SignAt(_) => {
            let positive = m
                .cells
                .iter()
                .filter(|c| matches!(c.exact, Ok(Some(a)) if a > 0.0))
                .count();
            format!(
                "a_bar > 0 on {:.2}% of the map",
                100.0 * positive as f64 / m.cells.len() as f64
            )
        }
        ExactMapKind::Reversal { .. } => {
            let reversing = m
                .cells
                .iter()
                .filter(|c| matches!(c.exact, Ok(Some(_))))
                .count();
            format!(
                "the direction reverses in range on {:.2}% of the map",
                100.0 * reversing as f64 / m.cells.len() as f64
            )
        }
    };
    println!(
        "{} x {} cells in {:.3} s: {summary}; {} cells failed (shown black); wrote {} and {}",
        o.spec.nx,
        o.spec.ny,
        compute_time.as_secs_f64(),
        m.failed(),
        o.png.display(),
        o.csv.display()
    );
    Ok(())
}
