//! Rolling resistance (issue 22): the derived damping against the Rayleigh function written by
//! hand, the reduced ODE against the DAE, the exact steady motion against runs from rest and
//! from other starts, and its Floquet multiplier against the decay those runs show.

mod common;

use rand::Rng;
use std::f64::consts::{PI, TAU};
use twistcar::asymptotics::steady::{self, SteadyMotion};
use twistcar::model::{dynamics, reduced as emitted};
use twistcar::params::{Nondimensional, Physical, Resistance, Rolling};
use twistcar::simulation::input::{Phase, Steering};
use twistcar::simulation::integrator::Tolerances;
use twistcar::simulation::noskid::{self, Vehicle};
use twistcar::simulation::reduced;

const TIGHT: Tolerances = Tolerances {
    rtol: 1e-12,
    atol: 1e-14,
};

fn random_resistance(r: &mut rand::rngs::StdRng) -> Resistance {
    Resistance {
        rho1: r.random_range(0.2..1.5),
        rho2: r.random_range(0.2..1.5),
        delta1: r.random_range(0.0..0.5),
        delta2: r.random_range(0.0..0.5),
    }
}

/// R = 1/2 sum_i k_i (u_i^2 + d_i^2 omega_i^2) from the kinematics, typed here: with c1' the
/// centre of mass 1's velocity, u1 = c1' . e1 (b1 theta' e1_perp is across link 1) and
/// u2 = c1' . e2 + h1 theta' sin(phi) (l2 (theta' + phi') e2_perp is across link 2).
fn rayleigh_by_hand(q: &[f64; 4], qd: &[f64; 4], p: &Physical, r: &Rolling) -> f64 {
    let (th, ph) = (q[2], q[3]);
    let h1 = p.l1 - p.b1;
    let u1 = qd[0] * th.cos() + qd[1] * th.sin();
    let u2 = qd[0] * (th + ph).cos() + qd[1] * (th + ph).sin() + h1 * qd[2] * ph.sin();
    let (w1, w2) = (qd[2], qd[2] + qd[3]);
    0.5 * (r.k1 * (u1 * u1 + r.d1 * r.d1 * w1 * w1) + r.k2 * (u2 * u2 + r.d2 * r.d2 * w2 * w2))
}

#[test]
fn the_damping_matrix_is_the_rayleigh_functions_hessian() {
    let mut rng = common::rng(221);
    for _ in 0..50 {
        let p = common::random_physical(&mut rng);
        let rolling = random_resistance(&mut rng).to_rolling(p.l1, p.m1, 1.3);
        let (q, qd) = common::random_state(&mut rng);
        let d = dynamics::damping_matrix_at(&dynamics::Angles::of(&q), &p, &rolling);
        let form: f64 = (0..4)
            .map(|i| (0..4).map(|j| qd[i] * d[i][j] * qd[j]).sum::<f64>())
            .sum();
        let want = 2.0 * rayleigh_by_hand(&q, &qd, &p, &rolling);
        assert!(common::rel(form, want) < 1e-12, "{form} vs {want}");
        for (i, row) in d.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                assert_eq!(*x, d[j][i], "D is symmetric");
            }
        }
    }
}

#[test]
fn the_drag_rate_is_never_negative() {
    let mut rng = common::rng(222);
    for _ in 0..2000 {
        let p = common::random_nondimensional(&mut rng);
        let r = random_resistance(&mut rng);
        let phi = rng.random_range(-PI..PI);
        let [c, _] = emitted::rolling_coefficients(phi, &p, &r);
        assert!(c >= 0.0, "c = {c} at phi = {phi}, {p:?}, {r:?}");
    }
}

fn steering(phi0: f64, eps: f64, omega: f64) -> Steering {
    Steering {
        phi0,
        eps,
        omega,
        phase: Phase::Sin,
    }
}

#[test]
fn the_reduced_ode_with_rolling_agrees_with_the_dae() {
    let mut rng = common::rng(223);
    for k in 0..6 {
        let p = common::random_physical(&mut rng);
        let omega = rng.random_range(0.5..2.0);
        let phi0 = if k % 2 == 0 { 0.0 } else { PI };
        let eps = rng.random_range(0.3..0.7);
        let resistance = random_resistance(&mut rng);
        let vehicle = Vehicle {
            p,
            steering: steering(phi0, eps, omega),
            rolling: resistance.to_rolling(p.l1, p.m1, omega),
        };
        let t_end = 15.0 * vehicle.steering.period();
        let dt = vehicle.steering.period() / 10.0;
        let dae = noskid::simulate(&vehicle, t_end, dt, TIGHT).unwrap();
        let nd = p.nondimensional();
        let red = reduced::simulate_resisted(
            &nd,
            &vehicle.rolling.nondimensional(&p, omega),
            steering(phi0, eps, 1.0),
            0.0,
            t_end * omega,
            dt * omega,
            TIGHT,
        )
        .unwrap();
        common::assert_dae_is_reduced(&dae, &red.v1, p.l1 * omega);
        // the energy audit: T(t) - T(0) = W - D, D now the rolling drag's int 2R dt
        let first = &dae.samples[0];
        let last = dae.samples.last().unwrap();
        let balance = (last.kinetic_energy - first.kinetic_energy) - (last.work - last.dissipation);
        assert!(last.dissipation > 0.0);
        assert!(
            balance.abs() < 1e-9 * last.work.abs().max(last.dissipation),
            "energy residual {balance}"
        );
    }
}

/// Periods after which a deviation has shrunk below 1e-13.
fn periods_to_settle(s: &SteadyMotion) -> usize {
    (1e-13f64.ln() / s.multiplier.ln()).ceil() as usize + 1
}

#[test]
fn the_exact_steady_motion_is_what_runs_from_rest_settle_to() {
    let mut rng = common::rng(224);
    for k in 0..20 {
        let p = common::random_nondimensional(&mut rng);
        let r = random_resistance(&mut rng);
        let phi0 = if k % 2 == 0 { 0.0 } else { PI };
        let input = steering(phi0, rng.random_range(0.3..0.8), 1.0);
        let exact = steady::steady_motion(&p, &r, &input.oscillation()).unwrap();
        let periods = periods_to_settle(&exact);
        assert!(periods < 400, "multiplier {}", exact.multiplier);
        let per_period = 32;
        let run = reduced::simulate_resisted(
            &p,
            &r,
            input,
            0.0,
            TAU * periods as f64,
            TAU / per_period as f64,
            TIGHT,
        )
        .unwrap();
        let scale = exact.v.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let stride = exact.nodes / per_period;
        let last_period = run.v.len() - 1 - per_period;
        for j in 0..per_period {
            let (v, v1) = (run.v[last_period + j], run.v1[last_period + j]);
            let (want, want_v1) = (exact.v[j * stride], exact.v1[j * stride]);
            assert!(
                (v - want).abs() < 1e-9 * scale && (v1 - want_v1).abs() < 1e-9 * scale,
                "vehicle {k}, node {j}: run {v} {v1} vs exact {want} {want_v1}"
            );
        }
        // the means over the last period, from the run's int v dt and int v1 dt
        let last_mean =
            |integral: &[f64]| (integral[integral.len() - 1] - integral[integral.len() - 2]) / TAU;
        let (mean, mean_v1) = (
            last_mean(&run.v_integral_at_periods),
            last_mean(&run.v1_integral_at_periods),
        );
        assert!(
            (mean - exact.mean_v).abs() < 1e-9 * scale
                && (mean_v1 - exact.mean_v1).abs() < 1e-9 * scale,
            "vehicle {k}: means {mean} {mean_v1} vs exact {} {}",
            exact.mean_v,
            exact.mean_v1
        );
        // the deviation's decay over the first two periods is the multiplier (the issue's
        // 1e-3; the run's error over the deviation it measures is 1e-12 / multiplier here)
        let at = |m: usize| run.v[m * per_period];
        let ratio = (at(2) - at(1)) / (at(1) - at(0));
        assert!(
            (ratio / exact.multiplier - 1.0).abs() < 1e-3,
            "decay {ratio} vs multiplier {}",
            exact.multiplier
        );
    }
}

#[test]
fn every_start_settles_to_the_one_steady_motion() {
    // Bizyaev, Borisov and Mamaev's Proposition 2: one attracting periodic motion when k_i > 0
    let mut rng = common::rng(225);
    for _ in 0..5 {
        let p = common::random_nondimensional(&mut rng);
        let r = random_resistance(&mut rng);
        let input = steering(PI, 0.5, 1.0);
        let exact = steady::steady_motion(&p, &r, &input.oscillation()).unwrap();
        let periods = periods_to_settle(&exact);
        let scale = exact.v.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for _ in 0..3 {
            let v0 = rng.random_range(-3.0..3.0);
            let run =
                reduced::simulate_resisted(&p, &r, input, v0, TAU * periods as f64, TAU, TIGHT)
                    .unwrap();
            let end = *run.v.last().unwrap();
            assert!(
                (end - exact.v[0]).abs() < 1e-9 * scale,
                "from v0 = {v0}: {end} vs {}",
                exact.v[0]
            );
        }
    }
}

#[test]
fn the_dae_from_rest_decays_by_the_multiplier_and_settles_to_the_exact_speed() {
    let mut rng = common::rng(226);
    for k in 0..4 {
        let p = common::random_physical(&mut rng);
        let omega = rng.random_range(0.5..2.0);
        let phi0 = if k % 2 == 0 { 0.0 } else { PI };
        let resistance = random_resistance(&mut rng);
        let vehicle = Vehicle {
            p,
            steering: steering(phi0, 0.5, omega),
            rolling: resistance.to_rolling(p.l1, p.m1, omega),
        };
        let nd: Nondimensional = p.nondimensional();
        let exact =
            steady::steady_motion(&nd, &resistance, &vehicle.steering.oscillation()).unwrap();
        let periods = periods_to_settle(&exact);
        let period = vehicle.steering.period();
        let dae = noskid::simulate(&vehicle, period * periods as f64, period, TIGHT).unwrap();
        let at = |m: usize| dae.samples[m].v1;
        let ratio = (at(2) - at(1)) / (at(1) - at(0));
        assert!(
            (ratio / exact.multiplier - 1.0).abs() < 1e-3,
            "DAE decay {ratio} vs multiplier {}",
            exact.multiplier
        );
        let speed = p.l1 * omega;
        let scale = exact.v1.iter().fold(0.0f64, |m, v| m.max(v.abs())) * speed;
        let end = dae.samples.last().unwrap().v1;
        assert!(
            (end - exact.v1[0] * speed).abs() < 1e-9 * scale,
            "DAE {end} vs exact {}",
            exact.v1[0] * speed
        );
        // mean over the last period from int v1 dt
        let integrals = &dae.v1_integral_at_periods;
        let mean = (integrals[integrals.len() - 1] - integrals[integrals.len() - 2]) / period;
        assert!((mean - exact.mean_v1 * speed).abs() < 1e-9 * scale);
    }
}

#[test]
fn the_ideal_model_has_no_steady_motion() {
    let p = twistcar::params::Preset::Robot
        .physical()
        .unwrap()
        .nondimensional();
    let input = steering(PI, 0.6, 1.0);
    assert_eq!(
        steady::steady_motion(&p, &Resistance::NONE, &input.oscillation()).unwrap_err(),
        steady::SteadyError::NoResistance
    );
}

#[test]
fn the_steady_speed_is_v2_eps_squared_with_an_error_of_order_eps4() {
    use twistcar::model::expansion as e;
    let mut rng = common::rng(227);
    for k in 0..6 {
        let p = common::random_nondimensional(&mut rng);
        let r = random_resistance(&mut rng);
        let (phi0, v2, v1_v2) = if k % 2 == 0 {
            (
                0.0,
                e::steady_v2_phi0_0(&p, &r),
                e::steady_v1_v2_phi0_0(&p, &r),
            )
        } else {
            (
                PI,
                e::steady_v2_phi0_pi(&p, &r),
                e::steady_v1_v2_phi0_pi(&p, &r),
            )
        };
        let errors = |eps: f64| {
            let exact =
                steady::steady_motion(&p, &r, &steering(phi0, eps, 1.0).oscillation()).unwrap();
            (
                (exact.mean_v - v2 * eps * eps).abs(),
                (exact.mean_v1 - v1_v2 * eps * eps).abs(),
            )
        };
        let (coarse, fine) = (errors(0.08), errors(0.04));
        for (a, b) in [(coarse.0, fine.0), (coarse.1, fine.1)] {
            let order = (a / b).log2();
            assert!(
                (order - 4.0).abs() < 0.2,
                "vehicle {k}: error order {order}"
            );
        }
    }
}

#[test]
fn v2_times_the_drag_rate_at_phi0_is_the_ideal_models_a2() {
    // V2 c(phi0) against Section 3.2's a2 of the ideal model: two derivations meet (the steady
    // speed's and the expansion's), with c(phi0) from the reduction's c(phi)
    use twistcar::model::expansion as e;
    let mut rng = common::rng(228);
    for _ in 0..20 {
        let p = common::random_nondimensional(&mut rng);
        let r = random_resistance(&mut rng);
        for (v2, drag, a2, v1_v2, v1_a2) in [
            (
                e::steady_v2_phi0_0(&p, &r),
                emitted::rolling_coefficients(0.0, &p, &r)[0],
                e::a2_phi0_0(&p),
                e::steady_v1_v2_phi0_0(&p, &r),
                e::v1_a2_phi0_0(&p),
            ),
            (
                e::steady_v2_phi0_pi(&p, &r),
                emitted::rolling_coefficients(PI, &p, &r)[0],
                e::a2_phi0_pi(&p),
                e::steady_v1_v2_phi0_pi(&p, &r),
                e::v1_a2_phi0_pi(&p),
            ),
        ] {
            assert!(common::rel(v2 * drag, a2) < 1e-12, "{} vs {a2}", v2 * drag);
            assert!(common::rel(v1_v2 * drag, v1_a2) < 1e-12);
        }
    }
}
