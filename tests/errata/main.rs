//! Each errata entry's evidence, reproduced.
#[path = "../common/mod.rs"]
mod common;
use common::*;
use twistcar::asymptotics::coefficients::{Coefficients, determinants, v2_v4_terms};
use twistcar::crosscheck::errata::table3::table3_residuals;
use twistcar::crosscheck::errata::{
    self, Status, matching_minor, numeric_minor, sample_points, series_error_ratio,
};
use twistcar::crosscheck::mean_acceleration::fitted_a2_a4;
use twistcar::crosscheck::paper;
use twistcar::model::series::Wave;
use twistcar::params::{Nondimensional, Phi0, Preset};
use twistcar::scenarios::{
    LANDSHARK_ALPHAS, LANDSHARK_KAPPA, LANDSHARK_PHI0, LANDSHARK_REVERSING, landshark,
};
use twistcar::simulation::normal_forces::{Variant, normal_forces};

/// The printed formulas the report must cover: the paper's equations by number, and Tables 2
/// and 3 once per determinant (Delta and its principal minors over the rows 4, 5, 6 of eq 31).
fn required_ids() -> Vec<String> {
    let mut ids: Vec<String> = [
        "table1.a2",
        "table1.b2",
        "table1.a4",
        "eq20",
        "eq21",
        "eq24",
        "eq12",
        "eq13",
        "eq14",
        "eq15",
        "eq16",
        "eq17",
        "eq26.a2",
        "eq26.a4",
        "sec3.3.fig5c",
        "sec3.3.condition",
        "eq29",
    ]
    .map(String::from)
    .to_vec();
    let minors = ["", "4", "5", "6", "45", "46", "56", "456"];
    for table in ["table2", "table3"] {
        ids.extend(minors.iter().map(|m| format!("{table}.D{m}")));
    }
    ids
}

/// The report's progress: (stage, k, n) as reported.
type Stages = Vec<(String, usize, usize)>;

/// The report, computed once for all tests of this file, with the progress it reported.
fn computed() -> &'static (Vec<errata::Entry>, Stages) {
    static REPORT: std::sync::OnceLock<(Vec<errata::Entry>, Stages)> = std::sync::OnceLock::new();
    REPORT.get_or_init(|| {
        let mut stages = vec![];
        let entries =
            errata::report_with_progress(|stage, k, n| stages.push((stage.to_string(), k, n)))
                .expect("Section 5 runs");
        (entries, stages)
    })
}

fn report() -> &'static [errata::Entry] {
    &computed().0
}

/// `errata`'s progress names each stage once, counting 1 of n to n of n, Section 5's runs first;
/// the report is the one without progress.
#[test]
fn the_report_says_its_progress_stage_by_stage() {
    let stages = &computed().1;
    let n = stages.len();
    assert!(n >= 2 && stages[0].0 == "Section 5's runs", "{stages:?}");
    for (i, (_, k, total)) in stages.iter().enumerate() {
        assert_eq!((*k, *total), (i + 1, n), "{stages:?}");
    }
    let ids = |entries: &[errata::Entry]| entries.iter().map(|e| e.id).collect::<Vec<_>>();
    let mut without = errata::independent_entries();
    without.push(report().last().unwrap().clone());
    assert_eq!(ids(report()), ids(&without));
}

fn status(id: &str) -> Status {
    report().iter().find(|e| e.id == id).unwrap().status
}

#[test]
fn report_has_every_required_id_once_and_serialises() {
    let report = report();
    let mut ids: Vec<&str> = report.iter().map(|e| e.id).collect();
    ids.sort();
    let mut required = required_ids();
    required.sort();
    assert_eq!(ids, required, "each required formula once, nothing else");
    let json: serde_json::Value = serde_json::to_value(report).unwrap();
    for e in json.as_array().unwrap() {
        for key in ["id", "status", "printed", "derived", "evidence"] {
            assert!(
                e.get(key).is_some_and(|v| v.is_string()),
                "{key} missing in {e}"
            );
        }
        assert!(["agrees", "disagrees", "unresolved"].contains(&e["status"].as_str().unwrap()));
    }
}

/// Table 1's a2: the denominator is (1 - zeta alpha)^3; printed (alpha + 1)^3 holds only about pi.
#[test]
fn table1_a2_is_wrong_about_zero_only() {
    assert_eq!(status("table1.a2"), Status::Disagrees);
    for p in sample_points() {
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            let derived = Coefficients::new(&p, phi0).a2;
            let zeta = phi0.zeta();
            let corrected = paper::table1_a2(&p, zeta) * (1.0 + p.alpha).powi(3)
                / (1.0 - zeta * p.alpha).powi(3);
            assert!(rel(corrected, derived) < 1e-13);
            let printed_ok = rel(paper::table1_a2(&p, zeta), derived) < 1e-9;
            assert_eq!(printed_ok, phi0 == Phi0::Pi);
        }
    }
    let p = sample_points()[0];
    assert!(
        rel(
            fitted_a2_a4(&p, Phi0::Zero).0,
            Coefficients::new(&p, Phi0::Zero).a2
        ) < 1e-7
    );
}

#[test]
fn table1_b2_agrees() {
    assert_eq!(status("table1.b2"), Status::Agrees);
    for p in sample_points() {
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            assert!(
                rel(
                    paper::table1_b2(&p, phi0.zeta()),
                    Coefficients::new(&p, phi0).b2
                ) < 1e-12
            );
        }
    }
}

#[test]
fn table1_a4_as_printed_disagrees_and_the_derived_a4_matches_simulation() {
    assert_eq!(status("table1.a4"), Status::Disagrees);
    for phi0 in [Phi0::Zero, Phi0::Pi] {
        let p = sample_points()[0];
        let derived = Coefficients::new(&p, phi0).a4;
        assert!(rel(paper::table1_a4(&p, phi0.zeta()), derived) > 1e-3);
        assert!(rel(fitted_a2_a4(&p, phi0).1, derived) < 1e-4);
    }
}

#[test]
fn eq20_v2_has_exactly_the_printed_terms() {
    assert_eq!(status("eq20"), Status::Agrees);
    for phi0 in [Phi0::Zero, Phi0::Pi] {
        let (v2, _) = v2_v4_terms(&sample_points()[0], phi0);
        let shape: Vec<_> = v2.iter().map(|t| (t.t_power, t.harmonic, t.wave)).collect();
        assert_eq!(shape.len(), 2);
        assert!(shape.contains(&(1, 0, Wave::Cos)) && shape.contains(&(0, 2, Wave::Sin)));
    }
}

/// Eq (21) lacks a sin(4t) term: without it the series error is only O(eps^4).
#[test]
fn eq21_misses_a_sin4t_term() {
    assert_eq!(status("eq21"), Status::Disagrees);
    let p = sample_points()[0];
    for phi0 in [Phi0::Zero, Phi0::Pi] {
        let (v2, v4) = v2_v4_terms(&p, phi0);
        let extra: Vec<_> = v4
            .iter()
            .filter(|t| (t.t_power, t.harmonic, t.wave) == (0, 4, Wave::Sin))
            .collect();
        assert_eq!(extra.len(), 1);
        assert!(extra[0].coeff.abs() > 1e-6);
        let printed: Vec<_> = v4.iter().filter(|t| t.harmonic != 4).copied().collect();
        let (_, full) = series_error_ratio(&p, phi0, 0.1, &v2, &v4);
        let (_, partial) = series_error_ratio(&p, phi0, 0.1, &v2, &printed);
        assert!((full.log2() - 6.0).abs() < 0.3, "full series ratio {full}");
        assert!(
            (partial.log2() - 4.0).abs() < 0.3,
            "printed series ratio {partial}"
        );
    }
}

/// Eq (24) is the forward speed's mean acceleration, not v's a2.
#[test]
fn eq24_belongs_to_v1() {
    assert_eq!(status("eq24"), Status::Disagrees);
    for base in sample_points() {
        let p = Nondimensional { beta2: 0.5, ..base };
        let c = Coefficients::new(&p, Phi0::Pi);
        assert!(rel(paper::eq24_a2(&p), c.v1_a2) < 1e-13);
        assert!(rel(paper::eq24_a2(&p), c.a2) > 1e-3);
        assert!(rel(c.v1_a2, -(1.0 + p.alpha) * c.a2) < 1e-13);
    }
}

#[test]
fn eq26_a2_agrees_and_a4_has_a_sign_slip() {
    assert_eq!(status("eq26.a2"), Status::Agrees);
    assert_eq!(status("eq26.a4"), Status::Disagrees);
    let mut points: Vec<(f64, f64)> = LANDSHARK_ALPHAS.map(|a| (a, LANDSHARK_KAPPA)).to_vec();
    points.push((0.3, 0.4));
    for (a, k) in points {
        let c = Coefficients::new(&landshark(a, k), LANDSHARK_PHI0);
        assert!(rel(paper::eq26_a2(a, k), c.a2) < 1e-13);
        // the sign of the lone alpha in the bracket is flipped in print
        let corrected =
            a * a * (k * (1.0 - 4.0 * a) + 4.0 - a) / (16.0 * (1.0 + a).powi(5) * (1.0 + k));
        assert!(rel(corrected, c.a4) < 1e-13);
        assert!(rel(paper::eq26_a4(a, k), c.a4) > 1e-3);
    }
    let reversing = landshark(LANDSHARK_ALPHAS[LANDSHARK_REVERSING], LANDSHARK_KAPPA);
    let fit = fitted_a2_a4(&reversing, LANDSHARK_PHI0);
    assert!(rel(fit.1, Coefficients::new(&reversing, LANDSHARK_PHI0).a4) < 1e-4);
}

#[test]
fn table2_agrees_except_delta456_which_is_delta46_again() {
    for id in [
        "table2.D",
        "table2.D4",
        "table2.D5",
        "table2.D6",
        "table2.D45",
        "table2.D46",
        "table2.D56",
    ] {
        assert_eq!(status(id), Status::Agrees, "{id}");
    }
    assert_eq!(status("table2.D456"), Status::Disagrees);
    assert_eq!(matching_minor(7), Some(5));
    for p in sample_points() {
        for phi in [0.3, 1.7] {
            assert!(rel(determinants(phi, &p)[7], numeric_minor(phi, &p, &[4, 5, 6])) < 1e-12);
        }
    }
}

#[test]
fn table3_conditions_are_singular() {
    for (text, closed, numeric) in table3_residuals() {
        assert!(
            closed < 1e-12 && numeric < 1e-12,
            "{text}: {closed} {numeric}"
        );
    }
}

/// Eq (29) as printed violates the moment balance (28) with the true centres of mass; the derived
/// system (generated, moments about p1) satisfies it about c1.
#[test]
fn eq29_printed_forces_violate_the_moment_balance() {
    assert_eq!(status("eq29"), Status::Disagrees);
    let p = Preset::RobotHybrid.physical().unwrap();
    let c = Preset::RobotHybrid.contact().unwrap();
    for phi in [0.2f64, 0.5, -0.4] {
        let n = |v| normal_forces(v, phi.cos(), phi.sin(), &p, c.d, c.gravity).unwrap();
        assert!(
            errata::static_balance_residual(n(Variant::Vector), phi, &p, c.d, c.gravity) < 1e-14
        );
        assert!(
            errata::static_balance_residual(n(Variant::Printed), phi, &p, c.d, c.gravity) > 1e-3
        );
    }
}

/// The verdict needs the numerical evidence: formulas that differ while the evidence backs
/// neither, or cannot tell them apart, are `unresolved`; and the sentence follows the numbers.
#[test]
fn a_verdict_without_backing_evidence_is_unresolved() {
    use errata::{Comparison, verdict};
    let c = |numeric: f64| Comparison {
        printed: 2.0,
        derived: 1.0,
        numeric,
        tolerance: 1e-6,
    };
    let backs_derived = c(1.0 + 1e-9);
    let backs_printed = c(2.0);
    let backs_neither = c(1.5);
    assert_eq!(
        verdict(
            false,
            backs_derived.backs_derived(),
            backs_derived.rejects_printed()
        ),
        Status::Disagrees
    );
    for c in [backs_printed, backs_neither] {
        assert_eq!(
            verdict(false, c.backs_derived(), c.rejects_printed()),
            Status::Unresolved
        );
        assert_eq!(
            verdict(true, c.backs_derived(), c.rejects_printed()),
            Status::Unresolved
        );
    }
    // numbers that cannot tell printed from derived apart
    let blind = Comparison {
        tolerance: 10.0,
        ..backs_derived
    };
    assert_eq!(
        verdict(false, blind.backs_derived(), blind.rejects_printed()),
        Status::Unresolved
    );
    assert!(
        backs_derived
            .describe("fit")
            .contains("is within the tolerance 1e-6 of the derived value")
    );
    assert!(
        backs_neither
            .describe("fit")
            .contains("is outside the tolerance 1e-6 of the derived value")
    );
}

mod later_rows;
