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

/// Solves the 5x5 system; None if it is singular.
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
    let mut a = [[0.0; 5]; 5];
    let mut rhs = [0.0; 5];
    for i in 0..3 {
        for j in 0..3 {
            a[i][j] = m[i][j];
        }
        a[i][3] = -w[0][i];
        a[i][4] = -w[1][i];
        rhs[i] = -b[i] - m[i][3] * phidd;
    }
    let drift = terms.constraint_drift;
    for k in 0..2 {
        match rows[k] {
            AxleRow::Sticking => {
                for j in 0..3 {
                    a[3 + k][j] = w[k][j];
                }
                rhs[3 + k] = -drift[k] - w[k][3] * phidd;
            }
            AxleRow::Force(f) => {
                a[3 + k][3 + k] = 1.0;
                rhs[3 + k] = f;
            }
        }
    }
    let x = nalgebra::Matrix5::from_fn(|i, j| a[i][j])
        .lu()
        .solve(&nalgebra::Vector5::from_column_slice(&rhs))?;
    if !x.iter().all(|v| v.is_finite()) {
        return None;
    }
    let qdd = [x[0], x[1], x[2], phidd];
    let lambda = [x[3], x[4]];
    let tau = (0..4).map(|j| m[3][j] * qdd[j]).sum::<f64>() + b[3]
        - w[0][3] * lambda[0]
        - w[1][3] * lambda[1];
    Some(Accelerations { qdd, lambda, tau })
}

/// Skid velocities sigma = W(q) q' (eq 2).
pub fn skid_velocities(q: &[f64; 4], qd: &[f64; 4], p: &Physical) -> [f64; 2] {
    let w = dynamics::constraint_rows(q, p);
    [0, 1].map(|k| (0..4).map(|j| w[k][j] * qd[j]).sum())
}
