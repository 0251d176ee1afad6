//! The errata report: every printed formula the derivation covers, whether it agrees with the
//! derivation, and the numerical evidence from a path independent of the symbolic algebra
//! (reduced-ODE simulation, nalgebra determinants, the vector force balance).

use super::mean_acceleration::{STEPS_PER_PERIOD, fitted_a2_a4, simulate_reduced};
use super::paper;
use crate::coefficients::{Coefficients, DETERMINANT_NAMES, determinants, v2_v4_terms};
use crate::model::{dynamics, expansion as ex};
use crate::params::{Nondimensional, Phi0, Preset};
use crate::series::{self, FourierTerm, Wave};
use crate::simulation::normal_forces::{Variant, normal_forces};
use std::f64::consts::TAU;

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Agrees,
    Disagrees,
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

/// Picks a2 or a4 from the simulation fit (a2, a4).
type FitPick = fn(&(f64, f64)) -> f64;

/// A coefficient printed for both phi0 (through zeta) compared with the derivation.
fn coefficient_entry(
    id: &'static str,
    printed: &str,
    printed_fn: impl Fn(&Nondimensional, f64) -> f64,
    derived_fn: impl Fn(&Coefficients) -> f64,
    fitted: Option<FitPick>,
) -> Entry {
    let mut failures = vec![];
    for phi0 in [Phi0::Zero, Phi0::Pi] {
        for p in sample_points() {
            let (pr, de) = (
                printed_fn(&p, phi0.zeta()),
                derived_fn(&Coefficients::new(&p, phi0)),
            );
            if relative_difference(pr, de) > RELATIVE_TOLERANCE {
                failures.push((phi0, p, pr, de));
            }
        }
    }
    let phis: Vec<Phi0> = failures.iter().map(|f| f.0).collect();
    let about = |phi0: Phi0| {
        if phis.contains(&phi0) {
            "disagrees"
        } else {
            "agrees"
        }
    };
    let mut evidence = format!(
        "compared at {} parameter points for phi0 = 0 and pi: phi0 = 0 {}, phi0 = pi {}.",
        sample_points().len(),
        about(Phi0::Zero),
        about(Phi0::Pi)
    );
    if let Some((phi0, p, pr, de)) = failures.first() {
        evidence += &format!(
            " At phi0 = {phi0}, {}: printed {pr:.9e}, derived {de:.9e}",
            fmt_point(p)
        );
        if let Some(pick) = fitted {
            let fit = pick(&fitted_a2_a4(p, *phi0));
            evidence += &format!("; fitted to reduced-ODE simulations (no series used): {fit:.9e}");
        }
        evidence += ".";
    }
    Entry {
        id,
        status: if failures.is_empty() {
            Status::Agrees
        } else {
            Status::Disagrees
        },
        printed: printed.into(),
        derived: String::new(),
        evidence,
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

fn structure_entry(
    id: &'static str,
    printed: &str,
    order: usize,
    expected: &[(u32, u32, Wave)],
) -> Entry {
    let p = sample_points()[0];
    let mut evidence = String::new();
    let mut agrees = true;
    let mut derived = String::new();
    for phi0 in [Phi0::Zero, Phi0::Pi] {
        let (v2, v4) = v2_v4_terms(&p, phi0);
        let terms = if order == 2 { &v2 } else { &v4 };
        let extra: Vec<FourierTerm> = terms
            .iter()
            .filter(|t| !expected.contains(&(t.t_power, t.harmonic, t.wave)))
            .copied()
            .collect();
        agrees &= extra.is_empty() && terms.len() == expected.len();
        derived = format!("v{order}(t) has the terms: {}", describe_terms(terms));
        let printed_v4: Vec<FourierTerm> = v4
            .iter()
            .filter(|t| expected.contains(&(t.t_power, t.harmonic, t.wave)) || order == 2)
            .copied()
            .collect();
        let eps = 0.1;
        let (err_all, ratio_all) = series_error_ratio(&p, phi0, eps, &v2, &v4);
        evidence += &format!(
            "phi0 = {phi0}, {}: extra terms {}; max |v - series| over two periods at eps = {eps}: {err_all:.3e} with every derived term of v2, v4 (halving eps divides it by {ratio_all:.1}, i.e. O(eps^6))",
            fmt_point(&p),
            if extra.is_empty() {
                "none".to_string()
            } else {
                describe_terms(&extra)
            },
        );
        if order == 4 && !extra.is_empty() {
            let (err_pr, ratio_pr) = series_error_ratio(&p, phi0, eps, &v2, &printed_v4);
            evidence += &format!(
                "; with v4 as printed ({} dropped): {err_pr:.3e}, divided by only {ratio_pr:.1} when halving eps (O(eps^4): a term is missing)",
                describe_terms(&extra)
            );
        }
        evidence += ". ";
    }
    Entry {
        id,
        status: if agrees {
            Status::Agrees
        } else {
            Status::Disagrees
        },
        printed: printed.into(),
        derived,
        evidence: evidence.trim_end().into(),
    }
}

/// The determinant of eq (31)'s A assembled numerically from the generated M and W at theta = 0
/// (l1 = m1 = 1), with the rows/columns in `removed` (1-based) deleted, by nalgebra's LU.
pub fn numeric_minor(phi: f64, p: &Nondimensional, removed: &[usize]) -> f64 {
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
    let sub = nalgebra::DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
    sub.determinant()
}

pub fn removed_indices(name: &str) -> Vec<usize> {
    name.trim_start_matches('D')
        .chars()
        .map(|c| c.to_digit(10).unwrap() as usize)
        .collect()
}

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
    let phis = [0.3, 1.1, 2.5];
    (0..8)
        .map(|k| {
            let mut worst: Option<(f64, Nondimensional, f64, f64, f64)> = None;
            let mut max_numeric_gap: f64 = 0.0;
            for p in sample_points() {
                for &phi in &phis {
                    let printed = paper::table2(phi, &p)[k];
                    let derived = determinants(phi, &p)[k];
                    let numeric = numeric_minor(phi, &p, &removed_indices(DETERMINANT_NAMES[k]));
                    max_numeric_gap = max_numeric_gap.max(relative_difference(derived, numeric));
                    if relative_difference(printed, derived) > RELATIVE_TOLERANCE && worst.is_none() {
                        worst = Some((phi, p, printed, derived, numeric));
                    }
                }
            }
            let mut evidence = format!(
                "derived closed form equals nalgebra's determinant of the numerically assembled A (generated M, W) to {max_numeric_gap:.1e} relative at every point"
            );
            if let Some((phi, p, pr, de, nu)) = worst {
                evidence += &format!("; at phi = {phi}, {}: printed {pr:.9e}, derived {de:.9e}, numeric {nu:.9e}", fmt_point(&p));
                if let Some(other) = matching_minor(k) {
                    evidence += &format!("; the printed formula equals the derived {} at every point: it is that determinant, printed again under this name", DETERMINANT_NAMES[other].replace('D', "Delta"));
                }
            }
            Entry {
                id: ids[k],
                status: if worst.is_none() { Status::Agrees } else { Status::Disagrees },
                printed: format!("Table 2, {}", if k == 7 { "D_456 (printed as D_456)".into() } else { DETERMINANT_NAMES[k].replace('D', "Delta") }),
                derived: format!("generated/determinants.rs `det_a{}`", if k == 0 { String::new() } else { format!("_{}", &DETERMINANT_NAMES[k][1..]) }),
                evidence,
            }
        })
        .collect()
}

/// The derived minor that the printed determinant `k` of Table 2 equals everywhere, if any.
pub fn matching_minor(k: usize) -> Option<usize> {
    (0..8).find(|&j| {
        sample_points().iter().all(|p| {
            [0.3, 1.1, 2.5].iter().all(|&phi| {
                relative_difference(paper::table2(phi, p)[k], determinants(phi, p)[j])
                    < RELATIVE_TOLERANCE
            })
        })
    })
}

/// One singularity condition of Table 3: which determinant, and how to impose it on a generic
/// parameter point and angle.
pub struct Condition {
    pub determinant: usize,
    pub text: &'static str,
    pub impose: fn(&mut Nondimensional, &mut f64),
}

pub fn table3_conditions() -> Vec<Condition> {
    fn c(
        determinant: usize,
        text: &'static str,
        impose: fn(&mut Nondimensional, &mut f64),
    ) -> Condition {
        Condition {
            determinant,
            text,
            impose,
        }
    }
    vec![
        c(0, "Delta = 0: kappa = eta1 = beta1 = 0", |p, _| {
            (p.kappa, p.eta1, p.beta1) = (0.0, 0.0, 0.0)
        }),
        c(
            0,
            "Delta = 0: eta1 = eta2 = beta1 = beta2 = sin phi = 0",
            |p, f| {
                (p.eta1, p.eta2, p.beta1, p.beta2) = (0.0, 0.0, 0.0, 0.0);
                *f = 0.0
            },
        ),
        c(
            1,
            "Delta4 = 0: kappa = eta1 = beta1 = 0, alpha = cos phi",
            |p, f| {
                (p.kappa, p.eta1, p.beta1) = (0.0, 0.0, 0.0);
                *f = p.alpha.acos()
            },
        ),
        c(2, "Delta5 = 0: kappa = eta1 = 0", |p, _| {
            (p.kappa, p.eta1) = (0.0, 0.0)
        }),
        c(2, "Delta5 = 0: eta1 = 0, beta1 = 1", |p, _| {
            (p.eta1, p.beta1) = (0.0, 1.0)
        }),
        c(
            2,
            "Delta5 = 0: eta1 = eta2 = beta1 = beta2 = sin phi = 0",
            |p, f| {
                (p.eta1, p.eta2, p.beta1, p.beta2) = (0.0, 0.0, 0.0, 0.0);
                *f = 0.0
            },
        ),
        c(
            4,
            "Delta45 = 0: kappa = eta1 = 0, alpha = (1 - beta1) cos phi",
            |p, f| {
                (p.kappa, p.eta1) = (0.0, 0.0);
                p.beta1 = 0.2;
                *f = (p.alpha / (1.0 - p.beta1)).acos()
            },
        ),
        c(
            4,
            "Delta45 = 0: eta1 = eta2 = beta2 = phi = 0, beta1 = 1 - alpha",
            |p, f| {
                (p.eta1, p.eta2, p.beta2) = (0.0, 0.0, 0.0);
                p.beta1 = 1.0 - p.alpha;
                *f = 0.0
            },
        ),
        c(3, "Delta6 = 0: kappa = 0", |p, _| p.kappa = 0.0),
        c(3, "Delta6 = 0: eta2 = 0, beta2 = 1", |p, _| {
            (p.eta2, p.beta2) = (0.0, 1.0)
        }),
        c(
            3,
            "Delta6 = 0: eta1 = eta2 = beta1 = 0, sin phi = 0",
            |p, f| {
                (p.eta1, p.eta2, p.beta1) = (0.0, 0.0, 0.0);
                *f = 0.0
            },
        ),
        c(5, "Delta46 = 0: kappa = eta1 = beta1 = 0", |p, _| {
            (p.kappa, p.eta1, p.beta1) = (0.0, 0.0, 0.0)
        }),
        c(6, "Delta56 = 0: kappa = 0", |p, _| p.kappa = 0.0),
        c(6, "Delta56 = 0: eta1 = eta2 = 0, sin phi = 0", |p, f| {
            (p.eta1, p.eta2) = (0.0, 0.0);
            *f = 0.0
        }),
        c(6, "Delta56 = 0: eta1 = eta2 = 0, beta1 = 1", |p, _| {
            (p.eta1, p.eta2, p.beta1) = (0.0, 0.0, 1.0)
        }),
        c(6, "Delta56 = 0: eta1 = eta2 = 0, beta2 = 1", |p, _| {
            (p.eta1, p.eta2, p.beta2) = (0.0, 0.0, 1.0)
        }),
        c(
            6,
            "Delta56 = 0: eta1 = 0, beta1 = 1 (kappa, eta2 != 0)",
            |p, _| (p.eta1, p.beta1) = (0.0, 1.0),
        ),
        c(
            6,
            "Delta56 = 0: eta2 = 0, beta2 = 1 (kappa, eta1 != 0)",
            |p, _| (p.eta2, p.beta2) = (0.0, 1.0),
        ),
        c(7, "Delta456 = 0: kappa = beta1 = eta1 = 0", |p, _| {
            (p.kappa, p.beta1, p.eta1) = (0.0, 0.0, 0.0)
        }),
    ]
}

/// For each condition of Table 3: the largest |Delta| / (Delta's scale at the unconstrained
/// point) over the sample points and angles; ~1e-16 means the condition is a true singularity.
pub fn table3_residuals() -> Vec<(&'static str, f64)> {
    table3_conditions()
        .iter()
        .map(|cond| {
            let mut worst: f64 = 0.0;
            for base in sample_points() {
                for phi0 in [0.4, 1.3, 2.2] {
                    let (mut p, mut phi) = (base, phi0);
                    (cond.impose)(&mut p, &mut phi);
                    let scale = determinants(phi0, &base)[cond.determinant]
                        .abs()
                        .max(1e-300);
                    worst = worst.max(determinants(phi, &p)[cond.determinant].abs() / scale);
                }
            }
            (cond.text, worst)
        })
        .collect()
}

fn table3_entry() -> Entry {
    let residuals = table3_residuals();
    let failing: Vec<String> = residuals
        .iter()
        .filter(|(_, r)| *r > 1e-9)
        .map(|(t, r)| format!("{t} (|Delta|/scale = {r:.2e})"))
        .collect();
    Entry {
        id: "table3",
        status: if failing.is_empty() {
            Status::Agrees
        } else {
            Status::Disagrees
        },
        printed:
            "Table 3: singularity conditions of each skid state (controlled tau and controlled phi)"
                .into(),
        derived:
            "each condition imposed on the generated determinants at 3 parameter points x 3 angles"
                .into(),
        evidence: if failing.is_empty() {
            format!(
                "all {} conditions make the named determinant vanish (|Delta|/scale < 1e-9)",
                residuals.len()
            )
        } else {
            format!(
                "conditions that do not make the determinant vanish: {}",
                failing.join("; ")
            )
        },
    }
}

/// Which normal-force variant reproduces Section 5's numbers: Delta theta at omega = 2.5 and 6
/// (paper: 124 and 38 deg) and where the both-skid state appears (paper: near 3.25 rad/s).
pub fn section5_comparison() -> String {
    use crate::figures::hybrid_figures::section5_model;
    use crate::simulation::hybrid::{Friction, HybridModel};
    use crate::simulation::periodic::{self, TOLERANCES};
    let model = |w: f64, variant: Variant| {
        let m = section5_model(w);
        HybridModel::new(
            m.vehicle,
            Friction {
                normal_forces: variant,
                ..m.friction
            },
        )
    };
    let mut s = String::from(
        "Section 5 (paper: Delta theta = 124 and 38 deg at omega = 2.5 and 6 rad/s; both-skid from about 3.25 rad/s):",
    );
    for variant in [Variant::Vector, Variant::Printed] {
        let dtheta = |w: f64| {
            periodic::periodic(&model(w, variant), TOLERANCES)
                .map(|r| r.0.delta_theta_deg)
                .unwrap_or(f64::NAN)
        };
        let omegas = periodic::frequencies(2.5, 4.0, 0.05);
        let rows = periodic::sweep(|w| model(w, variant), &omegas, TOLERANCES, |_, _| {});
        let onset = omegas
            .iter()
            .zip(&rows)
            .find(|(_, r)| r.as_ref().is_ok_and(|r| r.fraction.both_skid > 0.0))
            .map(|(w, _)| *w);
        s += &format!(
            " {variant:?}: Delta theta = {:.1} and {:.1} deg, both-skid from {};",
            dtheta(2.5),
            dtheta(6.0),
            onset.map_or("-".into(), |w| format!("{w:.2} rad/s"))
        );
    }
    s.trim_end_matches(';').to_string() + "."
}

fn eq29_entry() -> Entry {
    let p = Preset::RobotHybrid.physical().unwrap();
    let (d, g) = (0.1, 9.81);
    let mut text = String::new();
    let mut max_gap: f64 = 0.0;
    for phi in [0.0, 0.3, 0.6] {
        let v = normal_forces(Variant::Vector, phi, &p, d, g).unwrap();
        let pr = normal_forces(Variant::Printed, phi, &p, d, g).unwrap();
        let gap = (0..3).map(|i| (v[i] - pr[i]).abs()).fold(0.0, f64::max);
        max_gap = max_gap.max(gap);
        text += &format!(
            "phi = {phi}: vector (N1a, N1b, N2) = ({:.5}, {:.5}, {:.5}) N, printed ({:.5}, {:.5}, {:.5}) N. ",
            v[0], v[1], v[2], pr[0], pr[1], pr[2]
        );
    }
    text += &section5_comparison();
    Entry {
        id: "eq29",
        status: if max_gap > 1e-9 { Status::Disagrees } else { Status::Agrees },
        printed: "(29): rows [1 1 1; d -d -l2 sin phi; 0 0 l1 - l2 cos phi] N = [m1 + m2; m2 h2 sin phi; m1 b1 + m2 (l1 - l2 cos phi)] g".into(),
        derived: "(28) with the true positions (c2 = joint - h2 e2 carries m2): [1 1 1; d -d -l2 sin phi; 0 0 l1 - l2 cos phi] N = [m1 + m2; -m2 h2 sin phi; m1 b1 + m2 (l1 - h2 cos phi)] g (moments about p1). The printed form flips the sign of the x-moment of m2 and puts m2 at the front axle p2 in the y-moment (as (28) itself does, writing p1 m1 g + p2 m2 g)".into(),
        evidence: format!("Section 5's robot, d = 0.1 m, g = 9.81 m/s^2: {}", text.trim_end()),
    }
}

pub fn report() -> Vec<Entry> {
    let table1_a2 = "Table 1: a2 = alpha [(beta1^2 + eta1 + beta2 kappa) + zeta alpha (kappa beta2^2 + beta1 + eta2 kappa)] / [2 (alpha + 1)^3 (kappa + 1)]";
    let mut entries = vec![];
    let mut a2 = coefficient_entry(
        "table1.a2",
        table1_a2,
        paper::table1_a2,
        |c| c.a2,
        Some(|f| f.0),
    );
    a2.derived = "a2 = alpha [(beta1^2 + eta1 + beta2 kappa) + zeta alpha (kappa beta2^2 + beta1 + eta2 kappa)] / [2 (1 - zeta alpha)^3 (kappa + 1)]: the printed denominator (alpha + 1)^3 holds for phi0 = pi only".into();
    entries.push(a2);
    let mut b2 = coefficient_entry(
        "table1.b2",
        "Table 1: b2 = [alpha (beta2 kappa - eta1 + 2 beta1^2 kappa + beta1^2 + 2) + zeta alpha^2 (beta1 - kappa beta2^2 + 2 kappa - eta2 kappa)] / [4 (1 - alpha zeta)^3 (kappa + 1)]",
        paper::table1_b2,
        |c| c.b2,
        None,
    );
    b2.derived = "generated/expansion.rs `b2_phi0_0`, `b2_phi0_pi`".into();
    entries.push(b2);
    let mut a4 = coefficient_entry(
        "table1.a4",
        "Table 1: a4 (OCR-damaged; read from its unmangled lines, the mangled duplicate dropped)",
        paper::table1_a4,
        |c| c.a4,
        Some(|f| f.1),
    );
    a4.derived = "generated/closed_forms.md (a_4 about phi0 = 0 and pi); generated/expansion.rs `a4_phi0_0`, `a4_phi0_pi`".into();
    entries.push(a4);

    let mut eq20 = structure_entry(
        "eq20",
        "(20): v2(t) = a2 t + b2 sin(2t)",
        2,
        &[(1, 0, Wave::Cos), (0, 2, Wave::Sin)],
    );
    eq20.derived += " (from rest)";
    entries.push(eq20);
    let mut eq21 = structure_entry(
        "eq21",
        "(21): v4(t) = a4 t + b4 sin(2t) + d4 t cos(2t)",
        4,
        &[(1, 0, Wave::Cos), (0, 2, Wave::Sin), (1, 2, Wave::Cos)],
    );
    eq21.derived += " (from rest)";
    entries.push(eq21);

    entries.push(eq24_entry());
    entries.extend(eq26_entries());
    entries.extend(determinant_entries());
    entries.push(table3_entry());
    entries.push(eq29_entry());
    entries
}

fn eq24_entry() -> Entry {
    let mut failures = vec![];
    let mut v1_gap: f64 = 0.0;
    for base in sample_points() {
        let p = Nondimensional { beta2: 0.5, ..base };
        let c = Coefficients::new(&p, Phi0::Pi);
        let printed = paper::eq24_a2(&p);
        v1_gap = v1_gap.max(relative_difference(printed, c.v1_a2));
        if relative_difference(printed, c.a2) > RELATIVE_TOLERANCE {
            failures.push((p, printed, c.a2, c.v1_a2));
        }
    }
    let mut evidence = format!(
        "printed eq (24) equals the derived mean acceleration of the forward speed v1 (v1_a2 = (zeta - alpha) a2 = -(1 + alpha) a2) to {v1_gap:.1e} relative at every point"
    );
    if let Some((p, pr, a2, v1)) = failures.first() {
        let fit = fitted_a2_a4(p, Phi0::Pi).0;
        evidence += &format!(
            "; at {}: printed {pr:.9e}, derived a2 of v {a2:.9e} (reduced-ODE fit {fit:.9e}), derived v1_a2 {v1:.9e}",
            fmt_point(p)
        );
    }
    Entry {
        id: "eq24",
        status: if failures.is_empty() { Status::Agrees } else { Status::Disagrees },
        printed: "(24): a2 = alpha [4 beta1 (alpha - beta1) - 4 eta1 - kappa (2 - alpha) + 4 alpha eta2 kappa] / [8 (alpha + 1)^2 (kappa + 1)] (phi0 = pi, beta2 = 1/2), named the a2 of v".into(),
        derived: format!(
            "a2 of v = {}; the printed formula is the mean acceleration of the forward speed v1 instead, v1_a2 = {} (opposite sign, one power of 1 + alpha less)",
            ex::A2_BETA2_HALF_PHI0_PI_TEXT, ex::V1_A2_BETA2_HALF_PHI0_PI_TEXT
        ),
        evidence,
    }
}

fn eq26_entries() -> Vec<Entry> {
    let landshark = Nondimensional::landshark;
    let points = [(0.5, 1.8), (0.57, 1.8), (0.75, 1.8), (0.3, 0.4)];
    let mut out = vec![];
    for (id, printed, pick, fit_pick) in [
        (
            "eq26.a2",
            "(26): a2 = alpha (1 - alpha kappa) / [2 (1 + alpha)^3 (1 + kappa)]",
            paper::eq26_a2 as fn(f64, f64) -> f64,
            0usize,
        ),
        (
            "eq26.a4",
            "(26): a4 = alpha^2 [kappa (1 - 4 alpha) + 4 + alpha] / [16 (1 + alpha)^5 (1 + kappa)]",
            paper::eq26_a4,
            1,
        ),
    ] {
        let mut first_failure = None;
        for &(a, k) in &points {
            let c = Coefficients::new(&landshark(a, k), Phi0::Pi);
            let derived = if fit_pick == 0 { c.a2 } else { c.a4 };
            let pr = pick(a, k);
            if relative_difference(pr, derived) > RELATIVE_TOLERANCE && first_failure.is_none() {
                first_failure = Some((a, k, pr, derived));
            }
        }
        let mut evidence = format!(
            "Landshark (eta_i = 1, beta_i = 0, phi0 = pi) at (alpha, kappa) in {points:?}: "
        );
        match first_failure {
            None => evidence += "printed and derived agree at every point",
            Some((a, k, pr, de)) => {
                let fit = fitted_a2_a4(&landshark(a, k), Phi0::Pi);
                let f = if fit_pick == 0 { fit.0 } else { fit.1 };
                evidence += &format!(
                    "at (alpha, kappa) = ({a}, {k}): printed {pr:.9e}, derived {de:.9e}, reduced-ODE fit {f:.9e}"
                );
            }
        }
        out.push(Entry {
            id,
            status: if first_failure.is_none() {
                Status::Agrees
            } else {
                Status::Disagrees
            },
            printed: printed.into(),
            derived: format!(
                "{} = {} (generated `landshark_{}_phi0_pi`)",
                if fit_pick == 0 { "a2" } else { "a4" },
                if fit_pick == 0 {
                    ex::LANDSHARK_A2_PHI0_PI_TEXT
                } else {
                    ex::LANDSHARK_A4_PHI0_PI_TEXT
                },
                if fit_pick == 0 { "a2" } else { "a4" }
            ),
            evidence,
        });
    }
    out
}
