//! The errata report: every printed formula the derivation covers, whether it agrees with the
//! derivation, and the numerical evidence from a path independent of the symbolic algebra
//! (reduced-ODE simulation, nalgebra determinants, the vector force balance).
//!
//! The verdict takes both into account ([`verdict`]): `agrees` when printed and derived formulas
//! agree and the numerical evidence backs them; `disagrees` when they differ, the evidence
//! matches the derived value and rejects the printed one; `unresolved` otherwise (the evidence
//! backs neither, or cannot tell them apart). Every sentence of evidence is built from the
//! values just computed.

use super::mean_acceleration::{
    FIT_A2_TOLERANCE, FIT_A4_TOLERANCE, FIT_B2_TOLERANCE, STEPS_PER_PERIOD, fitted_a2_a4,
    fitted_b2, fitted_coefficients, simulate_reduced,
};
use super::paper;
use crate::asymptotics::coefficients::{Coefficients, DETERMINANT_NAMES, determinants, v2_v4_terms};
use crate::model::{dynamics, expansion as ex};
use crate::params::{Nondimensional, Phi0, Preset};
use crate::scenarios::{FIG6_OMEGA, FIG7_OMEGA, Section5};
use crate::model::series::{self, FourierTerm, Wave};
use crate::simulation::normal_forces::{Variant, normal_forces};
use std::f64::consts::TAU;

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Agrees,
    Disagrees,
    Unresolved,
}

/// The verdict from the formula comparison and the independent numerical evidence.
pub fn verdict(
    formulas_agree: bool,
    evidence_backs_derived: bool,
    evidence_rejects_printed: bool,
) -> Status {
    match (
        formulas_agree,
        evidence_backs_derived,
        evidence_rejects_printed,
    ) {
        (true, true, _) => Status::Agrees,
        (false, true, true) => Status::Disagrees,
        _ => Status::Unresolved,
    }
}

/// One quantity three ways: printed, derived, and by the independent numerical path.
#[derive(Clone, Copy, Debug)]
pub struct Comparison {
    pub printed: f64,
    pub derived: f64,
    pub numeric: f64,
    /// Relative accuracy of the numerical path.
    pub tolerance: f64,
}

impl Comparison {
    pub fn backs_derived(&self) -> bool {
        relative_difference(self.numeric, self.derived) <= self.tolerance
    }
    pub fn rejects_printed(&self) -> bool {
        relative_difference(self.numeric, self.printed) > self.tolerance
    }
    /// "printed P, derived D, <what> N: N is within/outside T of D (gap), outside/within T of P (gap)".
    pub fn describe(&self, what: &str) -> String {
        let (gd, gp) = (
            relative_difference(self.numeric, self.derived),
            relative_difference(self.numeric, self.printed),
        );
        let side = |gap: f64| {
            if gap <= self.tolerance {
                "within"
            } else {
                "outside"
            }
        };
        format!(
            "printed {:.9e}, derived {:.9e}, {what} {:.9e}: the {what} is {} the tolerance {:.0e} of the derived value ({gd:.1e} relative) and {} it of the printed one ({gp:.1e})",
            self.printed,
            self.derived,
            self.numeric,
            side(gd),
            self.tolerance,
            side(gp),
        )
    }
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Entry {
    pub id: &'static str,
    pub status: Status,
    pub printed: String,
    pub derived: String,
    pub evidence: String,
}

/// Parameter points at which printed and derived formulas are compared (generic values inside
/// the paper's bounds, plus Section 2's robot).
pub fn sample_points() -> Vec<Nondimensional> {
    vec![
        Nondimensional {
            alpha: 0.4,
            beta1: 0.3,
            beta2: 0.6,
            eta1: 0.1,
            eta2: 0.2,
            kappa: 0.5,
        },
        Nondimensional {
            alpha: 0.7,
            beta1: 0.8,
            beta2: 0.2,
            eta1: 0.05,
            eta2: 0.3,
            kappa: 1.3,
        },
        Preset::Robot.physical().unwrap().nondimensional(),
    ]
}

pub const RELATIVE_TOLERANCE: f64 = 1e-9;

pub fn relative_difference(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

fn fmt_point(p: &Nondimensional) -> String {
    format!(
        "(alpha, beta1, beta2, eta1, eta2, kappa) = ({}, {}, {}, {}, {}, {})",
        p.alpha, p.beta1, p.beta2, p.eta1, p.eta2, p.kappa
    )
}

/// The independent numerical value of a coefficient at a parameter point, and its tolerance.
pub struct NumericPath {
    pub name: &'static str,
    pub value: fn(&Nondimensional, Phi0) -> f64,
    pub tolerance: f64,
}

pub const FIT_A2: NumericPath = NumericPath {
    name: "reduced-ODE fit (no series used)",
    value: |p, phi0| fitted_a2_a4(p, phi0).0,
    tolerance: FIT_A2_TOLERANCE,
};
pub const FIT_A4: NumericPath = NumericPath {
    name: "reduced-ODE fit (no series used)",
    value: |p, phi0| fitted_a2_a4(p, phi0).1,
    tolerance: FIT_A4_TOLERANCE,
};
pub const FIT_B2: NumericPath = NumericPath {
    name: "sin(2t) projection of the reduced-ODE run",
    value: fitted_b2,
    tolerance: FIT_B2_TOLERANCE,
};

/// Printed against derived at every sample point for one phi0; the numerical path at the first
/// point where they differ (or at the first point if they agree everywhere).
fn compare_at_phi0(
    phi0: Phi0,
    points: &[Nondimensional],
    printed_fn: &dyn Fn(&Nondimensional, Phi0) -> f64,
    derived_fn: &dyn Fn(&Nondimensional, Phi0) -> f64,
    numeric: &NumericPath,
) -> (bool, Comparison, String) {
    let differs = |p: &Nondimensional| {
        relative_difference(printed_fn(p, phi0), derived_fn(p, phi0)) > RELATIVE_TOLERANCE
    };
    let failing = points.iter().filter(|p| differs(p)).count();
    let at = points.iter().find(|p| differs(p)).unwrap_or(&points[0]);
    let c = Comparison {
        printed: printed_fn(at, phi0),
        derived: derived_fn(at, phi0),
        numeric: (numeric.value)(at, phi0),
        tolerance: numeric.tolerance,
    };
    let text = format!(
        "phi0 = {phi0}: printed and derived differ (relative > {RELATIVE_TOLERANCE:.0e}) at {failing} of {} points; at {}: {}",
        points.len(),
        fmt_point(at),
        c.describe(numeric.name)
    );
    (failing == 0, c, text)
}

/// The verdict over several comparisons, each with whether its formulas agreed.
fn combined_verdict(parts: &[(bool, Comparison)]) -> Status {
    let agree = parts.iter().all(|(a, _)| *a);
    let backs = parts.iter().all(|(_, c)| c.backs_derived());
    let rejects = parts
        .iter()
        .filter(|(a, _)| !a)
        .all(|(_, c)| c.rejects_printed());
    verdict(agree, backs, rejects)
}

/// A coefficient printed for both phi0 (through zeta) compared with the derivation.
fn coefficient_entry(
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

fn describe_terms(terms: &[FourierTerm]) -> String {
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
fn structure_entry(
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

/// The determinant of eq (31)'s A assembled numerically from the generated M and W at theta = 0
/// (l1 = m1 = 1), with the rows/columns in `removed` (1-based) deleted, by nalgebra's LU.
pub fn numeric_minor(phi: f64, p: &Nondimensional, removed: &[usize]) -> f64 {
    assembled_minor(phi, p, removed).determinant()
}

/// Eq (31)'s A assembled from the generated M and W at theta = 0 (l1 = m1 = 1), without the
/// rows/columns in `removed` (1-based).
pub fn assembled_minor(phi: f64, p: &Nondimensional, removed: &[usize]) -> nalgebra::DMatrix<f64> {
    let phys = p.to_physical_unit();
    let q = [0.0, 0.0, 0.0, phi];
    let m = dynamics::mass_matrix(&q, &phys);
    let w = dynamics::constraint_rows(&q, &phys);
    let a = nalgebra::DMatrix::from_fn(6, 6, |i, j| match (i, j) {
        (i, j) if i < 4 && j < 4 => m[i][j],
        (i, j) if i < 4 => -w[j - 4][i],
        (i, j) if j < 4 => w[i - 4][j],
        _ => 0.0,
    });
    let keep: Vec<usize> = (0..6).filter(|k| !removed.contains(&(k + 1))).collect();
    nalgebra::DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])])
}

pub fn removed_indices(name: &str) -> Vec<usize> {
    name.trim_start_matches('D')
        .chars()
        .map(|c| c.to_digit(10).unwrap() as usize)
        .collect()
}

/// Angles at which Table 2 is compared.
const DETERMINANT_ANGLES: [f64; 3] = [0.3, 1.1, 2.5];

fn determinant_entries() -> Vec<Entry> {
    let ids = [
        "table2.D",
        "table2.D4",
        "table2.D5",
        "table2.D6",
        "table2.D45",
        "table2.D46",
        "table2.D56",
        "table2.D456",
    ];
    let points = sample_points();
    let compared = points.len() * DETERMINANT_ANGLES.len();
    (0..8)
        .map(|k| {
            let mut first_difference: Option<(f64, Nondimensional, Comparison)> = None;
            let mut differing = 0;
            let mut backs = true;
            let mut max_numeric_gap: f64 = 0.0;
            for p in &points {
                for &phi in &DETERMINANT_ANGLES {
                    let c = Comparison {
                        printed: paper::table2(phi, p)[k],
                        derived: determinants(phi, p)[k],
                        numeric: numeric_minor(phi, p, &removed_indices(DETERMINANT_NAMES[k])),
                        tolerance: RELATIVE_TOLERANCE,
                    };
                    max_numeric_gap = max_numeric_gap.max(relative_difference(c.derived, c.numeric));
                    backs &= c.backs_derived();
                    if relative_difference(c.printed, c.derived) > RELATIVE_TOLERANCE {
                        differing += 1;
                        first_difference.get_or_insert((phi, *p, c));
                    }
                }
            }
            let mut evidence = format!(
                "the derived closed form and nalgebra's LU determinant of the numerically assembled A (generated M, W) differ by at most {max_numeric_gap:.1e} relative over {compared} points (tolerance {RELATIVE_TOLERANCE:.0e}); printed and derived differ at {differing} of them"
            );
            let rejects = match &first_difference {
                Some((phi, p, c)) => {
                    evidence += &format!(
                        "; at phi = {phi}, {}: {}",
                        fmt_point(p),
                        c.describe("numeric determinant")
                    );
                    if let Some(other) = matching_minor(k) {
                        evidence += &format!(
                            "; the printed formula equals the derived {} at all {compared} points (relative {RELATIVE_TOLERANCE:.0e})",
                            DETERMINANT_NAMES[other].replace('D', "Delta")
                        );
                    }
                    c.rejects_printed()
                }
                None => true,
            };
            Entry {
                id: ids[k],
                status: verdict(first_difference.is_none(), backs, rejects),
                printed: format!("Table 2, {}", DETERMINANT_NAMES[k].replace('D', "Delta")),
                derived: format!("generated/determinants.rs `{}`", generated_determinant(k)),
                evidence,
            }
        })
        .collect()
}

/// The name of determinant `k`'s function in `generated/determinants.rs` (`det_a`, `det_a_45`, ...).
pub fn generated_determinant(k: usize) -> String {
    match &DETERMINANT_NAMES[k][1..] {
        "" => "det_a".into(),
        removed => format!("det_a_{removed}"),
    }
}

/// The derived minor that the printed determinant `k` of Table 2 equals everywhere, if any.
pub fn matching_minor(k: usize) -> Option<usize> {
    (0..8).find(|&j| {
        sample_points().iter().all(|p| {
            DETERMINANT_ANGLES.iter().all(|&phi| {
                relative_difference(paper::table2(phi, p)[k], determinants(phi, p)[j])
                    < RELATIVE_TOLERANCE
            })
        })
    })
}

/// |Delta| / scale below this counts as vanishing (scale: |Delta| at the unconstrained point).
pub const VANISHING: f64 = 1e-9;

/// Which normal-force variant reproduces Section 5's numbers: Delta theta at omega = 2.5 and 6
/// rad/s and where the both-skid state appears and the no-skid state ends, located by bisection.
pub fn section5_comparison(s5: &Section5) -> String {
    use crate::simulation::sweep::Change;
    let mut s = format!(
        "Section 5 (paper: Delta theta = {} and {} deg at omega = {} and {} rad/s; both-skid from about {} rad/s; no-skid gone by about {} rad/s):",
        paper::SECTION5_DELTA_THETA_DEG[0],
        paper::SECTION5_DELTA_THETA_DEG[1],
        FIG6_OMEGA,
        FIG7_OMEGA,
        paper::SECTION5_BOTH_SKID_ONSET,
        paper::SECTION5_NO_SKID_GONE,
    );
    let located = |t: Option<&crate::simulation::sweep::Transition>| match t {
        None => "not found in the sweep".to_string(),
        Some(t) if !t.located => format!(
            "{:.4} rad/s (bracket [{:.5}, {:.5}]: a run inside it failed)",
            t.omega, t.bracket[0], t.bracket[1]
        ),
        Some(t) if t.clean => format!("{:.4} rad/s", t.omega),
        Some(t) => format!(
            "{:.4} rad/s (not a single frequency: runs from rest reach different steady motions within {:.0e} rad/s, {} flips in the local scan)",
            t.omega,
            crate::simulation::sweep::TRANSITION_TOLERANCE * 3.0,
            t.local_flips
        ),
    };
    for v in s5.variants() {
        let sum = &v.summary;
        let no_skid_end = sum
            .transitions
            .iter()
            .rev()
            .find(|t| t.state == "no_skid" && t.change == Change::Disappears);
        s += &format!(
            " {:?}: Delta theta = {:.1} and {:.1} deg, both-skid from {}, no-skid gone from {};",
            v.normal_forces,
            v.at_fig6.delta_theta_deg,
            v.at_fig7.delta_theta_deg,
            located(sum.first("both_skid", Change::Appears)),
            located(no_skid_end),
        );
    }
    s.trim_end_matches(';').to_string() + "."
}

/// The largest residual of the static balance (28) for wheel forces N = (N1a, N1b, N2):
/// vertical force and the two moments about c1, with the positions written from the geometry
/// (body frame, origin c1), relative to the weight (m1 + m2) g. Independent of the generated
/// system, which takes moments about p1.
pub fn static_balance_residual(
    n: [f64; 3],
    phi: f64,
    p: &crate::params::Physical,
    d: f64,
    g: f64,
) -> f64 {
    let (s, c) = phi.sin_cos();
    let (h1, h2) = (p.l1 - p.b1, p.l2 - p.b2);
    let wheels = [(-p.b1, d), (-p.b1, -d), (h1 - p.l2 * c, -p.l2 * s)];
    let c2 = (h1 - h2 * c, -h2 * s);
    let across: f64 = (0..3).map(|k| n[k] * wheels[k].1).sum::<f64>() - p.m2 * g * c2.1;
    let along: f64 = (0..3).map(|k| n[k] * wheels[k].0).sum::<f64>() - p.m2 * g * c2.0;
    let vertical: f64 = n.iter().sum::<f64>() - (p.m1 + p.m2) * g;
    across.abs().max(along.abs()).max(vertical.abs()) / ((p.m1 + p.m2) * g)
}

/// Angles at which eq (29) is compared, rad.
const EQ29_ANGLES: [f64; 3] = [0.0, 0.3, 0.6];

fn eq29_entry(s5: &Section5) -> Entry {
    let p = Preset::RobotHybrid
        .physical()
        .expect("robot-hybrid is dimensional");
    let contact = Preset::RobotHybrid
        .contact()
        .expect("robot-hybrid has contact values");
    let (d, g) = (contact.d, contact.gravity);
    let mut text = String::new();
    let (mut max_gap, mut vector_residual, mut printed_residual): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for phi in EQ29_ANGLES {
        let v = normal_forces(Variant::Vector, phi, &p, d, g).expect("regular at the robot");
        let pr = normal_forces(Variant::Printed, phi, &p, d, g).expect("regular at the robot");
        let gap = (0..3).map(|i| (v[i] - pr[i]).abs()).fold(0.0, f64::max);
        max_gap = max_gap.max(gap / ((p.m1 + p.m2) * g));
        vector_residual = vector_residual.max(static_balance_residual(v, phi, &p, d, g));
        printed_residual = printed_residual.max(static_balance_residual(pr, phi, &p, d, g));
        text += &format!(
            "phi = {phi}: derived (N1a, N1b, N2) = ({:.5}, {:.5}, {:.5}) N, printed ({:.5}, {:.5}, {:.5}) N. ",
            v[0], v[1], v[2], pr[0], pr[1], pr[2]
        );
    }
    let backs = vector_residual < RELATIVE_TOLERANCE;
    let rejects = printed_residual > RELATIVE_TOLERANCE;
    text += &format!(
        "The static balance (28) about c1, written from the geometry independently of both: residual {vector_residual:.1e} of the weight for the derived forces, {printed_residual:.1e} for the printed ones (tolerance {RELATIVE_TOLERANCE:.0e}). "
    );
    text += &section5_comparison(s5);
    Entry {
        id: "eq29",
        status: verdict(max_gap < RELATIVE_TOLERANCE, backs, rejects),
        printed: "(29): rows [1 1 1; d -d -l2 sin phi; 0 0 l1 - l2 cos phi] N = [m1 + m2; m2 h2 sin phi; m1 b1 + m2 (l1 - l2 cos phi)] g".into(),
        derived: format!(
            "(28) with the true positions, moments about p1 (generated `normal_force_system`): A = [{}], rhs = {}",
            dynamics::NORMAL_FORCE_MATRIX_TEXT,
            dynamics::NORMAL_FORCE_RHS_TEXT
        ),
        evidence: format!("Section 5's robot, d = {d} m, g = {g} m/s^2: {}", text.trim_end()),
    }
}

/// The whole report; runs Section 5's sweeps for eq (29).
pub fn report() -> anyhow::Result<Vec<Entry>> {
    Ok(report_with(&Section5::compute()?))
}

/// The whole report, with Section 5's results computed once by the caller.
pub fn report_with(s5: &Section5) -> Vec<Entry> {
    let about_both =
        |zero: &str, pi: &str| format!("about phi0 = 0: {zero}; about phi0 = pi: {pi}");
    vec![
        coefficient_entry(
            "table1.a2",
            "Table 1: a2 = alpha [(beta1^2 + eta1 + beta2 kappa) + zeta alpha (kappa beta2^2 + beta1 + eta2 kappa)] / [2 (alpha + 1)^3 (kappa + 1)]",
            paper::table1_a2,
            |c| c.a2,
            format!("a2 {}", about_both(ex::A2_PHI0_0_TEXT, ex::A2_PHI0_PI_TEXT)),
            &FIT_A2,
        ),
        coefficient_entry(
            "table1.b2",
            "Table 1: b2 = [alpha (beta2 kappa - eta1 + 2 beta1^2 kappa + beta1^2 + 2) + zeta alpha^2 (beta1 - kappa beta2^2 + 2 kappa - eta2 kappa)] / [4 (1 - alpha zeta)^3 (kappa + 1)]",
            paper::table1_b2,
            |c| c.b2,
            format!("b2 {}", about_both(ex::B2_PHI0_0_TEXT, ex::B2_PHI0_PI_TEXT)),
            &FIT_B2,
        ),
        coefficient_entry(
            "table1.a4",
            "Table 1: a4 (OCR-damaged; read from its unmangled lines, the mangled duplicate dropped)",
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
    .into_iter()
    .chain(super::body_frame_errata::entries())
    .chain(eq26_entries())
    .chain(determinant_entries())
    .chain(super::table3_errata::entries())
    .chain([eq29_entry(s5)])
    .collect()
}

/// Eq (24) names its formula the a2 of v; it is compared with the derived a2 of v and with the
/// derived mean acceleration of the forward speed v1, both checked against simulation fits.
fn eq24_entry() -> Entry {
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
        printed: "(24): a2 = alpha [4 beta1 (alpha - beta1) - 4 eta1 - kappa (2 - alpha) + 4 alpha eta2 kappa] / [8 (alpha + 1)^2 (kappa + 1)] (phi0 = pi, beta2 = 1/2), named the a2 of v".into(),
        derived: format!(
            "a2 of v = {}; the mean acceleration of the forward speed v1 at order eps^2, v1_a2 = {}",
            ex::A2_BETA2_HALF_PHI0_PI_TEXT, ex::V1_A2_BETA2_HALF_PHI0_PI_TEXT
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
fn eq26_entries() -> Vec<Entry> {
    let points: Vec<Nondimensional> = [(0.5, 1.8), (0.57, 1.8), (0.75, 1.8), (0.3, 0.4)]
        .iter()
        .map(|&(a, k)| Nondimensional::landshark(a, k))
        .collect();
    [
        (
            "eq26.a2",
            "(26): a2 = alpha (1 - alpha kappa) / [2 (1 + alpha)^3 (1 + kappa)]",
            paper::eq26_a2 as fn(f64, f64) -> f64,
            (|c: &Coefficients| c.a2) as fn(&Coefficients) -> f64,
            format!(
                "a2 = {} (generated `landshark_a2_phi0_pi`)",
                ex::LANDSHARK_A2_PHI0_PI_TEXT
            ),
            &FIT_A2,
        ),
        (
            "eq26.a4",
            "(26): a4 = alpha^2 [kappa (1 - 4 alpha) + 4 + alpha] / [16 (1 + alpha)^5 (1 + kappa)]",
            paper::eq26_a4,
            |c: &Coefficients| c.a4,
            format!(
                "a4 = {} (generated `landshark_a4_phi0_pi`)",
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
            printed: printed.into(),
            derived,
            evidence: format!("Landshark (eta_i = 1, beta_i = 0), {text}."),
        }
    })
    .collect()
}
