//! Errata of the determinants of eq (31) (Table 2): the generated Delta_ijk against nalgebra
//! determinants of the numerically assembled matrix A.

use super::verdict::*;
use crate::asymptotics::coefficients::{DETERMINANT_NAMES, determinants};
use crate::crosscheck::paper;
use crate::model::dynamics;
use crate::params::Nondimensional;

/// The determinant of eq (31)'s A assembled numerically from the generated M and W at theta = 0
/// (l1 = m1 = 1), with the rows/columns in `removed` (1-based) deleted, by nalgebra's LU.
pub fn numeric_minor(phi: f64, p: &Nondimensional, removed: &[usize]) -> f64 {
    assembled_minor(phi, p, removed).determinant()
}

/// Eq (31)'s A assembled from the generated M and W at theta = 0 (l1 = m1 = 1), without the
/// rows/columns in `removed` (1-based).
pub fn assembled_minor(phi: f64, p: &Nondimensional, removed: &[usize]) -> nalgebra::DMatrix<f64> {
    let phys = p.to_physical_unit();
    let q = [0.0, 0.0, 0.0, phi];
    let m = dynamics::mass_matrix(&q, &phys);
    let w = dynamics::constraint_rows(&q, &phys);
    let a = nalgebra::DMatrix::from_fn(6, 6, |i, j| match (i, j) {
        (i, j) if i < 4 && j < 4 => m[i][j],
        (i, j) if i < 4 => -w[j - 4][i],
        (i, j) if j < 4 => w[i - 4][j],
        _ => 0.0,
    });
    let keep: Vec<usize> = (0..6).filter(|k| !removed.contains(&(k + 1))).collect();
    nalgebra::DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])])
}

pub fn removed_indices(name: &str) -> Vec<usize> {
    name.trim_start_matches('D')
        .chars()
        .map(|c| c.to_digit(10).unwrap() as usize)
        .collect()
}

/// Angles at which Table 2 is compared.
pub(super) const DETERMINANT_ANGLES: [f64; 3] = [0.3, 1.1, 2.5];

pub(super) fn entries() -> Vec<Entry> {
    let ids = [
        "table2.D",
        "table2.D4",
        "table2.D5",
        "table2.D6",
        "table2.D45",
        "table2.D46",
        "table2.D56",
        "table2.D456",
    ];
    let points = sample_points();
    let compared = points.len() * DETERMINANT_ANGLES.len();
    (0..8)
        .map(|k| {
            let mut first_difference: Option<(f64, Nondimensional, Comparison)> = None;
            let mut differing = 0;
            let mut backs = true;
            let mut max_numeric_gap: f64 = 0.0;
            for p in &points {
                for &phi in &DETERMINANT_ANGLES {
                    let c = Comparison {
                        printed: paper::table2(phi, p)[k],
                        derived: determinants(phi, p)[k],
                        numeric: numeric_minor(phi, p, &removed_indices(DETERMINANT_NAMES[k])),
                        tolerance: RELATIVE_TOLERANCE,
                    };
                    max_numeric_gap = max_numeric_gap.max(relative_difference(c.derived, c.numeric));
                    backs &= c.backs_derived();
                    if relative_difference(c.printed, c.derived) > RELATIVE_TOLERANCE {
                        differing += 1;
                        first_difference.get_or_insert((phi, *p, c));
                    }
                }
            }
            let mut evidence = format!(
                "the derived closed form and nalgebra's LU determinant of the numerically assembled A (generated M, W) differ by at most {max_numeric_gap:.1e} relative over {compared} points (tolerance {RELATIVE_TOLERANCE:.0e}); printed and derived differ at {differing} of them"
            );
            let rejects = match &first_difference {
                Some((phi, p, c)) => {
                    evidence += &format!(
                        "; at phi = {phi}, {}: {}",
                        fmt_point(p),
                        c.describe("numeric determinant")
                    );
                    if let Some(other) = matching_minor(k) {
                        evidence += &format!(
                            "; the printed formula equals the derived {} at all {compared} points (relative {RELATIVE_TOLERANCE:.0e})",
                            DETERMINANT_NAMES[other].replace('D', "Delta")
                        );
                    }
                    c.rejects_printed()
                }
                None => true,
            };
            Entry {
                id: ids[k],
                status: verdict(first_difference.is_none(), backs, rejects),
                printed: format!(
                    "Table 2, {} = {} (J_i = beta_i^2 + eta_i)",
                    DETERMINANT_NAMES[k].replace('D', "Delta"),
                    paper::TABLE2_TEXT[k]
                ),
                derived: format!("generated/determinants.rs `{}`", generated_determinant(k)),
                evidence,
            }
        })
        .collect()
}

/// The name of determinant `k`'s function in `generated/determinants.rs` (`det_a`, `det_a_45`, ...).
pub fn generated_determinant(k: usize) -> String {
    match &DETERMINANT_NAMES[k][1..] {
        "" => "det_a".into(),
        removed => format!("det_a_{removed}"),
    }
}

/// The derived minor that the printed determinant `k` of Table 2 equals everywhere, if any.
pub fn matching_minor(k: usize) -> Option<usize> {
    (0..8).find(|&j| {
        sample_points().iter().all(|p| {
            DETERMINANT_ANGLES.iter().all(|&phi| {
                relative_difference(paper::table2(phi, p)[k], determinants(phi, p)[j])
                    < RELATIVE_TOLERANCE
            })
        })
    })
}

/// |Delta| / scale below this counts as vanishing (scale: |Delta| at the unconstrained point).
pub const VANISHING: f64 = 1e-9;
