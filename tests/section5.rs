//! Section 5's reported behaviour of the robot (mu = 0.3, d = 0.1 m, phi = 0.6 cos(omega t)).
use twistcar::scenarios;
use twistcar::simulation::hybrid::MODE_NAMES;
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
    // the paper reads Delta theta = 124 deg off its Figure 6; this model gives 120.6
    assert!(
        (r.delta_theta_deg - 124.0).abs() < 0.05 * 124.0,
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
    // the paper: Delta theta = 38 deg; this model gives 37.3
    assert!(
        (r.delta_theta_deg - 38.0).abs() < 0.05 * 38.0,
        "Delta theta = {}",
        r.delta_theta_deg
    );
}

/// Every transition located by bisection is checked by a local sweep run here, independently of
/// the bisection (steps of 1e-4 rad/s across the located frequency): where the state's presence
/// flips once, the flip must lie in the bisection's bracket; where it flips more often (nearby
/// frequencies reach different steady motions from rest), the summary must say so. Checked for
/// both normal-force variants; the paper's qualitative claims (both axles come to skid, the
/// no-skid state vanishes) must hold in each.
#[test]
fn located_transitions_agree_with_a_local_sweep() {
    for variant in [Variant::Vector, Variant::Printed] {
        let make = |w: f64| scenarios::section5_model(w, variant);
        let omegas = sweep::frequencies(2.8, 3.6, 0.05);
        let rows = sweep::sweep(make, &omegas, TOLERANCES, 0, |_, _| {});
        let summary = SweepSummary::new(make, &rows, TOLERANCES, variant);
        assert!(
            summary.failed.is_empty(),
            "{variant:?}: {:?}",
            summary.failed
        );
        assert!(
            summary.first("both_skid", Change::Appears).is_some(),
            "{variant:?}: both-skid never appears: {:?}",
            summary.transitions
        );
        assert!(
            summary.first("no_skid", Change::Disappears).is_some(),
            "{variant:?}: the no-skid state never ends: {:?}",
            summary.transitions
        );
        for t in &summary.transitions {
            if !t.located {
                // a run inside the bracket failed: the summary must name it and why
                let (w, why) = summary
                    .bisection_failed
                    .iter()
                    .find(|(w, _)| t.bracket[0] <= *w && *w <= t.bracket[1])
                    .unwrap_or_else(|| panic!("{variant:?}: {t:?} unlocated without a reason"));
                assert!(
                    !why.is_empty(),
                    "{variant:?}: failed run at {w} without a reason"
                );
                continue;
            }
            assert!(t.bracket[1] - t.bracket[0] <= sweep::TRANSITION_TOLERANCE);
            let state = MODE_NAMES.iter().position(|m| *m == t.state).unwrap();
            let local: Vec<f64> = (-3..=3).map(|k| t.omega + 1e-4 * k as f64).collect();
            let present: Vec<bool> = sweep::sweep(make, &local, TOLERANCES, 0, |_, _| {})
                .iter()
                .map(|r| sweep::visited(r.steady().expect("steady near a transition"))[state])
                .collect();
            let flips: Vec<usize> = (0..present.len() - 1)
                .filter(|&i| present[i] != present[i + 1])
                .collect();
            let in_bracket =
                |i: usize| local[i] - 1e-12 <= t.bracket[1] && t.bracket[0] <= local[i + 1] + 1e-12;
            let clean_here = flips.len() == 1 && in_bracket(flips[0]);
            assert_eq!(
                clean_here, t.clean,
                "{variant:?} {t:?}: local presence {present:?} at {local:?}"
            );
            if t.clean {
                assert_eq!(
                    present[0],
                    t.change == Change::Disappears,
                    "{variant:?} {t:?}: wrong direction"
                );
            }
        }
    }
}

/// Over Section 5.2's whole grid (0.3 to 8.5 rad/s in steps of 0.05) and for both normal-force
/// variants: every run reaches a steady state without an error (the audit would stop one whose
/// sticking axle exceeded its bound), the largest friction ratio of a sticking axle in every
/// steady period stays within the audit's slack, and every skid-state transition is located by
/// bisection to 1e-4 rad/s with no failed run inside its bracket and a single flip in the local
/// scan around it.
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
        let summary = SweepSummary::new(make, &rows, TOLERANCES, variant);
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
        assert!(
            summary.transitions.len() >= 4,
            "{variant:?}: {:?}",
            summary.transitions
        );
        for t in &summary.transitions {
            assert!(t.located && t.clean, "{variant:?}: {t:?}");
            assert!(t.bracket[1] - t.bracket[0] <= sweep::TRANSITION_TOLERANCE);
        }
    }
}
