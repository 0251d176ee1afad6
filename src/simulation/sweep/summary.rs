//! What a sweep shows: the optimal frequencies of Fig 9 in the practical range and the summary
//! `sweep --summary` and `twistcar figures` write.

use super::transitions::{
    Change, TRANSITION_STARTS, TRANSITION_TOLERANCE, Transition, locate_transitions,
};
use super::{SteadyNumbers, SweepPoint};
use crate::simulation::hybrid::HybridModel;
use crate::simulation::integrator::Tolerances;
use crate::simulation::normal_forces::Variant;

/// The practical range of Section 5.2 excludes motions that turn a full revolution per cycle.
pub const PRACTICAL_MAX_DELTA_THETA_DEG: f64 = 360.0;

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
pub fn practical(row: &SweepPoint) -> bool {
    row.steady.is_some_and(|r| {
        r.distance_per_cycle > 0.0 && r.delta_theta_deg < PRACTICAL_MAX_DELTA_THETA_DEG
    })
}

pub fn optima(rows: &[SweepPoint]) -> Optima {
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
    let best = |score: &dyn Fn(&SteadyNumbers) -> f64, value: fn(&SteadyNumbers) -> f64| {
        rows.iter()
            .filter(|r| practical(r))
            .filter_map(|r| r.steady.map(|s| (r.omega, s)))
            .filter(|(_, r)| score(r).is_finite())
            .max_by(|a, b| score(&a.1).total_cmp(&score(&b.1)))
            .map(|(omega, r)| Optimum {
                omega,
                value: value(&r),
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
        rows: &[SweepPoint],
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
                .filter(|r| r.problem.is_some())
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
}

/// An optimum as {"omega": .., <quantity>: value}.
struct Named<'a>(&'static str, &'a Optimum);

impl serde::Serialize for Named<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(2))?;
        m.serialize_entry("omega", &self.1.omega)?;
        m.serialize_entry(self.0, &self.1.value)?;
        m.end()
    }
}

impl serde::Serialize for Optima {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut o = s.serialize_struct("Optima", 5)?;
        o.serialize_field("range", &self.range_text())?;
        o.serialize_field("range_intervals", &self.range)?;
        o.serialize_field("max_S", &self.max_s.as_ref().map(|m| Named("S", m)))?;
        o.serialize_field("max_v", &self.max_v.as_ref().map(|m| Named("v", m)))?;
        o.serialize_field("min_cot", &self.min_cot.as_ref().map(|m| Named("cot", m)))?;
        o.end()
    }
}

/// A frequency inside a bisection bracket whose run failed, and why.
#[derive(serde::Serialize)]
struct BisectionFailure<'a> {
    omega: f64,
    error: &'a str,
}

/// The summary as `sweep --summary` writes it, with the tolerance and starts of the bisection.
impl serde::Serialize for SweepSummary {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let failures: Vec<BisectionFailure> = self
            .bisection_failed
            .iter()
            .map(|(omega, error)| BisectionFailure {
                omega: *omega,
                error,
            })
            .collect();
        let mut o = s.serialize_struct("SweepSummary", 8)?;
        o.serialize_field("normal_forces", &self.normal_forces)?;
        o.serialize_field("rows", &self.rows)?;
        o.serialize_field("transition_tolerance", &TRANSITION_TOLERANCE)?;
        o.serialize_field("transition_starts", &TRANSITION_STARTS)?;
        o.serialize_field("transitions", &self.transitions)?;
        o.serialize_field("optima", &self.optima)?;
        o.serialize_field("failed", &self.failed)?;
        o.serialize_field("bisection_failed", &failures)?;
        o.end()
    }
}

/// The summaries of a grid sweep, one per line of its other axes' values ([`super::GRID_ORDER`]),
/// each along omega.
pub struct GridSummary {
    pub axes: Vec<&'static str>,
    pub lines: Vec<(Vec<f64>, SweepSummary)>,
}

impl serde::Serialize for GridSummary {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let lines: Vec<GridLine> = self
            .lines
            .iter()
            .map(|(at, summary)| GridLine {
                axes: &self.axes,
                at,
                summary,
            })
            .collect();
        let mut o = s.serialize_struct("GridSummary", 3)?;
        o.serialize_field("order", super::GRID_ORDER)?;
        o.serialize_field("axes", &self.axes)?;
        o.serialize_field("lines", &lines)?;
        o.end()
    }
}

/// One line of a grid summary: each ranged axis's value under its name (in name order), then
/// the line's summary.
struct GridLine<'a> {
    axes: &'a [&'static str],
    at: &'a [f64],
    summary: &'a SweepSummary,
}

impl serde::Serialize for GridLine<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut named: Vec<(&str, f64)> = self
            .axes
            .iter()
            .copied()
            .zip(self.at.iter().copied())
            .collect();
        named.sort_by_key(|(name, _)| *name);
        let mut m = s.serialize_map(Some(named.len() + 1))?;
        for (name, value) in named {
            m.serialize_entry(name, &value)?;
        }
        m.serialize_entry("summary", self.summary)?;
        m.end()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::simulation::periodic::{Fractions, PeriodicReport};
    use crate::simulation::sweep::SweepRow;

    /// A steady (or unconverged) row with the given numbers, for tests of what reads rows.
    pub(crate) fn row(
        omega: f64,
        s: f64,
        delta_theta_deg: f64,
        cot: f64,
        converged: bool,
    ) -> SweepRow {
        SweepRow {
            grid: vec![],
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
                grid: vec![],
                omega: 3.0,
                outcome: Err("failed".into()),
                starts: 1,
                motions: None,
            },
            row(3.5, 0.5, 50.0, f64::INFINITY, true),
        ];
        let o = optima(&crate::simulation::sweep::points(&rows));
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
    }
}
