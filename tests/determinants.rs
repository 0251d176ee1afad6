//! Generated determinants against nalgebra's determinant of A (eq 31) assembled from eqs (3), (8).
mod common;
use common::*;
use twistcar::asymptotics::coefficients::{DETERMINANT_NAMES, determinants};

#[test]
fn generated_determinants_match_nalgebra() {
    let mut r = rng(20);
    for _ in 0..300 {
        let p = random_nondimensional(&mut r);
        let phi = rand::Rng::random_range(&mut r, -3.1..3.1);
        let phys = p.to_physical_unit();
        let q = [0.0, 0.0, 0.0, phi];
        let m = paper_mass_matrix(&q, &phys);
        let w = paper_constraint_rows(&q, &phys);
        let a = nalgebra::DMatrix::from_fn(6, 6, |i, j| match (i, j) {
            (i, j) if i < 4 && j < 4 => m[i][j],
            (i, j) if i < 4 => -w[j - 4][i],
            (i, j) if j < 4 => w[i - 4][j],
            _ => 0.0,
        });
        let derived = determinants(phi, &p);
        for (k, name) in DETERMINANT_NAMES.iter().enumerate() {
            let removed: Vec<usize> = name[1..]
                .chars()
                .map(|c| c.to_digit(10).unwrap() as usize - 1)
                .collect();
            let keep: Vec<usize> = (0..6).filter(|i| !removed.contains(i)).collect();
            let sub =
                nalgebra::DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
            let numeric = sub.determinant();
            assert!(
                rel(derived[k], numeric) < 1e-11,
                "{name}: {} vs {numeric}",
                derived[k]
            );
        }
    }
}
