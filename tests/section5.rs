//! Section 5's reported behaviour of the robot (mu = 0.3, d = 0.1 m, phi = 0.6 cos(omega t)).
use twistcar::figures::hybrid_figures::section5_model;
use twistcar::simulation::hybrid::{Friction, HybridModel};
use twistcar::simulation::normal_forces::Variant;
use twistcar::simulation::periodic::{self, TOLERANCES};

#[test]
fn at_omega_2_5_only_the_front_axle_skids() {
    let (r, _) = periodic::periodic(&section5_model(2.5), TOLERANCES).unwrap();
    assert!(r.converged);
    assert_eq!(
        r.fraction.rear_skid + r.fraction.both_skid,
        0.0,
        "the rear axle skids: {:?}",
        r.fraction
    );
    assert!(
        r.fraction.front_skid > 0.1 && r.fraction.no_skid > 0.1,
        "{:?}",
        r.fraction
    );
    // the paper reads Delta theta = 124 deg off its Figure 6; this model gives 120.6
    assert!(
        (r.delta_theta_deg - 124.0).abs() < 0.05 * 124.0,
        "Delta theta = {}",
        r.delta_theta_deg
    );
}

#[test]
fn at_omega_6_the_front_always_skids_and_the_rear_alternates() {
    let (r, _) = periodic::periodic(&section5_model(6.0), TOLERANCES).unwrap();
    assert!(r.converged);
    assert!(
        (r.fraction.front_skid + r.fraction.both_skid - 1.0).abs() < 1e-12,
        "{:?}",
        r.fraction
    );
    assert!(
        r.fraction.front_skid > 0.1 && r.fraction.both_skid > 0.1,
        "{:?}",
        r.fraction
    );
    // the paper: Delta theta = 38 deg; this model gives 37.3
    assert!(
        (r.delta_theta_deg - 38.0).abs() < 0.05 * 38.0,
        "Delta theta = {}",
        r.delta_theta_deg
    );
}

/// The paper: the both-skid state appears near 3.25 rad/s and the no-skid state is gone by 3.5.
/// This model: both-skid from 3.05 (vector normal forces) or 3.30 (printed), no-skid gone there.
#[test]
fn sweep_transitions_are_near_the_papers() {
    for (variant, onset) in [(Variant::Vector, 3.05), (Variant::Printed, 3.30)] {
        let omegas = periodic::frequencies(2.8, 3.6, 0.05);
        let make = |w: f64| {
            let m = section5_model(w);
            HybridModel::new(
                m.vehicle,
                Friction {
                    normal_forces: variant,
                    ..m.friction
                },
            )
        };
        let rows = periodic::sweep(make, &omegas, TOLERANCES, |_, _| {});
        let first_both = omegas
            .iter()
            .zip(&rows)
            .find(|(_, r)| r.as_ref().unwrap().fraction.both_skid > 0.0)
            .map(|(w, _)| *w)
            .unwrap();
        assert!(
            (first_both - onset).abs() < 1e-9,
            "{variant:?}: both-skid from {first_both}"
        );
        for (w, r) in omegas.iter().zip(&rows) {
            if *w >= 3.5 {
                assert_eq!(
                    r.as_ref().unwrap().fraction.no_skid,
                    0.0,
                    "{variant:?}: no-skid at omega = {w}"
                );
            }
        }
    }
}
