//! Each errata entry's evidence, reproduced.
mod common;
use common::*;
use twistcar::coefficients::{Coefficients, determinants, v2_v4_terms};
use twistcar::crosscheck::errata::{
    self, Status, matching_minor, numeric_minor, sample_points, series_error_ratio,
    table3_residuals,
};
use twistcar::crosscheck::mean_acceleration::fitted_a2_a4;
use twistcar::crosscheck::paper;
use twistcar::params::{Nondimensional, Phi0, Preset};
use twistcar::series::Wave;
use twistcar::simulation::normal_forces::{Variant, normal_forces};

const IDS: [&str; 18] = [
    "table1.a2",
    "table1.b2",
    "table1.a4",
    "eq20",
    "eq21",
    "eq24",
    "eq26.a2",
    "eq26.a4",
    "table2.D",
    "table2.D4",
    "table2.D5",
    "table2.D6",
    "table2.D45",
    "table2.D46",
    "table2.D56",
    "table2.D456",
    "table3",
    "eq29",
];

fn status(id: &str) -> Status {
    errata::report()
        .into_iter()
        .find(|e| e.id == id)
        .unwrap()
        .status
}

#[test]
fn report_has_every_required_id_once_and_serialises() {
    let report = errata::report();
    let ids: Vec<&str> = report.iter().map(|e| e.id).collect();
    assert_eq!(ids, IDS);
    let json: serde_json::Value = serde_json::to_value(&report).unwrap();
    for e in json.as_array().unwrap() {
        for key in ["id", "status", "printed", "derived", "evidence"] {
            assert!(
                e.get(key).is_some_and(|v| v.is_string()),
                "{key} missing in {e}"
            );
        }
        assert!(["agrees", "disagrees"].contains(&e["status"].as_str().unwrap()));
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
    for (a, k) in [(0.5, 1.8), (0.57, 1.8), (0.75, 1.8), (0.3, 0.4)] {
        let c = Coefficients::new(&Nondimensional::landshark(a, k), Phi0::Pi);
        assert!(rel(paper::eq26_a2(a, k), c.a2) < 1e-13);
        // the sign of the lone alpha in the bracket is flipped in print
        let corrected =
            a * a * (k * (1.0 - 4.0 * a) + 4.0 - a) / (16.0 * (1.0 + a).powi(5) * (1.0 + k));
        assert!(rel(corrected, c.a4) < 1e-13);
        assert!(rel(paper::eq26_a4(a, k), c.a4) > 1e-3);
    }
    let fit = fitted_a2_a4(&Nondimensional::landshark(0.57, 1.8), Phi0::Pi);
    assert!(
        rel(
            fit.1,
            Coefficients::new(&Nondimensional::landshark(0.57, 1.8), Phi0::Pi).a4
        ) < 1e-4
    );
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
    assert_eq!(status("table3"), Status::Agrees);
    for (text, residual) in table3_residuals() {
        assert!(residual < 1e-12, "{text}: {residual}");
    }
}

/// Eq (29) as printed violates the moment balance (28) with the true centres of mass.
#[test]
fn eq29_printed_forces_violate_the_moment_balance() {
    assert_eq!(status("eq29"), Status::Disagrees);
    let p = Preset::RobotHybrid.physical().unwrap();
    let (d, g) = (0.1, 9.81);
    for phi in [0.2, 0.5, -0.4] {
        let (s, c) = f64::sin_cos(phi);
        let (h1, h2) = (p.l1 - p.b1, p.l2 - p.b2);
        // moments about c1 of the wheel forces minus the weights, body frame
        let residual = |n: [f64; 3]| {
            let wheels = [(-p.b1, d), (-p.b1, -d), (h1 - p.l2 * c, -p.l2 * s)];
            let (cx, cy) = (h1 - h2 * c, -h2 * s);
            let mx: f64 = (0..3).map(|k| n[k] * wheels[k].1).sum::<f64>() - p.m2 * g * cy;
            let my: f64 = (0..3).map(|k| n[k] * wheels[k].0).sum::<f64>() - p.m2 * g * cx;
            let fz: f64 = n.iter().sum::<f64>() - (p.m1 + p.m2) * g;
            mx.abs().max(my.abs()).max(fz.abs())
        };
        assert!(residual(normal_forces(Variant::Vector, phi, &p, d, g).unwrap()) < 1e-12);
        assert!(residual(normal_forces(Variant::Printed, phi, &p, d, g).unwrap()) > 1e-2);
    }
}
