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

fn no_skid(p: Physical, phi0: f64, t_end: f64) -> anyhow::Result<Run> {
    let vehicle = crate::scenarios::section2_vehicle(p, phi0);
    Ok(noskid::simulate(
        &vehicle,
        t_end,
        0.05,
        Tolerances {
            rtol: 1e-10,
            atol: 1e-12,
        },
    )?)
}

fn columns_csv(header: &[String], columns: &[Vec<f64>]) -> String {
    let mut s = header.join(",") + "\n";
    for i in 0..columns[0].len() {
        s += &columns
            .iter()
            .map(|c| crate::io::CsvField::csv_field(&c[i]))
            .collect::<Vec<_>>()
            .join(",");
        s += "\n";
    }
    s
}

/// A figure of line panels in a grid and its data under the same stem.
#[allow(clippy::too_many_arguments)]
fn write_pair(
    out: &mut Output,
    stem: &str,
    csv: &str,
    panels: &[Panel],
    rows: usize,
    cols: usize,
    size: (u32, u32),
    subtitle: &str,
) -> anyhow::Result<()> {
    out.text(&format!("{stem}.csv"), csv)?;
    out.figure(stem, size, subtitle, |area| draw(area, rows, cols, panels))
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
    write_pair(
        out,
        "fig2",
        &columns_csv(&header, &cols),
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
    write_pair(
        out,
        "fig4",
        &columns_csv(&header, &cols),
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
    write_pair(
        out,
        "fig5a",
        &columns_csv(&header, &cols),
        &[panel],
        1,
        1,
        (1000, 760),
        &format!(
            "alpha = 0.5, beta2 = 1/2 (the cases' other parameters in the legend); phi0 = pi; simulated: reduced ODE over 10 periods at eps = {eps}"
        ),
    )?;
    out.text("fig5a_numeric.csv", &numeric_csv)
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
    out.text("fig5b.csv", &map.csv())?;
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
    out.text("fig5d.csv", &csv)?;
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
        let truncated = |e: f64, order: usize| -> f64 {
            [c.a2, c.a4, c.a6]
                .iter()
                .zip([2i32, 4, 6])
                .take_while(|(_, k)| *k as usize <= order)
                .map(|(a, k)| a * e.powi(k))
                .sum()
        };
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
                    c.mean_acceleration(*e),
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
    write_pair(
        out,
        "fig5c",
        &csv,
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
    write_pair(
        out,
        "fig5e",
        &csv,
        &[panel],
        1,
        1,
        (1000, 760),
        &format!(
            "Landshark (eta = 1, beta = 0), kappa = {LANDSHARK_KAPPA}, phi0 = {LANDSHARK_PHI0}; a_2k: Taylor coefficients of the exact mean acceleration of v (Cauchy integral)"
        ),
    )
}
