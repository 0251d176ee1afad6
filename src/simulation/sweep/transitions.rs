//! Skid-state transitions of a sweep, located by bisection on omega and checked by a local scan
//! and by seeded starts at the bracket's ends.

use super::{SweepPoint, run_one, visited};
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

/// Which skid states the steady period visits at one frequency, or why there is no steady
/// state there.
pub type Presence = Result<[bool; 4], String>;

/// Locates, between each pair of neighbouring steady rows, every state whose presence differs,
/// with the runs from rest of `make`'s models, and counts the steady motions from seeded
/// starts at each bracket's ends. Returns the transitions sorted by omega and the frequencies
/// (with the reason) at which a bisection run failed.
pub fn locate_transitions(
    make: impl Fn(f64) -> HybridModel + Sync,
    rows: &[SweepPoint],
    tol: Tolerances,
) -> (Vec<Transition>, Vec<(f64, String)>) {
    let grid: Vec<(f64, Option<[bool; 4]>)> = rows
        .iter()
        .map(|r| (r.omega, r.steady.map(|s| s.visited)))
        .collect();
    let presence = |w: f64| {
        let row = run_one(&make, w, tol);
        row.steady()
            .map(visited)
            .ok_or_else(|| row.problem().unwrap_or_default())
    };
    let (mut transitions, failed) = locate_with(presence, &grid);
    let ends: Vec<f64> = transitions.iter().flat_map(|t| t.bracket).collect();
    let motions = parallel_map(
        &ends,
        |&w| {
            let m = crate::simulation::starts::steady_motions(&make(w), tol, TRANSITION_STARTS);
            (!m.motions.is_empty()).then_some(m.motions.len())
        },
        |_, _| {},
    );
    for (t, m) in transitions.iter_mut().zip(motions.chunks(2)) {
        t.motions_at_bracket = [m[0], m[1]];
    }
    (transitions, failed)
}

/// The bisection and the local scan of [`locate_transitions`], on any presence function: from
/// each pair of neighbouring grid frequencies whose (steady) presence of a state differs, the
/// bracket is halved down to [`TRANSITION_TOLERANCE`] (stopping where a run fails), then
/// [`LOCAL_SCAN_POINTS`] frequencies [`TRANSITION_TOLERANCE`] apart around its midpoint are
/// run. `motions_at_bracket` is left empty.
pub fn locate_with(
    presence: impl Fn(f64) -> Presence + Sync,
    grid: &[(f64, Option<[bool; 4]>)],
) -> (Vec<Transition>, Vec<(f64, String)>) {
    let mut tasks = vec![];
    for pair in grid.windows(2) {
        let ((w_a, Some(va)), (w_b, Some(vb))) = (pair[0], pair[1]) else {
            continue;
        };
        for state in 0..4 {
            if va[state] != vb[state] {
                tasks.push((w_a, w_b, state, va[state]));
            }
        }
    }
    let results = parallel_map(
        &tasks,
        |&(mut lo, mut hi, state, present_below)| {
            let mut failed = None;
            while hi - lo > TRANSITION_TOLERANCE {
                let mid = 0.5 * (lo + hi);
                match presence(mid) {
                    Ok(v) if v[state] == present_below => lo = mid,
                    Ok(_) => hi = mid,
                    Err(why) => {
                        failed = Some((mid, why));
                        break;
                    }
                }
            }
            let omega = 0.5 * (lo + hi);
            let half = (LOCAL_SCAN_POINTS / 2) as f64;
            let scan = |k: usize| omega + (k as f64 - half) * TRANSITION_TOLERANCE;
            let present: Vec<Option<bool>> = (0..LOCAL_SCAN_POINTS)
                .map(|k| presence(scan(k)).ok().map(|v| v[state]))
                .collect();
            let flips: Vec<usize> = (0..LOCAL_SCAN_POINTS - 1)
                .filter(|&k| present[k] != present[k + 1])
                .collect();
            let local_flips = flips.len();
            let clean = local_flips == 1
                && scan(flips[0]) <= hi + 1e-12
                && lo <= scan(flips[0] + 1) + 1e-12;
            let t = Transition {
                motions_at_bracket: [None; 2],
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

#[cfg(test)]
mod tests {
    use super::*;

    /// A presence known in closed form: rear skid from pi (clean), both skid flickering every
    /// 1e-4 rad/s on (5.0, 5.0008) and present beyond, and no steady state on (7.00005, 7.00007)
    /// inside the bracket of the front's appearance at 7.
    fn presence(w: f64) -> Presence {
        if w > 7.000_05 && w < 7.000_07 {
            return Err("diverged".into());
        }
        let flicker = w > 5.0 && w < 5.0008 && ((w - 5.0) * 1e4).floor() as i64 % 2 == 0;
        Ok([
            true,
            w > std::f64::consts::PI,
            w > 7.0,
            w >= 5.0008 || flicker,
        ])
    }

    fn grid() -> Vec<(f64, Option<[bool; 4]>)> {
        (0..=16)
            .map(|i| 0.5 * i as f64)
            .map(|w| (w, presence(w).ok()))
            .collect()
    }

    #[test]
    fn a_clean_transition_is_bracketed_to_the_tolerance_around_its_frequency() {
        let (transitions, failed) = locate_with(presence, &grid());
        let rear = transitions.iter().find(|t| t.state == "rear_skid").unwrap();
        let pi = std::f64::consts::PI;
        assert!(rear.bracket[0] <= pi && pi <= rear.bracket[1], "{rear:?}");
        assert!(rear.bracket[1] - rear.bracket[0] <= TRANSITION_TOLERANCE);
        assert_eq!(rear.change, Change::Appears);
        assert!(
            rear.located && rear.clean && rear.local_flips == 1,
            "{rear:?}"
        );
        assert_eq!(failed.len(), 1, "{failed:?}");
    }

    #[test]
    fn a_flickering_state_is_not_clean_and_a_failed_run_is_named() {
        let (transitions, failed) = locate_with(presence, &grid());
        let both = transitions.iter().find(|t| t.state == "both_skid").unwrap();
        assert!(both.local_flips > 1 && !both.clean, "{both:?}");
        let front = transitions
            .iter()
            .find(|t| t.state == "front_skid")
            .unwrap();
        assert!(!front.located && !front.clean, "{front:?}");
        assert!(
            front.bracket[0] <= 7.0 && 7.0 <= front.bracket[1],
            "{front:?}"
        );
        let (w, why) = &failed[0];
        assert!(
            *w > 7.000_05 && *w < 7.000_07 && why == "diverged",
            "{failed:?}"
        );
    }
}
