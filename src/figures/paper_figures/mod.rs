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

use super::plot::{PALETTE, Panel, Series, draw};
use super::render::Output;
use super::style::Stroke;
use super::{input_line, vehicle_line};
use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::exact;
use crate::asymptotics::reversal::{self, Velocity};
use crate::crosscheck::mean_acceleration::numeric_mean_acceleration;
use crate::params::{Nondimensional, Phi0, Physical, Preset};
use crate::scenarios::{
    LANDSHARK_ALPHAS, LANDSHARK_KAPPA, LANDSHARK_PHI0, LANDSHARK_REVERSING, landshark,
    landshark_map, section2_figure4_vehicles, section3_vehicles,
};
use crate::simulation::integrator::Tolerances;
use crate::simulation::noskid::{self, Run};

const NO_SKID_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-10,
    atol: 1e-12,
};

fn no_skid(p: Physical, phi0: f64, t_end: f64) -> anyhow::Result<Run> {
    let vehicle = crate::scenarios::section2_vehicle(p, phi0);
    Ok(noskid::simulate(&vehicle, t_end, 0.05, NO_SKID_TOLERANCES)?)
}

fn columns_csv(header: &[String], columns: &[Vec<f64>]) -> String {
    let mut s = header.join(",") + "\n";
    for i in 0..columns[0].len() {
        s += &columns
            .iter()
            .map(|c| crate::csv::CsvField::csv_field(&c[i]))
            .collect::<Vec<_>>()
            .join(",");
        s += "\n";
    }
    s
}

/// A figure's data: the CSV, the inputs and each column's unit (its sidecar).
struct Data {
    csv: String,
    inputs: serde_json::Value,
    columns: Vec<(String, &'static str)>,
}

impl Data {
    /// Columns named by `header`, each unit by `unit(name)`.
    fn new(
        csv: String,
        inputs: serde_json::Value,
        header: &[String],
        unit: impl Fn(&str) -> &'static str,
    ) -> Self {
        let columns = header.iter().map(|h| (h.clone(), unit(h))).collect();
        Data {
            csv,
            inputs,
            columns,
        }
    }
}

/// A figure of line panels in a grid and its data under the same stem.
#[allow(clippy::too_many_arguments)]
fn write_pair(
    out: &mut Output,
    stem: &str,
    data: Data,
    panels: &[Panel],
    rows: usize,
    cols: usize,
    size: (u32, u32),
    subtitle: &str,
) -> anyhow::Result<()> {
    out.csv(
        &format!("{stem}.csv"),
        &data.csv,
        data.inputs,
        &data.columns,
    )?;
    out.figure(stem, size, subtitle, |area| draw(area, rows, cols, panels))
}

/// The inputs of a no-skid run of Section 2 with vehicle `p` about `phi0`.
fn no_skid_inputs(p: Physical, phi0: f64) -> serde_json::Value {
    crate::report::run_inputs(
        &crate::scenarios::section2_vehicle(p, phi0),
        None,
        Some(NO_SKID_TOLERANCES),
    )
}

/// The unit of a time-series column by its name's start.
fn time_series_unit(name: &str) -> &'static str {
    match name.split('_').next().unwrap_or(name) {
        "t" => "s",
        "v1" => "m/s",
        "theta" => "rad",
        "lambda1" | "lambda2" => "N (constraint force)",
        _ => "?",
    }
}

/// Figure 2: the point-mass vehicle of Section 1.2.1 (phi0 = pi, eps = 0.6, omega = 1).
pub fn fig2(out: &mut Output) -> anyhow::Result<()> {
    let base = Preset::PointMass.physical().unwrap();
    let runs: Vec<(f64, Run)> = [0.3, 0.05]
        .iter()
        .map(|&b1| {
            Ok((
                b1,
                no_skid(Physical { b1, ..base }, std::f64::consts::PI, 80.0)?,
            ))
        })
        .collect::<anyhow::Result<_>>()?;
    let mut a = Panel::new(
        "(a) forward speed v1(t), point-mass model",
        "t [s]",
        "v1 [m/s]",
    );
    let mut b = Panel::new("(b) orientation theta(t)", "t [s]", "theta [rad]");
    let (mut header, mut cols) = (
        vec!["t".to_string()],
        vec![runs[0].1.samples.iter().map(|s| s.t).collect::<Vec<_>>()],
    );
    for (k, (b1, run)) in runs.iter().enumerate() {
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
        header.extend([format!("v1_b1_{b1}"), format!("theta_b1_{b1}")]);
        cols.push(run.samples.iter().map(|s| s.v1).collect());
        cols.push(run.samples.iter().map(|s| s.theta).collect());
    }
    let input = Preset::Robot.input();
    let mut inputs = no_skid_inputs(base, std::f64::consts::PI);
    inputs["varied"] = serde_json::json!({"b1": [0.3, 0.05], "unit": "m"});
    let data = Data::new(
        columns_csv(&header, &cols),
        inputs,
        &header,
        time_series_unit,
    );
    write_pair(
        out,
        "fig2",
        data,
        &[a, b],
        2,
        1,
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
pub fn fig4(out: &mut Output) -> anyhow::Result<()> {
    let cases = section2_figure4_vehicles();
    let runs: Vec<Run> = cases
        .iter()
        .map(|(_, p)| no_skid(*p, std::f64::consts::PI, 80.0))
        .collect::<anyhow::Result<_>>()?;
    let strokes = [Stroke::Solid, Stroke::Dashed, Stroke::Dotted];
    let mut a = Panel::new("(a) forward speed v1(t)", "t [s]", "v1 [m/s]");
    let (mut header, mut cols) = (
        vec!["t".to_string()],
        vec![runs[0].samples.iter().map(|s| s.t).collect::<Vec<_>>()],
    );
    for (k, ((label, _), run)) in cases.iter().zip(&runs).enumerate() {
        a.series.push(Series::new(
            label.clone(),
            run.samples.iter().map(|s| (s.t, s.v1)).collect(),
            PALETTE[k],
            strokes[k],
        ));
        header.push(format!("v1_case{}", k + 1));
        cols.push(run.samples.iter().map(|s| s.v1).collect());
    }
    let mut b = Panel::new(
        format!(
            "(b) constraint forces, robot with b1 = {} m",
            crate::report::human(cases[0].1.b1)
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
        header.push(format!("lambda{}_case1", i + 1));
        cols.push(runs[0].samples.iter().map(|s| s.lambda[i]).collect());
    }
    let input = Preset::Robot.input();
    let mut inputs = no_skid_inputs(cases[0].1, std::f64::consts::PI);
    inputs["cases"] = cases
        .iter()
        .map(|(label, p)| serde_json::json!({"label": label, "vehicle_si": p}))
        .collect();
    let data = Data::new(
        columns_csv(&header, &cols),
        inputs,
        &header,
        time_series_unit,
    );
    write_pair(
        out,
        "fig4",
        data,
        &[a, b],
        2,
        1,
        (1000, 900),
        &format!(
            "Section 2's robot: {}; {}",
            vehicle_line(&cases[0].1, &[]),
            input_line("pi", &input)
        ),
    )
}
