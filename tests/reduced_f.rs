//! The generated F of eq (16) against an independent numeric path: the inertial DAE (eqs 7, 9
//! typed from the paper) solved by nalgebra at theta = 0, the body acceleration
//! v_b' = R^T q'' + (R^T)' q', and the projection v = w_v . v_b / g of eq (13).
mod common;
use common::*;
use nalgebra::{Matrix5, Vector5};
use twistcar::crosscheck::errata::body_frame::printed_null_space;
use twistcar::model::reduced;
use twistcar::params::Nondimensional;

fn numeric_f(v: f64, phi: f64, phid: f64, phidd: f64, p: &Nondimensional) -> f64 {
    let phys = p.to_physical_unit();
    let (w_u, w_v, g) = printed_null_space(phi, p);
    let u = phid / g;
    let vb: [f64; 4] = std::array::from_fn(|i| w_u[i] * u + w_v[i] * v);
    let q = [0.0, 0.0, 0.0, phi];
    let m = paper_mass_matrix(&q, &phys);
    let b = paper_velocity_terms(&q, &vb, &phys);
    let w = paper_constraint_rows(&q, &phys);
    let drift = paper_constraint_drift(&q, &vb, &phys);
    // rows 1-3 of eq (7): M q'' + B = W^T Lambda; eq (9): W q'' = -W' q'; q''_4 = phi''
    let mut a = Matrix5::zeros();
    let mut rhs = Vector5::zeros();
    for i in 0..3 {
        for j in 0..3 {
            a[(i, j)] = m[i][j];
        }
        a[(i, 3)] = -w[0][i];
        a[(i, 4)] = -w[1][i];
        rhs[i] = -b[i] - m[i][3] * phidd;
    }
    for k in 0..2 {
        for j in 0..3 {
            a[(3 + k, j)] = w[k][j];
        }
        rhs[3 + k] = -drift[k] - w[k][3] * phidd;
    }
    let sol = a.lu().solve(&rhs).unwrap();
    let thetad = vb[2];
    let vb_dot = [
        sol[0] + thetad * vb[1],
        sol[1] - thetad * vb[0],
        sol[2],
        phidd,
    ];
    let (s, c) = phi.sin_cos();
    let dw_v = [-s, p.beta1 * c, c, 0.0];
    let dot = |x: &[f64; 4], y: &[f64; 4]| (0..4).map(|i| x[i] * y[i]).sum::<f64>();
    let dg = 2.0 * dot(&w_v, &dw_v);
    (dot(&dw_v, &vb) * phid + dot(&w_v, &vb_dot)) / g - dot(&w_v, &vb) * dg * phid / (g * g)
}

#[test]
fn generated_f_matches_the_numeric_constrained_dynamics() {
    let mut r = rng(10);
    for _ in 0..500 {
        let p = random_nondimensional(&mut r);
        let (phi, phid, phidd, v) = (
            rand::Rng::random_range(&mut r, -3.1..3.1),
            rand::Rng::random_range(&mut r, -2.0..2.0),
            rand::Rng::random_range(&mut r, -2.0..2.0),
            rand::Rng::random_range(&mut r, -2.0..2.0),
        );
        // g = 0 is the kinematic singularity of eq (14) (u = phi'/g unbounded): near it both paths
        // cancel large terms and lose digits, so compare only well-conditioned states.
        if printed_null_space(phi, &p).2 < 0.05 {
            continue;
        }
        let (f, n) = (
            reduced::reduced_f(v, phi, phid, phidd, &p),
            numeric_f(v, phi, phid, phidd, &p),
        );
        assert!(
            rel(f, n) < 1e-10,
            "F = {f}, numeric {n} at {p:?}, phi = {phi}"
        );
    }
}

/// The structure under eq (16), F = f1 phi'' + f2 phi'^2 + f3 phi' v: each generated f_k
/// equals the coefficient read off the numeric F (which knows nothing of the split), and F is
/// affine in phi'' and in v.
#[test]
fn f1_f2_f3_are_the_coefficients_of_the_numeric_f() {
    let mut r = rng(11);
    for _ in 0..300 {
        let p = random_nondimensional(&mut r);
        let phi = rand::Rng::random_range(&mut r, -3.1..3.1);
        if printed_null_space(phi, &p).2 < 0.05 {
            continue;
        }
        let f1 = numeric_f(0.0, phi, 0.0, 1.0, &p);
        let f2 = numeric_f(0.0, phi, 1.0, 0.0, &p);
        let f3 = numeric_f(1.0, phi, 1.0, 0.0, &p) - f2;
        for (k, (generated, numeric)) in [
            (reduced::f1(phi, &p), f1),
            (reduced::f2(phi, &p), f2),
            (reduced::f3(phi, &p), f3),
        ]
        .into_iter()
        .enumerate()
        {
            let scale = f1.abs().max(f2.abs()).max(f3.abs());
            assert!(
                (generated - numeric).abs() < 1e-10 * scale,
                "f{} = {generated}, numeric {numeric} at {p:?}, phi = {phi}",
                k + 1
            );
        }
        let (v, phid, phidd) = (0.7, -1.3, 0.4);
        let rebuilt = f1 * phidd + f2 * phid * phid + f3 * phid * v;
        let n = numeric_f(v, phi, phid, phidd, &p);
        assert!(
            rel(rebuilt, n) < 1e-10,
            "F has no other terms: {rebuilt} vs {n}"
        );
    }
}

#[test]
fn generated_null_space_matches_eq13() {
    let mut r = rng(11);
    for _ in 0..100 {
        let p = random_nondimensional(&mut r);
        let phi = rand::Rng::random_range(&mut r, -3.1..3.1);
        let s = reduced::null_space(phi, &p);
        let (w_u, w_v, g) = printed_null_space(phi, &p);
        for i in 0..4 {
            assert!(close(s[i][0], w_u[i], 1.0, 1e-14) && close(s[i][1], w_v[i], 1.0, 1e-14));
        }
        assert!(rel(reduced::g(phi, &p), g) < 1e-14);
    }
}

/// Eq (17): F(v, phi0 + d, phi', phi'') = F(v, phi0 - d, -phi', -phi'') about phi0 = 0 and pi.
#[test]
fn f_is_even_about_both_symmetric_configurations() {
    let mut r = rng(12);
    for _ in 0..200 {
        let p = random_nondimensional(&mut r);
        let d = rand::Rng::random_range(&mut r, -1.0..1.0);
        let (phid, phidd, v) = (
            rand::Rng::random_range(&mut r, -2.0..2.0),
            rand::Rng::random_range(&mut r, -2.0..2.0),
            rand::Rng::random_range(&mut r, -2.0..2.0),
        );
        for phi0 in [0.0, std::f64::consts::PI] {
            let a = reduced::reduced_f(v, phi0 + d, phid, phidd, &p);
            let b = reduced::reduced_f(v, phi0 - d, -phid, -phidd, &p);
            assert!(
                close(a, b, a.abs().max(1.0), 1e-12),
                "phi0 = {phi0}: {a} vs {b}"
            );
        }
    }
}

/// The build step's quadratics in cos phi of g (eq 14) and of w_v^T M_b w_v (the denominator of
/// eq 16), against those quantities assembled here from eq (7)'s M typed from the paper (at
/// theta = 0, l1 = m1 = 1) and eq (13)'s printed w_v and g.
#[test]
fn the_emitted_denominator_quadratics_are_g_and_the_inertia_along_w_v() {
    let mut r = rng(16);
    for _ in 0..200 {
        let p = random_nondimensional(&mut r);
        let phi: f64 = rand::Rng::random_range(&mut r, -6.0..6.0);
        let m = paper_mass_matrix(&[0.0, 0.0, 0.0, phi], &p.to_physical_unit());
        let (_, w, g) = printed_null_space(phi, &p);
        let inertia: f64 = (0..4)
            .map(|i| (0..4).map(|j| w[i] * m[i][j] * w[j]).sum::<f64>())
            .sum();
        let c = phi.cos();
        let at = |[a, b, d]: [f64; 3]| a * c * c + b * c + d;
        assert!((at(reduced::g_cos_quadratic(&p)) - g).abs() < 1e-12 * g.abs().max(1.0));
        let emitted = at(reduced::inertia_cos_quadratic(&p));
        assert!(
            (emitted - inertia).abs() < 1e-12 * inertia.abs().max(1.0),
            "{emitted} vs {inertia}"
        );
    }
}

/// Eq (13)'s claims beyond the entries (`generated_null_space_matches_eq13`): w_u and w_v typed
/// from the paper are orthogonal and annihilated by eq (9)'s constraint rows typed by hand (at
/// theta = 0 the body frame is the inertial one); eq (15): w_v does not move phi, so tau drops
/// out of the equation for v. With the tests above (eq 14's g, eq 16's f1, f2, f3 against the
/// inertial DAE, eq 17's symmetry) these are the errata's eqs 13-17, checked without its report.
#[test]
fn eq13_null_vectors_satisfy_the_constraints_and_eq15_drops_tau() {
    let dot = |a: &[f64; 4], b: &[f64; 4]| (0..4).map(|i| a[i] * b[i]).sum::<f64>();
    let norm = |a: &[f64; 4]| dot(a, a).sqrt();
    let mut r = rng(13);
    for _ in 0..200 {
        let p = random_nondimensional(&mut r);
        let phi: f64 = rand::Rng::random_range(&mut r, -3.0..3.0);
        let (w_u, w_v, g) = printed_null_space(phi, &p);
        if g < 1e-3 {
            continue;
        }
        assert!(dot(&w_u, &w_v).abs() < 1e-12 * norm(&w_u) * norm(&w_v));
        for row in paper_constraint_rows(&[0.0, 0.0, 0.0, phi], &p.to_physical_unit()) {
            for w in [&w_u, &w_v] {
                assert!(
                    dot(&row, w).abs() < 1e-12 * norm(&row) * norm(w),
                    "phi = {phi}"
                );
            }
        }
        assert_eq!(reduced::null_space(phi, &p)[3][1], 0.0);
    }
}
