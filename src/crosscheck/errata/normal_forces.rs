//! Errata of the normal forces (eqs 28-29): the printed closed form against the vector force
//! balance, and Section 5's results under both.

use super::verdict::*;
use crate::crosscheck::paper;
use crate::model::dynamics;
use crate::params::Preset;
use crate::scenarios::{FIG6_OMEGA, FIG7_OMEGA, Section5};
use crate::simulation::normal_forces::{Variant, normal_forces};

/// Which normal-force variant reproduces Section 5's numbers: Delta theta at omega = 2.5 and 6
/// rad/s and where the both-skid state appears and the no-skid state ends, located by bisection.
pub fn section5_comparison(s5: &Section5) -> String {
    use crate::simulation::sweep::Change;
    let mut s = format!(
        "Section 5 (paper: Delta theta = {} and {} deg at omega = {} and {} rad/s; both-skid from about {} rad/s; no-skid gone by about {} rad/s):",
        paper::SECTION5_DELTA_THETA_DEG[0],
        paper::SECTION5_DELTA_THETA_DEG[1],
        FIG6_OMEGA,
        FIG7_OMEGA,
        paper::SECTION5_BOTH_SKID_ONSET,
        paper::SECTION5_NO_SKID_GONE,
    );
    let located = |t: Option<&crate::simulation::sweep::Transition>| match t {
        None => "not found in the sweep".to_string(),
        Some(t) if !t.located => format!(
            "{:.4} rad/s (bracket [{:.5}, {:.5}]: a run inside it failed)",
            t.omega, t.bracket[0], t.bracket[1]
        ),
        Some(t) if t.clean => format!("{:.4} rad/s", t.omega),
        Some(t) => format!(
            "{:.4} rad/s (not a single frequency: runs from rest reach different steady motions within {:.0e} rad/s, {} flips in the local scan)",
            t.omega,
            crate::simulation::sweep::TRANSITION_TOLERANCE * 3.0,
            t.local_flips
        ),
    };
    for v in s5.variants() {
        let sum = &v.summary;
        let no_skid_end = sum
            .transitions
            .iter()
            .rev()
            .find(|t| t.state == "no_skid" && t.change == Change::Disappears);
        s += &format!(
            " {:?}: Delta theta = {:.1} and {:.1} deg, both-skid from {}, no-skid gone from {};",
            v.normal_forces,
            v.at_fig6.delta_theta_deg,
            v.at_fig7.delta_theta_deg,
            located(sum.first("both_skid", Change::Appears)),
            located(no_skid_end),
        );
    }
    s.trim_end_matches(';').to_string() + "."
}

/// The largest residual of the static balance (28) for wheel forces N = (N1a, N1b, N2):
/// vertical force and the two moments about c1, with the positions written from the geometry
/// (body frame, origin c1), relative to the weight (m1 + m2) g. Independent of the generated
/// system, which takes moments about p1.
pub fn static_balance_residual(
    n: [f64; 3],
    phi: f64,
    p: &crate::params::Physical,
    d: f64,
    g: f64,
) -> f64 {
    let (s, c) = phi.sin_cos();
    let (h1, h2) = (p.l1 - p.b1, p.l2 - p.b2);
    let wheels = [(-p.b1, d), (-p.b1, -d), (h1 - p.l2 * c, -p.l2 * s)];
    let c2 = (h1 - h2 * c, -h2 * s);
    let across: f64 = (0..3).map(|k| n[k] * wheels[k].1).sum::<f64>() - p.m2 * g * c2.1;
    let along: f64 = (0..3).map(|k| n[k] * wheels[k].0).sum::<f64>() - p.m2 * g * c2.0;
    let vertical: f64 = n.iter().sum::<f64>() - (p.m1 + p.m2) * g;
    across.abs().max(along.abs()).max(vertical.abs()) / ((p.m1 + p.m2) * g)
}

/// Angles at which eq (29) is compared, rad.
pub(super) const EQ29_ANGLES: [f64; 3] = [0.0, 0.3, 0.6];

pub(super) fn eq29_entry(s5: &Section5) -> Entry {
    let p = Preset::RobotHybrid
        .physical()
        .expect("robot-hybrid is dimensional");
    let contact = Preset::RobotHybrid
        .contact()
        .expect("robot-hybrid has contact values");
    let (d, g) = (contact.d, contact.gravity);
    let mut text = String::new();
    let (mut max_gap, mut vector_residual, mut printed_residual): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for phi in EQ29_ANGLES {
        let v = normal_forces(Variant::Vector, phi.cos(), phi.sin(), &p, d, g)
            .expect("regular at the robot");
        let pr = normal_forces(Variant::Printed, phi.cos(), phi.sin(), &p, d, g)
            .expect("regular at the robot");
        let gap = (0..3).map(|i| (v[i] - pr[i]).abs()).fold(0.0, f64::max);
        max_gap = max_gap.max(gap / ((p.m1 + p.m2) * g));
        vector_residual = vector_residual.max(static_balance_residual(v, phi, &p, d, g));
        printed_residual = printed_residual.max(static_balance_residual(pr, phi, &p, d, g));
        text += &format!(
            "phi = {phi}: derived (N1a, N1b, N2) = ({:.5}, {:.5}, {:.5}) N, printed ({:.5}, {:.5}, {:.5}) N. ",
            v[0], v[1], v[2], pr[0], pr[1], pr[2]
        );
    }
    let backs = vector_residual < RELATIVE_TOLERANCE;
    let rejects = printed_residual > RELATIVE_TOLERANCE;
    text += &format!(
        "The static balance (28) about c1, written from the geometry independently of both: residual {vector_residual:.1e} of the weight for the derived forces, {printed_residual:.1e} for the printed ones (tolerance {RELATIVE_TOLERANCE:.0e}). "
    );
    text += &section5_comparison(s5);
    Entry {
        id: "eq29",
        status: verdict(max_gap < RELATIVE_TOLERANCE, backs, rejects),
        printed: "(29): rows [1 1 1; d -d -l2 sin phi; 0 0 l1 - l2 cos phi] N = [m1 + m2; m2 h2 sin phi; m1 b1 + m2 (l1 - l2 cos phi)] g".into(),
        derived: format!(
            "(28) with the true positions, moments about p1 (generated `normal_force_system`): A = [{}], rhs = {}",
            dynamics::NORMAL_FORCE_MATRIX_TEXT,
            dynamics::NORMAL_FORCE_RHS_TEXT
        ),
        evidence: format!("Section 5's robot, d = {d} m, g = {g} m/s^2: {}", text.trim_end()),
    }
}
