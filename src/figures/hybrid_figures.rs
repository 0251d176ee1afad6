//! Figures 6-9: the hybrid (friction) dynamics of Section 5's robot.

use super::plot::{PALETTE, Panel, Series, draw};
use super::render::Output;
use super::style::{Stroke, significant};
use crate::results::hybrid::{ContactSample, mode_index};
use crate::results::periodic::{PeriodicReport, TOLERANCES};
use crate::results::section5::{FIG6_OMEGA, FIG7_OMEGA, Section5Variant, section5_vehicle};
use crate::results::sweep::{Optima, SweepRow, SweepSummary};

/// Line style of each skid state (no skid, rear, front, both): four distinct dash patterns.
pub const STROKES: [Stroke; 4] = [
    Stroke::Solid,
    Stroke::LongDash,
    Stroke::Dashed,
    Stroke::Dotted,
];
const STATE_LABELS: [&str; 4] = [
    "no skid (solid)",
    "rear skids (long dash)",
    "front skids (dashed)",
    "both skid (dotted)",
];

/// A series split into runs of equal skid state, each drawn in that state's line style.
fn by_state(
    samples: &[ContactSample],
    value: impl Fn(&ContactSample) -> f64,
    color: plotters::style::RGBColor,
    name: &str,
    labelled: &mut [bool; 4],
) -> Vec<Series> {
    let mut out: Vec<Series> = vec![];
    let mut current: Option<usize> = None;
    for r in samples {
        let m = mode_index(r.record.mode);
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
        out.last_mut().unwrap().points.push((r.record.t, value(r)));
    }
    out
}

/// A time plot of Section 5's run at `omega` (its samples with their contacts).
fn time_plot(
    out: &mut Output,
    stem: &str,
    s5: &Section5Variant,
    (omega, report, t_last, contact): (f64, &PeriodicReport, f64, &[ContactSample]),
    steady_only: bool,
) -> anyhow::Result<()> {
    let (vehicle, friction) = section5_vehicle(omega, s5.normal_forces);
    let tp = vehicle.steering.period();
    let t_from = if steady_only { t_last - 2.0 * tp } else { 0.0 };
    let rows: Vec<ContactSample> = contact
        .iter()
        .copied()
        .filter(|c| c.record.t >= t_from - 1e-9 && c.record.t <= t_last + 1e-9)
        .collect();
    let mu = friction.mu;
    let ratio = move |c: &ContactSample, k: usize| c.friction_use(k, mu);
    let table = crate::output::tables::figures::section5_time_plot(mu);
    let title = |what: &str| {
        format!(
            "{what}, omega = {omega} rad/s{}",
            if steady_only { " (steady state)" } else { "" }
        )
    };
    let mut labelled = [false; 4];
    let mut a = Panel::new(title("(a) forward speed v1"), "t [s]", "v1 [m/s]");
    a.series = by_state(
        &rows,
        |r| r.contact.terms_forward_speed,
        PALETTE[0],
        "v1",
        &mut labelled,
    );
    let mut b = Panel::new(title("(b) orientation theta"), "t [s]", "theta [rad]");
    b.series = by_state(
        &rows,
        |r| r.record.y[2],
        PALETTE[1],
        "theta",
        &mut [true; 4],
    );
    let mut c = Panel::new(
        title("(c) friction use lambda_i / (mu N_i)"),
        "t [s]",
        "lambda_i / (mu N_i)",
    );
    let mut l = [false; 4];
    c.series = by_state(&rows, |r| ratio(r, 0), PALETTE[2], "rear", &mut l);
    let mut l = [false; 4];
    c.series.extend(by_state(
        &rows,
        |r| ratio(r, 1),
        PALETTE[3],
        "front",
        &mut l,
    ));
    let mut d = Panel::new(
        title("(d) skid velocities sigma_i"),
        "t [s]",
        "sigma_i [m/s]",
    );
    let mut l = [false; 4];
    d.series = by_state(
        &rows,
        |r| r.contact.sigma[0],
        PALETTE[2],
        "sigma1 (rear)",
        &mut l,
    );
    let mut l = [false; 4];
    d.series.extend(by_state(
        &rows,
        |r| r.contact.sigma[1],
        PALETTE[3],
        "sigma2 (front)",
        &mut l,
    ));
    out.table(
        &format!("{stem}.csv"),
        &table,
        &rows,
        crate::output::inputs::run_inputs(&vehicle, Some(&friction), Some(TOLERANCES)),
    )?;
    let f = &friction;
    let subtitle = format!(
        "Section 5's robot: {}; {}; mu = {}, d = {} m, g = {} m/s^2, normal forces: {}",
        super::captions::vehicle_line(&vehicle.p, &[]),
        super::captions::input_line(
            &crate::output::text::phi0_label(vehicle.steering.phi0),
            &crate::params::Input {
                omega,
                ..crate::params::Preset::RobotHybrid.input()
            }
        ),
        significant(f.mu, 4),
        significant(f.d, 4),
        significant(f.gravity, 4),
        f.normal_forces.name()
    );
    out.figure(stem, (1000, 1450), &subtitle, |area| {
        draw(area, 4, 1, &[a, b, c, d])
    })?;
    out.json(&format!("{stem}_periodic.json"), report)
}

/// Figure 6: omega = 2.5 rad/s from rest to the periodic motion.
pub fn fig6(out: &mut Output, s5: &Section5Variant) -> anyhow::Result<()> {
    let t_last = s5.run_fig6.period_states.last().expect("a settled run").t;
    let at = (FIG6_OMEGA, &s5.at_fig6, t_last, s5.contact_fig6.as_slice());
    time_plot(out, "fig6", s5, at, false)
}

/// Figure 7: omega = 6 rad/s, two steady periods.
pub fn fig7(out: &mut Output, s5: &Section5Variant) -> anyhow::Result<()> {
    let t_last = s5.run_fig7.period_states.last().expect("a settled run").t;
    let at = (FIG7_OMEGA, &s5.at_fig7, t_last, s5.contact_fig7.as_slice());
    time_plot(out, "fig7", s5, at, true)
}

/// The four sweep panels: (a) the time in each skid state, (b) Delta theta, (c) S and v,
/// (d) W/|S|, against omega; a frequency without a steady state is a gap in every curve and a
/// cross on the axis; the optima of the practical range (`optima`, from the sweep's summary) marked. `labels`
/// start the panels' titles.
pub fn sweep_panels(rows: &[SweepRow], optima: &Optima, labels: [&str; 4]) -> [Panel; 4] {
    let failures: Vec<f64> = rows
        .iter()
        .filter(|r| r.problem().is_some())
        .map(|r| r.omega)
        .collect();
    let pts = |f: &dyn Fn(&PeriodicReport) -> f64| {
        rows.iter()
            .map(|row| (row.omega, row.steady().map_or(f64::NAN, f)))
            .collect::<Vec<_>>()
    };
    let mut a = Panel::new(
        format!("{} time in each skid state", labels[0]),
        "omega [rad/s]",
        "time in the state [% of the period]",
    );
    let fraction = |k: usize| {
        move |r: &PeriodicReport| {
            100.0
                * [
                    r.fraction.no_skid,
                    r.fraction.rear_skid,
                    r.fraction.front_skid,
                    r.fraction.both_skid,
                ][k]
        }
    };
    for (k, label) in [
        (0, "no skid"),
        (2, "front skids, rear sticks"),
        (3, "both skid"),
        (1, "rear skids, front sticks"),
    ] {
        a.series.push(Series::new(
            label,
            pts(&fraction(k)),
            PALETTE[k],
            STROKES[k],
        ));
    }
    let mut b = Panel::new(
        format!(
            "{} Delta theta = max theta − min theta over a steady period",
            labels[1]
        ),
        "omega [rad/s]",
        "Delta theta [deg]",
    );
    b.series.push(Series::new(
        "Delta theta",
        pts(&|r| r.delta_theta_deg),
        PALETTE[0],
        Stroke::Solid,
    ));
    let mut c = Panel::new(
        format!("{} displacement per cycle S and mean speed v", labels[2]),
        "omega [rad/s]",
        "S [m], v [m/s]",
    );
    c.series.push(Series::new(
        "S [m]",
        pts(&|r| r.distance_per_cycle),
        PALETTE[0],
        Stroke::Solid,
    ));
    c.series.push(Series::new(
        "v = S / t_p [m/s]",
        pts(&|r| r.mean_speed),
        PALETTE[1],
        Stroke::Dashed,
    ));
    // beyond two decades (the spike where S passes through zero) a linear axis hides the
    // optimum: log10 then
    let cot = pts(&|r| r.cot);
    let positive = cot
        .iter()
        .map(|p| p.1)
        .filter(|c| c.is_finite() && *c > 0.0);
    let (low, high) = positive.fold((f64::INFINITY, 0.0f64), |(l, h), c| (l.min(c), h.max(c)));
    let logarithmic = high > 100.0 * low;
    let mut d = Panel::new(
        format!(
            "{} cost of transport W / |S|{}",
            labels[3],
            if logarithmic { " (log scale)" } else { "" }
        ),
        "omega [rad/s]",
        if logarithmic {
            "log10 (W / |S| in J/m)"
        } else {
            "W / |S| [J/m]"
        },
    );
    d.series.push(Series::new(
        "W / |S| [J/m]",
        if logarithmic {
            cot.iter().map(|&(w, c)| (w, c.log10())).collect()
        } else {
            cot
        },
        PALETTE[0],
        Stroke::Solid,
    ));
    let o = optima;
    if let Some(m) = o.max_s {
        c.mark(
            m.omega,
            format!("max S at omega = {:.2} (practical range)", m.omega),
        );
    }
    if let Some(m) = o.max_v {
        c.mark_coloured(
            m.omega,
            format!("max v at omega = {:.2} (practical range)", m.omega),
            PALETTE[6],
        );
    }
    if let Some(m) = o.min_cot {
        d.mark(
            m.omega,
            format!("min W/|S| at omega = {:.2} (practical range)", m.omega),
        );
    }
    let mut panels = [a, b, c, d];
    for p in &mut panels {
        p.failures = failures.clone();
    }
    panels
}

/// A sweep's subtitle: what was swept after `fixed` (the vehicle, input and contact).
pub fn sweep_subtitle(fixed: &str, rows: &[SweepRow]) -> String {
    format!(
        "{fixed}; {} frequencies from {} to {} rad/s; {} without a steady state (crosses)",
        rows.len(),
        significant(rows.first().map_or(f64::NAN, |r| r.omega), 4),
        significant(rows.last().map_or(f64::NAN, |r| r.omega), 4),
        rows.iter().filter(|r| r.problem().is_some()).count()
    )
}

/// Figures 8 and 9: Section 5's sweep, two panels each, the frequencies of Figs 6 and 7 marked.
pub fn fig8_fig9(
    out: &mut Output,
    rows: &[SweepRow],
    summary: &SweepSummary,
) -> anyhow::Result<()> {
    let [mut a, mut b, c, d] = sweep_panels(
        rows,
        &summary.optima,
        ["Fig. 8 (a)", "Fig. 8 (b)", "Fig. 9 (a)", "Fig. 9 (b)"],
    );
    for p in [&mut a, &mut b] {
        p.mark(FIG6_OMEGA, format!("omega = {} (Fig. 6)", FIG6_OMEGA));
        p.mark_coloured(
            FIG7_OMEGA,
            format!("omega = {} (Fig. 7)", FIG7_OMEGA),
            PALETTE[6],
        );
    }
    let subtitle = sweep_subtitle(
        &format!(
            "Section 5's robot, phi = {} cos(omega t); normal forces: {}",
            significant(crate::params::Preset::RobotHybrid.input().eps, 4),
            summary.normal_forces.name()
        ),
        rows,
    );
    let (vehicle, friction) = section5_vehicle(
        rows.first().map_or(f64::NAN, |r| r.omega),
        summary.normal_forces,
    );
    let omegas: Vec<f64> = rows.iter().map(|r| r.omega).collect();
    let inputs = crate::output::inputs::sweep_inputs(&vehicle, &friction, &omegas, TOLERANCES);
    let table = crate::output::tables::sweep();
    out.table("fig8.csv", &table, rows, inputs.clone())?;
    out.figure("fig8", (1000, 1050), &subtitle, |area| {
        draw(area, 2, 1, &[a, b])
    })?;
    out.table("fig9.csv", &table, rows, inputs)?;
    out.figure("fig9", (1000, 1050), &subtitle, |area| {
        draw(area, 2, 1, &[c, d])
    })
}

#[cfg(test)]
mod tests {
    /// Figs 6 and 7 draw four skid states: each needs its own line style and legend label.
    #[test]
    fn the_four_skid_states_have_four_styles() {
        for i in 0..4 {
            for j in 0..i {
                assert!(super::STROKES[i] != super::STROKES[j], "states {j} and {i}");
                assert_ne!(super::STATE_LABELS[i], super::STATE_LABELS[j]);
            }
        }
    }
}
