//! Frequency sweeps of the steady periodic motion (Section 5.2) and what a sweep shows.
//!
//! Takes a model per frequency; gives one [`SweepRow`] per requested frequency (a failed or
//! unconverged run stays a row and says why), the frequencies at which the set of skid states
//! visited in the steady period changes, located by bisection on omega to
//! [`TRANSITION_TOLERANCE`] (not read off the grid), and the optimal frequencies inside the
//! practical range (converged rows with S > 0 and Delta theta < 360 deg), all in a
//! [`SweepSummary`].

pub(crate) mod summary;
mod transitions;

pub use summary::{
    GridSummary, Optima, Optimum, PRACTICAL_MAX_DELTA_THETA_DEG, SweepSummary, optima, practical,
};
pub use transitions::{
    Change, LOCAL_SCAN_POINTS, Presence, TRANSITION_STARTS, TRANSITION_TOLERANCE, Transition,
    locate_transitions, locate_with,
};

use super::hybrid::HybridModel;
use super::integrator::Tolerances;
use super::periodic::{self, MAX_PERIODS, PERIODIC_TOLERANCE, PeriodicReport};
use crate::parallel::parallel_map;

/// Frequencies min, min + step, ... up to max, never beyond it (max itself where the steps
/// reach it to within a millionth of a step), each rounded to the decimals that min and step
/// are written with (0.3 + 11 x 0.05 is 0.85, not 0.8500000000000001): the value simulated is
/// the value written.
pub fn frequencies(min: f64, max: f64, step: f64) -> Vec<f64> {
    let n = frequency_count(min, max, step) as usize - 1;
    let decimals = decimals_of(min).max(decimals_of(step));
    (0..=n)
        .map(|i| tidy(min + step * i as f64, decimals).min(max))
        .collect()
}

/// How many frequencies [`frequencies`] makes, as a float so that a typo in the step can be
/// refused before anything is allocated.
pub fn frequency_count(min: f64, max: f64, step: f64) -> f64 {
    ((max - min) / step + 1e-6).floor() + 1.0
}

/// `count` frequencies from min to max, both included, evenly spaced, each rounded to 12
/// significant digits.
pub fn frequencies_between(min: f64, max: f64, count: usize) -> Vec<f64> {
    if count == 1 {
        return vec![min];
    }
    (0..count)
        .map(|i| {
            let x = min + (max - min) * i as f64 / (count - 1) as f64;
            let decimals = 11 - x.abs().log10().floor() as i32;
            tidy(x, decimals.clamp(0, 15) as u32).clamp(min, max)
        })
        .collect()
}

/// The decimals of x's shortest round-trip form (15 if it needs an exponent or more).
fn decimals_of(x: f64) -> u32 {
    let text = format!("{x}");
    match text.split_once('.') {
        _ if text.contains('e') => 15,
        Some((_, fraction)) => (fraction.len() as u32).min(15),
        None => 0,
    }
}

/// x rounded to `decimals` decimals, written back as the nearest double.
fn tidy(x: f64, decimals: u32) -> f64 {
    format!("{x:.*}", decimals as usize).parse().unwrap_or(x)
}

/// One requested frequency and its periodic run, or the reason there is none.
#[derive(Clone, Debug)]
pub struct SweepRow {
    /// The values of the grid's other axes ([`GridAxis`]; empty for a sweep in omega alone).
    pub grid: Vec<f64>,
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
}

/// A grid axis of a sweep besides omega (`sweep --mu 0.1:0.6:0.05`): mu, eps or d.
#[derive(Clone, Debug, PartialEq)]
pub struct GridAxis {
    pub name: &'static str,
    pub unit: &'static str,
    pub values: Vec<f64>,
}

/// The order of a grid sweep's rows.
pub const GRID_ORDER: &str =
    "mu outermost, then eps, then d, omega innermost (each ranged axis's column before omega)";

/// The axes that may be ranged, in [`GRID_ORDER`], with their units.
pub const GRID_AXES: [(&str, &str); 3] = [("mu", "1"), ("eps", "rad"), ("d", "m")];

/// Every combination of the axes' values, in [`GRID_ORDER`] (one empty line without axes).
pub fn grid_lines(axes: &[GridAxis]) -> Vec<Vec<f64>> {
    let mut lines = vec![vec![]];
    for axis in axes {
        lines = lines
            .iter()
            .flat_map(|line| {
                axis.values.iter().map(move |&v| {
                    let mut l: Vec<f64> = line.clone();
                    l.push(v);
                    l
                })
            })
            .collect();
    }
    lines
}

/// The model at one grid line and frequency: `base` with the line's mu, eps and d.
pub fn model_at(
    vehicle: crate::simulation::noskid::Vehicle,
    friction: super::hybrid::Friction,
    axes: &[GridAxis],
    line: &[f64],
    omega: f64,
) -> HybridModel {
    let (mut vehicle, mut friction) = (vehicle, friction);
    vehicle.steering.omega = omega;
    for (axis, &value) in axes.iter().zip(line) {
        match axis.name {
            "mu" => friction.mu = value,
            "eps" => vehicle.steering.eps = value,
            "d" => friction.d = value,
            other => unreachable!("no grid axis {other}"),
        }
    }
    HybridModel::new(vehicle, friction)
}

/// What a sweep's summary reads of one grid frequency. A live [`SweepRow`] and a row read back
/// from a sweep's CSV (`twistcar merge`) give the same point, so a merged summary is the one the
/// whole sweep would have written.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepPoint {
    pub omega: f64,
    /// The steady motion's numbers; None where the run failed or did not converge.
    pub steady: Option<SteadyNumbers>,
    /// Why there is no steady motion (None where there is one).
    pub problem: Option<String>,
}

/// The numbers of a steady row that the summary uses.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteadyNumbers {
    /// Which skid states (no skid, rear, front, both) the steady period visits.
    pub visited: [bool; 4],
    pub distance_per_cycle: f64,
    pub mean_speed: f64,
    pub cot: f64,
    pub delta_theta_deg: f64,
}

impl SweepRow {
    pub fn point(&self) -> SweepPoint {
        SweepPoint {
            omega: self.omega,
            steady: self.steady().map(|r| SteadyNumbers {
                visited: visited(r),
                distance_per_cycle: r.distance_per_cycle,
                mean_speed: r.mean_speed,
                cot: r.cot,
                delta_theta_deg: r.delta_theta_deg,
            }),
            problem: self.problem(),
        }
    }
}

/// The rows' [`SweepPoint`]s.
pub fn points(rows: &[SweepRow]) -> Vec<SweepPoint> {
    rows.iter().map(SweepRow::point).collect()
}

pub(crate) fn not_converged_text() -> String {
    format!(
        "not periodic after {MAX_PERIODS} periods (tolerance {PERIODIC_TOLERANCE:e}); the numbers describe the last period run"
    )
}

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
    let (outcome, motions) = if seeded == 0 {
        let outcome = periodic::periodic(&model, tol)
            .map(|(report, _)| report)
            .map_err(|e| e.to_string());
        let motions = outcome.as_ref().ok().filter(|r| r.converged).map(|_| 1);
        (outcome, motions)
    } else {
        // the starts include rest: its run is the row's
        let m = crate::simulation::starts::steady_motions(&model, tol, seeded);
        let motions = (!m.motions.is_empty()).then_some(m.motions.len());
        (m.from_rest, motions)
    };
    SweepRow {
        grid: vec![],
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
    r.fraction.values().map(|x| x > 0.0)
}

#[cfg(test)]
mod frequency_tests {
    use super::*;

    #[test]
    fn frequencies_are_written_as_given_and_never_pass_the_end() {
        let f = frequencies(0.3, 8.5, 0.05);
        assert_eq!(f.len(), 165);
        assert_eq!(f[11], 0.85);
        assert_eq!(*f.last().unwrap(), 8.5);
        // an end between two steps is not passed
        assert_eq!(*frequencies(0.3, 8.53, 0.05).last().unwrap(), 8.5);
        assert_eq!(frequencies(1.0, 1.0, 0.1), vec![1.0]);
        assert_eq!(frequencies_between(0.5, 2.0, 4), vec![0.5, 1.0, 1.5, 2.0]);
        let h = frequencies_between(0.3, 8.5, 7);
        assert_eq!((h[0], h[6], h.len()), (0.3, 8.5, 7));
        assert!(h.windows(2).all(|w| w[1] > w[0]));
    }
}
