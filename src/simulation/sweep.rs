//! Frequency sweeps of the steady periodic motion (Section 5.2) and what a sweep shows.
//!
//! Takes a model per frequency; gives one [`SweepRow`] per requested frequency (a failed or
//! unconverged run stays a row and says why), the frequencies at which the set of skid states
//! visited in the steady period changes, located by bisection on omega to
//! [`TRANSITION_TOLERANCE`] (not read off the grid), and the optimal frequencies inside the
//! practical range (converged rows with S > 0 and Delta theta < 360 deg), all in a
//! [`SweepSummary`].

use super::hybrid::{HybridModel, MODE_NAMES};
use super::integrator::Tolerances;
use super::normal_forces::Variant;
use super::periodic::{self, MAX_PERIODS, PERIODIC_TOLERANCE, PeriodicReport};
use crate::parallel::parallel_map;

/// Width of the omega bracket (rad/s) to which a skid-state transition is located.
pub const TRANSITION_TOLERANCE: f64 = 1e-4;

/// The practical range of Section 5.2 excludes motions that turn a full revolution per cycle.
pub const PRACTICAL_MAX_DELTA_THETA_DEG: f64 = 360.0;

/// Frequencies min, min + step, ... up to max (inclusive within half a step).
pub fn frequencies(min: f64, max: f64, step: f64) -> Vec<f64> {
    let n = ((max - min) / step + 0.5).floor() as usize;
    (0..=n).map(|i| min + step * i as f64).collect()
}

/// One requested frequency and its periodic run, or the reason there is none.
#[derive(Clone, Debug)]
pub struct SweepRow {
    pub omega: f64,
    /// The run from rest.
    pub outcome: Result<PeriodicReport, String>,
    /// Starts run at this frequency (1: rest only) and the distinct steady motions they reach
    /// ([`crate::simulation::starts`]); None where no start converged.
    pub starts: usize,
    pub motions: Option<usize>,
}

impl SweepRow {
    /// The steady periodic motion, if the run reached one.
    pub fn steady(&self) -> Option<&PeriodicReport> {
        self.outcome.as_ref().ok().filter(|r| r.converged)
    }

    /// Why this row has no steady state (`None` if it has one).
    pub fn problem(&self) -> Option<String> {
        match &self.outcome {
            Err(e) => Some(e.clone()),
            Ok(r) if !r.converged => Some(not_converged_text()),
            Ok(_) => None,
        }
    }

    pub fn csv(&self) -> String {
        let error = self
            .problem()
            .map(|e| format!("\"{}\"", e.replace('"', "'")))
            .unwrap_or_default();
        match &self.outcome {
            Ok(r) => crate::csv_row!(
                r.omega,
                r.psi,
                r.fraction.no_skid,
                r.fraction.rear_skid,
                r.fraction.front_skid,
                r.fraction.both_skid,
                r.delta_theta_deg,
                r.distance_per_cycle,
                r.mean_speed,
                r.work_per_cycle,
                r.cot,
                r.periods_to_converge,
                r.converged,
                r.lifted_fraction,
                r.energy_residual,
                r.friction_ratio[0],
                r.friction_ratio[1],
                self.starts,
                self.motions,
                error
            ),
            Err(_) => format!(
                "{},,,,,,,,,,,,false,,,,,{},{error}",
                crate::csv_row!(self.omega),
                crate::csv_row!(self.starts, self.motions)
            ),
        }
    }
}

fn not_converged_text() -> String {
    format!(
        "not periodic after {MAX_PERIODS} periods (tolerance {PERIODIC_TOLERANCE:e}); the numbers describe the last period run"
    )
}

/// The columns of [`CSV_HEADER`] with their units.
pub const CSV_COLUMNS: [(&str, &str); 20] = [
    ("omega", "rad/s"),
    ("psi", "1 (l1 omega^2 / (mu g))"),
    ("no_skid", "1 (fraction of the period)"),
    ("rear_skid", "1 (fraction of the period)"),
    ("front_skid", "1 (fraction of the period)"),
    ("both_skid", "1 (fraction of the period)"),
    ("delta_theta_deg", "deg (Delta theta of Section 5)"),
    ("S", "m (displacement per cycle)"),
    ("v", "m/s (S / period)"),
    ("W", "J (input work per cycle)"),
    ("cot", "J/m (W / |S|)"),
    ("periods_to_converge", "periods (empty if not converged)"),
    ("converged", "true/false"),
    (
        "lifted_fraction",
        "1 (fraction of the period with a negative rear normal force, flat model; depends on phi only)",
    ),
    (
        "energy_residual",
        "1 (|W - dT - D| relative to the largest of |W|, |dT|, D)",
    ),
    (
        "rear_friction_ratio",
        "1 (largest |lambda1| / (mu N1) while the rear axle sticks in the steady period; empty if it never does)",
    ),
    (
        "front_friction_ratio",
        "1 (largest |lambda2| / (mu N2) while the front axle sticks in the steady period; empty if it never does)",
    ),
    (
        "starts",
        "runs (from rest, and from the seeded initial velocities of --starts)",
    ),
    (
        "motions",
        "distinct steady motions the starts reach (skid-state sequence and S); empty if none converged",
    ),
    ("error", "text (why the row has no numbers, or empty)"),
];

pub const CSV_HEADER: &str = "omega,psi,no_skid,rear_skid,front_skid,both_skid,delta_theta_deg,S,v,W,cot,periods_to_converge,converged,lifted_fraction,energy_residual,rear_friction_ratio,front_friction_ratio,starts,motions,error";

/// The periodic run from rest at one frequency, as a row.
pub fn run_one(
    make: &(impl Fn(f64) -> HybridModel + Sync),
    omega: f64,
    tol: Tolerances,
) -> SweepRow {
    run_with_starts(make, omega, tol, 0)
}

/// As [`run_one`], with `seeded` more starts from seeded initial velocities counted in the
/// row's `motions`.
pub fn run_with_starts(
    make: &(impl Fn(f64) -> HybridModel + Sync),
    omega: f64,
    tol: Tolerances,
    seeded: usize,
) -> SweepRow {
    let model = make(omega);
    let outcome = periodic::periodic(&model, tol)
        .map(|(report, _)| report)
        .map_err(|e| e.to_string());
    let motions = if seeded == 0 {
        outcome.as_ref().ok().filter(|r| r.converged).map(|_| 1)
    } else {
        let m = crate::simulation::starts::steady_motions(&model, tol, seeded);
        (!m.motions.is_empty()).then_some(m.motions.len())
    };
    SweepRow {
        omega,
        outcome,
        starts: seeded + 1,
        motions,
    }
}

/// Runs `periodic` for each frequency on all cores (from rest and `seeded` seeded starts);
/// every frequency gives a row.
pub fn sweep(
    make: impl Fn(f64) -> HybridModel + Sync,
    omegas: &[f64],
    tol: Tolerances,
    seeded: usize,
    progress: impl Fn(usize, usize) + Sync,
) -> Vec<SweepRow> {
    parallel_map(
        omegas,
        |&w| run_with_starts(&make, w, tol, seeded),
        progress,
    )
}

/// Which skid states (no skid, rear, front, both) the steady period visits.
pub fn visited(r: &PeriodicReport) -> [bool; 4] {
    let f = &r.fraction;
    [f.no_skid, f.rear_skid, f.front_skid, f.both_skid].map(|x| x > 0.0)
}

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

/// The frequency that maximises `score` among `rows`, with its value.
#[derive(Clone, Copy, Debug)]
pub struct Optimum {
    pub omega: f64,
    pub value: f64,
}

/// The optimal frequencies of Fig 9 inside the practical range.
#[derive(Clone, Debug)]
pub struct Optima {
    /// The practical range as intervals of grid frequencies.
    pub range: Vec<[f64; 2]>,
    pub max_s: Option<Optimum>,
    pub max_v: Option<Optimum>,
    pub min_cot: Option<Optimum>,
}

/// Whether a row lies in the practical range: converged, S > 0, Delta theta < 360 deg.
pub fn practical(row: &SweepRow) -> bool {
    row.steady().is_some_and(|r| {
        r.distance_per_cycle > 0.0 && r.delta_theta_deg < PRACTICAL_MAX_DELTA_THETA_DEG
    })
}

pub fn optima(rows: &[SweepRow]) -> Optima {
    let mut range: Vec<[f64; 2]> = vec![];
    let mut previous_in = false;
    for row in rows {
        let inside = practical(row);
        match (inside, previous_in, range.last_mut()) {
            (true, true, Some(last)) => last[1] = row.omega,
            (true, _, _) => range.push([row.omega, row.omega]),
            _ => {}
        }
        previous_in = inside;
    }
    let best = |score: &dyn Fn(&PeriodicReport) -> f64, value: fn(&PeriodicReport) -> f64| {
        rows.iter()
            .filter(|r| practical(r))
            .filter_map(|r| r.steady())
            .filter(|r| score(r).is_finite())
            .max_by(|a, b| score(a).total_cmp(&score(b)))
            .map(|r| Optimum {
                omega: r.omega,
                value: value(r),
            })
    };
    Optima {
        range,
        max_s: best(&|r| r.distance_per_cycle, |r| r.distance_per_cycle),
        max_v: best(&|r| r.mean_speed, |r| r.mean_speed),
        min_cot: best(&|r| -r.cot, |r| r.cot),
    }
}

impl Optima {
    pub fn range_text(&self) -> String {
        if self.range.is_empty() {
            return "empty: no converged row has S > 0 and Delta theta < 360 deg".into();
        }
        let parts: Vec<String> = self
            .range
            .iter()
            .map(|[a, b]| format!("[{a:.2}, {b:.2}]"))
            .collect();
        format!(
            "omega in {} rad/s (converged rows with S > 0 and Delta theta < {PRACTICAL_MAX_DELTA_THETA_DEG} deg)",
            parts.join(" U ")
        )
    }
}

/// What a sweep shows, as `sweep --summary` and `twistcar figures` write it.
#[derive(Clone, Debug)]
pub struct SweepSummary {
    pub normal_forces: Variant,
    pub rows: usize,
    pub transitions: Vec<Transition>,
    pub optima: Optima,
    /// Grid frequencies whose run failed or did not converge.
    pub failed: Vec<f64>,
    /// Frequencies inside a bisection bracket whose run failed or did not converge, and why.
    pub bisection_failed: Vec<(f64, String)>,
}

impl SweepSummary {
    pub fn new(
        make: impl Fn(f64) -> HybridModel + Sync,
        rows: &[SweepRow],
        tol: Tolerances,
        normal_forces: Variant,
    ) -> Self {
        let (transitions, bisection_failed) = locate_transitions(make, rows, tol);
        SweepSummary {
            normal_forces,
            rows: rows.len(),
            transitions,
            optima: optima(rows),
            failed: rows
                .iter()
                .filter(|r| r.problem().is_some())
                .map(|r| r.omega)
                .collect(),
            bisection_failed,
        }
    }

    /// The first located frequency at which `state` makes `change`.
    pub fn first(&self, state: &str, change: Change) -> Option<&Transition> {
        self.transitions
            .iter()
            .find(|t| t.state == state && t.change == change)
    }

    pub fn to_json(&self) -> serde_json::Value {
        let optimum = |o: &Option<Optimum>, key: &str| match o {
            Some(o) => serde_json::json!({"omega": o.omega, key: o.value}),
            None => serde_json::Value::Null,
        };
        serde_json::json!({
            "normal_forces": self.normal_forces,
            "rows": self.rows,
            "transition_tolerance": TRANSITION_TOLERANCE,
            "transition_starts": TRANSITION_STARTS,
            "transitions": self.transitions,
            "optima": {
                "range": self.optima.range_text(),
                "range_intervals": self.optima.range,
                "max_S": optimum(&self.optima.max_s, "S"),
                "max_v": optimum(&self.optima.max_v, "v"),
                "min_cot": optimum(&self.optima.min_cot, "cot"),
            },
            "failed": self.failed,
            "bisection_failed": self
                .bisection_failed
                .iter()
                .map(|(omega, error)| serde_json::json!({"omega": omega, "error": error}))
                .collect::<Vec<_>>(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simulation::periodic::Fractions;

    fn row(omega: f64, s: f64, delta_theta_deg: f64, cot: f64, converged: bool) -> SweepRow {
        SweepRow {
            omega,
            outcome: Ok(PeriodicReport {
                omega,
                psi: 0.0,
                fraction: Fractions {
                    no_skid: 1.0,
                    rear_skid: 0.0,
                    front_skid: 0.0,
                    both_skid: 0.0,
                },
                delta_theta_deg,
                distance_per_cycle: s,
                mean_speed: s / omega,
                work_per_cycle: cot * s.abs(),
                cot,
                periods_to_converge: converged.then_some(10),
                converged,
                energy_residual: 0.0,
                antisymmetry_residual: 0.0,
                lifted_fraction: 0.0,
                dissipation: 0.0,
                events: 0,
                friction_ratio: [Some(0.5), None],
            }),
            starts: 1,
            motions: converged.then_some(1),
        }
    }

    #[test]
    fn optima_lie_in_the_practical_range_only() {
        let rows = vec![
            row(0.5, 3.0, 400.0, 0.1, true),  // a full turn per cycle: outside
            row(1.0, -2.0, 100.0, 0.2, true), // S < 0: outside, though its W/|S| is lowest
            row(1.5, 1.0, 100.0, 5.0, true),
            row(2.0, 1.5, 90.0, 4.0, true),
            row(2.5, 9.0, 80.0, 0.01, false), // not converged: outside
            SweepRow {
                omega: 3.0,
                outcome: Err("failed".into()),
                starts: 1,
                motions: None,
            },
            row(3.5, 0.5, 50.0, f64::INFINITY, true),
        ];
        let o = optima(&rows);
        assert_eq!(o.range, vec![[1.5, 2.0], [3.5, 3.5]]);
        assert_eq!(o.max_s.unwrap().omega, 2.0);
        assert_eq!(o.min_cot.unwrap().omega, 2.0);
        assert_eq!(o.min_cot.unwrap().value, 4.0);
        let problems: Vec<f64> = rows
            .iter()
            .filter(|r| r.problem().is_some())
            .map(|r| r.omega)
            .collect();
        assert_eq!(problems, vec![2.5, 3.0]);
        // every row stays in the CSV, failures with their reason and no numbers
        assert!(rows[5].csv().starts_with("3.0,,,,") && rows[5].csv().ends_with(",1,,\"failed\""));
        assert!(rows[4].csv().contains(",,false,") && rows[4].csv().contains("not periodic"));
        assert!(rows[4].csv().contains(",0.5,,1,,\""), "{}", rows[4].csv());
    }
}
