//! The column specifications of every CSV the toolkit writes: each [`Table`] gives a file's
//! header, its rows and its sidecar's units from one list, so they cannot drift apart.

pub mod figures;
mod maps;

pub use maps::*;

use crate::asymptotics::reversal::MapSpec;
use crate::csv::{Table, quoted};
use crate::simulation::noskid::Sample;
use crate::simulation::periodic::PeriodicReport;
use crate::simulation::sweep::{GridAxis, SteadyNumbers, SweepPoint, SweepRow};

/// A no-skid or hybrid run's samples (`twistcar simulate`).
pub fn samples<'a>() -> Table<'a, Sample> {
    Table::new()
        .column("t", "s", |s: &Sample| s.t)
        .column(
            "c1_x",
            "m (x of link 1's centre of mass c1)",
            |s: &Sample| s.x,
        )
        .column(
            "c1_y",
            "m (y of link 1's centre of mass c1)",
            |s: &Sample| s.y,
        )
        .column("theta", "rad", |s: &Sample| s.theta)
        .column("phi", "rad", |s: &Sample| s.phi)
        .column("v1", "m/s (rear-axle forward speed)", |s: &Sample| s.v1)
        .column("sigma1", "m/s (rear axle's skid velocity)", |s: &Sample| {
            s.sigma[0]
        })
        .column(
            "sigma2",
            "m/s (front axle's skid velocity)",
            |s: &Sample| s.sigma[1],
        )
        .column("lambda1", "N (rear axle's lateral force)", |s: &Sample| {
            s.lambda[0]
        })
        .column("lambda2", "N (front axle's lateral force)", |s: &Sample| {
            s.lambda[1]
        })
        .column(
            "residual",
            "m/s (largest |sigma| of the sticking axles)",
            |s: &Sample| s.residual,
        )
}

use crate::results::run::HybridSample;

fn hybrid_sample(h: &HybridSample) -> &crate::simulation::noskid::Sample {
    &h.sample
}

/// [`samples`] with the skid state, the normal forces and the steering torque.
pub fn hybrid_samples<'a>() -> Table<'a, HybridSample> {
    let mut t: Table<'a, HybridSample> = Table::new();
    for c in samples().into_columns() {
        t.push_field(c, hybrid_sample);
    }
    t.column("mode", "skid state", |h: &HybridSample| h.mode)
        .column("N1", "N (rear normal force)", |h: &HybridSample| {
            h.normals[0]
        })
        .column("N2", "N (front normal force)", |h: &HybridSample| {
            h.normals[1]
        })
        .column("tau", "N m (steering torque)", |h: &HybridSample| h.tau)
}

/// One row per swept frequency (`twistcar sweep`, Figures 8 and 9); a failed row keeps its
/// frequency, its starts and its reason.
pub fn sweep<'a>() -> Table<'a, SweepRow> {
    const FRACTION: &str = "1 (fraction of the period)";
    let mut t = Table::new().column("omega", "rad/s", |r: &SweepRow| r.omega);
    let mut of_run = |name: &str, unit: &str, value: fn(&PeriodicReport) -> String| {
        t.push(name, unit, move |r: &SweepRow| {
            r.outcome.as_ref().map(value).unwrap_or_default()
        });
    };
    use crate::csv::CsvField;
    of_run("psi", "1 (l1 omega^2 / (mu g))", |r| r.psi.csv_field());
    of_run("no_skid", FRACTION, |r| r.fraction.no_skid.csv_field());
    of_run("rear_skid", FRACTION, |r| r.fraction.rear_skid.csv_field());
    of_run("front_skid", FRACTION, |r| {
        r.fraction.front_skid.csv_field()
    });
    of_run("both_skid", FRACTION, |r| r.fraction.both_skid.csv_field());
    of_run("delta_theta_deg", "deg (Delta theta of Section 5)", |r| {
        r.delta_theta_deg.csv_field()
    });
    of_run("S", "m (displacement per cycle)", |r| {
        r.distance_per_cycle.csv_field()
    });
    of_run("v", "m/s (S / period)", |r| r.mean_speed.csv_field());
    of_run("W", "J (input work per cycle)", |r| {
        r.work_per_cycle.csv_field()
    });
    of_run("cot", "J/m (W / |S|)", |r| r.cot.csv_field());
    of_run(
        "periods_to_converge",
        "periods (empty if not converged)",
        |r| r.periods_to_converge.csv_field(),
    );
    t.push("converged", "true/false", |r: &SweepRow| {
        r.outcome.as_ref().is_ok_and(|r| r.converged)
    });
    let mut of_run = |name: &str, unit: &str, value: fn(&PeriodicReport) -> String| {
        t.push(name, unit, move |r: &SweepRow| {
            r.outcome.as_ref().map(value).unwrap_or_default()
        });
    };
    of_run(
        "lifted_fraction",
        "1 (fraction of the period with a negative rear normal force, flat model; depends on phi only)",
        |r| r.lifted_fraction.csv_field(),
    );
    of_run(
        "energy_residual",
        "1 (|W - dT - D| relative to the largest of |W|, |dT|, D)",
        |r| r.energy_residual.csv_field(),
    );
    of_run(
        "rear_friction_ratio",
        "1 (largest |lambda1| / (mu N1) while the rear axle sticks in the steady period; empty if it never does)",
        |r| r.friction_ratio[0].csv_field(),
    );
    of_run(
        "front_friction_ratio",
        "1 (largest |lambda2| / (mu N2) while the front axle sticks in the steady period; empty if it never does)",
        |r| r.friction_ratio[1].csv_field(),
    );
    t.column(
        "starts",
        "runs (from rest, and from the seeded initial velocities of --starts)",
        |r: &SweepRow| r.starts,
    )
    .column(
        "motions",
        "distinct steady motions the starts reach (skid-state sequence and S); empty if none converged",
        |r: &SweepRow| r.motions,
    )
    .column(
        "error",
        "text (why the row has no numbers, or empty)",
        |r: &SweepRow| quoted(r.problem().as_deref()),
    )
}

/// A branch of `twistcar continue`: one row per point, with the parameter's name and unit.
pub fn branch<'a>(
    parameter: crate::simulation::continuation::Parameter,
) -> Table<'a, crate::simulation::continuation::BranchPoint> {
    use crate::simulation::continuation::BranchPoint;
    const FRACTION: &str = "1 (fraction of the period)";
    let mut t = Table::new()
        .column(parameter.name(), parameter.unit(), |p: &BranchPoint| {
            p.parameter
        })
        .column("S", "m (displacement per cycle)", |p: &BranchPoint| {
            p.distance_per_cycle
        })
        .column(
            "delta_theta_deg",
            "deg (Delta theta of Section 5)",
            |p: &BranchPoint| p.delta_theta_deg,
        )
        .column("no_skid", FRACTION, |p: &BranchPoint| p.fraction.no_skid)
        .column("rear_skid", FRACTION, |p: &BranchPoint| {
            p.fraction.rear_skid
        })
        .column("front_skid", FRACTION, |p: &BranchPoint| {
            p.fraction.front_skid
        })
        .column("both_skid", FRACTION, |p: &BranchPoint| {
            p.fraction.both_skid
        })
        .column(
            "stability",
            "stable/unstable/neutral (largest Floquet multiplier modulus below, above or within 1e-6 of 1)",
            |p: &BranchPoint| p.stability.verdict.name(),
        )
        .column(
            "largest_modulus",
            "1 (largest modulus of the Floquet multipliers of the map (v_x, v_y, theta') over one period)",
            |p: &BranchPoint| p.stability.largest_modulus,
        );
    for k in 0..3 {
        let m = move |p: &BranchPoint| p.stability.multipliers.get(k).copied();
        t.push(
            format!("multiplier{}_re", k + 1),
            "1 (Floquet multiplier, by decreasing modulus; empty where the section has fewer free directions)",
            move |p: &BranchPoint| m(p).map(|m| m.re),
        );
        t.push(
            format!("multiplier{}_im", k + 1),
            "1",
            move |p: &BranchPoint| m(p).map(|m| m.im),
        );
    }
    t.column(
        "collapsed",
        "directions removed by an axle sticking at t = 0 (multiplier 0 each)",
        |p: &BranchPoint| p.stability.collapsed,
    )
    .column(
        "residual",
        "1 (max |P(z) - z| relative to the velocity scale)",
        |p: &BranchPoint| p.residual,
    )
    .column(
        "sequence",
        "text (the skid states of the period in order from t = 0, slip directions in brackets)",
        |p: &BranchPoint| quoted(Some(p.sequence.as_str())),
    )
}

/// A [`MeanAccelerationCurve`](crate::results::curve::MeanAccelerationCurve) by row index
/// (`meanacc --plot`, `reversal --plot`): eps, exact, then one column per series order.
pub fn mean_acceleration_curve(
    curve: &crate::results::curve::MeanAccelerationCurve,
) -> Table<'_, usize> {
    const UNIT: &str = "l1 omega^2 (mean acceleration, nondimensional)";
    let mut table = Table::new()
        .column("eps", "rad", |&i: &usize| curve.eps[i])
        .column("exact", UNIT, |&i: &usize| curve.exact[i]);
    for (k, (order, _)) in curve.series.iter().enumerate() {
        table = table.column(format!("order{order}"), UNIT, move |&i: &usize| {
            curve.series[k].1[i]
        });
    }
    table
}

/// [`sweep`] with a column for each grid axis before omega (none for a sweep in omega alone).
pub fn sweep_on<'a>(axes: &[GridAxis]) -> Table<'a, SweepRow> {
    let mut t = Table::new();
    for (i, axis) in axes.iter().enumerate() {
        t.push(axis.name, axis.unit, move |r: &SweepRow| r.grid[i]);
    }
    for c in sweep().into_columns() {
        t.push_field(c, |r| r);
    }
    t
}

/// One row of a CSV these tables wrote, read back by column name (`twistcar merge`). Numbers
/// read back exactly: they are written in the shortest form that does.
struct ReadRow<'a> {
    header: &'a [String],
    fields: Vec<String>,
}

impl<'a> ReadRow<'a> {
    fn new(header: &'a [String], line: &str) -> Result<Self, String> {
        let fields = crate::csv::fields(line);
        if fields.len() != header.len() {
            return Err(format!(
                "{} fields, the header has {}",
                fields.len(),
                header.len()
            ));
        }
        Ok(Self { header, fields })
    }

    fn text(&self, name: &str) -> Result<&str, String> {
        self.header
            .iter()
            .position(|h| h == name)
            .map(|i| self.fields[i].as_str())
            .ok_or_else(|| format!("no column `{name}`"))
    }

    fn number(&self, name: &str) -> Result<f64, String> {
        let text = self.text(name)?;
        text.parse()
            .map_err(|_| format!("column `{name}`: `{text}` is not a number"))
    }

    /// (x, y, a2, a4) of a map's row ([`map_axes`]).
    fn map_axes(&self, spec: &MapSpec) -> Result<(f64, f64, f64, f64), String> {
        Ok((
            self.number(spec.x.name())?,
            self.number(spec.y.name())?,
            self.number("a2")?,
            self.number("a4")?,
        ))
    }
}

/// A row of [`sweep`]'s CSV read back as the summary's [`SweepPoint`], so that a merged
/// summary equals the whole sweep's.
pub fn sweep_point(header: &[String], line: &str) -> Result<SweepPoint, String> {
    let row = ReadRow::new(header, line)?;
    let problem = Some(row.text("error")?.to_string()).filter(|e| !e.is_empty());
    let steady = if row.text("converged")? == "true" && problem.is_none() {
        Some(SteadyNumbers {
            visited: [
                row.number("no_skid")? > 0.0,
                row.number("rear_skid")? > 0.0,
                row.number("front_skid")? > 0.0,
                row.number("both_skid")? > 0.0,
            ],
            distance_per_cycle: row.number("S")?,
            mean_speed: row.number("v")?,
            cot: row.number("cot")?,
            delta_theta_deg: row.number("delta_theta_deg")?,
        })
    } else {
        None
    };
    Ok(SweepPoint {
        omega: row.number("omega")?,
        steady,
        problem,
    })
}

/// One period of the steady motion with rolling resistance (`twistcar steady --csv`): a row per
/// quadrature node, (t, v_p, v1) nondimensional and in SI.
pub struct SteadyNode {
    pub t: f64,
    pub v: f64,
    pub v1: f64,
    pub omega: f64,
    pub speed_unit: f64,
}

pub fn steady_period<'a>() -> Table<'a, SteadyNode> {
    Table::new()
        .column("t", "s", |n: &SteadyNode| n.t / n.omega)
        .column("v", "l1 omega (eq 13's v)", |n: &SteadyNode| n.v)
        .column("v1", "m/s (rear-axle forward speed)", |n: &SteadyNode| {
            n.v1 * n.speed_unit
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every row stays in the CSV: a failed one with its frequency, its starts and its reason
    /// and no numbers, an unconverged one with its numbers, `converged` false and the reason.
    #[test]
    fn failed_and_unconverged_sweep_rows_keep_their_place_and_reason() {
        let table = sweep();
        let failed = SweepRow {
            grid: vec![],
            omega: 3.0,
            outcome: Err("failed, \"singular\"".into()),
            starts: 1,
            motions: None,
        };
        // omega, then psi .. periods_to_converge empty (11 fields), then converged
        let empty = ",".repeat(12);
        assert_eq!(
            table.row(&failed),
            format!("3.0{empty}false,,,,,1,,\"failed, 'singular'\"")
        );
        let unconverged =
            crate::simulation::sweep::summary::tests::row(2.5, 9.0, 80.0, 0.01, false);
        let line = table.row(&unconverged);
        let fields: Vec<&str> = line.splitn(table.columns().len(), ',').collect();
        let field = |name: &str| {
            let i = table.columns().iter().position(|c| c.name == name).unwrap();
            fields[i]
        };
        assert_eq!(
            (field("omega"), field("S"), field("converged")),
            ("2.5", "9.0", "false")
        );
        assert_eq!(
            (field("rear_friction_ratio"), field("front_friction_ratio")),
            ("0.5", "")
        );
        assert!(field("error").starts_with("\"not periodic after"), "{line}");
        assert_eq!(table.header().split(',').count(), table.columns().len());
    }
}
