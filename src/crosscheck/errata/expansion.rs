//! Errata of the perturbation expansion (Section 3): Table 1's a2, b2, a4, the structure of
//! v2 and v4 (eqs 20-21), eq (24) and the Landshark's eq (26), each against reduced-ODE fits.
//! The printed formulas are in `crosscheck::paper`.

use super::verdict::*;
use crate::asymptotics::coefficients::{Coefficients, v2_v4_terms};
use crate::crosscheck::mean_acceleration::{
    FIT_A2_TOLERANCE, STEPS_PER_PERIOD, fitted_coefficients, simulate_reduced,
};
use crate::crosscheck::paper;
use crate::model::expansion as ex;
use crate::model::series::{self, FourierTerm, Wave};
use crate::params::{Nondimensional, Phi0};
use crate::scenarios::{LANDSHARK_ALPHAS, LANDSHARK_KAPPA, landshark};
use std::f64::consts::TAU;

/// A coefficient printed for both phi0 (through zeta) compared with the derivation.
pub(super) fn coefficient_entry(
    id: &'static str,
    printed: &str,
    printed_fn: impl Fn(&Nondimensional, f64) -> f64,
    derived_fn: impl Fn(&Coefficients) -> f64,
    derived: String,
    numeric: &NumericPath,
) -> Entry {
    let points = sample_points();
    let mut parts = vec![];
    let mut texts = vec![];
    for phi0 in [Phi0::Zero, Phi0::Pi] {
        let (agree, c, text) = compare_at_phi0(
            phi0,
            &points,
            &|p, phi0| printed_fn(p, phi0.zeta()),
            &|p, phi0| derived_fn(&Coefficients::new(p, phi0)),
            numeric,
        );
        parts.push((agree, c));
        texts.push(text);
    }
    Entry {
        id,
        status: combined_verdict(&parts),
        printed: printed.into(),
        derived,
        evidence: texts.join(". ") + ".",
    }
}

/// Max |v_sim - series| over the first two periods (series = eps^2 v2 + eps^4 v4 with the terms
/// given), for eps and eps/2: the ratio is 2^order of the neglected remainder.
pub fn series_error_ratio(
    p: &Nondimensional,
    phi0: Phi0,
    eps: f64,
    v2: &[FourierTerm],
    v4: &[FourierTerm],
) -> (f64, f64) {
    let error = |e: f64| {
        let steps = STEPS_PER_PERIOD;
        let v = simulate_reduced(p, phi0, e, 2, steps);
        v.iter()
            .enumerate()
            .map(|(j, vj)| {
                let t = j as f64 * TAU / steps as f64;
                (vj - e * e * series::eval(v2, t) - e.powi(4) * series::eval(v4, t)).abs()
            })
            .fold(0.0, f64::max)
    };
    let (big, small) = (error(eps), error(eps / 2.0));
    (big, big / small)
}

pub(super) fn describe_terms(terms: &[FourierTerm]) -> String {
    let names: Vec<String> = terms
        .iter()
        .map(|t| {
            let time = if t.t_power == 1 { "t " } else { "" };
            let wave = match (t.harmonic, t.wave) {
                (0, _) => "1".to_string(),
                (n, Wave::Cos) => format!("cos({n}t)"),
                (n, Wave::Sin) => format!("sin({n}t)"),
            };
            format!("{time}{wave}").replace("t 1", "t")
        })
        .collect();
    names.join(", ")
}

/// The remainder of the series eps^2 v2 + eps^4 v4 is O(eps^6); an observed order within this of
/// 6 counts as complete, one below 6 minus this as incomplete.
pub const SERIES_ORDER_SLACK: f64 = 0.5;

/// The terms of v2 or v4 (eq 20 or 21) as printed against the derived ones, judged by the error
/// of the series against the reduced-ODE simulation (`series_error_ratio`).
pub(super) fn structure_entry(
    id: &'static str,
    printed: &str,
    order: usize,
    expected: &[(u32, u32, Wave)],
) -> Entry {
    let p = sample_points()[0];
    let mut texts = vec![];
    let mut derived = vec![];
    let (mut agree, mut backs, mut rejects) = (true, true, true);
    let eps = 0.1;
    for phi0 in [Phi0::Zero, Phi0::Pi] {
        let (v2, v4) = v2_v4_terms(&p, phi0);
        let terms = if order == 2 { &v2 } else { &v4 };
        let key = |t: &FourierTerm| (t.t_power, t.harmonic, t.wave);
        let extra: Vec<FourierTerm> = terms
            .iter()
            .filter(|t| !expected.contains(&key(t)))
            .copied()
            .collect();
        let missing = expected
            .iter()
            .filter(|e| !terms.iter().any(|t| key(t) == **e))
            .count();
        let formulas_agree = extra.is_empty() && missing == 0;
        derived.push(format!(
            "about phi0 = {phi0}: v{order}(t) has the terms {}",
            describe_terms(terms)
        ));
        let (err_all, ratio_all) = series_error_ratio(&p, phi0, eps, &v2, &v4);
        let order_all = ratio_all.log2();
        let complete = (order_all - 6.0).abs() < SERIES_ORDER_SLACK;
        let mut text = format!(
            "phi0 = {phi0}, {}: the derived v{order} has {} term(s) the printed one lacks{} and lacks {missing} printed term(s); with every derived term of v2 and v4, max |v - series| over two periods at eps = {eps} is {err_all:.3e} and halving eps divides it by {ratio_all:.1} (observed order {order_all:.2}; {} for a complete series, which has an O(eps^6) remainder)",
            fmt_point(&p),
            extra.len(),
            if extra.is_empty() {
                String::new()
            } else {
                format!(" ({})", describe_terms(&extra))
            },
            if complete {
                "as expected"
            } else {
                "NOT as expected"
            },
        );
        if !formulas_agree {
            let keep = |terms: &[FourierTerm], this_order: usize| -> Vec<FourierTerm> {
                terms
                    .iter()
                    .filter(|t| this_order != order || expected.contains(&key(t)))
                    .copied()
                    .collect()
            };
            let (err_pr, ratio_pr) =
                series_error_ratio(&p, phi0, eps, &keep(&v2, 2), &keep(&v4, 4));
            let order_pr = ratio_pr.log2();
            let incomplete = order_pr < 6.0 - SERIES_ORDER_SLACK;
            rejects &= incomplete;
            text += &format!(
                "; with v{order} as printed: {err_pr:.3e}, divided by {ratio_pr:.1} (observed order {order_pr:.2}: {})",
                if incomplete {
                    "the printed terms leave a lower-order remainder"
                } else {
                    "as complete as the derived series, so the comparison cannot tell them apart"
                }
            );
        }
        agree &= formulas_agree;
        backs &= complete;
        texts.push(text);
    }
    Entry {
        id,
        status: verdict(agree, backs, rejects),
        printed: printed.into(),
        derived: derived.join("; ") + " (from rest)",
        evidence: texts.join(". ") + ".",
    }
}

/// Eq (24) names its formula the a2 of v; it is compared with the derived a2 of v and with the
/// derived mean acceleration of the forward speed v1, both checked against simulation fits.
pub(super) fn eq24_entry() -> Entry {
    use crate::asymptotics::reversal::Velocity;
    let points: Vec<Nondimensional> = sample_points()
        .into_iter()
        .map(|p| Nondimensional { beta2: 0.5, ..p })
        .collect();
    let (agree, c, text) = compare_at_phi0(
        Phi0::Pi,
        &points,
        &|p, _| paper::eq24_a2(p),
        &|p, phi0| Coefficients::new(p, phi0).a2,
        &FIT_A2,
    );
    // the forward speed's coefficient, checked the same way
    let (v1_agree, v1, v1_text) = compare_at_phi0(
        Phi0::Pi,
        &points,
        &|p, _| paper::eq24_a2(p),
        &|p, phi0| Coefficients::new(p, phi0).v1_a2,
        &NumericPath {
            name: "reduced-ODE fit of v1 (no series used)",
            value: |p, phi0| fitted_coefficients(p, phi0, Velocity::V1).0,
            tolerance: FIT_A2_TOLERANCE,
        },
    );
    let ratio_gap = points
        .iter()
        .map(|p| {
            let c = Coefficients::new(p, Phi0::Pi);
            relative_difference(c.v1_a2 / c.a2, -(1.0 + p.alpha))
        })
        .fold(0.0, f64::max);
    let identified = v1_agree && v1.backs_derived();
    Entry {
        id: "eq24",
        status: verdict(agree, c.backs_derived(), c.rejects_printed()),
        printed: format!(
            "(24): a2 = {} (phi0 = pi, beta2 = 1/2), named the a2 of v",
            paper::EQ24_A2_TEXT
        ),
        derived: format!(
            "a2 of v = {}; the mean acceleration of the forward speed v1 at order eps^2, v1_a2 = {}",
            ex::A2_BETA2_HALF_PHI0_PI_TEXT,
            ex::V1_A2_BETA2_HALF_PHI0_PI_TEXT
        ),
        evidence: format!(
            "against the a2 of v: {text}. Against v1_a2: {v1_text}. v1_a2 / a2 = -(1 + alpha) to {ratio_gap:.1e} relative at every point. {}",
            if identified {
                "The printed formula is the forward speed's v1_a2."
            } else {
                "The printed formula is not the forward speed's v1_a2 either."
            }
        ),
    }
}

/// Eq (26): the Landshark's a2 and a4 about phi0 = pi.
pub(super) fn eq26_entries() -> Vec<Entry> {
    // Figure 5c's three vehicles and one far from them
    let points: Vec<Nondimensional> = LANDSHARK_ALPHAS
        .iter()
        .map(|&alpha| landshark(alpha, LANDSHARK_KAPPA))
        .chain([landshark(0.3, 0.4)])
        .collect();
    [
        (
            "eq26.a2",
            format!("(26): a2 = {}", paper::EQ26_A2_TEXT),
            paper::eq26_a2 as fn(f64, f64) -> f64,
            (|c: &Coefficients| c.a2) as fn(&Coefficients) -> f64,
            format!(
                "a2 = {} (generated `LANDSHARK_A2_PHI0_PI_TEXT`: the general a2 about pi at eta_i = 1, beta_i = 0)",
                ex::LANDSHARK_A2_PHI0_PI_TEXT
            ),
            &FIT_A2,
        ),
        (
            "eq26.a4",
            format!("(26): a4 = {}", paper::EQ26_A4_TEXT),
            paper::eq26_a4,
            |c: &Coefficients| c.a4,
            format!(
                "a4 = {} (generated `LANDSHARK_A4_PHI0_PI_TEXT`: the general a4 about pi at eta_i = 1, beta_i = 0)",
                ex::LANDSHARK_A4_PHI0_PI_TEXT
            ),
            &FIT_A4,
        ),
    ]
    .into_iter()
    .map(|(id, printed, printed_fn, pick, derived, numeric)| {
        let (agree, c, text) = compare_at_phi0(
            Phi0::Pi,
            &points,
            &|p, _| printed_fn(p.alpha, p.kappa),
            &|p, phi0| pick(&Coefficients::new(p, phi0)),
            numeric,
        );
        Entry {
            id,
            status: verdict(agree, c.backs_derived(), c.rejects_printed()),
            printed,
            derived,
            evidence: format!("Landshark (eta_i = 1, beta_i = 0), {text}."),
        }
    })
    .collect()
}

/// Table 1's a2, b2, a4, the structure of eqs (20)-(21) and eq (24), in the report's order.
pub(super) fn entries() -> Vec<Entry> {
    let about_both =
        |zero: &str, pi: &str| format!("about phi0 = 0: {zero}; about phi0 = pi: {pi}");
    vec![
        coefficient_entry(
            "table1.a2",
            &format!("Table 1: a2 = {}", paper::TABLE1_A2_TEXT),
            paper::table1_a2,
            |c| c.a2,
            format!("a2 {}", about_both(ex::A2_PHI0_0_TEXT, ex::A2_PHI0_PI_TEXT)),
            &FIT_A2,
        ),
        coefficient_entry(
            "table1.b2",
            &format!("Table 1: b2 = {}", paper::TABLE1_B2_TEXT),
            paper::table1_b2,
            |c| c.b2,
            format!("b2 {}", about_both(ex::B2_PHI0_0_TEXT, ex::B2_PHI0_PI_TEXT)),
            &FIT_B2,
        ),
        coefficient_entry(
            "table1.a4",
            &format!(
                "Table 1 (OCR-damaged; read from its unmangled lines, the mangled duplicate dropped): a4 = {}",
                paper::TABLE1_A4_TEXT
            ),
            paper::table1_a4,
            |c| c.a4,
            "generated/closed_forms.md (a_4 about phi0 = 0 and pi); generated/expansion.rs `a4_phi0_0`, `a4_phi0_pi`".into(),
            &FIT_A4,
        ),
        structure_entry(
            "eq20",
            "(20): v2(t) = a2 t + b2 sin(2t)",
            2,
            &[(1, 0, Wave::Cos), (0, 2, Wave::Sin)],
        ),
        structure_entry(
            "eq21",
            "(21): v4(t) = a4 t + b4 sin(2t) + d4 t cos(2t)",
            4,
            &[(1, 0, Wave::Cos), (0, 2, Wave::Sin), (1, 2, Wave::Cos)],
        ),
        eq24_entry(),
    ]
}
