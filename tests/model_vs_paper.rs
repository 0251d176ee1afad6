//! The generated inertial model against eqs (3) and (8) typed by hand.
mod common;
use common::*;
use twistcar::model::dynamics;

#[test]
fn mass_matrix_velocity_terms_and_constraints_match_the_paper() {
    let mut r = rng(1);
    for _ in 0..200 {
        let p = random_physical(&mut r);
        let (q, qd) = random_state(&mut r);
        let (m, mp) = (dynamics::mass_matrix(&q, &p), paper_mass_matrix(&q, &p));
        let scale = mp.iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    close(m[i][j], mp[i][j], scale, 1e-13),
                    "M[{i}][{j}]: {} vs {}",
                    m[i][j],
                    mp[i][j]
                );
            }
        }
        let (b, bp) = (
            dynamics::velocity_terms(&q, &qd, &p),
            paper_velocity_terms(&q, &qd, &p),
        );
        let scale = bp.iter().fold(1e-3f64, |a, x| a.max(x.abs()));
        for i in 0..4 {
            assert!(
                close(b[i], bp[i], scale, 1e-12),
                "B[{i}]: {} vs {}",
                b[i],
                bp[i]
            );
        }
        let (w, wp) = (
            dynamics::constraint_rows(&q, &p),
            paper_constraint_rows(&q, &p),
        );
        let (d, dp) = (
            dynamics::constraint_drift(&q, &qd, &p),
            paper_constraint_drift(&q, &qd, &p),
        );
        for i in 0..2 {
            for j in 0..4 {
                assert!(close(w[i][j], wp[i][j], 1.0, 1e-14), "W[{i}][{j}]");
            }
            assert!(
                close(d[i], dp[i], 1.0, 1e-13),
                "W' q'[{i}]: {} vs {}",
                d[i],
                dp[i]
            );
        }
    }
}

#[test]
fn kinetic_energy_is_half_qdot_m_qdot() {
    let mut r = rng(2);
    for _ in 0..100 {
        let p = random_physical(&mut r);
        let (q, qd) = random_state(&mut r);
        let m = paper_mass_matrix(&q, &p);
        let quad: f64 = (0..4)
            .map(|i| (0..4).map(|j| qd[i] * m[i][j] * qd[j]).sum::<f64>())
            .sum();
        assert!(rel(dynamics::kinetic_energy(&q, &qd, &p), 0.5 * quad) < 1e-13);
    }
}

#[test]
fn forward_speed_is_rear_axle_velocity_along_the_link() {
    let mut r = rng(3);
    for _ in 0..100 {
        let p = random_physical(&mut r);
        let (q, qd) = random_state(&mut r);
        // p1 = c1 - b1 e1 => p1' = c1' - b1 theta' e1_perp, and e1_perp . e1 = 0
        let v1 = qd[0] * q[2].cos() + qd[1] * q[2].sin();
        assert!(close(dynamics::forward_speed(&q, &qd, &p), v1, 1.0, 1e-14));
    }
}
