//! Stage 1: from the geometry of the two links to the constrained equations of motion
//!
//! ```text
//!   M(q) q'' + B(q, q') = E tau + W(q)^T Lambda,      W(q) q'' + W'(q, q') q' = 0      (7), (9)
//! ```
//!
//! Only the positions are written by hand (the geometry of docs/paper-notes.md):
//! p1 = c1 - b1 e1, joint = c1 + h1 e1, c2 = joint - h2 e2, p2 = joint - l2 e2, h_i = l_i - b_i,
//! link 2 at heading theta + phi. The kinetic energy, M, B (Euler-Lagrange), the no-skid rows
//! W (from sigma_i = p_i' . e_i_perp) and the drift W' q' all follow by differentiation.
//!
//! Rolling resistance (issue 22): the Rayleigh function
//! R = 1/2 sum_i k_i (u_i^2 + d_i^2 omega_i^2), u_i = p_i' . e_i the axle's rolling speed,
//! omega_1 = theta', omega_2 = theta' + phi', adds the generalised force -dR/dq' = -D q' to the
//! right-hand side of eq (7), D = d^2 R / dq'^2 (R is quadratic in q').

use crate::algebra::{
    Coordinate, Matrix, Vector, int, rational, reduce_trig_polynomial, time_derivative,
};
use crate::symbols::Symbols;
use symbolica::prelude::*;

pub type Planar = [Atom; 2];

/// The points of the vehicle in the plane (inertial coordinates).
pub struct Positions {
    /// Rear axle midpoint, centre of mass of link 1, of link 2, front axle.
    pub p1: Planar,
    pub c1: Planar,
    pub c2: Planar,
    pub p2: Planar,
    /// Across link 1 (the rear axle's direction).
    pub e1_perp: Planar,
}

pub fn add(a: &Planar, b: &Planar) -> Planar {
    [&a[0] + &b[0], &a[1] + &b[1]]
}

pub fn scale(k: &Atom, a: &Planar) -> Planar {
    [k * &a[0], k * &a[1]]
}

fn dot2(a: &Planar, b: &Planar) -> Atom {
    &a[0] * &b[0] + &a[1] * &b[1]
}

/// The dimensional constrained dynamics in inertial coordinates.
pub struct Mechanics {
    pub kinetic_energy: Atom,
    pub mass_matrix: Matrix,
    pub velocity_terms: Vector,
    pub constraint_rows: Matrix,
    pub constraint_drift: Vector,
    /// D = d^2 R / dq'^2 of the rolling resistance's Rayleigh function R (q'^T D q' = 2R).
    pub damping_matrix: Matrix,
    /// Rear-axle forward speed v1 = p1' . e1.
    pub forward_speed: Atom,
    pub positions: Positions,
}

/// Lagrange's equations of a kinetic energy T(q, q'): d/dt dT/dq' - dT/dq = M q'' + B, as
/// (M, B) with M_ij = d^2 T / dq'_i dq'_j and B_i = sum_j d(dT/dq'_i)/dq_j q'_j - dT/dq_i, each
/// entry through `reduce`.
pub fn equations_of_motion(
    kinetic_energy: &Atom,
    coords: &[Coordinate],
    reduce: impl Fn(&Atom) -> Atom,
) -> (Matrix, Vector) {
    let n = coords.len();
    let dt_dqd: Vector = coords
        .iter()
        .map(|c| kinetic_energy.derivative(c.qd))
        .collect();
    let mass_matrix: Matrix = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| reduce(&dt_dqd[i].derivative(coords[j].qd)))
                .collect()
        })
        .collect();
    let velocity_terms: Vector = (0..n)
        .map(|i| {
            let convective = coords
                .iter()
                .fold(int(0), |acc, c| acc + c.partial(&dt_dqd[i]) * c.velocity());
            reduce(&(convective - coords[i].partial(kinetic_energy)))
        })
        .collect();
    (mass_matrix, velocity_terms)
}

pub fn derive(s: &Symbols) -> Mechanics {
    let p = &s.physical;
    let (th, ph) = (s.theta(), s.phi());
    let e1: Planar = [th.cos(), th.sin()];
    let e1_perp: Planar = [-th.sin(), th.cos()];
    // heading theta + phi by the angle-addition formulas
    let e2: Planar = [
        th.cos() * ph.cos() - th.sin() * ph.sin(),
        th.sin() * ph.cos() + th.cos() * ph.sin(),
    ];
    let e2_perp: Planar = [-e2[1].clone(), e2[0].clone()];
    let (h1, h2) = (&p.l1 - &p.b1, &p.l2 - &p.b2);

    let c1: Planar = [Atom::var(s.coords[0].q), Atom::var(s.coords[1].q)];
    let p1 = add(&c1, &scale(&-&p.b1, &e1));
    let joint = add(&c1, &scale(&h1, &e1));
    let c2 = add(&joint, &scale(&-&h2, &e2));
    let p2 = add(&joint, &scale(&-&p.l2, &e2));
    let heading1 = Atom::var(th.q);
    let heading2 = Atom::var(th.q) + Atom::var(ph.q);

    let coords = &s.coords;
    let rate = |v: &Planar| -> Planar {
        [
            time_derivative(&v[0], coords),
            time_derivative(&v[1], coords),
        ]
    };
    let (c1d, c2d, p1d, p2d) = (rate(&c1), rate(&c2), rate(&p1), rate(&p2));
    let (w1, w2) = (
        time_derivative(&heading1, coords),
        time_derivative(&heading2, coords),
    );

    let pairs = s.trig_pairs();
    let reduce = |a: &Atom| reduce_trig_polynomial(a, &pairs);
    let half = rational(1, 2);
    let kinetic_energy = reduce(
        &(&half * (&p.m1 * dot2(&c1d, &c1d) + &p.j1 * w1.pow(int(2)))
            + &half * (&p.m2 * dot2(&c2d, &c2d) + &p.j2 * w2.pow(int(2)))),
    );

    let (mass_matrix, velocity_terms) = equations_of_motion(&kinetic_energy, coords, reduce);

    let skid = [dot2(&p1d, &e1_perp), dot2(&p2d, &e2_perp)];
    let constraint_rows: Matrix = skid
        .iter()
        .map(|sig| {
            coords
                .iter()
                .map(|c| reduce(&sig.derivative(c.qd)))
                .collect()
        })
        .collect();
    let constraint_drift: Vector = skid
        .iter()
        .map(|sig| {
            reduce(
                &coords
                    .iter()
                    .fold(int(0), |acc, c| acc + c.partial(sig) * c.velocity()),
            )
        })
        .collect();
    let forward_speed = reduce(&dot2(&p1d, &e1));

    let r = &s.rolling;
    let rolling_speeds = [dot2(&p1d, &e1), dot2(&p2d, &e2)];
    let rayleigh = reduce(
        &(&half
            * (&r.k1 * (rolling_speeds[0].pow(int(2)) + r.d1.pow(int(2)) * w1.pow(int(2)))
                + &r.k2 * (rolling_speeds[1].pow(int(2)) + r.d2.pow(int(2)) * w2.pow(int(2))))),
    );
    let damping_matrix: Matrix = coords
        .iter()
        .map(|ci| {
            let per_i = rayleigh.derivative(ci.qd);
            coords
                .iter()
                .map(|cj| reduce(&per_i.derivative(cj.qd)))
                .collect()
        })
        .collect();
    let qd: Vector = coords.iter().map(|c| c.velocity()).collect();
    let quadratic_form = crate::algebra::dot(&qd, &crate::algebra::mat_vec(&damping_matrix, &qd));
    assert!(
        reduce(&(quadratic_form - int(2) * &rayleigh)).is_zero(),
        "R is a quadratic form in q': q'^T D q' = 2R"
    );

    Mechanics {
        kinetic_energy,
        mass_matrix,
        velocity_terms,
        constraint_rows,
        constraint_drift,
        damping_matrix,
        forward_speed,
        positions: Positions {
            p1,
            c1,
            c2,
            p2,
            e1_perp,
        },
    }
}
