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

/// Solves the system in the cheapest way for each skid state, with a = (x'', y'', theta''):
/// - both axles stick: the null-space method. The rows w_k . a = s_k fix a = a_p + n z (a_p a
///   particular solution, n = w_1 x w_2), projecting M a - W^T Lambda = r on n gives
///   z = n . (r - M a_p) / (n . M n), and (W W^T) Lambda = W (M a - r) the forces;
/// - one axle sticks: the range-space method, a = M^-1 (r + w lambda) with lambda from its row;
/// - both skid: M a = r.
///
/// All by explicit 2x2 and 3x3 formulas instead of one 5x5 LU; None if a system is singular.
/// (The tests check every state against the dense 5x5 system.)
pub fn solve_mode(
    q: &[f64; 4],
    qd: &[f64; 4],
    phidd: f64,
    rows: [AxleRow; 2],
    p: &Physical,
) -> Option<Accelerations> {
    solve_with(&dynamics::constrained_terms(q, qd, p), phidd, rows)
}

/// As [`solve_mode`], from terms already evaluated. Always inlined, with the callers down to the
/// no-skid right-hand side: only then does the compiler see its fixed skid state and drop the
/// other branches (`#[inline]` alone left a call, and the no-skid DAE ran 15% slower).
#[inline(always)]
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
            // a_p = W_S^T G^-1 s with the Gram matrix G = W_S W_S^T; n = w_1 x w_2 spans the
            // null space
            let (w0, w1) = (&w3[0], &w3[1]);
            let (g00, g01, g11) = (w0.dot(w0), w0.dot(w1), w1.dot(w1));
            let n = w0.cross(w1);
            let mn = m3 * n;
            let inv_det = 1.0 / nonzero(g00 * g11 - g01 * g01)?;
            let inv_n_m_n = 1.0 / nonzero(n.dot(&mn))?;
            let g_inv = [
                [g11 * inv_det, -g01 * inv_det],
                [-g01 * inv_det, g00 * inv_det],
            ];
            let c = mul2(&g_inv, [s(0), s(1)]);
            let a_p = w0 * c[0] + w1 * c[1];
            let rest = r - m3 * a_p;
            let z = n.dot(&rest) * inv_n_m_n;
            // M a - r = M a_p + z M n - r
            let residual = mn * z - rest;
            lambda = mul2(&g_inv, [w0.dot(&residual), w1.dot(&residual)]);
            a_p + n * z
        }
        [AxleRow::Sticking, AxleRow::Force(_)] | [AxleRow::Force(_), AxleRow::Sticking] => {
            // one sticking row w . a = s: a = M^-1 (r + w lambda) with lambda from the row,
            // lambda = (s - w . M^-1 r) / (w . M^-1 w) (the range-space method; M is the
            // positive definite inertia of x, y, theta)
            let k = if rows[0] == AxleRow::Sticking { 0 } else { 1 };
            let wk = w3[k];
            let m_inv = inverse3(&m3)?;
            let (x, y) = (m_inv * r, m_inv * wk);
            lambda[k] = (s(k) - wk.dot(&x)) / nonzero(wk.dot(&y))?;
            x + y * lambda[k]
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

/// The axles' lateral accelerations as an affine function of their lateral forces,
/// sigma' = A Lambda + c (sigma' = W q'' + W' q' with q'' from M a = r + W^T Lambda): the
/// contact-space inverse inertia A = W M^-1 W^T (2x2, symmetric positive definite when the two
/// rows are independent) and the free accelerations c (Lambda = 0). None if M is singular.
pub fn contact_space(terms: &dynamics::Terms, phidd: f64) -> Option<([[f64; 2]; 2], [f64; 2])> {
    let (m, b, w) = (
        &terms.mass_matrix,
        &terms.velocity_terms,
        &terms.constraint_rows,
    );
    let inertia = ContactInertia::of(terms)?;
    let r = Vector3::new(
        -b[0] - m[0][3] * phidd,
        -b[1] - m[1][3] * phidd,
        -b[2] - m[2][3] * phidd,
    );
    let free = inertia.m_inv * r;
    let c = [0, 1].map(|k| inertia.w3[k].dot(&free) + terms.constraint_drift[k] + w[k][3] * phidd);
    Some((inertia.a, c))
}

/// The velocities (x', y', theta') with the skid velocities of the axles `in_contact` set to
/// zero by the lateral impulse that does it, q' -> q' + M^-1 W_Q^T p with W_Q M^-1 W_Q^T p =
/// -sigma_Q (the correction of least kinetic energy). None if M or A_QQ is singular.
pub fn zero_slip_velocity(
    terms: &dynamics::Terms,
    qd: &[f64; 4],
    in_contact: [bool; 2],
) -> Option<[f64; 3]> {
    let inertia = ContactInertia::of(terms)?;
    let sigma = apply_rows(&terms.constraint_rows, qd);
    let p = solve_on_axles(&inertia.a, sigma.map(|s| -s), in_contact)?;
    let u = &inertia.m_inv_w;
    let v = Vector3::new(qd[0], qd[1], qd[2]) + u[0] * p[0] + u[1] * p[1];
    Some([v.x, v.y, v.z])
}

/// M^-1, the rows w_k over (x, y, theta), M^-1 w_k and A = W M^-1 W^T at one state.
struct ContactInertia {
    m_inv: Matrix3<f64>,
    w3: [Vector3<f64>; 2],
    m_inv_w: [Vector3<f64>; 2],
    a: [[f64; 2]; 2],
}

impl ContactInertia {
    fn of(terms: &dynamics::Terms) -> Option<Self> {
        let (m, w) = (&terms.mass_matrix, &terms.constraint_rows);
        let m_inv = inverse3(&Matrix3::from_fn(|i, j| m[i][j]))?;
        let w3 = [0, 1].map(|k| Vector3::new(w[k][0], w[k][1], w[k][2]));
        let m_inv_w = w3.map(|wk| m_inv * wk);
        let a = [0, 1].map(|i| [0, 1].map(|j| w3[i].dot(&m_inv_w[j])));
        Some(ContactInertia {
            m_inv,
            w3,
            m_inv_w,
            a,
        })
    }
}

/// x with (A x)_k = r_k for the axles k in `axles` and x_k = 0 for the others (the 2x2 or 1x1
/// system on those axles, by its explicit inverse); None if that system is singular.
pub fn solve_on_axles(a: &[[f64; 2]; 2], r: [f64; 2], axles: [bool; 2]) -> Option<[f64; 2]> {
    Some(match axles {
        [true, true] => {
            let det = nonzero(a[0][0] * a[1][1] - a[0][1] * a[1][0])?;
            [
                (a[1][1] * r[0] - a[0][1] * r[1]) / det,
                (a[0][0] * r[1] - a[1][0] * r[0]) / det,
            ]
        }
        [true, false] => [r[0] / nonzero(a[0][0])?, 0.0],
        [false, true] => [0.0, r[1] / nonzero(a[1][1])?],
        [false, false] => [0.0, 0.0],
    })
}

fn nonzero(x: f64) -> Option<f64> {
    (x.abs() > f64::MIN_POSITIVE && x.is_finite()).then_some(x)
}

// The systems here are 2x2 and 3x3 and well scaled (Gram matrices, the inertia), so explicit
// inverses are accurate enough and several times faster than a general LU.

fn mul2(a: &[[f64; 2]; 2], x: [f64; 2]) -> [f64; 2] {
    [
        a[0][0] * x[0] + a[0][1] * x[1],
        a[1][0] * x[0] + a[1][1] * x[1],
    ]
}

/// The inverse of M by its adjugate; None if M is singular.
fn inverse3(m: &Matrix3<f64>) -> Option<Matrix3<f64>> {
    let (c0, c1, c2) = (m.column(0), m.column(1), m.column(2));
    let (r0, r1, r2) = (c1.cross(&c2), c2.cross(&c0), c0.cross(&c1));
    let inv_det = 1.0 / nonzero(c0.dot(&r0))?;
    // the rows of the inverse are the cross products of M's columns
    Some(Matrix3::from_rows(&[r0.transpose(), r1.transpose(), r2.transpose()]) * inv_det)
}

/// M x = r by the adjugate; None if M is singular.
pub fn solve3(m: &Matrix3<f64>, r: &Vector3<f64>) -> Option<Vector3<f64>> {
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

    /// The same equations as [`solve_mode`] with row 4 of eq (7) among them, as one dense 6x6
    /// system in (x'', y'', theta'', lambda_1, lambda_2, tau) (the reference in the tests): the
    /// torque is solved for, not computed by the production formula.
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
        let mut a = nalgebra::Matrix6::zeros();
        let mut rhs = nalgebra::Vector6::zeros();
        // rows 1-4 of eq (7): M q'' + B = W^T Lambda + (0, 0, 0, tau)
        for i in 0..4 {
            for j in 0..3 {
                a[(i, j)] = m[i][j];
            }
            a[(i, 3)] = -w[0][i];
            a[(i, 4)] = -w[1][i];
            rhs[i] = -b[i] - m[i][3] * phidd;
        }
        a[(3, 5)] = -1.0;
        for k in 0..2 {
            match rows[k] {
                AxleRow::Sticking => {
                    for j in 0..3 {
                        a[(4 + k, j)] = w[k][j];
                    }
                    rhs[4 + k] = -terms.constraint_drift[k] - w[k][3] * phidd;
                }
                AxleRow::Force(f) => {
                    a[(4 + k, 3 + k)] = 1.0;
                    rhs[4 + k] = f;
                }
            }
        }
        let x = a.lu().solve(&rhs)?;
        Some(Accelerations {
            qdd: [x[0], x[1], x[2], phidd],
            lambda: [x[3], x[4]],
            tau: x[5],
        })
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
