//! Section 3.3's statements on the amplitude-dependent reversal, judged by the exact mean
//! acceleration (`asymptotics::exact`) and checked against the reduced-ODE simulation.
//!
//! The paper takes a2 a4 < 0 (the 4th-order series has a positive root) as the necessary and
//! sufficient condition for the direction of motion to reverse as eps grows, and reads Figure 5c
//! as: of kappa = 1.8, alpha = 0.5, 0.57, 0.75 only alpha = 0.57 reverses. The exact formula
//! answers both at every amplitude; the simulation checks its answer where it matters.

use super::verdict::{Entry, verdict};
use crate::asymptotics::coefficients::Coefficients;
use crate::asymptotics::exact;
use crate::asymptotics::reversal::Velocity;
use crate::crosscheck::mean_acceleration::SIMULATED_PERIODS;
use crate::crosscheck::mean_acceleration::numeric_mean_acceleration;
use crate::scenarios::{
    LANDSHARK_ALPHAS, LANDSHARK_KAPPA, LANDSHARK_PHI0, LANDSHARK_REVERSING, landshark,
};

/// Figure 5c's amplitude range.
pub const FIG5C_EPS_MAX: f64 = 1.2;
/// The amplitudes (0, pi] the quadrature scans for a sign change per cell of the condition
/// check where the expansion in the angle is unresolved.
pub const CONDITION_SCAN: usize = 32;
/// Cells per axis of the condition check over Figure 5b's plane.
pub const CONDITION_CELLS: usize = 16;
/// Half-width of the bracket in which the simulation must change sign at an exact root.
const BRACKET: f64 = 1e-4;

fn simulated(alpha: f64, eps: f64) -> f64 {
    numeric_mean_acceleration(
        &landshark(alpha, LANDSHARK_KAPPA),
        LANDSHARK_PHI0,
        eps,
        SIMULATED_PERIODS,
        Velocity::V,
    )
}

/// Figure 5c: which of the three vehicles reverse below eps = 1.2.
fn fig5c_entry() -> Entry {
    let mut evidence = vec![];
    let (mut exact_matches_paper, mut simulation_backs_exact) = (true, true);
    for (k, &alpha) in LANDSHARK_ALPHAS.iter().enumerate() {
        let p = landshark(alpha, LANDSHARK_KAPPA);
        let roots = exact::reversal_amplitudes(&p, LANDSHARK_PHI0, Velocity::V, FIG5C_EPS_MAX)
            .unwrap_or_default();
        // the paper: only the '+' vehicle reverses
        let reverses_in_paper = k == LANDSHARK_REVERSING;
        exact_matches_paper &= roots.is_empty() != reverses_in_paper;
        match roots.first() {
            Some(&r) => {
                let (below, above) = (simulated(alpha, r - BRACKET), simulated(alpha, r + BRACKET));
                simulation_backs_exact &= below * above < 0.0;
                evidence.push(format!(
                    "alpha = {alpha}: the exact mean acceleration changes sign at eps = {r:.6} (the simulation: {below:.3e} at eps - 1e-4, {above:.3e} at eps + 1e-4; the 4th-order series at {})",
                    Coefficients::new(&p, LANDSHARK_PHI0)
                        .critical_amplitude()
                        .map_or("no amplitude".to_string(), |e| format!("{e:.6}"))
                ));
            }
            None => {
                // no sign change of the simulation on Figure 5c's grid either
                let signs: Vec<f64> = (1..=24)
                    .map(|i| simulated(alpha, 0.05 * i as f64).signum())
                    .collect();
                let constant = signs.iter().all(|s| *s == signs[0]);
                simulation_backs_exact &= constant;
                evidence.push(format!(
                    "alpha = {alpha}: no sign change of the exact mean acceleration in (0, {FIG5C_EPS_MAX}]; the simulation at eps = 0.05, 0.1, .., 1.2 keeps {}",
                    if constant { "its sign" } else { "no single sign" }
                ));
            }
        }
    }
    Entry {
        id: "sec3.3.fig5c",
        status: verdict(exact_matches_paper, simulation_backs_exact, !exact_matches_paper),
        printed: "Section 3.3, Fig 5c: of kappa = 1.8, alpha = 0.5, 0.57, 0.75 ('x', '+', '*'), only alpha = 0.57 reverses its direction of motion as eps grows (to 1.2)".into(),
        derived: "the sign changes of the exact mean acceleration a_bar(eps) = <e^-G q><e^G> in (0, 1.2] (twistcar reversal)".into(),
        evidence: format!("Landshark about phi0 = pi: {}.", evidence.join("; ")),
    }
}

/// Whether the exact mean acceleration changes sign in (0, pi] ([`exact::reversals`]); None if
/// the quadrature failed.
fn reverses_below_pi(p: &crate::params::Nondimensional) -> Option<bool> {
    exact::reversals(
        p,
        LANDSHARK_PHI0,
        Velocity::V,
        std::f64::consts::PI,
        exact::MAP_ROOT_TOLERANCE,
        1,
        CONDITION_SCAN,
    )
    .ok()
    .map(|r| !r.amplitudes.is_empty())
}

/// a2 a4 < 0 against the exact answer over Figure 5b's plane.
fn condition_entry() -> Entry {
    let spec = crate::scenarios::landshark_map();
    let centre = |range: (f64, f64), i: usize| {
        range.0 + (range.1 - range.0) * (i as f64 + 0.5) / CONDITION_CELLS as f64
    };
    let (mut cells, mut not_sufficient, mut not_necessary, mut failed) = (0, vec![], vec![], 0);
    for i in 0..CONDITION_CELLS {
        for j in 0..CONDITION_CELLS {
            let (kappa, alpha) = (centre(spec.x_range, i), centre(spec.y_range, j));
            let p = landshark(alpha, kappa);
            let c = Coefficients::new(&p, LANDSHARK_PHI0);
            let series_says = c.a2 * c.a4 < 0.0;
            cells += 1;
            match reverses_below_pi(&p) {
                None => failed += 1,
                Some(exact_says) if exact_says != series_says => {
                    let cell = (kappa, alpha, c.critical_amplitude());
                    if series_says {
                        not_sufficient.push(cell)
                    } else {
                        not_necessary.push(cell)
                    }
                }
                _ => {}
            }
        }
    }
    // the simulation checks the exact answer at the first cell of each kind
    let mut simulation_backs_exact = true;
    let mut checked = vec![];
    for (kind, list) in [
        ("a2 a4 < 0 without reversal", &not_sufficient),
        ("reversal with a2 a4 >= 0", &not_necessary),
    ] {
        if let Some(&(kappa, alpha, eps0)) = list.first() {
            let p = landshark(alpha, kappa);
            let signs: Vec<f64> = (1..=CONDITION_SCAN)
                .map(|i| {
                    let eps = std::f64::consts::PI * i as f64 / CONDITION_SCAN as f64;
                    numeric_mean_acceleration(
                        &p,
                        LANDSHARK_PHI0,
                        eps,
                        SIMULATED_PERIODS,
                        Velocity::V,
                    )
                    .signum()
                })
                .collect();
            let sim_reverses = signs.iter().any(|s| *s != signs[0]);
            simulation_backs_exact &= sim_reverses == (kind == "reversal with a2 a4 >= 0");
            let first_root =
                exact::reversal_amplitudes(&p, LANDSHARK_PHI0, Velocity::V, std::f64::consts::PI)
                    .ok()
                    .and_then(|r| r.first().copied());
            checked.push(format!(
                "{kind} at kappa = {kappa:.4}, alpha = {alpha:.4}{}{}: the simulation {} in (0, pi]",
                eps0.map_or(String::new(), |e| format!(" (eps0 = {e:.3})")),
                first_root.map_or(String::new(), |r| format!(", exact sign change at eps = {r:.4}")),
                if sim_reverses { "changes sign" } else { "keeps its sign" }
            ));
        }
    }
    // cells where the quadrature did not converge (the input grazes a near-real singular angle
    // at large eps) are counted, not judged
    let agree = not_sufficient.is_empty() && not_necessary.is_empty();
    Entry {
        id: "sec3.3.condition",
        status: verdict(agree, simulation_backs_exact, !agree),
        printed: "Section 3.3, Fig 5b: a2 a4 < 0 is the necessary and sufficient condition for amplitude-dependent direction reversal".into(),
        derived: format!("a sign change of the exact mean acceleration among {CONDITION_SCAN} amplitudes in (0, pi] (the scan of `map --exact --reversal`), at each cell of Fig 5b's plane"),
        evidence: format!(
            "Landshark about phi0 = pi on {cells} cell centres of Fig 5b's (kappa, alpha) plane, the exact mean acceleration scanned at {CONDITION_SCAN} amplitudes in (0, pi]: a2 a4 < 0 but no reversal at {} cells, reversal with a2 a4 >= 0 at {} cells{}{}.",
            not_sufficient.len(),
            not_necessary.len(),
            if failed > 0 { format!(", {failed} cells not judged (the quadrature did not converge: the input passes near a singular angle)") } else { String::new() },
            if checked.is_empty() { String::new() } else { format!("; {}", checked.join("; ")) }
        ),
    }
}

/// Section 3.3's two reversal statements.
pub(super) fn entries() -> Vec<Entry> {
    vec![fig5c_entry(), condition_entry()]
}
