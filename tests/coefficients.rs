//! The closed-form coefficients against simulations of the reduced ODE that use no series.
mod common;
use common::*;
use twistcar::coefficients::{Coefficients, v2_v4_terms};
use twistcar::crosscheck::errata::series_error_ratio;
use twistcar::crosscheck::mean_acceleration::{
    STEPS_PER_PERIOD, fitted_a2_a4, mean_acceleration, simulate_reduced,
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
                rel(c.a2, a2) < 1e-7,
                "a2 {} vs fit {a2} at {p:?}, phi0 = {phi0}",
                c.a2
            );
            assert!(
                rel(c.a4, a4) < 1e-4,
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
            // (1/pi) int_0^{2pi} (v/eps^2 - a2 t) sin 2t dt = b2 + O(eps^2), with a2 from the
            // simulation fit (not the closed form); Richardson over eps, eps/2
            let a2_numeric = fitted_a2_a4(&p, phi0).0;
            let projection = |eps: f64| {
                let v = simulate_reduced(&p, phi0, eps, 1, STEPS_PER_PERIOD);
                let h = std::f64::consts::TAU / STEPS_PER_PERIOD as f64;
                let f: Vec<f64> = v
                    .iter()
                    .enumerate()
                    .map(|(j, x)| {
                        (x / (eps * eps) - a2_numeric * j as f64 * h) * (2.0 * j as f64 * h).sin()
                    })
                    .collect();
                let inner: f64 = (1..STEPS_PER_PERIOD)
                    .map(|i| f[i] * if i % 2 == 1 { 4.0 } else { 2.0 })
                    .sum();
                (f[0] + f[STEPS_PER_PERIOD] + inner) * h / 3.0 / std::f64::consts::PI
            };
            let b2 = (4.0 * projection(0.01) - projection(0.02)) / 3.0;
            assert!(rel(c.b2, b2) < 1e-6, "b2 {} vs {b2}", c.b2);
        }
    }
}

#[test]
fn integrator_step_is_converged() {
    let p = Preset::Robot.physical().unwrap().nondimensional();
    let coarse = simulate_reduced(&p, Phi0::Pi, 0.3, 4, STEPS_PER_PERIOD / 2);
    let fine = simulate_reduced(&p, Phi0::Pi, 0.3, 4, STEPS_PER_PERIOD);
    let scale = fine.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let diff = coarse
        .iter()
        .zip(fine.iter().step_by(2))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    // RK4: the error at STEPS_PER_PERIOD is ~1/15 of this difference
    assert!(
        diff < 1e-10 * scale,
        "step halving changed v by {diff} (scale {scale})"
    );
}

#[test]
fn mean_acceleration_of_the_point_mass_reverses_with_b1() {
    // Section 1.2.1: about phi0 = pi the point-mass vehicle moves forward (v1 grows) for b1 > l2
    // and backward for b1 < l2 (Fig. 2a: b1 = 0.3 and 0.05 with l2 = 0.1).
    let base = Preset::PointMass.physical().unwrap();
    for (b1, sign) in [(0.3, 1.0), (0.05, -1.0)] {
        let p = twistcar::params::Physical { b1, ..base }.nondimensional();
        let c = Coefficients::new(&p, Phi0::Pi);
        assert_eq!(c.v1_a2.signum(), -sign, "b1 = {b1}: v1_a2 = {}", c.v1_a2);
        let numeric = mean_acceleration(&p, Phi0::Pi, 0.1, 4) * (-1.0 - p.alpha);
        assert_eq!(numeric.signum(), c.v1_a2.signum());
    }
}
