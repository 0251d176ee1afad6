//! The closed-form coefficients against simulations of the reduced ODE that use no series.
mod common;
use common::*;
use twistcar::asymptotics::coefficients::{Coefficients, v2_v4_terms};
use twistcar::crosscheck::errata::series_error_ratio;
use twistcar::crosscheck::mean_acceleration::{
    FIT_A2_TOLERANCE, FIT_A4_TOLERANCE, FIT_B2_TOLERANCE, STEPS_PER_PERIOD, fitted_a2_a4, fitted_b2,
};
use twistcar::params::{Phi0, Preset};

/// Random vehicles with alpha <= 0.7: about phi0 = 0 the coefficients carry (1 - alpha)^-3 and
/// g(phi0) = (1 - alpha)^2, so the expansion's small parameter is about eps / (1 - alpha); the
/// amplitudes used here (eps <= 0.12) are asymptotic only away from alpha -> 1.
fn points() -> Vec<twistcar::params::Nondimensional> {
    let mut r = rng(30);
    let mut v: Vec<_> = (0..3)
        .map(|_| {
            let p = random_nondimensional(&mut r);
            twistcar::params::Nondimensional {
                alpha: 0.1 + 0.75 * (p.alpha - 0.1),
                ..p
            }
        })
        .collect();
    v.push(Preset::Robot.physical().unwrap().nondimensional());
    v
}

#[test]
fn a2_and_a4_match_amplitude_fits_of_the_simulated_mean_acceleration() {
    for p in points() {
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            let c = Coefficients::new(&p, phi0);
            let (a2, a4) = fitted_a2_a4(&p, phi0);
            assert!(
                rel(c.a2, a2) < FIT_A2_TOLERANCE,
                "a2 {} vs fit {a2} at {p:?}, phi0 = {phi0}",
                c.a2
            );
            assert!(
                rel(c.a4, a4) < FIT_A4_TOLERANCE,
                "a4 {} vs fit {a4} at {p:?}, phi0 = {phi0}",
                c.a4
            );
        }
    }
}

/// With every term of v2 and v4 the remainder is O(eps^6): halving eps divides the error by ~64.
/// This checks b2, b4, d4 and the sin(4t) term of v4 together.
#[test]
fn series_error_shrinks_at_sixth_order() {
    for p in points() {
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            let (v2, v4) = v2_v4_terms(&p, phi0);
            let (_, ratio) = series_error_ratio(&p, phi0, 0.1, &v2, &v4);
            assert!(
                (ratio.log2() - 6.0).abs() < 0.3,
                "error ratio {ratio} at {p:?}, phi0 = {phi0}"
            );
        }
    }
}

#[test]
fn b2_matches_the_sin2t_projection_of_the_simulation() {
    for p in points() {
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            let c = Coefficients::new(&p, phi0);
            let b2 = fitted_b2(&p, phi0);
            assert!(rel(c.b2, b2) < FIT_B2_TOLERANCE, "b2 {} vs {b2}", c.b2);
        }
    }
}

/// The reduced-ODE runs behind every fit are converged in the integrator's tolerance: loosening
/// it 100-fold changes v by far less than the fits resolve, and 10^4-fold changes it more (so
/// the comparison is sensitive to the tolerance at all).
#[test]
fn reduced_runs_are_converged_in_the_tolerance() {
    use twistcar::crosscheck::mean_acceleration::{FIT_TOLERANCES, simulate_reduced_at};
    use twistcar::simulation::integrator::Tolerances;
    let p = Preset::Robot.physical().unwrap().nondimensional();
    let at = |rtol: f64| {
        let tol = Tolerances {
            rtol,
            atol: rtol * FIT_TOLERANCES.atol / FIT_TOLERANCES.rtol,
        };
        simulate_reduced_at(&p, Phi0::Pi, 0.3, 4, STEPS_PER_PERIOD, tol)
    };
    let reference = at(FIT_TOLERANCES.rtol);
    let scale = reference.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let gap = |v: &[f64]| {
        v.iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
            / scale
    };
    let (looser, loosest) = (
        gap(&at(1e2 * FIT_TOLERANCES.rtol)),
        gap(&at(1e4 * FIT_TOLERANCES.rtol)),
    );
    assert!(
        looser < 1e-10,
        "100x looser tolerance changes v by {looser:e} of its scale"
    );
    assert!(
        loosest > looser,
        "the gap does not grow with the tolerance: {loosest:e} vs {looser:e}"
    );
}

/// Section 1.2.1, Fig. 2a: about phi0 = pi the point-mass vehicle with b1 = 0.3 m has a negative
/// mean acceleration of its forward speed v1 ("moving backwards"), and with b1 = 0.05 m < l2 a
/// positive one (the text's sentence on b1 > l2 has the directions the other way round). The
/// closed-form v1_a2 eps^2 + v1_a4 eps^4 + v1_a6 eps^6 must match the mean acceleration of v1
/// simulated by the reduced ODE directly (no conversion factor), to the eps^8 left out.
#[test]
fn mean_acceleration_of_the_point_mass_reverses_with_b1() {
    use twistcar::asymptotics::reversal::Velocity;
    use twistcar::crosscheck::mean_acceleration::numeric_mean_acceleration;
    let base = Preset::PointMass.physical().unwrap();
    let eps = 0.1;
    for (b1, sign) in [(0.3, -1.0), (0.05, 1.0)] {
        let p = twistcar::params::Physical { b1, ..base }.nondimensional();
        let c = Coefficients::new(&p, Phi0::Pi);
        assert_eq!(c.v1_a2.signum(), sign, "b1 = {b1}: v1_a2 = {}", c.v1_a2);
        let simulated = numeric_mean_acceleration(&p, Phi0::Pi, eps, 10, Velocity::V1);
        let series = c.series(Velocity::V1, eps, 6);
        assert!(
            (simulated - series).abs() < 1e-6 * series.abs(),
            "b1 = {b1}: simulated {simulated} vs series {series}"
        );
    }
}
