//! Figures 5a (the forward speed's v1_a2 against beta1) and 5b (the Landshark's plane shaded by
//! the signs of a2 and a4).

use super::*;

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
pub(super) fn landshark_markers() -> Vec<(f64, f64, String)> {
    LANDSHARK_ALPHAS
        .iter()
        .map(|&alpha| (LANDSHARK_KAPPA, alpha, format!("alpha = {alpha}")))
        .collect()
}

/// The fixed parameters of a Landshark map.
pub(super) fn landshark_subtitle(spec: &crate::asymptotics::reversal::MapSpec) -> String {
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
        crate::figures::map::size(1),
        &landshark_subtitle(&map.spec),
        |area| {
            crate::figures::map::draw(
                area,
                &map,
                &markers,
                "(b) Landshark about phi0 = pi: signs of a2, a4 of v",
            )
        },
    )
}
