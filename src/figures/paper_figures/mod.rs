//! Figures 2, 4 and 5 of the paper, each written as SVG and PNG with its data as CSV under the
//! same stem.

mod fig5ab;
mod fig5c;
mod fig5d;
mod fig5e;

pub use fig5ab::*;
pub use fig5c::*;
pub use fig5d::*;
pub use fig5e::*;

use super::captions::{input_line, vehicle_line};
use super::plot::{PALETTE, Panel, Series, draw};
use super::render::Output;
use super::style::Stroke;
use crate::csv::Table;
use crate::params::Preset;
use crate::results::reversal_plane::{Fig5d, Fig5e};
use crate::results::section2::Run;
use crate::results::section2::{Fig2, Fig4};
use crate::results::section3::{Fig5a, Fig5c};
use crate::results::section3::{LANDSHARK_ALPHAS, LANDSHARK_KAPPA, LANDSHARK_PHI0};

/// A figure of line panels in a grid and its data under the same stem: the table's rows
/// `rows`, with `inputs` in the sidecar.
#[allow(clippy::too_many_arguments)]
fn write_pair<'r, R: 'r>(
    out: &mut Output,
    stem: &str,
    (table, rows, inputs): (
        &Table<R>,
        impl IntoIterator<Item = &'r R>,
        serde_json::Value,
    ),
    panels: &[Panel],
    grid: (usize, usize),
    size: (u32, u32),
    subtitle: &str,
) -> anyhow::Result<()> {
    out.table(&format!("{stem}.csv"), table, rows, inputs)?;
    out.figure(stem, size, subtitle, |area| {
        draw(area, grid.0, grid.1, panels)
    })
}

fn times(run: &Run) -> Vec<f64> {
    run.samples.iter().map(|s| s.t).collect()
}

/// Figure 2: the point-mass vehicle of Section 1.2.1 (phi0 = pi, eps = 0.6, omega = 1).
pub fn fig2(out: &mut Output, fig: &Fig2) -> anyhow::Result<()> {
    let base = fig.base;
    let mut a = Panel::new(
        "(a) forward speed v1(t), point-mass model",
        "t [s]",
        "v1 [m/s]",
    );
    let mut b = Panel::new("(b) orientation theta(t)", "t [s]", "theta [rad]");
    let mut columns = vec![];
    for (k, (b1, run)) in fig.runs.iter().enumerate() {
        let stroke = if k == 0 {
            Stroke::Solid
        } else {
            Stroke::Dashed
        };
        let label = format!("b1 = {b1} m (b1/l2 = {:.1})", b1 / base.l2);
        a.series.push(Series::new(
            &label,
            run.samples.iter().map(|s| (s.t, s.v1)).collect(),
            PALETTE[k],
            stroke,
        ));
        b.series.push(Series::new(
            &label,
            run.samples.iter().map(|s| (s.t, s.theta)).collect(),
            PALETTE[k],
            stroke,
        ));
        columns.push((
            format!("v1_b1_{b1}"),
            "m/s",
            run.samples.iter().map(|s| s.v1).collect(),
        ));
        columns.push((
            format!("theta_b1_{b1}"),
            "rad",
            run.samples.iter().map(|s| s.theta).collect(),
        ));
    }
    let input = Preset::Robot.input();
    let inputs = crate::output::inputs::figures::fig2(base);
    let t = times(&fig.runs[0].1);
    let table = crate::output::tables::figures::time_series(&t, columns);
    write_pair(
        out,
        "fig2",
        (&table, &(0..t.len()).collect::<Vec<_>>(), inputs),
        &[a, b],
        (2, 1),
        (1000, 900),
        &format!(
            "point mass (Section 1.2.1): {}; {}",
            vehicle_line(&base, &["b1"]),
            input_line("pi", &input)
        ),
    )
}

/// Figure 4: Section 2's robot (phi0 = pi, eps = 0.6, omega = 1), three vehicles, and the
/// constraint forces of the first.
pub fn fig4(out: &mut Output, fig: &Fig4) -> anyhow::Result<()> {
    let (cases, runs) = (&fig.cases, &fig.runs);
    let strokes = [Stroke::Solid, Stroke::Dashed, Stroke::Dotted];
    let mut a = Panel::new("(a) forward speed v1(t)", "t [s]", "v1 [m/s]");
    let mut columns = vec![];
    for (k, ((label, _), run)) in cases.iter().zip(runs).enumerate() {
        a.series.push(Series::new(
            label.clone(),
            run.samples.iter().map(|s| (s.t, s.v1)).collect(),
            PALETTE[k],
            strokes[k],
        ));
        columns.push((
            format!("v1_case{}", k + 1),
            "m/s",
            run.samples.iter().map(|s| s.v1).collect(),
        ));
    }
    let mut b = Panel::new(
        format!(
            "(b) constraint forces, robot with b1 = {} m",
            crate::output::text::human(cases[0].1.b1)
        ),
        "t [s]",
        "lambda_i [N]",
    );
    for i in 0..2 {
        b.series.push(Series::new(
            format!("lambda{}", i + 1),
            runs[0].samples.iter().map(|s| (s.t, s.lambda[i])).collect(),
            PALETTE[3 + i],
            [Stroke::Solid, Stroke::Dashed][i],
        ));
        columns.push((
            format!("lambda{}_case1", i + 1),
            "N (constraint force)",
            runs[0].samples.iter().map(|s| s.lambda[i]).collect(),
        ));
    }
    let input = Preset::Robot.input();
    let inputs = crate::output::inputs::figures::fig4(cases);
    let t = times(&runs[0]);
    let table = crate::output::tables::figures::time_series(&t, columns);
    write_pair(
        out,
        "fig4",
        (&table, &(0..t.len()).collect::<Vec<_>>(), inputs),
        &[a, b],
        (2, 1),
        (1000, 900),
        &format!(
            "Section 2's robot: {}; {}",
            vehicle_line(&cases[0].1, &[]),
            input_line("pi", &input)
        ),
    )
}
