//! The hybrid friction dynamics (Sections 4, 5).
mod common;
use common::rel;
use twistcar::scenarios;
use twistcar::simulation::hybrid::{self, Friction, HybridModel, mode_index};
use twistcar::simulation::integrator::Tolerances;
use twistcar::simulation::normal_forces::Variant;
use twistcar::simulation::noskid;
use twistcar::simulation::periodic::{self, TOLERANCES};

#[test]
fn with_ample_friction_the_hybrid_model_is_the_no_skid_model() {
    let m = scenarios::section5_model(2.5, Variant::Vector);
    let model = HybridModel::new(
        m.vehicle,
        Friction {
            mu: 1e3,
            ..m.friction
        },
    );
    let t_end = 10.0 * model.vehicle.steering.period();
    let dt = model.vehicle.steering.period() / 8.0;
    let tol = Tolerances {
        rtol: 1e-11,
        atol: 1e-13,
    };
    let h = hybrid::simulate(&model, t_end, dt, tol, None, hybrid::Recording::Everything).unwrap();
    let n = noskid::simulate(&model.vehicle, t_end, dt, tol).unwrap();
    assert_eq!(h.events, 0);
    let scale = n
        .samples
        .iter()
        .fold(0.0f64, |m, s| m.max(s.v1.abs()).max(s.x.abs()));
    for (r, s) in h.samples.iter().zip(&n.samples) {
        assert_eq!(mode_index(r.mode), 0);
        assert!(
            (r.y[0] - s.x).abs() < 1e-9 * scale
                && (r.y[2] - s.theta).abs() < 1e-9 * (1.0 + s.theta.abs()),
            "t = {}",
            s.t
        );
    }
}

#[test]
fn energy_balances_in_every_mode_sequence() {
    for omega in [2.5, 3.3, 6.0] {
        let (r, _) = periodic::periodic(
            &scenarios::section5_model(omega, Variant::Vector),
            TOLERANCES,
        )
        .unwrap();
        assert!(
            r.energy_residual < 1e-8,
            "omega = {omega}: energy residual {}",
            r.energy_residual
        );
        assert!(r.converged, "omega = {omega}");
    }
}

#[test]
fn steady_motion_is_half_period_antisymmetric() {
    for omega in [2.5, 6.0] {
        let (r, _) = periodic::periodic(
            &scenarios::section5_model(omega, Variant::Vector),
            TOLERANCES,
        )
        .unwrap();
        assert!(
            r.antisymmetry_residual < 1e-5,
            "omega = {omega}: {}",
            r.antisymmetry_residual
        );
    }
}

#[test]
fn halving_rtol_changes_s_by_less_than_1e6() {
    for omega in [2.5, 6.0] {
        let model = scenarios::section5_model(omega, Variant::Vector);
        let (a, _) = periodic::periodic(
            &model,
            Tolerances {
                rtol: 1e-10,
                atol: 1e-12,
            },
        )
        .unwrap();
        let model = scenarios::section5_model(omega, Variant::Vector);
        let (b, _) = periodic::periodic(
            &model,
            Tolerances {
                rtol: 5e-11,
                atol: 5e-13,
            },
        )
        .unwrap();
        assert!(
            rel(a.distance_per_cycle, b.distance_per_cycle) < 1e-6,
            "omega = {omega}: S = {} vs {}",
            a.distance_per_cycle,
            b.distance_per_cycle
        );
    }
}

/// Dynamic similarity: with the normal forces proportional to g and time measured in 1/omega,
/// the motion depends on omega and mu only through psi = l1 omega^2 / (mu g). Runs at the same
/// psi must reach the same steady motion: the same time in each skid state, the same S and
/// Delta theta, after the same number of periods, and W in units of omega^2. The pairs span
/// near-frictionless axles (mu = 0.01) to ample friction (mu = 2); the test fails if the contact
/// problem, the event location or the friction and normal forces break the scaling (it cannot
/// see an error that respects it).
#[test]
fn runs_at_the_same_psi_reach_the_same_motion() {
    let run = |mu: f64, omega: f64| {
        let m = scenarios::section5_model(omega, Variant::Vector);
        let model = HybridModel::new(m.vehicle, Friction { mu, ..m.friction });
        let (r, _) = periodic::periodic(&model, TOLERANCES)
            .unwrap_or_else(|e| panic!("mu = {mu}, omega = {omega}: {e}"));
        assert!(r.converged, "mu = {mu}, omega = {omega}");
        r
    };
    for ((mu_a, w_a), (mu_b, w_b)) in [
        ((0.01, 1.0), (0.04, 2.0)),
        ((0.05, 4.0), (0.2, 8.0)),
        ((0.15, 4.0), (0.6, 8.0)),
        ((2.0, 4.0), (0.5, 2.0)),
    ] {
        let (a, b) = (run(mu_a, w_a), run(mu_b, w_b));
        let at = format!("mu, omega = {mu_a}, {w_a} and {mu_b}, {w_b}");
        assert!((a.psi - b.psi).abs() < 1e-12 * a.psi, "{at}");
        let fa = a.fraction.values();
        let fb = b.fraction.values();
        for k in 0..4 {
            assert!((fa[k] - fb[k]).abs() < 1e-7, "{at}: {fa:?} vs {fb:?}");
        }
        assert!(
            rel(a.distance_per_cycle, b.distance_per_cycle) < 1e-7,
            "{at}: S {} vs {}",
            a.distance_per_cycle,
            b.distance_per_cycle
        );
        assert!(rel(a.delta_theta_deg, b.delta_theta_deg) < 1e-7, "{at}");
        let (wa, wb) = (
            a.work_per_cycle / (w_a * w_a),
            b.work_per_cycle / (w_b * w_b),
        );
        assert!(rel(wa, wb) < 1e-7, "{at}: W/omega^2 {wa} vs {wb}");
        assert_eq!(a.periods_to_converge, b.periods_to_converge, "{at}");
    }
}

/// At omega = 6 rad/s the front axle reverses and the rear alternates stick and skid: several
/// switches per period. With the cap set below that count the run must stop as chattering and say
/// so; with the default cap the same run is periodic.
#[test]
fn the_switch_cap_stops_a_run_that_switches_more_often_than_allowed() {
    let m = scenarios::section5_model(6.0, Variant::Vector);
    let (free, _) = periodic::periodic(&m, TOLERANCES).unwrap();
    let per_period = free.events as f64 / free.periods_to_converge.unwrap() as f64;
    assert!(per_period > 3.0, "{per_period} switches per period");
    let mut capped = scenarios::section5_model(6.0, Variant::Vector);
    capped.max_events_per_period = 2;
    match periodic::periodic(&capped, TOLERANCES) {
        Err(e @ hybrid::HybridError::Chattering { events, limit, .. }) => {
            assert_eq!((events, limit), (3, 2));
            let text = e.to_string();
            assert!(
                text.starts_with(
                    "chattering: 3 located events (skid-state switches and touches) in one period (limit 2)"
                ),
                "{text}"
            );
        }
        other => panic!("expected the cap to fire, got {:?}", other.map(|r| r.0)),
    }
}

/// Friction must oppose slip: every hybrid run checks at each step end, event and sample that a
/// skidding axle moves in its skid direction (s sigma >= 0) against its force (lambda sigma <= 0),
/// and stops with an error otherwise. These runs pass that check and between them visit all four skid states:
/// omega = 2.5 (no skid, front skids), 3.5 (rear skids, among others), 6 (front, both).
#[test]
fn skidding_axles_dissipate_in_runs_that_visit_every_state() {
    let mut visited = [false; 4];
    for omega in [2.5, 3.5, 6.0] {
        let (r, _) = periodic::periodic(
            &scenarios::section5_model(omega, Variant::Vector),
            TOLERANCES,
        )
        .unwrap_or_else(|e| panic!("omega = {omega}: {e}"));
        let f = r.fraction.values();
        for k in 0..4 {
            visited[k] |= f[k] > 0.0;
        }
    }
    assert_eq!(visited, [true; 4], "states visited");
}

/// The check itself: a skidding axle moving against its skid sign, or pushed along its slip, is
/// reported with the axle and the time.
#[test]
fn the_dissipation_check_reports_a_wrong_slip_direction() {
    use twistcar::simulation::hybrid::{Axle, check_dissipation};
    let rear_skids_forward = [Axle::Skid(1), Axle::Stick];
    assert!(check_dissipation(1.0, rear_skids_forward, [0.2, 0.0], [-3.0, 0.0], 1.0).is_ok());
    for (sigma, lambda) in [(-0.2, -3.0), (0.2, 3.0)] {
        let err = check_dissipation(1.5, rear_skids_forward, [sigma, 0.0], [lambda, 0.0], 1.0)
            .unwrap_err();
        assert!(
            err.to_string()
                .starts_with("friction does not oppose the slip of the rear axle at t = 1.5"),
            "{err}"
        );
    }
}

/// `--normal-forces printed` uses eq (29) as printed: its wheel forces are those of the printed
/// matrix, typed here from the paper, rows [1 1 1; d -d -l2 sin phi; 0 0 l1 - l2 cos phi] N =
/// [m1 + m2; m2 h2 sin phi; m1 b1 + m2 (l1 - l2 cos phi)] g with h2 = l2 - b2. Both variants
/// carry the whole weight, and they differ (errata `eq29` says which one balances moments).
#[test]
fn printed_normal_forces_are_those_of_the_printed_matrix() {
    let m = scenarios::section5_model(2.5, Variant::Vector);
    let printed = HybridModel::new(
        m.vehicle,
        Friction {
            normal_forces: Variant::Printed,
            ..m.friction
        },
    );
    let (p, d, g) = (&m.vehicle.p, m.friction.d, m.friction.gravity);
    for phi in [0.0, 0.3, -0.45, 0.6] {
        let (s, c) = (f64::sin(phi), f64::cos(phi));
        let a = nalgebra::Matrix3::new(1.0, 1.0, 1.0, d, -d, -p.l2 * s, 0.0, 0.0, p.l1 - p.l2 * c);
        let rhs = nalgebra::Vector3::new(
            p.m1 + p.m2,
            p.m2 * (p.l2 - p.b2) * s,
            p.m1 * p.b1 + p.m2 * (p.l1 - p.l2 * c),
        ) * g;
        let typed = a.lu().solve(&rhs).unwrap();
        let model = printed.wheel_forces(c, s).unwrap();
        for k in 0..3 {
            assert!(
                (model[k] - typed[k]).abs() < 1e-12 * (p.m1 + p.m2) * g,
                "phi = {phi}: {model:?} vs {typed:?}"
            );
        }
        let vector = m.wheel_forces(c, s).unwrap();
        for n in [model, vector] {
            assert!(((n[0] + n[1] + n[2]) - (p.m1 + p.m2) * g).abs() < 1e-12 * (p.m1 + p.m2) * g);
        }
        assert!(
            (vector[2] - model[2]).abs() > 1e-3 * g,
            "phi = {phi}: the variants agree"
        );
    }
}

#[test]
fn keeping_only_the_measured_period_changes_no_number_of_the_report() {
    for omega in [2.5, 3.2, 6.0] {
        let m = scenarios::section5_model(omega, Variant::Vector);
        let (steady, steady_run) = periodic::periodic(&m, TOLERANCES).unwrap();
        let (all, all_run) =
            periodic::periodic_recorded(&m, TOLERANCES, hybrid::Recording::Everything).unwrap();
        assert!(steady.converged, "omega = {omega}");
        assert_eq!(
            serde_json::to_string(&steady).unwrap(),
            serde_json::to_string(&all).unwrap(),
            "omega = {omega}"
        );
        // the steady run kept the measured period's samples (and those of the rest of its last
        // step), the full one every period's
        let k = steady_run.converged_at.unwrap();
        let (start, end) = (
            &steady_run.period_states[k],
            &steady_run.period_states[k + 1],
        );
        let tp = m.vehicle.steering.period();
        assert!(
            steady_run
                .samples
                .iter()
                .all(|r| r.t >= start.t - 1e-9 * tp)
        );
        let measured = steady_run
            .samples
            .iter()
            .filter(|r| r.t <= end.t + 1e-9 * tp)
            .count();
        assert_eq!(
            measured,
            periodic::SAMPLES_PER_PERIOD + 1,
            "omega = {omega}"
        );
        assert!(all_run.samples.len() > (k + 1) * periodic::SAMPLES_PER_PERIOD);
    }
}

/// The crossing that runs used to miss: at omega = 2.892 and 2.9 rad/s the rear axle's friction
/// force passes its bound and comes back within one integration step, so the step's end values
/// show nothing. With the interior search switched off, as the event location was before it, the
/// audit of the friction bound at the output samples catches the excursion and stops the run,
/// naming the axle; with it on, the crossing is located, the rear axle skids, and the run passes
/// the audit at every step end, event and sample.
#[test]
fn without_the_interior_search_the_audit_catches_the_missed_crossing() {
    for omega in [2.892, 2.9] {
        let mut m = scenarios::section5_model(omega, Variant::Vector);
        let t_end = 60.0;
        m.interior_search = false;
        match hybrid::simulate(
            &m,
            t_end,
            5e-4,
            TOLERANCES,
            None,
            hybrid::Recording::Everything,
        ) {
            Err(e @ hybrid::HybridError::FrictionBoundExceeded { axle, ratio, .. }) => {
                assert_eq!(axle, "rear", "omega = {omega}: {e}");
                assert!(ratio > 1.0 + hybrid::FRICTION_BOUND_SLACK, "{e}");
                assert!(
                    e.to_string()
                        .starts_with("the rear axle sticks beyond its friction bound at t = "),
                    "{e}"
                );
            }
            other => panic!(
                "omega = {omega}: expected the audit to stop the run, got {:?}",
                other.map(|r| r.events)
            ),
        }
        m.interior_search = true;
        let run = hybrid::simulate(
            &m,
            t_end,
            5e-4,
            TOLERANCES,
            None,
            hybrid::Recording::Everything,
        )
        .unwrap_or_else(|e| panic!("omega = {omega}: {e}"));
        assert!(
            run.samples.iter().any(|r| mode_index(r.mode) == 1),
            "omega = {omega}: the rear axle never skids alone"
        );
        let worst = run
            .friction_ratio
            .iter()
            .filter_map(|p| p[0])
            .fold(0.0, f64::max);
        assert!(
            worst <= 1.0 + hybrid::FRICTION_BOUND_SLACK,
            "omega = {omega}: rear friction ratio {worst}"
        );
    }
}

/// The audit itself: a sticking axle beyond its bound is reported with the axle, the time and
/// the ratio; on the bound (within the slack) it passes.
#[test]
fn the_audit_reports_a_sticking_axle_beyond_its_bound() {
    use twistcar::simulation::hybrid::{Axle, audit};
    let stick = [Axle::Stick, Axle::Stick];
    // mu N = 0.3 * 10 = 3 N at both axles
    let ok = audit(2.0, stick, [0.0; 2], [3.0, -2.0], [10.0, 10.0], 0.3, 1.0);
    assert!(ok.is_ok(), "{ok:?}");
    let err = audit(2.5, stick, [0.0; 2], [1.0, -3.03], [10.0, 10.0], 0.3, 1.0).unwrap_err();
    assert_eq!(
        err.to_string(),
        "the front axle sticks beyond its friction bound at t = 2.500000000 s: |lambda| / (mu N) = 1.010000000 (allowed 1 + 1e-9); a transition was missed"
    );
}

/// The event functions' rates (the screen's Hermite model uses them) are their time derivatives
/// along the run: a central difference of the recorded event values, between samples of the
/// same skid state, agrees with the rate to 1e-3 of the rates' scale. Where a sticking axle's
/// force changes sign between the samples, |lambda| has a kink and no central difference holds:
/// those are left out.
#[test]
fn event_rates_are_the_derivatives_of_the_event_values() {
    let model = scenarios::section5_model(2.5, Variant::Vector);
    let period = model.vehicle.steering.period();
    let dt = period / 4000.0;
    let run = hybrid::simulate(
        &model,
        2.0 * period,
        dt,
        TOLERANCES,
        None,
        hybrid::Recording::Everything,
    )
    .unwrap();
    let evaluate = |r: &hybrid::Record| model.evaluate(r.t, &r.y, r.mode).unwrap();
    let (mut checked, mut worst) = (0, 0f64);
    for w in run.samples.windows(3) {
        let (a, b, c) = (&w[0], &w[1], &w[2]);
        if a.mode != b.mode || b.mode != c.mode || (c.t - a.t - 2.0 * dt).abs() > 1e-12 {
            continue;
        }
        let (ea, eb, ec) = (evaluate(a), evaluate(b), evaluate(c));
        let rates = model.event_rates(b.t, &b.y, &eb, b.mode);
        let (ha, hc) = (
            model.event_values(&ea, a.mode),
            model.event_values(&ec, c.mode),
        );
        for k in 0..2 {
            let signs = [&ea, &eb, &ec].map(|e| e.acc.lambda[k] > 0.0);
            if b.mode[k] == hybrid::Axle::Stick && signs.iter().any(|s| *s != signs[0]) {
                continue;
            }
            let difference = (hc[k] - ha[k]) / (c.t - a.t);
            let scale = rates[k].abs().max(difference.abs()).max(1.0 / period);
            worst = worst.max((rates[k] - difference).abs() / scale);
            checked += 1;
        }
    }
    assert!(checked > 8000, "{checked} rates checked");
    assert!(
        worst < 1e-3,
        "rate against the central difference: {worst:e}"
    );
}
