//! Stage 2: body-frame reduction to the scalar ODE v' = F(v, phi, phi', phi'') of eq (16)
//!
//! In the nondimensional parameters of eq (10) and the body frame theta = 0 (eq 12):
//!
//! ```text
//!   v_b = (v_x, v_y, theta', phi'),    M_b = M(theta = 0),   W_b = W(theta = 0),
//!   B_b = M_b R'(0) v_b + B(theta = 0, q' = v_b)              (= R^T (M R' v_b + B) at theta = 0)
//! ```
//!
//! The constraint-free velocities (u, v) of eq (13) come from the null space of W_b:
//! w_v spans the null space with phi' = 0 (cross product of the first three columns of the two
//! constraint rows), w_u is orthogonal to both rows and to w_v (the 4-D cross product), signed so
//! that its phi' component is g = |w_v|^2 > 0. Then phi' = g u (eq 14), and projecting
//! M_b v_b' + B_b = E tau + W_b^T Lambda on w_v (which has no phi' component and satisfies the
//! constraints) eliminates both tau and Lambda:
//!
//! ```text
//!   (w_v^T M_b w_v) v' = -w_v^T [ M_b (w_u' phi' u + w_u u' + w_v' phi' v) + B_b(w_u u + w_v v) ],
//!   u = phi'/g,   u' = phi''/g - g' phi'^2/g^2        (' on w, g: d/dphi)
//! ```
//!
//! The rolling drag D_b v_b (D_b = D(theta = 0): R depends on the body velocities alone)
//! projects the same way, linear in v:
//!
//! ```text
//!   v' = F - c(phi) v + e(phi) phi',   c = w_v^T D_b w_v / (w_v^T M_b w_v) >= 0,
//!   e = -w_v^T D_b w_u / (g w_v^T M_b w_v)
//! ```

use crate::algebra::{
    Coordinate, Matrix, Vector, coefficients, determinant, dot, int, map_matrix, map_vector,
    mat_vec, numerator_denominator, reduce_trig, substitute,
};
use crate::lagrangian::Mechanics;
use crate::symbols::Symbols;
use symbolica::prelude::*;

pub struct Reduction {
    pub body_mass_matrix: Matrix,
    pub body_velocity_terms: Vector,
    pub body_constraint_rows: Matrix,
    /// Columns of S(phi) = [w_u w_v], eq (13).
    pub w_u: Vector,
    pub w_v: Vector,
    /// g(phi) = phi'/u, eq (14).
    pub g: Atom,
    /// w_v^T M_b w_v, the denominator of F (eq 16).
    pub inertia: Atom,
    /// F(v, phi, phi', phi'') of eq (16).
    pub f: Atom,
    /// F = f1(phi) phi'' + f2(phi) phi'^2 + f3(phi) phi' v, the structure stated under eq (16).
    pub f123: [Atom; 3],
    /// D_b(phi), nondimensional, and the rolling drag's (c, e): v' = F - c v + e phi'.
    pub body_damping_matrix: Matrix,
    pub rolling: [Atom; 2],
    /// Rear-axle forward speed v1 = p1' . e1 as a function of (phi, u, v).
    pub forward_speed_uv: Atom,
    /// The constraint-free velocity symbols (u, v).
    pub u: Symbol,
    pub v: Symbol,
    /// The symbols (cos phi, sin phi).
    pub phi_pair: (Symbol, Symbol),
}

/// (a, b, d) with `p` = a c^2 + b c + d in c = cos(angle), `pair` = (c, s) its cosine and sine
/// symbols; panics unless `p` is such a quadratic once s^2 = 1 - c^2 is applied.
pub fn cos_quadratic(p: &Atom, pair: (Symbol, Symbol)) -> [Atom; 3] {
    let reduced = crate::algebra::reduce_trig_polynomial(p, &[pair]);
    let mut out = [int(0), int(0), int(0)];
    for (e, coefficient) in crate::algebra::coefficients(&reduced, &[pair.1, pair.0]) {
        assert!(
            e[0] == 0 && e[1] <= 2,
            "not a quadratic in cos: exponents {e:?}"
        );
        out[2 - e[1] as usize] = &out[2 - e[1] as usize] + coefficient;
    }
    out.map(|a| a.expand())
}

fn cross3(a: &[Atom], b: &[Atom]) -> Vector {
    vec![
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// n with n . x = det[a; b; c; x] for every x: orthogonal to a, b and c.
fn cross4(a: &[Atom], b: &[Atom], c: &[Atom]) -> Vector {
    (0..4)
        .map(|i| {
            let minor: Matrix = [a, b, c]
                .iter()
                .map(|row| {
                    row.iter()
                        .enumerate()
                        .filter(|(k, _)| *k != i)
                        .map(|(_, x)| x.clone())
                        .collect()
                })
                .collect();
            let sign = if (3 + i) % 2 == 0 { 1 } else { -1 };
            int(sign) * determinant(&minor)
        })
        .collect()
}

/// The numerators of (f1, f2, f3) over F's denominator, and that denominator, with
/// F = f1 phi'' + f2 phi'^2 + f3 phi' v: the denominator w_v^T M_b w_v depends on phi only, so
/// F's numerator is read term by term; panics if F has another term.
fn split_f(
    f: &Atom,
    phidd: &Atom,
    phid: &Atom,
    v: &Atom,
    simplify: impl Fn(&Atom) -> Atom,
) -> ([Atom; 3], Atom) {
    let (numerator, denominator) = numerator_denominator(f);
    let vars = [phidd, phid, v].map(|a| a.get_symbol().expect("a symbol"));
    let mut parts = [int(0), int(0), int(0)];
    for (exponents, coefficient) in coefficients(&numerator, &vars) {
        let k = match exponents.as_slice() {
            [1, 0, 0] => 0,
            [0, 2, 0] => 1,
            [0, 1, 1] => 2,
            other => panic!("F has a term phi''^a phi'^b v^c with (a, b, c) = {other:?}"),
        };
        parts[k] = &parts[k] + coefficient;
    }
    let rebuilt =
        (&parts[0] * phidd + &parts[1] * phid.pow(int(2)) + &parts[2] * phid * v) / &denominator;
    assert_eq!(
        simplify(&(rebuilt - f)),
        int(0),
        "F = f1 phi'' + f2 phi'^2 + f3 phi' v"
    );
    (parts, denominator)
}

pub fn derive(s: &Symbols, mech: &Mechanics) -> Reduction {
    let phi_pair = vec![s.phi().trig.unwrap()];
    let simplify = |a: &Atom| reduce_trig(a, &phi_pair);
    let mut to_body = s.nondimensionalisation();
    to_body.extend(s.body_frame());
    let nondim_body = |a: &Atom| substitute(a, &to_body).expand();

    let (vx, vy) = (symbol!("vx"), symbol!("vy"));
    let (th, ph): (&Coordinate, &Coordinate) = (s.theta(), s.phi());
    let v_b: Vector = vec![Atom::var(vx), Atom::var(vy), th.velocity(), ph.velocity()];
    let q_dot_to_body = [
        (s.coords[0].velocity(), Atom::var(vx)),
        (s.coords[1].velocity(), Atom::var(vy)),
    ];

    let m_b = map_matrix(&mech.mass_matrix, |a| simplify(&nondim_body(a)));
    let w_b = map_matrix(&mech.constraint_rows, |a| simplify(&nondim_body(a)));
    // R(theta) v_b for the planar block, differentiated in theta and taken at theta = 0.
    let rotated = vec![
        th.cos() * &v_b[0] - th.sin() * &v_b[1],
        th.sin() * &v_b[0] + th.cos() * &v_b[1],
        int(0),
        int(0),
    ];
    let r_dot_v: Vector = map_vector(&rotated, |a| nondim_body(&(th.partial(a) * th.velocity())));
    let b_inertial_at_0 = map_vector(&mech.velocity_terms, |a| {
        substitute(&nondim_body(a), &q_dot_to_body)
    });
    let b_b: Vector = mat_vec(&m_b, &r_dot_v)
        .iter()
        .zip(&b_inertial_at_0)
        .map(|(a, b)| simplify(&(a + b)))
        .collect();

    let first3 = |row: &Vector| row[..3].to_vec();
    let mut w_v = cross3(&first3(&w_b[0]), &first3(&w_b[1]));
    w_v.push(int(0));
    let w_v = map_vector(&w_v, simplify);
    let g = simplify(&dot(&w_v, &w_v));
    let mut w_u = map_vector(&cross4(&w_b[0], &w_b[1], &w_v), simplify);
    let sign = simplify(&(&w_u[3] / &g));
    if sign == int(-1) {
        w_u = map_vector(&w_u, |a| -a);
    } else {
        assert_eq!(sign, int(1), "w_u's phi' component must be +-|w_v|^2");
    }
    for row in &w_b {
        for w in [&w_u, &w_v] {
            assert_eq!(
                simplify(&dot(row, w)),
                int(0),
                "S(phi) must satisfy the constraints"
            );
        }
    }

    let (u, v) = (symbol!("u"), symbol!("v"));
    let (phid, phidd) = (ph.velocity(), Atom::var(ph.qdd));
    let d_dphi = |a: &Atom| ph.partial(a);
    let u_of_phi = &phid / &g;
    let u_dot = &phidd / &g - d_dphi(&g) * phid.pow(int(2)) / g.pow(int(2));
    let known_accel: Vector = (0..4)
        .map(|i| {
            d_dphi(&w_u[i]) * &phid * &u_of_phi
                + &w_u[i] * &u_dot
                + d_dphi(&w_v[i]) * &phid * Atom::var(v)
        })
        .collect();
    let v_b_of_uv: Vector = (0..4)
        .map(|i| &w_u[i] * &u_of_phi + &w_v[i] * Atom::var(v))
        .collect();
    // phi' stays phi' (= g u); replace only v_x, v_y, theta'
    let into_uv = [
        (Atom::var(vx), v_b_of_uv[0].clone()),
        (Atom::var(vy), v_b_of_uv[1].clone()),
        (th.velocity(), v_b_of_uv[2].clone()),
    ];
    let b_b_uv = map_vector(&b_b, |a| substitute(a, &into_uv));
    let generalized_force: Vector = mat_vec(&m_b, &known_accel)
        .iter()
        .zip(&b_b_uv)
        .map(|(a, b)| a + b)
        .collect();
    let inertia = simplify(&dot(&w_v, &mat_vec(&m_b, &w_v)));
    let f = simplify(&(-dot(&w_v, &generalized_force) / &inertia));

    let (f_numerators, f_denominator) = split_f(&f, &phidd, &phid, &Atom::var(v), simplify);
    let f123 = f_numerators
        .clone()
        .map(|n| simplify(&(n / &f_denominator)));

    let d_b = map_matrix(&mech.damping_matrix, |a| simplify(&nondim_body(a)));
    let drag_along_v = |w: &Vector| dot(&w_v, &mat_vec(&d_b, w));
    let rolling = [
        simplify(&(drag_along_v(&w_v) / &inertia)),
        simplify(&(-drag_along_v(&w_u) / (&g * &inertia))),
    ];

    let v1_body = substitute(&nondim_body(&mech.forward_speed), &q_dot_to_body);
    let uv_of_body = [
        (
            Atom::var(vx),
            &w_u[0] * Atom::var(u) + &w_v[0] * Atom::var(v),
        ),
        (
            Atom::var(vy),
            &w_u[1] * Atom::var(u) + &w_v[1] * Atom::var(v),
        ),
        (
            th.velocity(),
            &w_u[2] * Atom::var(u) + &w_v[2] * Atom::var(v),
        ),
        (ph.velocity(), &w_u[3] * Atom::var(u)),
    ];
    let forward_speed_uv = simplify(&substitute(&v1_body, &uv_of_body));

    Reduction {
        body_mass_matrix: m_b,
        body_velocity_terms: b_b,
        body_constraint_rows: w_b,
        w_u,
        w_v,
        g,
        inertia,
        f,
        f123,
        body_damping_matrix: d_b,
        rolling,
        forward_speed_uv,
        u,
        v,
        phi_pair: phi_pair[0],
    }
}
