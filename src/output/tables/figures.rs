//! The column specifications of the figures' data files (`figures/*.csv`): each figure's table
//! over its rows, the units in the sidecar.

use crate::csv::Table;
use crate::params::Nondimensional;
use crate::results::hybrid::{ContactSample, MODE_NAMES, mode_index};
use crate::results::presets::{Coefficients, PresetCoefficients};
use crate::results::reversal_plane::{FIG5D_ORDERS, Fig5dCell, Fig5eVehicle, reliable};
use crate::results::rolling::RollingFigure;
use crate::results::section3::{Fig5a, Fig5cPoint};
use crate::results::{COEFFICIENT_UNIT, MapSpec, PARAMETER_UNIT};

/// A time-series table over sample indices: t, then one column per (name, unit, values).
pub fn time_series<'a>(
    t: &'a [f64],
    columns: Vec<(String, &'static str, Vec<f64>)>,
) -> Table<'a, usize> {
    let mut table = Table::new().column("t", "s", move |&i: &usize| t[i]);
    for (name, unit, values) in columns {
        table.push(name, unit, move |&i: &usize| values[i]);
    }
    table
}

/// `fig5a_numeric.csv`: the simulated points, rows (case, index of the beta1).
pub fn fig5a_simulated(fig: &Fig5a) -> Table<'_, (usize, usize)> {
    Table::new()
        .column("case", "1 (row of `cases`)", |r: &(usize, usize)| r.0 + 1)
        .column("beta1", PARAMETER_UNIT, |r: &(usize, usize)| {
            fig.simulated_betas[r.1]
        })
        .column(
            format!("abar_v1_over_eps2_eps{}", fig.eps),
            "l1 omega^2 (simulated mean acceleration of v1 / eps^2)",
            |r: &(usize, usize)| fig.cases[r.0].simulated[r.1],
        )
}

/// `fig5a.csv`: v1_a2 of each case, rows the index of the beta1.
pub fn fig5a_curves(fig: &Fig5a) -> Table<'_, usize> {
    let mut curves = Table::new().column("beta1", PARAMETER_UNIT, |&i: &usize| fig.betas[i]);
    for (k, case) in fig.cases.iter().enumerate() {
        curves.push(
            format!("v1_a2_case{}", k + 1),
            COEFFICIENT_UNIT,
            move |&i: &usize| case.v1_a2[i],
        );
    }
    curves
}

/// `fig5c.csv`: rows (alpha, simulated point).
pub fn fig5c<'a>() -> Table<'a, (f64, Fig5cPoint)> {
    const MEAN_ACCELERATION: &str = "l1 omega^2 (mean acceleration of v, nondimensional)";
    type Row = (f64, Fig5cPoint);
    Table::new()
        .column("alpha", PARAMETER_UNIT, |r: &Row| r.0)
        .column("eps", "rad", |r: &Row| r.1.eps)
        .column("exact", MEAN_ACCELERATION, |r: &Row| r.1.exact)
        .column("series4", MEAN_ACCELERATION, |r: &Row| r.1.series4)
        .column("series6", MEAN_ACCELERATION, |r: &Row| r.1.series6)
        .column("numeric", MEAN_ACCELERATION, |r: &Row| r.1.simulated)
}

/// `fig5d.csv`: one row per cell of the map `spec`.
pub fn fig5d(spec: &MapSpec) -> Table<'_, Fig5dCell> {
    let mut table = Table::new()
        .column(spec.x.name(), PARAMETER_UNIT, |c: &Fig5dCell| c.kappa)
        .column(spec.y.name(), PARAMETER_UNIT, |c: &Fig5dCell| c.alpha)
        .column("a2", COEFFICIENT_UNIT, |c: &Fig5dCell| c.a2)
        .column("a4", COEFFICIENT_UNIT, |c: &Fig5dCell| c.a4)
        .column("a6", COEFFICIENT_UNIT, |c: &Fig5dCell| c.a6)
        .column(
            "exact_reversal_eps",
            "rad (first sign change in (0, pi], empty if none)",
            |c: &Fig5dCell| c.exact.ok().flatten(),
        );
    for (i, order) in FIG5D_ORDERS.into_iter().enumerate() {
        let series = if order == 4 {
            "a2 eps^2 + a4 eps^4".to_string()
        } else {
            format!("the series to eps^{order}")
        };
        table.push(
            format!("eps0_order{order}"),
            format!("rad (first positive root of {series}, empty if none)"),
            move |c: &Fig5dCell| c.roots[i],
        );
    }
    table.column(
        "status",
        "reverses, no_reversal or failed",
        |c: &Fig5dCell| super::exact_status(c.exact, "reverses"),
    )
}

/// A row of `fig5e.csv`: the vehicle and one term (order, coefficient, its error).
pub type Fig5eRow<'v> = (&'v Fig5eVehicle, (usize, f64, f64));

/// `fig5e.csv`.
pub fn fig5e<'a, 'v: 'a>() -> Table<'a, Fig5eRow<'v>> {
    const COEFFICIENT: &str = "l1 omega^2 (coefficient of eps^order, nondimensional)";
    Table::new()
        .column("alpha", PARAMETER_UNIT, |r: &Fig5eRow| r.0.alpha)
        .column("order", "1 (power of eps)", |r: &Fig5eRow| r.1.0)
        .column("a", COEFFICIENT, |r: &Fig5eRow| r.1.1)
        .column("error", COEFFICIENT, |r: &Fig5eRow| r.1.2)
        .column(
            "reliable",
            "true/false (error <= |a|/10)",
            |r: &Fig5eRow| reliable(&r.1),
        )
        .column(
            "radius",
            "rad (radius of convergence in eps)",
            |r: &Fig5eRow| r.0.radius,
        )
}

/// `fig6.csv`, `fig7.csv`: a hybrid run's samples with their contact, friction use against
/// the Coulomb coefficient `mu`.
pub fn section5_time_plot<'a>(mu: f64) -> Table<'a, ContactSample> {
    let ratio = move |c: &ContactSample, k: usize| c.friction_use(k, mu);
    type Row = ContactSample;
    Table::new()
        .column("t", "s", |r: &Row| r.record.t)
        .column("mode", "skid state", |r: &Row| {
            MODE_NAMES[mode_index(r.record.mode)]
        })
        .column("v1", "m/s", |r: &Row| r.contact.terms_forward_speed)
        .column("theta", "rad", |r: &Row| r.record.y[2])
        .column(
            "lambda1_over_muN1",
            "1 (rear friction force / (mu N1))",
            move |r: &Row| ratio(r, 0),
        )
        .column(
            "lambda2_over_muN2",
            "1 (front friction force / (mu N2))",
            move |r: &Row| ratio(r, 1),
        )
        .column("sigma1", "m/s (rear skid velocity)", |r: &Row| {
            r.contact.sigma[0]
        })
        .column("sigma2", "m/s (front skid velocity)", |r: &Row| {
            r.contact.sigma[1]
        })
}

/// `preset_coefficients.csv`: a2 ... v1_a4 of every dimensional preset about both phi0.
pub fn preset_coefficients<'a>() -> Table<'a, PresetCoefficients> {
    const VELOCITY_UNIT: &str = "l1 omega (nondimensional velocity coefficient)";
    type Row = PresetCoefficients;
    let mut table = Table::new()
        .column("preset", "name", |r: &Row| r.preset.name())
        .column("phi0", "0 or pi (expansion point)", |r: &Row| r.phi0);
    for (i, name) in Nondimensional::NAMES.into_iter().enumerate() {
        table.push(name, PARAMETER_UNIT, move |r: &Row| {
            r.parameters.values()[i]
        });
    }
    type Coefficient = (&'static str, &'static str, fn(&Coefficients) -> f64);
    let coefficients: [Coefficient; 7] = [
        ("a2", COEFFICIENT_UNIT, |c| c.a2),
        ("b2", VELOCITY_UNIT, |c| c.b2),
        ("a4", COEFFICIENT_UNIT, |c| c.a4),
        ("b4", VELOCITY_UNIT, |c| c.b4),
        ("d4", VELOCITY_UNIT, |c| c.d4),
        ("v1_a2", COEFFICIENT_UNIT, |c| c.v1_a2),
        ("v1_a4", COEFFICIENT_UNIT, |c| c.v1_a4),
    ];
    for (name, unit, value) in coefficients {
        table.push(name, unit, move |r: &Row| value(&r.coefficients));
    }
    table
}

/// A row of `fig_rolling.csv`: (k, eps, exact `<v1>` where the quadrature converged, V2 eps^2).
pub type RollingSpeedRow = (f64, f64, Option<f64>, f64);

/// `fig_rolling.csv`: the steady mean speed against eps at each resistance level.
pub fn rolling_speeds<'a>() -> Table<'a, RollingSpeedRow> {
    Table::new()
        .column("k", "N s/m (k1 = k2)", |r: &RollingSpeedRow| r.0)
        .column("eps", "rad", |r: &RollingSpeedRow| r.1)
        .column(
            "steady_mean_v1",
            "m/s (exact; empty where the quadrature failed)",
            |r: &RollingSpeedRow| r.2,
        )
        .column("series_mean_v1", "m/s (V2 eps^2)", |r: &RollingSpeedRow| {
            r.3
        })
}

/// `fig_rolling_runs.csv`: v1(t) of the run at each level, rows the sample index.
pub fn rolling_runs(fig: &RollingFigure) -> Table<'_, usize> {
    let mut runs = Table::new().column("t", "s", move |&i: &usize| fig.levels[0].run.samples[i].t);
    for l in &fig.levels {
        runs.push(format!("v1_k{}", l.k), "m/s", move |&i: &usize| {
            l.run.samples[i].v1
        });
    }
    runs
}
