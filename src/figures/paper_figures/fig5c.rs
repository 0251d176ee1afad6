//! Figure 5c: the Landshark's mean acceleration against eps, exact, series and simulated.

use super::*;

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
        printed_eq26_eps0: (crate::crosscheck::paper::eq26_a2(alpha, kappa)
            / crate::crosscheck::paper::eq26_a4(alpha, kappa))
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
