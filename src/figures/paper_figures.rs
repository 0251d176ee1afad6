//! Figures 2, 4 and 5 of the paper, each written as SVG and PNG with its data as CSV under the
//! same stem.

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

/// Figure 5a: the forward speed's leading mean-acceleration coefficient (eq 24's quantity,
/// v1_a2) against beta1, with the simulated a_bar/eps^2 of v1 at Section 2's eps.
pub fn fig5a(out: &mut Output, progress: &mut dyn FnMut(&str)) -> anyhow::Result<()> {
    let mut panel = Panel::new(
        "(a) forward-speed mean acceleration / eps^2 against beta1",
        "beta1 = b1/l1",
        "a_bar(v1) / eps^2 [l1 omega^2]",
    );
    let betas: Vec<f64> = (0..=100).map(|i| 0.01 * i as f64).collect();
    let numeric_betas: Vec<f64> = (0..=20).map(|i| 0.05 * i as f64).collect();
    let (mut header, mut cols) = (vec!["beta1".to_string()], vec![betas.clone()]);
    // the amplitude of Section 2's runs
    let eps = Preset::Robot.input().eps;
    let mut numeric_csv = format!("case,beta1,abar_v1_over_eps2_eps{eps}\n");
    for (k, (label, p)) in section3_vehicles().iter().enumerate() {
        let series: Vec<(f64, f64)> = betas
            .iter()
            .map(|&b| {
                (
                    b,
                    Coefficients::new(&Nondimensional { beta1: b, ..*p }, Phi0::Pi).v1_a2,
                )
            })
            .collect();
        cols.push(series.iter().map(|s| s.1).collect());
        header.push(format!("v1_a2_case{}", k + 1));
        panel.series.push(Series::new(
            format!("{label}: a2 of v1"),
            series,
            PALETTE[k],
            Stroke::Solid,
        ));
        let numeric: Vec<(f64, f64)> = numeric_betas
            .iter()
            .map(|&b| {
                (
                    b,
                    numeric_mean_acceleration(
                        &Nondimensional { beta1: b, ..*p },
                        Phi0::Pi,
                        eps,
                        10,
                        Velocity::V1,
                    ) / (eps * eps),
                )
            })
            .collect();
        for (b, a) in &numeric {
            numeric_csv += &crate::csv_row!(k + 1, *b, *a);
            numeric_csv += "\n";
        }
        panel.series.push(Series::new(
            format!(
                "{}: simulated, eps = {eps}",
                label.split(' ').next().unwrap_or("")
            ),
            numeric,
            PALETTE[k],
            Stroke::Dashed,
        ));
        progress(&format!("fig5a: case {} of 3", k + 1));
    }
    use crate::asymptotics::reversal::{COEFFICIENT_UNIT, PARAMETER_UNIT};
    let cases: Vec<serde_json::Value> = section3_vehicles()
        .iter()
        .enumerate()
        .map(|(k, (label, p))| serde_json::json!({"case": k + 1, "label": label, "parameters": p}))
        .collect();
    let inputs = serde_json::json!({
        "phi0": std::f64::consts::PI,
        "phi0_label": "pi",
        "cases": cases,
        "beta1": "0, 0.01, ..., 1 (each case's beta1 replaced)",
        "simulated": {"eps": eps, "periods": 10, "beta1": "0, 0.05, ..., 1", "method": "reduced ODE v' = F"},
    });
    let unit = |name: &str| {
        if name == "beta1" {
            PARAMETER_UNIT
        } else {
            COEFFICIENT_UNIT
        }
    };
    out.csv(
        "fig5a_numeric.csv",
        &numeric_csv,
        inputs.clone(),
        &[
            ("case", "1 (row of `cases`)"),
            ("beta1", PARAMETER_UNIT),
            (
                &*format!("abar_v1_over_eps2_eps{eps}"),
                "l1 omega^2 (simulated mean acceleration of v1 / eps^2)",
            ),
        ],
    )?;
    let data = Data::new(columns_csv(&header, &cols), inputs, &header, unit);
    write_pair(
        out,
        "fig5a",
        data,
        &[panel],
        1,
        1,
        (1000, 760),
        &format!(
            "alpha = 0.5, beta2 = 1/2 (the cases' other parameters in the legend); phi0 = pi; simulated: reduced ODE over 10 periods at eps = {eps}"
        ),
    )
}

/// Figure 5b's markers (kappa, alpha, label): Figure 5c's vehicles.
fn landshark_markers() -> Vec<(f64, f64, String)> {
    LANDSHARK_ALPHAS
        .iter()
        .map(|&alpha| (LANDSHARK_KAPPA, alpha, format!("alpha = {alpha}")))
        .collect()
}

/// The fixed parameters of a Landshark map.
fn landshark_subtitle(spec: &crate::asymptotics::reversal::MapSpec) -> String {
    format!(
        "Landshark (eta1 = eta2 = 1, beta1 = beta2 = 0) about phi0 = {}; {} x {} cells",
        spec.phi0, spec.nx, spec.ny
    )
}

/// Figure 5b: the Landshark's (kappa, alpha) map about phi0 = pi.
pub fn fig5b(out: &mut Output) -> anyhow::Result<()> {
    let map = reversal::compute(&landshark_map());
    let markers = landshark_markers();
    let mut inputs = map.spec.inputs();
    inputs["markers"] = markers
        .iter()
        .map(|(x, y, label)| serde_json::json!({"x": x, "y": y, "label": label}))
        .collect();
    out.csv("fig5b.csv", &map.csv(), inputs, &map.csv_columns())?;
    out.figure(
        "fig5b",
        super::map::size(1),
        &landshark_subtitle(&map.spec),
        |area| {
            super::map::draw(
                area,
                &map,
                &markers,
                "(b) Landshark about phi0 = pi: signs of a2, a4 of v",
            )
        },
    )
}

/// Figure 5d's grid over the Landshark's (kappa, alpha) plane (Figure 5b's ranges).
pub const FIG5D_CELLS: usize = 120;
/// Amplitudes scanned per cell for the exact sign change (as `map --exact --reversal`).
pub const FIG5D_SCAN: usize = 64;

/// What Figure 5d shows, counted over its cells.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5dSummary {
    pub cells: usize,
    pub failed: usize,
    pub exact_reversing: usize,
    /// Per order (4, 6): cells where both reverse, the median relative error there, and the
    /// cells where only the series or only the exact mean acceleration reverses.
    pub orders: Vec<Fig5dOrder>,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5dOrder {
    pub order: usize,
    pub both_reverse: usize,
    pub median_relative_error: Option<f64>,
    pub estimate_only: usize,
    pub exact_only: usize,
}

/// Figure 5d: the Landshark's true first reversal amplitude over (kappa, alpha) beside the
/// errors of the 4th- and 6th-order estimates (the first positive root of the truncated series
/// with the closed-form a2, a4, a6).
pub fn fig5d(out: &mut Output) -> anyhow::Result<Fig5dSummary> {
    use super::map::EstimateCell;
    let spec = crate::asymptotics::reversal::MapSpec {
        nx: FIG5D_CELLS,
        ny: FIG5D_CELLS,
        ..landshark_map()
    };
    let eps_max = std::f64::consts::PI;
    let map = exact::compute_map(
        &spec,
        exact::ExactMapKind::Reversal {
            eps_max,
            scan: FIG5D_SCAN,
        },
        |_, _| {},
    );
    let mut csv =
        String::from("kappa,alpha,a2,a4,a6,exact_reversal_eps,eps0_order4,eps0_order6,status\n");
    let mut estimates: Vec<(usize, Vec<EstimateCell>)> = vec![(4, vec![]), (6, vec![])];
    for c in &map.cells {
        let mut p = spec.base;
        spec.x.set(&mut p, c.x);
        spec.y.set(&mut p, c.y);
        let k = Coefficients::new(&p, spec.phi0);
        let roots = [
            exact::truncated_root(&[k.a2, k.a4]),
            exact::truncated_root(&[k.a2, k.a4, k.a6]),
        ];
        for ((_, cells), root) in estimates.iter_mut().zip(roots) {
            cells.push(EstimateCell::new(c.exact, root, eps_max));
        }
        let (exact_eps, status) = match c.exact {
            Ok(Some(e)) => (Some(e), "reverses"),
            Ok(None) => (None, "no_reversal"),
            Err(()) => (None, "failed"),
        };
        csv += &crate::csv_row!(
            c.x, c.y, k.a2, k.a4, k.a6, exact_eps, roots[0], roots[1], status
        );
        csv += "\n";
    }
    let summary = Fig5dSummary {
        cells: map.cells.len(),
        failed: map.cells.iter().filter(|c| c.exact.is_err()).count(),
        exact_reversing: map
            .cells
            .iter()
            .filter(|c| matches!(c.exact, Ok(Some(_))))
            .count(),
        orders: estimates
            .iter()
            .map(|(order, cells)| {
                let mut errors: Vec<f64> = cells
                    .iter()
                    .filter_map(|c| match c {
                        EstimateCell::RelativeError(r) => Some(*r),
                        _ => None,
                    })
                    .collect();
                errors.sort_by(f64::total_cmp);
                let count = |kind: EstimateCell| cells.iter().filter(|c| **c == kind).count();
                Fig5dOrder {
                    order: *order,
                    both_reverse: errors.len(),
                    median_relative_error: errors.get(errors.len() / 2).copied(),
                    estimate_only: count(EstimateCell::EstimateOnly),
                    exact_only: count(EstimateCell::ExactOnly),
                }
            })
            .collect(),
    };
    use crate::asymptotics::reversal::COEFFICIENT_UNIT;
    let mut inputs = spec.inputs();
    inputs["exact"] = serde_json::json!({"reversal_eps_max": eps_max, "scan": FIG5D_SCAN});
    let mut columns = spec.csv_columns();
    columns.extend([
        ("a6", COEFFICIENT_UNIT),
        (
            "exact_reversal_eps",
            "rad (first sign change in (0, pi], empty if none)",
        ),
        (
            "eps0_order4",
            "rad (first positive root of a2 eps^2 + a4 eps^4, empty if none)",
        ),
        (
            "eps0_order6",
            "rad (first positive root of the series to eps^6, empty if none)",
        ),
        ("status", "reverses, no_reversal or failed"),
    ]);
    out.csv("fig5d.csv", &csv, inputs, &columns)?;
    out.figure(
        "fig5d",
        super::map::size(1 + estimates.len()),
        &format!(
            "{}; exact: first sign change in (0, pi], {FIG5D_SCAN} amplitudes scanned per cell",
            landshark_subtitle(&spec)
        ),
        |area| {
            super::map::draw_reversal_estimates(
                area,
                &map,
                &estimates,
                &landshark_markers(),
                "(d) exact first reversal amplitude of v",
            )
        },
    )?;
    Ok(summary)
}

/// What Figure 5c shows about the reversing Landshark ([`LANDSHARK_REVERSING`]).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Fig5cSummary {
    pub alpha: f64,
    pub kappa: f64,
    /// Amplitude at which the simulated mean acceleration changes sign (bisection to
    /// [`SIGN_CHANGE_TOLERANCE`]), if it does below the plotted maximum.
    pub simulated_sign_change_eps: Option<f64>,
    /// The first sign change of the exact mean acceleration (`asymptotics::exact`), to 1e-12.
    pub exact_reversal_eps: Option<f64>,
    /// eps0 = sqrt(|a2/a4|) with the derived a2, a4 (`None` if a2 a4 >= 0).
    pub series_eps0: Option<f64>,
    /// The smallest positive root of the series truncated at orders 4, 6, .., [`FIG5C_ORDER`].
    pub series_estimates: Vec<(usize, Option<f64>)>,
    /// eps0 with eq (26)'s a2 and a4 as printed.
    pub printed_eq26_eps0: f64,
    /// The series' radius of convergence: the distance from phi0 to the nearest zero of
    /// w_v^T M_b w_v (`exact::convergence_radius`).
    pub radius_of_convergence: f64,
}

/// The highest series order of Figure 5c's estimates.
pub const FIG5C_ORDER: usize = 10;

/// Tolerance in eps of the simulated sign change of Figure 5c.
pub const SIGN_CHANGE_TOLERANCE: f64 = 1e-4;
/// Periods of the reduced ODE behind each simulated mean acceleration of Figure 5c.
const FIG5C_PERIODS: usize = 10;

/// The first eps in `grid` after which the simulated mean acceleration changes sign, refined by
/// bisection.
fn simulated_sign_change(p: &Nondimensional, grid: &[(f64, f64)]) -> Option<f64> {
    let pair = grid.windows(2).find(|w| w[0].1 * w[1].1 < 0.0)?;
    let (mut lo, mut hi, sign_lo) = (pair[0].0, pair[1].0, pair[0].1.signum());
    while hi - lo > SIGN_CHANGE_TOLERANCE {
        let mid = 0.5 * (lo + hi);
        let a = numeric_mean_acceleration(p, LANDSHARK_PHI0, mid, FIG5C_PERIODS, Velocity::V);
        if a.signum() == sign_lo {
            lo = mid
        } else {
            hi = mid
        }
    }
    Some(0.5 * (lo + hi))
}

/// Figure 5c: mean acceleration of v against eps for the three Landshark vehicles of Fig 5b
/// (exact, 4th-order series and simulation, eps0 of each marked), and the reversing one alone
/// with the 6th-order series too, the series' eps0 and the exact sign change marked.
pub fn fig5c(out: &mut Output, progress: &mut dyn FnMut(&str)) -> anyhow::Result<Fig5cSummary> {
    let mut panel = Panel::new(
        format!(
            "(c) Landshark mean acceleration of v against the amplitude (kappa = {LANDSHARK_KAPPA})"
        ),
        "eps [rad]",
        "a_bar(v) [l1 omega^2]",
    );
    let eps_fine: Vec<f64> = (1..=120).map(|i| 0.01 * i as f64).collect();
    let eps_numeric: Vec<f64> = (1..=24).map(|i| 0.05 * i as f64).collect();
    let mut csv = String::from("alpha,eps,exact,series4,series6,numeric\n");
    let mut numerics = vec![];
    // per vehicle: exact, 4th- and 6th-order series on the fine grid
    let mut curves = vec![];
    for (k, (kappa, alpha, label)) in landshark_markers().iter().enumerate() {
        let p = landshark(*alpha, *kappa);
        let c = Coefficients::new(&p, LANDSHARK_PHI0);
        // the closed forms (tests/exact.rs checks them against the Cauchy coefficients)
        let truncated = |e: f64, order: usize| c.series(Velocity::V, e, order);
        let exact_at = |e: f64| -> anyhow::Result<f64> {
            Ok(exact::mean_acceleration(&p, LANDSHARK_PHI0, e, Velocity::V)?.value)
        };
        let exact_curve: Vec<(f64, f64)> = eps_fine
            .iter()
            .map(|&e| Ok((e, exact_at(e)?)))
            .collect::<anyhow::Result<_>>()?;
        let series4: Vec<(f64, f64)> = eps_fine.iter().map(|&e| (e, truncated(e, 4))).collect();
        let series6: Vec<(f64, f64)> = eps_fine.iter().map(|&e| (e, truncated(e, 6))).collect();
        panel.series.push(Series::new(
            format!("{label}: exact"),
            exact_curve.clone(),
            PALETTE[k],
            Stroke::Solid,
        ));
        panel.series.push(Series::new(
            format!("{label}: a2 eps^2 + a4 eps^4"),
            series4.clone(),
            PALETTE[k],
            Stroke::LongDash,
        ));
        let numeric: Vec<(f64, f64)> = eps_numeric
            .iter()
            .map(|&e| {
                (
                    e,
                    numeric_mean_acceleration(&p, LANDSHARK_PHI0, e, FIG5C_PERIODS, Velocity::V),
                )
            })
            .collect();
        for (e, a) in &numeric {
            csv += &format!(
                "{}\n",
                crate::csv_row!(
                    *alpha,
                    *e,
                    exact_at(*e)?,
                    c.series(Velocity::V, *e, 4),
                    truncated(*e, 6),
                    *a
                )
            );
        }
        panel.series.push(Series::new(
            format!("{label}: simulated"),
            numeric.clone(),
            PALETTE[k],
            Stroke::Dotted,
        ));
        numerics.push(numeric);
        curves.push((exact_curve, series4, series6));
        if let Some(e0) = c.critical_amplitude() {
            panel.mark_coloured(
                e0,
                format!("eps0 = sqrt(|a2/a4|) = {e0:.3} (alpha = {alpha})"),
                PALETTE[k],
            );
        }
        progress(&format!("fig5c: vehicle {} of 3", k + 1));
    }
    let zero_line = || {
        Series::new(
            "",
            vec![(0.0, 0.0), (1.2, 0.0)],
            plotters::style::RGBColor(0, 0, 0),
            Stroke::Solid,
        )
    };
    panel.series.push(zero_line());
    // the reversing vehicle alone, where its sign change is visible
    let (kappa, alpha, label) = landshark_markers().swap_remove(LANDSHARK_REVERSING);
    let p = landshark(alpha, kappa);
    let series = exact::series_coefficients(&p, LANDSHARK_PHI0, Velocity::V, FIG5C_ORDER)?;
    let coefficients: Vec<f64> = series.terms.iter().map(|t| t.1).collect();
    let summary = Fig5cSummary {
        alpha,
        kappa,
        simulated_sign_change_eps: simulated_sign_change(&p, &numerics[LANDSHARK_REVERSING]),
        exact_reversal_eps: exact::reversal_amplitudes(&p, LANDSHARK_PHI0, Velocity::V, 1.2)?
            .first()
            .copied(),
        series_eps0: Coefficients::new(&p, LANDSHARK_PHI0).critical_amplitude(),
        series_estimates: (2..=FIG5C_ORDER / 2)
            .map(|k| (2 * k, exact::truncated_root(&coefficients[..k])))
            .collect(),
        radius_of_convergence: exact::convergence_radius(&p, LANDSHARK_PHI0),
        printed_eq26_eps0: (super::super::crosscheck::paper::eq26_a2(alpha, kappa)
            / super::super::crosscheck::paper::eq26_a4(alpha, kappa))
        .abs()
        .sqrt(),
    };
    let mut zoom = Panel::new(
        format!("(c') alpha = {alpha} alone: where the direction of motion reverses"),
        "eps [rad]",
        "a_bar(v) [l1 omega^2]",
    );
    let (exact_curve, series4, series6) = &curves[LANDSHARK_REVERSING];
    let colour = PALETTE[LANDSHARK_REVERSING];
    zoom.series = vec![
        Series::new(
            format!("{label}: exact"),
            exact_curve.clone(),
            colour,
            Stroke::Solid,
        ),
        Series::new(
            format!("{label}: series to eps^4"),
            series4.clone(),
            colour,
            Stroke::LongDash,
        ),
        Series::new(
            format!("{label}: series to eps^6"),
            series6.clone(),
            colour,
            Stroke::Dashed,
        ),
        Series::new(
            format!("{label}: simulated"),
            numerics[LANDSHARK_REVERSING].clone(),
            colour,
            Stroke::Dotted,
        ),
        zero_line(),
    ];
    if let Some(e0) = summary.series_eps0 {
        zoom.mark(e0, format!("series to eps^4: eps0 = {e0:.3}"));
    }
    if let Some(e) = summary.exact_reversal_eps {
        zoom.mark_coloured(e, format!("exact: sign change at eps = {e:.4}"), PALETTE[6]);
    }
    let landshark_inputs = |extra: serde_json::Value| {
        let mut v = serde_json::json!({
            "vehicles": landshark_markers()
                .iter()
                .map(|(kappa, alpha, _)| serde_json::json!({"alpha": alpha, "kappa": kappa, "parameters": landshark(*alpha, *kappa)}))
                .collect::<Vec<_>>(),
            "phi0": LANDSHARK_PHI0.radians(),
            "phi0_label": LANDSHARK_PHI0.to_string(),
        });
        v["method"] = extra;
        v
    };
    let header: Vec<String> = ["alpha", "eps", "exact", "series4", "series6", "numeric"]
        .map(String::from)
        .to_vec();
    let data = Data::new(
        csv,
        landshark_inputs(serde_json::json!({
            "exact": "asymptotics::exact",
            "series4": "a2 eps^2 + a4 eps^4 (closed forms)",
            "series6": "the series to eps^6 (closed forms)",
            "numeric": format!("reduced ODE over {FIG5C_PERIODS} periods"),
        })),
        &header,
        |name| match name {
            "alpha" => crate::asymptotics::reversal::PARAMETER_UNIT,
            "eps" => "rad",
            _ => "l1 omega^2 (mean acceleration of v, nondimensional)",
        },
    );
    write_pair(
        out,
        "fig5c",
        data,
        &[panel, zoom],
        2,
        1,
        (1000, 1150),
        &format!(
            "Landshark (eta = 1, beta = 0), kappa = {LANDSHARK_KAPPA}, phi0 = {LANDSHARK_PHI0}; exact: asymptotics::exact; simulated: reduced ODE over {FIG5C_PERIODS} periods"
        ),
    )?;
    Ok(summary)
}

/// The highest order of Figure 5e's coefficients.
pub const FIG5E_ORDER: usize = 30;

/// Figure 5e: log10 |a_2k| of the exact mean acceleration against the order 2k for Figure 5c's
/// three vehicles, beside the slope -2k log10 R of the radius of convergence R
/// (through the first coefficient). Coefficients whose error estimate exceeds a tenth of their
/// size are drawn apart, as unreliable.
pub fn fig5e(out: &mut Output) -> anyhow::Result<()> {
    let mut panel = Panel::new(
        "(e) Landshark series coefficients and the radius of convergence",
        "order 2k",
        "log10 |a_2k|",
    );
    let mut csv = String::from("alpha,order,a,error,reliable,radius\n");
    for (k, (kappa, alpha, label)) in landshark_markers().iter().enumerate() {
        let p = landshark(*alpha, *kappa);
        let series = exact::series_coefficients(&p, LANDSHARK_PHI0, Velocity::V, FIG5E_ORDER)?;
        let radius = exact::convergence_radius(&p, LANDSHARK_PHI0);
        let reliable = |t: &(usize, f64, f64)| t.2 <= 0.1 * t.1.abs();
        for t in &series.terms {
            csv += &crate::csv_row!(*alpha, t.0, t.1, t.2, reliable(t), radius);
            csv += "\n";
        }
        let points = |keep: bool| -> Vec<(f64, f64)> {
            series
                .terms
                .iter()
                .filter(|t| reliable(t) == keep && t.1 != 0.0)
                .map(|t| (t.0 as f64, t.1.abs().log10()))
                .collect()
        };
        panel.series.push(Series::new(
            format!("{label}: |a_2k|"),
            points(true),
            PALETTE[k],
            Stroke::Solid,
        ));
        let unreliable = points(false);
        if !unreliable.is_empty() {
            panel.series.push(Series::new(
                format!("{label}: |a_2k| with error > |a_2k|/10"),
                unreliable,
                PALETTE[k],
                Stroke::Dotted,
            ));
        }
        let first = series.terms[0];
        panel.series.push(Series::new(
            format!("{label}: slope of R = {radius:.3} (radius of convergence)"),
            series
                .terms
                .iter()
                .map(|t| {
                    let order = t.0 as f64;
                    (
                        order,
                        first.1.abs().log10() - (order - 2.0) * radius.log10(),
                    )
                })
                .collect(),
            PALETTE[k],
            Stroke::Dashed,
        ));
    }
    let header: Vec<String> = ["alpha", "order", "a", "error", "reliable", "radius"]
        .map(String::from)
        .to_vec();
    let inputs = serde_json::json!({
        "kappa": LANDSHARK_KAPPA,
        "alphas": LANDSHARK_ALPHAS,
        "phi0": LANDSHARK_PHI0.radians(),
        "phi0_label": LANDSHARK_PHI0.to_string(),
        "highest_order": FIG5E_ORDER,
        "method": "Taylor coefficients of the exact mean acceleration of v by a Cauchy integral",
    });
    let data = Data::new(csv, inputs, &header, |name| match name {
        "alpha" => crate::asymptotics::reversal::PARAMETER_UNIT,
        "order" => "1 (power of eps)",
        "a" | "error" => "l1 omega^2 (coefficient of eps^order, nondimensional)",
        "reliable" => "true/false (error <= |a|/10)",
        _ => "rad (radius of convergence in eps)",
    });
    write_pair(
        out,
        "fig5e",
        data,
        &[panel],
        1,
        1,
        (1000, 760),
        &format!(
            "Landshark (eta = 1, beta = 0), kappa = {LANDSHARK_KAPPA}, phi0 = {LANDSHARK_PHI0}; a_2k: Taylor coefficients of the exact mean acceleration of v (Cauchy integral)"
        ),
    )
}
