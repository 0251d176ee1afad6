//! The constrained dynamics of Section 2 in one linear system per skid state (eqs 7, 9, 30).
//!
//! With phi(t) prescribed, rows 1-3 of eq (7) and one row per axle give a 5x5 system in
//! (x'', y'', theta'', lambda_1, lambda_2):
//!
//! ```text
//!   sum_j M_ij q''_j - (W^T Lambda)_i = -B_i - M_i4 phi''              i = 1, 2, 3
//!   sticking axle k:  w_k . q'' = -(W' q')_k - W_k4 phi''               (eq 9)
//!   skidding axle k:  lambda_k = f_k  (= -mu N_k sgn sigma_k, eq 30)
//! ```
//!
//! Row 4 of eq (7) then gives the steering torque tau. M, B, W, W' q' are the generated ones.

use crate::model::dynamics;
use crate::params::Physical;
use nalgebra::{Matrix3, Vector3};

/// How each axle's row of the system is closed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AxleRow {
    Sticking,
    /// The axle skids and carries this lateral force (N).
    Force(f64),
}

#[derive(Clone, Copy, Debug)]
pub struct Accelerations {
    /// (x'', y'', theta'', phi'')
    pub qdd: [f64; 4],
    pub lambda: [f64; 2],
    /// Steering torque from row 4 of eq (7), N m.
    pub tau: f64,
}

/// Solves the system by the null-space method: with a = (x'', y'', theta''), the sticking rows
/// w_k . a = s_k fix a = a_p + N z (a_p a particular solution, N a basis of their null space),
/// and projecting M a - W_S^T Lambda_S = r on N eliminates the unknown forces:
/// (N^T M N) z = N^T (r - M a_p). The sticking forces then follow from
/// (W_S W_S^T) Lambda_S = W_S (M a - r). The systems are 1x1 to 3x3 instead of 5x5; None if
/// one is singular. (The tests check it against one dense 5x5 system.)
pub fn solve_mode(
    q: &[f64; 4],
    qd: &[f64; 4],
    phidd: f64,
    rows: [AxleRow; 2],
    p: &Physical,
) -> Option<Accelerations> {
    solve_with(&dynamics::constrained_terms(q, qd, p), phidd, rows)
}

/// As [`solve_mode`], from terms already evaluated.
pub fn solve_with(
    terms: &dynamics::Terms,
    phidd: f64,
    rows: [AxleRow; 2],
) -> Option<Accelerations> {
    let (m, b, w) = (
        &terms.mass_matrix,
        &terms.velocity_terms,
        &terms.constraint_rows,
    );
    let m3 = Matrix3::from_fn(|i, j| m[i][j]);
    let w3 = [
        Vector3::new(w[0][0], w[0][1], w[0][2]),
        Vector3::new(w[1][0], w[1][1], w[1][2]),
    ];
    // r = -B - M_i4 phi'' + sum over skidding axles of w_k f_k
    let mut r = Vector3::new(
        -b[0] - m[0][3] * phidd,
        -b[1] - m[1][3] * phidd,
        -b[2] - m[2][3] * phidd,
    );
    let mut lambda = [0.0; 2];
    for k in 0..2 {
        if let AxleRow::Force(f) = rows[k] {
            r += w3[k] * f;
            lambda[k] = f;
        }
    }
    let s = |k: usize| -terms.constraint_drift[k] - w[k][3] * phidd;
    let accel = match rows {
        [AxleRow::Sticking, AxleRow::Sticking] => {
            // one inverse of the Gram matrix serves the particular solution and the forces
            let g = gram2_inverse(&w3[0], &w3[1])?;
            let c = mul2(&g, [s(0), s(1)]);
            let a_p = w3[0] * c[0] + w3[1] * c[1];
            let n = w3[0].cross(&w3[1]);
            let z = n.dot(&(r - m3 * a_p)) / nonzero(n.dot(&(m3 * n)))?;
            let accel = a_p + n * z;
            let residual = m3 * accel - r;
            lambda = mul2(&g, [w3[0].dot(&residual), w3[1].dot(&residual)]);
            accel
        }
        [AxleRow::Sticking, AxleRow::Force(_)] | [AxleRow::Force(_), AxleRow::Sticking] => {
            let k = if rows[0] == AxleRow::Sticking { 0 } else { 1 };
            let wk = w3[k];
            let wk2 = nonzero(wk.norm_squared())?;
            let a_p = wk * (s(k) / wk2);
            let helper = if wk.x.abs() < 0.9 * wk.norm() {
                Vector3::x()
            } else {
                Vector3::y()
            };
            let n1 = wk.cross(&helper).normalize();
            let n2 = wk.cross(&n1).normalize();
            let (mn1, mn2) = (m3 * n1, m3 * n2);
            let projected = [[n1.dot(&mn1), n1.dot(&mn2)], [n2.dot(&mn1), n2.dot(&mn2)]];
            let rest = r - m3 * a_p;
            let z = mul2(&inverse2(&projected)?, [n1.dot(&rest), n2.dot(&rest)]);
            let accel = a_p + n1 * z[0] + n2 * z[1];
            lambda[k] = wk.dot(&(m3 * accel - r)) / wk2;
            accel
        }
        _ => solve3(&m3, &r)?,
    };
    let qdd = [accel.x, accel.y, accel.z, phidd];
    if !qdd.iter().chain(&lambda).all(|v| v.is_finite()) {
        return None;
    }
    let tau = (0..4).map(|j| m[3][j] * qdd[j]).sum::<f64>() + b[3]
        - w[0][3] * lambda[0]
        - w[1][3] * lambda[1];
    Some(Accelerations { qdd, lambda, tau })
}

fn nonzero(x: f64) -> Option<f64> {
    (x.abs() > f64::MIN_POSITIVE && x.is_finite()).then_some(x)
}

// The systems here are 2x2 and 3x3 and well scaled (Gram matrices, projected inertias), so
// explicit inverses are accurate enough and several times faster than a general LU.

/// The inverse of the Gram matrix of two rows; None if they are parallel.
fn gram2_inverse(a: &Vector3<f64>, b: &Vector3<f64>) -> Option<[[f64; 2]; 2]> {
    let ab = a.dot(b);
    inverse2(&[[a.dot(a), ab], [ab, b.dot(b)]])
}

fn inverse2(a: &[[f64; 2]; 2]) -> Option<[[f64; 2]; 2]> {
    let inv_det = 1.0 / nonzero(a[0][0] * a[1][1] - a[0][1] * a[1][0])?;
    Some([
        [a[1][1] * inv_det, -a[0][1] * inv_det],
        [-a[1][0] * inv_det, a[0][0] * inv_det],
    ])
}

fn mul2(a: &[[f64; 2]; 2], x: [f64; 2]) -> [f64; 2] {
    [
        a[0][0] * x[0] + a[0][1] * x[1],
        a[1][0] * x[0] + a[1][1] * x[1],
    ]
}

/// M x = r by the adjugate; None if M is singular.
fn solve3(m: &Matrix3<f64>, r: &Vector3<f64>) -> Option<Vector3<f64>> {
    let (c0, c1, c2) = (m.column(0), m.column(1), m.column(2));
    let det = nonzero(c0.dot(&c1.cross(&c2)))?;
    Some(
        Vector3::new(
            r.dot(&c1.cross(&c2)),
            c0.dot(&r.cross(&c2)),
            c0.dot(&c1.cross(r)),
        ) / det,
    )
}

/// W v for the two constraint rows: the skid velocities sigma = W q' (eq 2) for v = q'.
pub fn apply_rows(w: &[[f64; 4]; 2], v: &[f64; 4]) -> [f64; 2] {
    w.map(|row| (0..4).map(|j| row[j] * v[j]).sum())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same equations as [`solve_mode`], as one dense 5x5 system (the reference in the tests).
    fn solve_mode_dense(
        q: &[f64; 4],
        qd: &[f64; 4],
        phidd: f64,
        rows: [AxleRow; 2],
        p: &Physical,
    ) -> Option<Accelerations> {
        let terms = dynamics::constrained_terms(q, qd, p);
        let (m, b, w) = (
            &terms.mass_matrix,
            &terms.velocity_terms,
            &terms.constraint_rows,
        );
        let mut a = nalgebra::Matrix5::zeros();
        let mut rhs = nalgebra::Vector5::zeros();
        for i in 0..3 {
            for j in 0..3 {
                a[(i, j)] = m[i][j];
            }
            a[(i, 3)] = -w[0][i];
            a[(i, 4)] = -w[1][i];
            rhs[i] = -b[i] - m[i][3] * phidd;
        }
        for k in 0..2 {
            match rows[k] {
                AxleRow::Sticking => {
                    for j in 0..3 {
                        a[(3 + k, j)] = w[k][j];
                    }
                    rhs[3 + k] = -terms.constraint_drift[k] - w[k][3] * phidd;
                }
                AxleRow::Force(f) => {
                    a[(3 + k, 3 + k)] = 1.0;
                    rhs[3 + k] = f;
                }
            }
        }
        let x = a.lu().solve(&rhs)?;
        let qdd = [x[0], x[1], x[2], phidd];
        let lambda = [x[3], x[4]];
        let tau = (0..4).map(|j| m[3][j] * qdd[j]).sum::<f64>() + b[3]
            - w[0][3] * lambda[0]
            - w[1][3] * lambda[1];
        Some(Accelerations { qdd, lambda, tau })
    }

    #[test]
    fn null_space_solve_matches_the_dense_system_in_every_mode() {
        let p = crate::params::Preset::Robot.physical().unwrap();
        let modes = [
            [AxleRow::Sticking, AxleRow::Sticking],
            [AxleRow::Force(0.3), AxleRow::Sticking],
            [AxleRow::Sticking, AxleRow::Force(-0.2)],
            [AxleRow::Force(0.1), AxleRow::Force(0.4)],
        ];
        for (i, phi) in [0.3, 1.9, -2.7, 3.1].iter().enumerate() {
            let q = [0.1, -0.2, 0.7 * i as f64, *phi];
            let qd = [0.3, -0.1, 0.5, 0.8];
            for rows in modes {
                let a = solve_mode(&q, &qd, 0.4, rows, &p).unwrap();
                let b = solve_mode_dense(&q, &qd, 0.4, rows, &p).unwrap();
                for k in 0..4 {
                    assert!(
                        (a.qdd[k] - b.qdd[k]).abs() < 1e-11 * (1.0 + b.qdd[k].abs()),
                        "{rows:?}: {a:?} vs {b:?}"
                    );
                }
                for k in 0..2 {
                    assert!(
                        (a.lambda[k] - b.lambda[k]).abs() < 1e-11 * (1.0 + b.lambda[k].abs()),
                        "{rows:?}: {a:?} vs {b:?}"
                    );
                }
                assert!((a.tau - b.tau).abs() < 1e-11 * (1.0 + b.tau.abs()));
            }
        }
    }
}
