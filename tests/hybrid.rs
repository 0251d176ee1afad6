//! The hybrid friction dynamics (Sections 4, 5).
mod common;
use common::rel;
use twistcar::figures::hybrid_figures::section5_model;
use twistcar::simulation::hybrid::{self, Friction, HybridModel, mode_index};
use twistcar::simulation::integrator::Tolerances;
use twistcar::simulation::normal_forces::Variant;
use twistcar::simulation::noskid;
use twistcar::simulation::periodic::{self, TOLERANCES};

#[test]
fn with_ample_friction_the_hybrid_model_is_the_no_skid_model() {
    let m = section5_model(2.5);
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
    let h = hybrid::simulate(&model, t_end, dt, tol, None).unwrap();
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
        let (r, _) = periodic::periodic(&section5_model(omega), TOLERANCES).unwrap();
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
        let (r, _) = periodic::periodic(&section5_model(omega), TOLERANCES).unwrap();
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
        let model = section5_model(omega);
        let (a, _) = periodic::periodic(
            &model,
            Tolerances {
                rtol: 1e-10,
                atol: 1e-12,
            },
        )
        .unwrap();
        let model = section5_model(omega);
        let (b, _) = periodic::periodic(
            &model,
            Tolerances {
                rtol: 5e-11,
                atol: 5e-13,
            },
        )
        .unwrap();
        assert!(
            rel(a.s, b.s) < 1e-6,
            "omega = {omega}: S = {} vs {}",
            a.s,
            b.s
        );
    }
}

/// Near-frictionless axles and friction near the no-skid requirement invite chattering: every
/// run must end, either periodic with finite measures or with a named report, never a hang or NaN.
#[test]
fn chattering_prone_runs_end_with_a_result_or_a_report() {
    let mut outcomes = vec![];
    for mu in [0.01, 0.05, 0.15, 0.6, 2.0] {
        for omega in [1.0, 4.0, 8.0] {
            let m = section5_model(omega);
            let model = HybridModel::new(m.vehicle, Friction { mu, ..m.friction });
            match periodic::periodic(&model, TOLERANCES) {
                Ok((r, _)) => {
                    for x in [r.delta_theta_deg, r.s, r.v, r.w, r.energy_residual] {
                        assert!(x.is_finite(), "mu = {mu}, omega = {omega}: {r:?}");
                    }
                    assert!(
                        r.energy_residual < 1e-8,
                        "mu = {mu}, omega = {omega}: {}",
                        r.energy_residual
                    );
                    outcomes.push((mu, omega, format!("periodic: {}", r.converged)));
                }
                Err(
                    e @ (hybrid::HybridError::Chattering { .. }
                    | hybrid::HybridError::NoConsistentMode { .. }),
                ) => outcomes.push((mu, omega, e.to_string())),
                Err(e) => panic!("mu = {mu}, omega = {omega}: unexpected {e}"),
            }
        }
    }
    assert_eq!(outcomes.len(), 15);
}

#[test]
fn printed_normal_forces_are_selectable_and_differ() {
    let m = section5_model(2.5);
    let printed = HybridModel::new(
        m.vehicle,
        Friction {
            normal_forces: Variant::Printed,
            ..m.friction
        },
    );
    let (a, _) = periodic::periodic(&m, TOLERANCES).unwrap();
    let (b, _) = periodic::periodic(&printed, TOLERANCES).unwrap();
    assert!(rel(a.s, b.s) > 1e-6, "{} {}", a.s, b.s);
}
