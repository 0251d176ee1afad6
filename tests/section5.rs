//! Section 5's reported behaviour of the robot (mu = 0.3, d = 0.1 m, phi = 0.6 cos(omega t)).
mod common;
use common::rel;
use twistcar::scenarios;
use twistcar::simulation::normal_forces::Variant;
use twistcar::simulation::periodic::{self, TOLERANCES};
use twistcar::simulation::sweep::{self, Change, SweepSummary};

#[test]
fn at_omega_2_5_only_the_front_axle_skids() {
    let (r, _) =
        periodic::periodic(&scenarios::section5_model(2.5, Variant::Vector), TOLERANCES).unwrap();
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
    // Delta theta against the SciPy peer's 120.60597368514854 deg (benches/peers/delta_theta.py,
    // an independent implementation of eqs 3, 8 and 28); the paper reads 124 deg off Figure 6
    assert!(
        rel(r.delta_theta_deg, 120.605_973_685_148_54) < 1e-8,
        "Delta theta = {}",
        r.delta_theta_deg
    );
}

#[test]
fn at_omega_6_the_front_always_skids_and_the_rear_alternates() {
    let (r, _) =
        periodic::periodic(&scenarios::section5_model(6.0, Variant::Vector), TOLERANCES).unwrap();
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
    // Delta theta against the SciPy peer's 37.305120395277655 deg (benches/peers/delta_theta.py);
    // the paper: 38 deg
    assert!(
        rel(r.delta_theta_deg, 37.305_120_395_277_655) < 1e-8,
        "Delta theta = {}",
        r.delta_theta_deg
    );
}

/// Over Section 5.2's whole grid (0.3 to 8.5 rad/s in steps of 0.05) and for both normal-force
/// variants: every run reaches a steady state without an error (the audit would stop one whose
/// sticking axle exceeded its bound), the largest friction ratio of a sticking axle in every
/// steady period stays within the audit's slack, and every skid-state transition is located by
/// bisection to 1e-4 rad/s with no failed run inside its bracket and a single flip in the local
/// scan around it (the scan itself is tested on a closed-form presence in
/// `simulation::sweep::transitions`).
#[test]
fn the_whole_grid_stays_within_the_friction_bound_and_every_transition_is_located() {
    use twistcar::simulation::hybrid::FRICTION_BOUND_SLACK;
    for variant in [Variant::Vector, Variant::Printed] {
        let make = |w: f64| scenarios::section5_model(w, variant);
        let omegas = scenarios::section5_frequencies();
        assert_eq!(omegas.len(), 165);
        let rows = sweep::sweep(make, &omegas, TOLERANCES, 0, |_, _| {});
        let mut worst = [0.0f64; 2];
        for row in &rows {
            let r = row.steady().unwrap_or_else(|| {
                panic!("{variant:?} omega = {}: {:?}", row.omega, row.problem())
            });
            for (w, ratio) in worst.iter_mut().zip(r.friction_ratio) {
                *w = w.max(ratio.unwrap_or(0.0));
            }
        }
        // both axles stick somewhere and reach their bound at a located transition
        for (axle, w) in ["rear", "front"].iter().zip(worst) {
            assert!(
                w <= 1.0 + FRICTION_BOUND_SLACK && w > 1.0 - 1e-9,
                "{variant:?}: worst friction ratio of the {axle} axle is {w}"
            );
        }
        let summary = SweepSummary::new(
            make,
            &twistcar::simulation::sweep::points(&rows),
            TOLERANCES,
            variant,
        );
        assert!(
            summary.failed.is_empty(),
            "{variant:?}: {:?}",
            summary.failed
        );
        assert!(
            summary.bisection_failed.is_empty(),
            "{variant:?}: {:?}",
            summary.bisection_failed
        );
        // the paper's qualitative claims hold in each variant: both axles come to skid, and the
        // no-skid state vanishes
        for (state, change) in [
            ("both_skid", Change::Appears),
            ("no_skid", Change::Disappears),
        ] {
            assert!(
                summary.first(state, change).is_some(),
                "{variant:?}: {state} never {change:?}: {:?}",
                summary.transitions
            );
        }
        for t in &summary.transitions {
            assert!(t.located && t.clean, "{variant:?}: {t:?}");
            assert!(t.bracket[1] - t.bracket[0] <= sweep::TRANSITION_TOLERANCE);
        }
    }
}
