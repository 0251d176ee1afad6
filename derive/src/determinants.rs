//! Stage 5: the constrained-dynamics matrix of eq (31) and its principal minors (Table 2)
//!
//! ```text
//!   A = [ M   -W^T ]      (nondimensional, theta = 0; rows/columns 1-4: q, 5-6: lambda_1,2)
//!       [ W    0   ]
//! ```
//!
//! Delta_ijk is the determinant of A with rows and columns i, j, k (1-based) removed: 4 for a
//! prescribed steering angle, 5 / 6 when the rear / front axle skids.

use crate::algebra::{Matrix, determinant, int, principal_minor_matrix, reduce_trig_polynomial};
use crate::reduction::Reduction;
use crate::symbols::Symbols;
use symbolica::prelude::*;

pub struct Determinant {
    /// Name suffix: "" for Delta, "4", "45", ...
    pub removed: &'static str,
    pub value: Atom,
}

pub const MINORS: [&str; 8] = ["", "4", "5", "6", "45", "46", "56", "456"];

pub fn derive(s: &Symbols, red: &Reduction) -> (Matrix, Vec<Determinant>) {
    let mut a: Matrix = vec![vec![int(0); 6]; 6];
    for (i, row) in red.body_mass_matrix.iter().enumerate() {
        a[i][..4].clone_from_slice(row);
        for k in 0..2 {
            a[i][4 + k] = -&red.body_constraint_rows[k][i];
            a[4 + k][i] = red.body_constraint_rows[k][i].clone();
        }
    }
    let pairs = vec![s.phi().trig.unwrap()];
    let dets = MINORS
        .iter()
        .map(|removed| {
            let idx: Vec<usize> = removed
                .chars()
                .map(|c| c.to_digit(10).unwrap() as usize - 1)
                .collect();
            let value =
                reduce_trig_polynomial(&determinant(&principal_minor_matrix(&a, &idx)), &pairs);
            Determinant { removed, value }
        })
        .collect();
    (a, dets)
}
