//! Our model against Bizyaev, Borisov and Mamaev's roller racer (2018, eqs 2.6-2.7), typed as
//! the published oracle in `twistcar::crosscheck::roller_racer::published`, with the map of
//! docs/roller-racer.md, in both labelings: their platform 1 as our rear link and as our front
//! link. Each comparison must agree to 1e-10 relative (the bound); the cases are seeded
//! draws over the admissible box with their equations regular along the input.

use std::f64::consts::PI;
use twistcar::crosscheck::roller_racer::{self as rr, LABELINGS};

/// The bound: 1e-10 relative.
const AGREEMENT: f64 = 1e-10;

fn rel((theirs, ours): (f64, f64)) -> f64 {
    (theirs - ours).abs() / ours.abs()
}

/// v1(t) and the heading from rest over four periods, both labelings, to [`AGREEMENT`].
fn assert_from_rest_agrees(cases: &[rr::Case]) {
    for (k, case) in cases.iter().enumerate() {
        for labeling in LABELINGS {
            let d = rr::from_rest(case, labeling, 4.0).unwrap();
            assert!(
                d.v1 < AGREEMENT && d.heading < AGREEMENT,
                "case {k}, {labeling:?}: v1 {:.1e}, heading {:.1e} relative, {case:?}",
                d.v1,
                d.heading
            );
        }
    }
}

#[test]
fn bizyaev_borisov_mamaev_frictionless_v1_and_heading_from_rest_are_ours() {
    assert_from_rest_agrees(&rr::cases(3201, 20, &[0.2, 0.5, 0.8], false));
}

#[test]
fn bizyaev_borisov_mamaev_frictionless_mean_acceleration_is_ours() {
    let cases = rr::cases(3202, 24, &[0.3, 0.6, 0.9], false);
    for (k, case) in cases.iter().enumerate() {
        for labeling in LABELINGS {
            let pair = rr::mean_acceleration(case, labeling).unwrap();
            assert!(
                rel(pair) < AGREEMENT,
                "case {k}, {labeling:?}: theirs {} vs ours {}, {case:?}",
                pair.0,
                pair.1
            );
        }
    }
}

#[test]
fn bizyaev_borisov_mamaev_drag_terms_c_and_d_are_our_c_and_e() {
    let cases = rr::cases(3203, 100, &[0.5], true);
    let mut compared = 0;
    for (k, case) in cases.iter().enumerate() {
        // angles over the whole circle and rates of both signs, from the case's own numbers
        let phi = -PI + 2.0 * PI * ((k as f64 * 0.618_034) % 1.0);
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        let dphi = sign * case.omega * (0.3 + 0.2 * (k % 7) as f64);
        for labeling in LABELINGS {
            let Some((c, d, d_scale)) =
                rr::drag_terms(&case.p, &case.rolling, case.omega, (phi, dphi), labeling)
            else {
                continue;
            };
            assert!(
                rel(c) < 1e-12,
                "{labeling:?}: their C {} vs our c omega {} at phi {phi}, {case:?}",
                c.0,
                c.1
            );
            assert!(
                (d.0 - d.1).abs() < 1e-12 * d_scale,
                "{labeling:?}: their D {} vs ours {} at phi {phi}, phi' {dphi}",
                d.0,
                d.1
            );
            compared += 1;
        }
    }
    assert!(compared >= 150, "only {compared} regular points compared");
}

#[test]
fn bizyaev_borisov_mamaev_resisted_v1_and_heading_from_rest_are_ours() {
    let cases = rr::cases(3204, 20, &[0.2, 0.5, 0.8], true);
    assert!(
        cases
            .iter()
            .all(|c| c.rolling.d1 > 0.0 && c.rolling.d2 > 0.0)
    );
    assert_from_rest_agrees(&cases);
}

#[test]
fn bizyaev_borisov_mamaev_steady_motion_and_multiplier_are_ours() {
    let cases = rr::cases(3205, 20, &[0.3, 0.6, 0.9], true);
    for (k, case) in cases.iter().enumerate() {
        for labeling in LABELINGS {
            let s = rr::steady(case, labeling).unwrap();
            assert!(
                rel(s.multiplier) < AGREEMENT && rel(s.mean_v1) < AGREEMENT,
                "case {k}, {labeling:?}: multiplier {:?}, steady <v1> {:?} (theirs, ours), {case:?}",
                s.multiplier,
                s.mean_v1
            );
        }
    }
}

#[test]
fn the_cases_cover_both_expansion_points_and_labelings_are_distinct_vehicles() {
    let cases = rr::cases(3206, 10, &[0.5], true);
    assert!(cases.iter().any(|c| c.phi0 == 0.0) && cases.iter().any(|c| c.phi0 == PI));
    for case in &cases {
        let [a, b] = LABELINGS.map(|l| l.roller_racer(&case.p, &case.rolling));
        // rear first their c1 is the longer link, front first the shorter
        assert!(a.c1 > a.c2 && b.c1 < b.c2 && a.c1 == b.c2);
    }
}
