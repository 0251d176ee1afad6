//! Skid-state transitions of a sweep, located by bisection on omega and checked by a local scan
//! and by seeded starts at the bracket's ends.

use super::{SweepRow, run_one, visited};
use crate::parallel::parallel_map;
use crate::simulation::hybrid::{HybridModel, MODE_NAMES};
use crate::simulation::integrator::Tolerances;

/// Width of the omega bracket (rad/s) to which a skid-state transition is located.
pub const TRANSITION_TOLERANCE: f64 = 1e-4;

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Change {
    Appears,
    Disappears,
}

/// A frequency at which a skid state enters or leaves the steady period (with omega rising).
#[derive(Clone, Debug, serde::Serialize)]
pub struct Transition {
    /// Midpoint of the final bracket, rad/s.
    pub omega: f64,
    pub state: &'static str,
    pub change: Change,
    /// The final bracket [below, above], rad/s.
    pub bracket: [f64; 2],
    /// False when a run inside the bracket failed or did not converge: the bracket is then
    /// wider than [`TRANSITION_TOLERANCE`].
    pub located: bool,
    /// How often the state's presence flips over [`LOCAL_SCAN_POINTS`] frequencies spaced
    /// [`TRANSITION_TOLERANCE`] apart, centred on `omega`. 1: a clean transition. More: the run
    /// from rest lands on different steady motions at nearby frequencies (coexisting motions),
    /// so no single transition frequency exists there.
    pub local_flips: usize,
    /// The scan flips once, inside `bracket`: the transition is a single frequency to
    /// [`TRANSITION_TOLERANCE`]. False: the presence flickers at this scale.
    pub clean: bool,
    /// The distinct steady motions reached at the bracket's two ends from rest and
    /// [`TRANSITION_STARTS`] seeded starts ([`crate::simulation::starts`]); more than one means
    /// coexisting motions there (None: no start converged).
    pub motions_at_bracket: [Option<usize>; 2],
}

/// Seeded starts (besides rest) run at both ends of each located transition's bracket.
pub const TRANSITION_STARTS: usize = 8;

/// Frequencies of the local scan around each located transition.
pub const LOCAL_SCAN_POINTS: usize = 7;

/// Locates, between each pair of neighbouring steady rows, every state whose presence differs.
/// Returns the transitions sorted by omega and the frequencies (with the reason) at which a
/// bisection run failed.
pub fn locate_transitions(
    make: impl Fn(f64) -> HybridModel + Sync,
    rows: &[SweepRow],
    tol: Tolerances,
) -> (Vec<Transition>, Vec<(f64, String)>) {
    let mut tasks = vec![];
    for pair in rows.windows(2) {
        let (Some(a), Some(b)) = (pair[0].steady(), pair[1].steady()) else {
            continue;
        };
        let (va, vb) = (visited(a), visited(b));
        for state in 0..4 {
            if va[state] != vb[state] {
                tasks.push((pair[0].omega, pair[1].omega, state, va[state]));
            }
        }
    }
    let results = parallel_map(
        &tasks,
        |&(mut lo, mut hi, state, present_below)| {
            let mut failed = None;
            while hi - lo > TRANSITION_TOLERANCE {
                let mid = 0.5 * (lo + hi);
                let row = run_one(&make, mid, tol);
                match row.steady() {
                    Some(r) if visited(r)[state] == present_below => lo = mid,
                    Some(_) => hi = mid,
                    None => {
                        failed = Some((mid, row.problem().unwrap_or_default()));
                        break;
                    }
                }
            }
            let omega = 0.5 * (lo + hi);
            let half = (LOCAL_SCAN_POINTS / 2) as f64;
            let presence: Vec<Option<bool>> = (0..LOCAL_SCAN_POINTS)
                .map(|k| {
                    let w = omega + (k as f64 - half) * TRANSITION_TOLERANCE;
                    run_one(&make, w, tol).steady().map(|r| visited(r)[state])
                })
                .collect();
            let scan = |k: usize| omega + (k as f64 - half) * TRANSITION_TOLERANCE;
            let flips: Vec<usize> = (0..LOCAL_SCAN_POINTS - 1)
                .filter(|&k| presence[k] != presence[k + 1])
                .collect();
            let local_flips = flips.len();
            let clean = local_flips == 1
                && scan(flips[0]) <= hi + 1e-12
                && lo <= scan(flips[0] + 1) + 1e-12;
            let motions_at_bracket = [lo, hi].map(|w| {
                let m = crate::simulation::starts::steady_motions(&make(w), tol, TRANSITION_STARTS);
                (!m.motions.is_empty()).then_some(m.motions.len())
            });
            let t = Transition {
                motions_at_bracket,
                omega,
                state: MODE_NAMES[state],
                change: if present_below {
                    Change::Disappears
                } else {
                    Change::Appears
                },
                bracket: [lo, hi],
                located: failed.is_none(),
                local_flips,
                clean,
            };
            (t, failed)
        },
        |_, _| {},
    );
    let mut failed: Vec<(f64, String)> = results.iter().filter_map(|r| r.1.clone()).collect();
    failed.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut transitions: Vec<Transition> = results.into_iter().map(|r| r.0).collect();
    transitions.sort_by(|a, b| a.omega.total_cmp(&b.omega));
    (transitions, failed)
}
