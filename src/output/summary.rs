//! `figures/summary.json`: every number the README quotes about the figures, taken from the runs
//! that drew them (`tests/readme_numbers.rs` checks the README against this file).

use crate::crosscheck::paper;
use crate::results::PaperResults;
use crate::scenarios::{FIG6_OMEGA, FIG7_OMEGA, Section5Variant};
use crate::simulation::sweep::Change;
use serde_json::{Value, json};

fn variant(v: &Section5Variant) -> Value {
    let s = &v.summary;
    let find = |state: &str, change: Change, last: bool| {
        let mut it = s
            .transitions
            .iter()
            .filter(|t| t.state == state && t.change == change);
        let t = if last { it.next_back() } else { it.next() };
        t.map(|t| json!({"omega": t.omega, "clean": t.clean, "located": t.located}))
    };
    let steady = || v.rows.iter().filter_map(|r| r.steady());
    let max_omega = |pred: &dyn Fn(&crate::simulation::periodic::PeriodicReport) -> bool| {
        steady()
            .filter(|r| pred(r))
            .map(|r| r.omega)
            .fold(None, |m: Option<f64>, w| Some(m.map_or(w, |m| m.max(w))))
    };
    let f6 = &v.at_fig6;
    json!({
        "delta_theta_deg_fig6": f6.delta_theta_deg,
        "delta_theta_deg_fig7": v.at_fig7.delta_theta_deg,
        "front_skid_percent_fig6": 100.0 * f6.fraction.front_skid,
        "distance_per_cycle_fig6": f6.distance_per_cycle,
        // the same input about the straight configuration phi0 = pi
        "straight_fig6": {
            "delta_theta_deg": v.at_fig6_straight.delta_theta_deg,
            "distance_per_cycle": v.at_fig6_straight.distance_per_cycle,
            "no_skid_percent": 100.0 * v.at_fig6_straight.fraction.no_skid,
            "converged": v.at_fig6_straight.converged,
        },
        "rear_skids_fig6": f6.fraction.rear_skid + f6.fraction.both_skid > 0.0,
        "front_always_skids_fig7": v.at_fig7.fraction.no_skid + v.at_fig7.fraction.rear_skid == 0.0,
        "lifted_percent": 100.0 * f6.lifted_fraction,
        "both_skid_appears": find("both_skid", Change::Appears, false),
        "no_skid_last_disappears": find("no_skid", Change::Disappears, true),
        "rear_skid_first_appears": find("rear_skid", Change::Appears, false),
        "rear_skid_last_disappears": find("rear_skid", Change::Disappears, true),
        "max_omega_with_full_turn": max_omega(&|r| r.delta_theta_deg >= 360.0),
        "max_omega_with_negative_S": max_omega(&|r| r.distance_per_cycle < 0.0),
        "failed": s.failed,
        // the most distinct steady motions reached at any transition's bracket ends
        "max_motions_at_transitions": s
            .transitions
            .iter()
            .flat_map(|t| t.motions_at_bracket)
            .flatten()
            .max(),
        "summary": s,
        "continuation": continuation(v),
    })
}

/// The branch of a variant: its extent, stability and bifurcations, and the sweep's transitions
/// matched to its grazing points.
fn continuation(v: &Section5Variant) -> Value {
    match &v.branch {
        Err(e) => json!({ "error": e }),
        Ok(b) => json!({
            "points": b.points.len(),
            "from": b.points.first().map(|p| p.parameter),
            "to": b.points.last().map(|p| p.parameter),
            "stopped": b.stopped,
            "all_stable": b.points.iter().all(|p| p.stable()),
            "largest_modulus": b.points.iter().map(|p| p.stability.largest_modulus).fold(0.0, f64::max),
            "bifurcations": b.bifurcations.iter().map(|e| json!({
                "kind": e.kind,
                "omega": e.parameter,
                "bracket_width": e.bracket[1] - e.bracket[0],
                "located": e.located,
                "before": e.sequence_before,
                "after": e.sequence_after,
            })).collect::<Vec<_>>(),
            "transitions_matched": v.matches.iter().filter(|m| m.matched).count(),
            "transitions": v.matches.len(),
            "largest_difference": v.matches.iter().filter_map(|m| m.difference).fold(0.0, f64::max),
            "matches": v.matches,
        }),
    }
}

/// The summary of `results`, with the layouts of the figures drawn from them.
pub fn summary(results: &PaperResults, figures: &[impl serde::Serialize]) -> Value {
    use crate::crosscheck::errata::Status;
    let (s5, errata) = (&results.section5, &results.errata);
    let count = |s: Status| errata.iter().filter(|e| e.status == s).count();
    json!({
        "figures": figures,
        "errata": {
            "entries": errata.len(),
            "agrees": count(Status::Agrees),
            "disagrees": count(Status::Disagrees),
            "unresolved": count(Status::Unresolved),
        },
        "fig5a": results.fig5a.summary,
        "section5": {
            "fig6_omega": FIG6_OMEGA,
            "fig7_omega": FIG7_OMEGA,
            "vector": variant(&s5.vector),
            "printed": variant(&s5.printed),
            "paper": {
                "delta_theta_deg_fig6": paper::SECTION5_DELTA_THETA_DEG[0],
                "delta_theta_deg_fig7": paper::SECTION5_DELTA_THETA_DEG[1],
                "both_skid_appears": paper::SECTION5_BOTH_SKID_ONSET,
                "no_skid_gone": paper::SECTION5_NO_SKID_GONE,
            },
        },
        "fig5c": results.fig5c.summary,
        "fig5d": results.fig5d.summary,
        "rolling": results.rolling.summary,
        "roller_racer": results.roller_racer,
    })
}
