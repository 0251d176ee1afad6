//! Frequency sweeps of the hybrid model's steady periodic motion (`twistcar sweep`, Section 5.2,
//! Figures 8 and 9): one row per grid point (omega, and mu, eps, d where they are ranged), run
//! on all cores, and the summary of what the sweep shows (skid-state transitions located by
//! bisection, optimal frequencies).
//!
//! ```
//! use twistcar::params::{Preset, Rolling};
//! use twistcar::results::sweep::{Summary, SweepRequest, run_sweep, summarise};
//! use twistcar::results::{Friction, Steering, Variant, Vehicle};
//!
//! let preset = Preset::RobotHybrid;
//! let vehicle = Vehicle {
//!     p: preset.physical().unwrap(),
//!     steering: Steering::from_input(&preset.input(), 2.0),
//!     rolling: Rolling::NONE,
//! };
//! let friction = Friction { mu: 0.4, d: 0.03, gravity: 9.81, normal_forces: Variant::Vector };
//! let request = SweepRequest::along_omega(vehicle, friction, vec![2.0, 2.5, 3.0]);
//! let points = request.points();
//! let rows = run_sweep(&request, &points, |_| {});
//! assert_eq!(rows.len(), 3);
//! assert!(rows.iter().all(|r| r.steady().is_some()));
//! let indexed: Vec<_> = points.iter().zip(&rows).map(|(p, r)| (p.0, r.point())).collect();
//! // along omega alone the summary is one, over the three rows
//! let summary = summarise(&request, &indexed);
//! assert!(matches!(summary, Summary::AlongOmega(s) if s.rows == 3 && s.failed.is_empty()));
//! ```

use crate::simulation::hybrid::{Friction, HybridModel};
use crate::simulation::integrator::Tolerances;
use crate::simulation::noskid::Vehicle;
use crate::simulation::periodic::TOLERANCES;
use crate::simulation::sweep::{self, GridSummary};

pub use crate::simulation::sweep::{
    Change, GRID_AXES, GRID_ORDER, GridAxis, Optima, SweepPoint, SweepRow, SweepSummary,
    frequencies, frequencies_between, frequency_count, grid_lines,
};

/// The optimal frequencies of `rows` inside the practical range (converged, S > 0, Delta theta
/// below 360 deg): what a sweep's plot marks.
pub fn optima(rows: &[SweepRow]) -> Optima {
    crate::simulation::sweep::optima(&crate::simulation::sweep::points(rows))
}

/// A sweep: the vehicle (its omega replaced at each frequency) and friction, the frequencies,
/// the ranged axes among mu, eps, d with every combination of their values (`lines`, in
/// [`GRID_ORDER`]; one empty line for a sweep in omega alone), and the seeded starts besides
/// rest at each point.
#[derive(Clone, Debug)]
pub struct SweepRequest {
    pub vehicle: Vehicle,
    pub friction: Friction,
    pub frequencies: Vec<f64>,
    pub axes: Vec<GridAxis>,
    pub lines: Vec<Vec<f64>>,
    pub starts: usize,
    /// The integrator's tolerances of every run, the bisections' included.
    pub tolerances: Tolerances,
}

/// A sweep's summary: one along omega, or one per line of a grid.
#[derive(serde::Serialize)]
#[serde(untagged)]
pub enum Summary {
    AlongOmega(SweepSummary),
    Grid(GridSummary),
}

impl SweepRequest {
    /// A sweep in omega alone, from rest only.
    pub fn along_omega(vehicle: Vehicle, friction: Friction, frequencies: Vec<f64>) -> Self {
        SweepRequest {
            vehicle,
            friction,
            frequencies,
            axes: vec![],
            lines: vec![vec![]],
            starts: 0,
            tolerances: TOLERANCES,
        }
    }

    /// The grid's points in [`GRID_ORDER`]: (index of the line of the other axes' values,
    /// omega). A shard runs a contiguous block of them.
    pub fn points(&self) -> Vec<(usize, f64)> {
        (0..self.lines.len())
            .flat_map(|line| self.frequencies.iter().map(move |&w| (line, w)))
            .collect()
    }

    fn model_at(&self, line: usize, omega: f64) -> HybridModel {
        sweep::model_at(
            self.vehicle,
            self.friction,
            &self.axes,
            &self.lines[line],
            omega,
        )
    }
}

/// (line index, item) pairs in [`SweepRequest::points`]'s order, cut into the runs of one line
/// each: (line index, its run).
fn by_line<T>(items: &[(usize, T)]) -> impl Iterator<Item = (usize, &[(usize, T)])> {
    items.chunk_by(|a, b| a.0 == b.0).map(|run| (run[0].0, run))
}

/// The rows of `points` (a block of [`SweepRequest::points`]), one parallel sweep in omega per
/// line of the other axes' values; `progress` gets the count of points done.
pub fn run_sweep(
    request: &SweepRequest,
    points: &[(usize, f64)],
    progress: impl Fn(usize) + Sync,
) -> Vec<SweepRow> {
    let mut rows = vec![];
    for (line, run) in by_line(points) {
        let omegas: Vec<f64> = run.iter().map(|p| p.1).collect();
        let done = rows.len();
        let make = |omega: f64| request.model_at(line, omega);
        let mut on_line =
            sweep::sweep(make, &omegas, request.tolerances, request.starts, |k, _| {
                progress(done + k)
            });
        for r in &mut on_line {
            r.grid = request.lines[line].clone();
        }
        rows.extend(on_line);
    }
    rows
}

/// The summary of `points` (line index, point): the skid-state transitions, each located by
/// bisection between grid points (new runs), and the optimal frequencies.
pub fn summarise(request: &SweepRequest, points: &[(usize, SweepPoint)]) -> Summary {
    let along = |line: usize, run: &[(usize, SweepPoint)]| {
        let on_line: Vec<SweepPoint> = run.iter().map(|p| p.1.clone()).collect();
        SweepSummary::new(
            |omega: f64| request.model_at(line, omega),
            &on_line,
            request.tolerances,
            request.friction.normal_forces,
        )
    };
    if request.axes.is_empty() {
        Summary::AlongOmega(along(0, points))
    } else {
        Summary::Grid(GridSummary {
            axes: request.axes.iter().map(|a| a.name).collect(),
            lines: by_line(points)
                .map(|(line, run)| (request.lines[line].clone(), along(line, run)))
                .collect(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::{Preset, Rolling};
    use crate::simulation::normal_forces::Variant;
    use std::sync::Mutex;

    /// Over a grid of two lines the progress counts every point once: 1 to 4, whatever order
    /// the parallel runs finish in.
    #[test]
    fn progress_counts_each_point_of_the_grid_once() {
        let preset = Preset::RobotHybrid;
        let vehicle = Vehicle {
            p: preset.physical().unwrap(),
            steering: crate::simulation::input::Steering::from_input(&preset.input(), 2.0),
            rolling: Rolling::NONE,
        };
        let friction = Friction {
            mu: 0.4,
            d: 0.03,
            gravity: 9.81,
            normal_forces: Variant::Vector,
        };
        let request = SweepRequest {
            axes: vec![GridAxis {
                name: "mu",
                unit: "1",
                values: vec![0.4, 0.5],
            }],
            lines: vec![vec![0.4], vec![0.5]],
            ..SweepRequest::along_omega(vehicle, friction, vec![2.0, 2.5])
        };
        let seen = Mutex::new(vec![]);
        let rows = run_sweep(&request, &request.points(), |k| {
            seen.lock().unwrap().push(k)
        });
        assert_eq!(rows.len(), 4);
        let mut seen = seen.into_inner().unwrap();
        seen.sort_unstable();
        assert_eq!(seen, [1, 2, 3, 4]);
    }
}
