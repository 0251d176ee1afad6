//! The rolling-resistance figure (issue 22): Section 2's robot from rest with three levels of
//! resistance settling to the exact steady motion, and the steady mean speed against eps.

use super::plot::{PALETTE, Panel, Series, draw};
use super::render::Output;
use super::style::Stroke;
use crate::results::rolling::RollingFigure;

pub fn fig_rolling(out: &mut Output, fig: &RollingFigure) -> anyhow::Result<()> {
    let mut a = Panel::new(
        "(a) forward speed v1(t) from rest; dashed: the exact steady motion",
        "t [s]",
        "v1 [m/s]",
    );
    let mut b = Panel::new(
        "(b) steady mean speed <v1>: exact (solid), order eps^2 V2 eps^2 = a2 eps^2 / c(pi) (dashed)",
        "eps [rad]",
        "<v1> [m/s]",
    );
    let mut failed = 0;
    for (k, level) in fig.levels.iter().enumerate() {
        let label = format!("k1 = k2 = {} N s/m", level.k);
        let run = &level.run;
        a.series.push(Series::new(
            &label,
            run.samples.iter().map(|s| (s.t, s.v1)).collect(),
            PALETTE[k],
            Stroke::Solid,
        ));
        // the periodic v1_p at the quadrature's nodes, repeated over the run
        let m = &level.steady.motion;
        let t_end = run.samples.last().map_or(0.0, |s| s.t);
        let times = m.times();
        let periods = (t_end / level.period).ceil() as usize;
        let steady: Vec<(f64, f64)> = (0..=periods)
            .flat_map(|p| {
                times.iter().zip(&m.v1).map(move |(t, v1)| {
                    (
                        p as f64 * level.period + t / std::f64::consts::TAU * level.period,
                        v1 * level.steady.speed_unit,
                    )
                })
            })
            .filter(|(t, _)| *t <= t_end)
            .collect();
        a.series.push(Series::new(
            format!("exact steady motion, k = {}", level.k),
            steady,
            PALETTE[6],
            Stroke::Dashed,
        ));
        b.series.push(Series::new(
            &label,
            level
                .speeds
                .iter()
                .filter_map(|(eps, v, _)| v.as_ref().ok().map(|v| (*eps, *v)))
                .collect(),
            PALETTE[k],
            Stroke::Solid,
        ));
        b.series.push(Series::new(
            format!("V2 eps^2, k = {}", level.k),
            level.speeds.iter().map(|(eps, _, s)| (*eps, *s)).collect(),
            PALETTE[k],
            Stroke::Dashed,
        ));
        failed += level.speeds.iter().filter(|s| s.1.is_err()).count();
    }
    if failed > 0 {
        b.title += &format!(" - {failed} amplitudes failed, left as gaps (see the CSV)");
    }
    write_tables(out, fig)?;
    let robot = crate::params::Preset::Robot
        .physical()
        .expect("the robot is dimensional");
    out.figure(
        "fig_rolling",
        (1000, 900),
        &format!(
            "Section 2's robot with rolling resistance (k1 = k2, no half-track): {}; {}",
            super::captions::vehicle_line(&robot, &[]),
            super::captions::input_line("pi", &crate::params::Preset::Robot.input())
        ),
        |area| draw(area, 2, 1, &[a, b]),
    )
}

/// `fig_rolling.csv` (the runs and the steady motion at the run's samples are in panel (a);
/// the table holds panel (b), the speeds against eps, and `fig_rolling_runs.csv` the runs).
fn write_tables(out: &mut Output, fig: &RollingFigure) -> anyhow::Result<()> {
    let rows: Vec<(f64, f64, Option<f64>, f64)> = fig
        .levels
        .iter()
        .flat_map(|l| {
            l.speeds
                .iter()
                .map(move |(eps, v, s)| (l.k, *eps, v.as_ref().ok().copied(), *s))
        })
        .collect();
    let table = crate::output::tables::figures::rolling_speeds();
    let inputs = crate::output::inputs::figures::rolling();
    out.table("fig_rolling.csv", &table, &rows, inputs.clone())?;
    let n = fig.levels[0].run.samples.len();
    let runs = crate::output::tables::figures::rolling_runs(fig);
    out.table(
        "fig_rolling_runs.csv",
        &runs,
        &(0..n).collect::<Vec<_>>(),
        inputs,
    )
}
