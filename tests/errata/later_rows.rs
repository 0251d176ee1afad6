//! The errata of eqs (12)-(17), Table 3's incomplete and over-constrained rows, the reversal statements and the Delta456 families the print lacks.

use super::*;

/// Eq (12)'s B_b column lacks a factor alpha on delta2 (h2 = alpha (1 - beta2) in units of l1):
/// checked with eq (8)'s B typed by hand and the printed column corrected here.
#[test]
fn eq12_bb_column_lacks_alpha_on_delta2() {
    use twistcar::crosscheck::errata::body_frame::printed_body_velocity_terms;
    use twistcar::model::reduced;
    assert_eq!(status("eq12"), Status::Disagrees);
    let mut r = rng(12);
    for _ in 0..100 {
        let p = random_nondimensional(&mut r);
        let (q, qd) = random_state(&mut r);
        let (phi, vb) = (q[3], qd);
        let b = paper_velocity_terms(&[0.0, 0.0, 0.0, phi], &vb, &p.to_physical_unit());
        let [vx, vy, thd, _] = vb;
        let (d1, h2) = (1.0 - p.beta1, p.alpha * (1.0 - p.beta2));
        let (s, c, k) = (phi.sin(), phi.cos(), p.kappa);
        let corrected = [
            b[0] - (1.0 + k) * thd * vy,
            b[1] + (1.0 + k) * thd * vx,
            b[2] + k * thd * (vx * (d1 - h2 * c) - vy * h2 * s),
            b[3] - k * thd * h2 * (vx * c + vy * s),
        ];
        let derived = reduced::body_velocity_terms(phi, &vb, &p);
        let printed = printed_body_velocity_terms(phi, &vb, &p);
        let scale = derived.iter().fold(1e-12f64, |m, x| m.max(x.abs()));
        for i in 0..4 {
            assert!(close(corrected[i], derived[i], scale, 1e-12), "entry {i}");
        }
        assert!((0..2).all(|i| close(printed[i], derived[i], scale, 1e-12)));
    }
}

/// Eqs (13)-(17): the report says `agrees`; tests/reduced_f.rs checks each claim without the
/// report (eq 13's entries and constraints, eq 14's g, eq 15's tau, eq 16's f1, f2, f3 against
/// the inertial DAE, eq 17's symmetry).
#[test]
fn eqs_13_to_17_agree() {
    for id in ["eq13", "eq14", "eq15", "eq16", "eq17"] {
        assert_eq!(status(id), Status::Agrees, "{id}");
    }
}

/// Table 3's completeness findings, each checked here by hand at random vehicles with both the
/// closed form and nalgebra's determinant: Delta456 also vanishes on eta1 = eta2 = 0, phi = 0,
/// l1 - b1 = l2 - b2 (a family the table lacks), and without beta1 = 0; Delta5 vanishes on
/// eta1 = eta2 = beta2 = sin phi = 0 for any beta1; Delta56's eta1 = eta2 = 0, beta_i = 1 rows are
/// special cases of its eta_i = 0, beta_i = 1 rows.
#[test]
fn table3_rows_that_are_incomplete_or_over_constrained() {
    for id in [
        "table3.D",
        "table3.D4",
        "table3.D6",
        "table3.D45",
        "table3.D46",
    ] {
        assert_eq!(status(id), Status::Agrees, "{id}");
    }
    for id in ["table3.D5", "table3.D56", "table3.D456"] {
        assert_eq!(status(id), Status::Disagrees, "{id}");
    }
    let vanishes = |k: usize, phi: f64, p: &Nondimensional, removed: &[usize]| {
        let generic = Nondimensional {
            eta1: 0.3,
            eta2: 0.2,
            ..*p
        };
        let scale = determinants(0.7, &generic)[k].abs();
        determinants(phi, p)[k].abs() < 1e-12 * scale
            && numeric_minor(phi, p, removed).abs() < 1e-12 * scale
    };
    let mut r = rng(33);
    for _ in 0..30 {
        let base = random_nondimensional(&mut r);
        // Delta456: h1 = h2 with massless-inertia links, straight
        let h_equal = Nondimensional {
            eta1: 0.0,
            eta2: 0.0,
            beta1: 1.0 - base.alpha * (1.0 - base.beta2),
            ..base
        };
        assert!(vanishes(7, 0.0, &h_equal, &[4, 5, 6]), "{h_equal:?}");
        let no_beta1 = Nondimensional {
            kappa: 0.0,
            eta1: 0.0,
            ..base
        };
        assert!(vanishes(7, 1.1, &no_beta1, &[4, 5, 6]), "{no_beta1:?}");
        // Delta5 with beta1 free
        let d5 = Nondimensional {
            eta1: 0.0,
            eta2: 0.0,
            beta2: 0.0,
            ..base
        };
        assert!(vanishes(2, std::f64::consts::PI, &d5, &[5]), "{d5:?}");
        // Delta56: eta1 = 0, beta1 = 1 is enough
        let d56 = Nondimensional {
            eta1: 0.0,
            beta1: 1.0,
            ..base
        };
        assert!(vanishes(6, 0.9, &d56, &[5, 6]), "{d56:?}");
    }
}

/// Section 3.3: Figure 5c's reading holds; a2 a4 < 0 is not necessary for a reversal by eps = pi.
#[test]
fn reversal_statements_by_the_exact_mean_acceleration() {
    use twistcar::asymptotics::exact;
    use twistcar::asymptotics::reversal::Velocity;
    use twistcar::crosscheck::mean_acceleration::numeric_mean_acceleration;
    assert_eq!(status("sec3.3.fig5c"), Status::Agrees);
    assert_eq!(status("sec3.3.condition"), Status::Disagrees);
    // a vehicle of Fig 5b's plane with a2 a4 >= 0 whose motion reverses below pi, by simulation
    let found = (1..10)
        .flat_map(|i| (1..10).map(move |j| (0.3 * i as f64, 0.1 * j as f64)))
        .find_map(|(kappa, alpha)| {
            let p = landshark(alpha, kappa);
            let c = Coefficients::new(&p, LANDSHARK_PHI0);
            if c.a2 * c.a4 < 0.0 {
                return None;
            }
            let roots = exact::reversal_amplitudes(&p, LANDSHARK_PHI0, Velocity::V, 3.0).ok()?;
            roots.first().map(|&r| (p, r))
        });
    let (p, root) = found.expect("a reversal without a2 a4 < 0");
    let sim = |eps: f64| numeric_mean_acceleration(&p, LANDSHARK_PHI0, eps, 10, Velocity::V);
    assert!(sim(root - 1e-4) * sim(root + 1e-4) < 0.0, "{p:?} at {root}");
}

/// The two families Table 3's Delta456 row lacks are zeros of nalgebra's determinant of the
/// assembled matrix (not the generated closed form) at random vehicles imposed onto them, and
/// the report finds no zero outside them and the printed row.
#[test]
fn delta456_families_the_print_lacks_are_singular() {
    use twistcar::crosscheck::errata::table3::unprinted_families;
    let families = unprinted_families();
    assert_eq!(families.iter().filter(|f| f.determinant == 7).count(), 2);
    let mut r = common::rng(456);
    for family in &families {
        for _ in 0..20 {
            let base = common::random_nondimensional(&mut r);
            let phi0: f64 = rand::Rng::random_range(&mut r, 0.2..2.9);
            let (mut p, mut phi) = (base, phi0);
            family.impose(&mut p, &mut phi, None);
            let removed = twistcar::crosscheck::errata::removed_indices("D456");
            let generic = numeric_minor(phi0, &base, &removed).abs();
            let at_family = numeric_minor(phi, &p, &removed).abs();
            assert!(
                at_family <= 1e-12 * generic,
                "{}: {at_family} vs {generic}",
                family.text
            );
        }
    }
    let entry = report().iter().find(|e| e.id == "table3.D456").unwrap();
    assert!(
        entry
            .evidence
            .contains("every zero outside the printed conditions lies in a named family"),
        "{}",
        entry.evidence
    );
}
