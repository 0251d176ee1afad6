//! Continuation of the Section 5 branch in omega: its located grazing bifurcations against the
//! skid-state transitions that the sweep finds by bisecting runs from rest (an independent
//! path: no shooting, no monodromy), and its points against the runs from rest themselves.

use twistcar::scenarios::section5_model;
use twistcar::simulation::continuation::{BifurcationKind, Settings, follow, match_transitions};
use twistcar::simulation::floquet::shooting::shoot;
use twistcar::simulation::hybrid::body_velocity;
use twistcar::simulation::normal_forces::Variant;
use twistcar::simulation::periodic::{TOLERANCES, periodic};
use twistcar::simulation::sweep::locate_transitions;
use twistcar::simulation::sweep::run_one;

/// Over [2.8, 3.1] rad/s (vector normal forces) the rear axle starts to skid, both axles come
/// to skid together, and the no-skid phase ends: each transition the sweep's bisection of runs
/// from rest locates (to 1e-4 rad/s) is a grazing bifurcation of the branch, located to 1e-9
/// rad/s, where the skid state appears or disappears in the same way; and the branch stays
/// stable, as the runs from rest that reach it say.
#[test]
fn the_branch_locates_every_transition_the_sweep_brackets() {
    let variant = Variant::Vector;
    let make = move |w: f64| section5_model(w, variant);
    let (a, b) = (2.8, 3.1);
    let (report, run) = periodic(&make(a), TOLERANCES).unwrap();
    let settled = run.period_states[report.periods_to_converge.unwrap()];
    let branch = follow(
        &make,
        a,
        b,
        &body_velocity(&settled.y),
        "run from rest".into(),
        Settings::for_span(b - a),
    )
    .unwrap();
    assert!(branch.stopped.is_none(), "{:?}", branch.stopped);
    assert!((branch.points.last().unwrap().parameter - b).abs() < 1e-12);
    let grid: Vec<f64> = (0..=6).map(|i| a + 0.05 * i as f64).collect();
    let rows: Vec<_> = grid
        .iter()
        .map(|&w| run_one(&make, w, TOLERANCES))
        .collect();
    let (transitions, failed) = locate_transitions(
        make,
        &twistcar::simulation::sweep::points(&rows),
        TOLERANCES,
    );
    assert!(failed.is_empty(), "{failed:?}");
    assert!(transitions.len() >= 3, "{transitions:?}");
    // the summary's matching: the state absent on one side of a grazing point and present on
    // the other, as the sweep says, within the sweep's bracket
    let matches = match_transitions(&transitions, &branch);
    for (t, m) in transitions.iter().zip(&matches) {
        assert!(
            m.matched,
            "no grazing point for {t:?}: {m:?} in {:?}",
            branch.bifurcations
        );
        let g = branch
            .bifurcations
            .iter()
            .find(|g| Some(g.parameter) == m.grazing_omega)
            .unwrap();
        assert!(g.kind == BifurcationKind::Grazing, "{g:?}");
        assert!(g.located && g.bracket[1] - g.bracket[0] <= 1e-9, "{g:?}");
        println!(
            "{} {:?} at {} (sweep) and {} (branch)",
            t.state, t.change, t.omega, g.parameter
        );
    }
    assert!(branch.points.iter().all(|p| p.stable()));
    // at the grid's frequencies the run from rest settles on the branch's orbit
    for (&w, row) in grid.iter().zip(&rows) {
        let near = branch
            .points
            .iter()
            .min_by(|p, q| (p.parameter - w).abs().total_cmp(&(q.parameter - w).abs()))
            .unwrap();
        let on_branch = shoot(&make(w), &near.state).unwrap();
        let from_rest = row.outcome.as_ref().unwrap();
        let gap = (on_branch.report.distance_per_cycle - from_rest.distance_per_cycle).abs();
        assert!(
            gap < 1e-6,
            "omega {w}: S {} against {}",
            on_branch.report.distance_per_cycle,
            from_rest.distance_per_cycle
        );
    }
}
