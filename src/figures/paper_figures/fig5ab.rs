//! Figures 5a (the forward speed's v1_a2 against beta1) and 5b (the Landshark's plane shaded by
//! the signs of a2 and a4).

use super::*;
use crate::results::map::ReversalMap;

/// Figure 5a: the forward speed's leading mean-acceleration coefficient (eq 24's quantity,
/// v1_a2) against beta1, with the simulated a_bar/eps^2 of v1 at Section 2's eps.
pub fn fig5a(out: &mut Output, fig: &Fig5a) -> anyhow::Result<()> {
    use crate::results::section3::SIMULATED_PERIODS;
    let mut panel = Panel::new(
        "(a) forward-speed mean acceleration / eps^2 against beta1",
        "beta1 = b1/l1",
        "a_bar(v1) / eps^2 [l1 omega^2]",
    );
    let eps = fig.eps;
    for (k, case) in fig.cases.iter().enumerate() {
        panel.series.push(Series::new(
            format!("{}: a2 of v1", case.label),
            fig.betas
                .iter()
                .copied()
                .zip(case.v1_a2.iter().copied())
                .collect(),
            PALETTE[k],
            Stroke::Solid,
        ));
        panel.series.push(Series::new(
            format!(
                "{}: simulated, eps = {eps}",
                case.label.split(' ').next().unwrap_or("")
            ),
            fig.simulated_betas
                .iter()
                .copied()
                .zip(case.simulated.iter().copied())
                .collect(),
            PALETTE[k],
            Stroke::Dashed,
        ));
    }
    let inputs = crate::output::inputs::figures::fig5a(fig);
    // the simulated points: (case, index of the beta1)
    let simulated: Vec<(usize, usize)> = (0..fig.cases.len())
        .flat_map(|k| (0..fig.simulated_betas.len()).map(move |i| (k, i)))
        .collect();
    let table = crate::output::tables::figures::fig5a_simulated(fig);
    out.table("fig5a_numeric.csv", &table, &simulated, inputs.clone())?;
    let curves = crate::output::tables::figures::fig5a_curves(fig);
    write_pair(
        out,
        "fig5a",
        (&curves, &(0..fig.betas.len()).collect::<Vec<_>>(), inputs),
        &[panel],
        (1, 1),
        (1000, 760),
        &format!(
            "alpha = 0.5, beta2 = 1/2 (the cases' other parameters in the legend); phi0 = pi; simulated: reduced ODE over {SIMULATED_PERIODS} periods at eps = {eps}"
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
pub(super) fn landshark_subtitle(spec: &crate::results::MapSpec) -> String {
    format!(
        "Landshark (eta1 = eta2 = 1, beta1 = beta2 = 0) about phi0 = {}; {} x {} cells",
        spec.phi0, spec.nx, spec.ny
    )
}

/// Figure 5b: the Landshark's (kappa, alpha) map about phi0 = pi.
pub fn fig5b(out: &mut Output, map: &ReversalMap) -> anyhow::Result<()> {
    let markers = landshark_markers();
    let mut inputs = crate::output::inputs::map(&map.spec);
    inputs["markers"] = crate::output::inputs::markers(&markers);
    let table = crate::output::tables::reversal_map(&map.spec);
    out.table("fig5b.csv", &table, &map.cells, inputs)?;
    out.figure(
        "fig5b",
        crate::figures::map::size(1),
        &landshark_subtitle(&map.spec),
        |area| {
            crate::figures::map::draw(
                area,
                map,
                &markers,
                "(b) Landshark about phi0 = pi: signs of a2, a4 of v",
            )
        },
    )
}
