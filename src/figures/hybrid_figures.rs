//! Figures 6-9: the hybrid (friction) dynamics of Section 5's robot.

use super::plot::{PALETTE, Panel, Series, Stroke, draw, render_atomic};
use crate::output::write_atomic;
use crate::params::Preset;
use crate::simulation::hybrid::{
    Friction, HybridModel, MODE_NAMES, Record, mode_index, section5_steering,
};
use crate::simulation::normal_forces::Variant;
use crate::simulation::noskid::Vehicle;
use crate::simulation::periodic::{self, PeriodicReport};
use std::path::{Path, PathBuf};

pub fn section5_model(omega: f64) -> HybridModel {
    let p = Preset::RobotHybrid.physical().unwrap();
    let c = Preset::RobotHybrid.contact().unwrap();
    HybridModel::new(
        Vehicle {
            p,
            steering: section5_steering(omega, 0.6),
        },
        Friction {
            mu: c.mu,
            d: c.d,
            g: c.g,
            normal_forces: Variant::Vector,
        },
    )
}

/// Line style of each skid state (no skid, rear, front, both).
const STROKES: [Stroke; 4] = [
    Stroke::Solid,
    Stroke::Dotted,
    Stroke::Dashed,
    Stroke::Dotted,
];
const STATE_LABELS: [&str; 4] = [
    "no skid (solid)",
    "rear skids",
    "front skids (dashed)",
    "both skid (dotted)",
];

/// A series split into runs of equal skid state, each drawn in that state's line style.
fn by_state(
    records: &[Record],
    value: impl Fn(&Record) -> f64,
    color: plotters::style::RGBColor,
    name: &str,
    labelled: &mut [bool; 4],
) -> Vec<Series> {
    let mut out: Vec<Series> = vec![];
    let mut current: Option<usize> = None;
    for r in records {
        let m = mode_index(r.mode);
        if current != Some(m) {
            // start a new segment from the last point so the curve stays connected
            let start: Vec<(f64, f64)> = out
                .last()
                .and_then(|s| s.points.last().copied())
                .into_iter()
                .collect();
            let label = if labelled[m] {
                String::new()
            } else {
                format!("{name}: {}", STATE_LABELS[m])
            };
            labelled[m] = true;
            out.push(Series::new(label, start, color, STROKES[m]));
            current = Some(m);
        }
        out.last_mut().unwrap().points.push((r.t, value(r)));
    }
    out
}

fn time_plot(
    out: &Path,
    stem: &str,
    omega: f64,
    steady_only: bool,
) -> anyhow::Result<Vec<PathBuf>> {
    let model = section5_model(omega);
    let (report, run) = periodic::periodic(&model, periodic::TOLERANCES)?;
    let tp = model.vehicle.steering.period();
    let t_last = run.period_states.last().unwrap().t;
    let t_from = if steady_only { t_last - 2.0 * tp } else { 0.0 };
    let recs: Vec<Record> = run
        .samples
        .iter()
        .copied()
        .filter(|r| r.t >= t_from - 1e-9 && r.t <= t_last + 1e-9)
        .collect();
    let evals: Vec<_> = recs
        .iter()
        .map(|r| model.evaluate(r.t, &r.y, r.mode).expect("recorded state"))
        .collect();
    let mu = model.friction.mu;
    let mut csv =
        String::from("t,mode,v1,theta,lambda1_over_muN1,lambda2_over_muN2,sigma1,sigma2\n");
    for (r, e) in recs.iter().zip(&evals) {
        csv += &format!(
            "{},{},{},{},{},{},{},{}\n",
            r.t,
            MODE_NAMES[mode_index(r.mode)],
            e.terms_forward_speed,
            r.y[2],
            e.acc.lambda[0] / (mu * e.normals[0]),
            e.acc.lambda[1] / (mu * e.normals[1]),
            e.sigma[0],
            e.sigma[1]
        );
    }
    let lookup = |r: &Record| {
        recs.iter()
            .position(|x| x.t == r.t)
            .map(|i| evals[i])
            .unwrap()
    };
    let title = |what: &str| {
        format!(
            "{what}, omega = {omega} rad/s{}",
            if steady_only { " (steady state)" } else { "" }
        )
    };
    let mut labelled = [false; 4];
    let mut a = Panel::new(title("(a) forward speed v1"), "t (s)", "v1 (m/s)");
    a.series = by_state(
        &recs,
        |r| lookup(r).terms_forward_speed,
        PALETTE[0],
        "v1",
        &mut labelled,
    );
    let mut b = Panel::new(title("(b) orientation theta"), "t (s)", "theta (rad)");
    b.series = by_state(&recs, |r| r.y[2], PALETTE[1], "theta", &mut [true; 4]);
    let mut c = Panel::new(
        title("(c) lambda_i / (mu N_i)"),
        "t (s)",
        "lambda_i / (mu N_i)",
    );
    let mut l = [false; 4];
    c.series = by_state(
        &recs,
        |r| {
            let e = lookup(r);
            e.acc.lambda[0] / (mu * e.normals[0])
        },
        PALETTE[2],
        "rear",
        &mut l,
    );
    let mut l = [false; 4];
    c.series.extend(by_state(
        &recs,
        |r| {
            let e = lookup(r);
            e.acc.lambda[1] / (mu * e.normals[1])
        },
        PALETTE[3],
        "front",
        &mut l,
    ));
    let mut d = Panel::new(
        title("(d) skid velocities sigma_i"),
        "t (s)",
        "sigma_i (m/s)",
    );
    let mut l = [false; 4];
    d.series = by_state(
        &recs,
        |r| lookup(r).sigma[0],
        PALETTE[2],
        "sigma1 (rear)",
        &mut l,
    );
    let mut l = [false; 4];
    d.series.extend(by_state(
        &recs,
        |r| lookup(r).sigma[1],
        PALETTE[3],
        "sigma2 (front)",
        &mut l,
    ));
    let png = out.join(format!("{stem}.png"));
    let data = out.join(format!("{stem}.csv"));
    write_atomic(&data, csv.as_bytes())?;
    render_atomic(&png, |tmp| draw(tmp, (1000, 1400), 4, 1, &[a, b, c, d]))?;
    let json = out.join(format!("{stem}_periodic.json"));
    write_atomic(&json, serde_json::to_string_pretty(&report)?.as_bytes())?;
    Ok(vec![png, data, json])
}

/// Figure 6: omega = 2.5 rad/s from rest to the periodic motion.
pub fn fig6(out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    time_plot(out, "fig6", 2.5, false)
}

/// Figure 7: omega = 6 rad/s, two steady periods.
pub fn fig7(out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    time_plot(out, "fig7", 6.0, true)
}

/// The sweep of Section 5.2 (0.3 to 8.5 rad/s in steps of 0.05).
pub fn section5_sweep() -> Vec<(f64, PeriodicReport)> {
    section5_sweep_at(&periodic::frequencies(0.3, 8.5, 0.05))
}

/// Section 5's robot at the given frequencies; failed frequencies are left out.
pub fn section5_sweep_at(omegas: &[f64]) -> Vec<(f64, PeriodicReport)> {
    let results = periodic::sweep(section5_model, omegas, periodic::TOLERANCES, |_, _| {});
    omegas
        .iter()
        .copied()
        .zip(results)
        .filter_map(|(w, r)| r.ok().map(|r| (w, r)))
        .collect()
}

/// The frequency (>= 0.9 rad/s, where the body turns less than a revolution per cycle) that
/// maximises `score`.
fn optimum(rows: &[(f64, PeriodicReport)], score: impl Fn(&PeriodicReport) -> f64) -> Option<f64> {
    rows.iter()
        .filter(|(w, _)| *w >= 0.9)
        .max_by(|a, b| score(&a.1).total_cmp(&score(&b.1)))
        .map(|(w, _)| *w)
}

pub fn fig8_fig9(out: &Path, rows: &[(f64, PeriodicReport)]) -> anyhow::Result<Vec<PathBuf>> {
    let mut csv = format!("{}\n", periodic::SWEEP_HEADER);
    for (w, r) in rows {
        csv += &periodic::sweep_row(*w, &Ok(r.clone()));
        csv += "\n";
    }
    let marks = |p: &mut Panel| {
        p.vlines.push((2.5, "omega = 2.5 (Fig. 6)".into()));
        p.vlines.push((6.0, "omega = 6 (Fig. 7)".into()));
    };
    let pts = |f: &dyn Fn(&PeriodicReport) -> f64| {
        rows.iter().map(|(w, r)| (*w, f(r))).collect::<Vec<_>>()
    };
    let mut a = Panel::new(
        "Fig. 8 (a) time in each skid state",
        "omega (rad/s)",
        "percentage of the period",
    );
    a.series.push(Series::new(
        "no skid",
        pts(&|r| 100.0 * r.fraction.no_skid),
        PALETTE[0],
        Stroke::Solid,
    ));
    a.series.push(Series::new(
        "front skids, rear sticks",
        pts(&|r| 100.0 * r.fraction.front_skid),
        PALETTE[1],
        Stroke::Dashed,
    ));
    a.series.push(Series::new(
        "both skid",
        pts(&|r| 100.0 * r.fraction.both_skid),
        PALETTE[2],
        Stroke::Dotted,
    ));
    a.series.push(Series::new(
        "rear skids, front sticks",
        pts(&|r| 100.0 * r.fraction.rear_skid),
        PALETTE[3],
        Stroke::Solid,
    ));
    marks(&mut a);
    let mut b = Panel::new(
        "Fig. 8 (b) Delta theta = theta_max - theta_min",
        "omega (rad/s)",
        "Delta theta (deg)",
    );
    b.series.push(Series::new(
        "Delta theta",
        pts(&|r| r.delta_theta_deg),
        PALETTE[0],
        Stroke::Solid,
    ));
    marks(&mut b);
    let mut files = vec![];
    let (png, data) = (out.join("fig8.png"), out.join("fig8.csv"));
    write_atomic(&data, csv.as_bytes())?;
    render_atomic(&png, |tmp| draw(tmp, (1000, 1000), 2, 1, &[a, b]))?;
    files.extend([png, data]);

    let mut c = Panel::new(
        "Fig. 9 (a) displacement per cycle S and mean speed v",
        "omega (rad/s)",
        "S (m), v (m/s)",
    );
    c.series.push(Series::new(
        "S (m)",
        pts(&|r| r.s),
        PALETTE[0],
        Stroke::Solid,
    ));
    c.series.push(Series::new(
        "v = S / t_p (m/s)",
        pts(&|r| r.v),
        PALETTE[1],
        Stroke::Dashed,
    ));
    let mut d = Panel::new(
        "Fig. 9 (b) cost of transport W / |S|",
        "omega (rad/s)",
        "W / |S| (J/m)",
    );
    d.series.push(Series::new(
        "W / |S|",
        pts(&|r| r.cot),
        PALETTE[0],
        Stroke::Solid,
    ));
    if let Some(w) = optimum(rows, |r| r.s.abs()) {
        c.vlines.push((
            w,
            format!("max S at omega = {w:.2} (S > 0, Delta theta < 360 deg)"),
        ));
    }
    if let Some(w) = optimum(rows, |r| r.v.abs()) {
        c.vlines.push((w, format!("max v at omega = {w:.2}")));
    }
    if let Some(w) = optimum(rows, |r| -r.cot) {
        d.vlines.push((
            w,
            format!("min W/|S| at omega = {w:.2} (S > 0, Delta theta < 360 deg)"),
        ));
    }
    let (png, data) = (out.join("fig9.png"), out.join("fig9.csv"));
    write_atomic(&data, csv.as_bytes())?;
    render_atomic(&png, |tmp| draw(tmp, (1000, 1000), 2, 1, &[c, d]))?;
    files.extend([png, data]);
    Ok(files)
}
