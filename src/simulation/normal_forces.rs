//! Normal forces of the flat vehicle (Section 4.1), two variants.
//!
//! Body frame (theta = 0), origin at c1. Rear wheels p1a,b = p1 +- d e1_perp, front wheel p2,
//! centres of mass c1, c2 (the geometry of docs/paper-notes.md):
//!
//! ```text
//!   p1a = (-b1, d), p1b = (-b1, -d), p2 = (h1 - l2 cos phi, -l2 sin phi),
//!   c1 = (0, 0),    c2 = (h1 - h2 cos phi, -h2 sin phi)
//! ```
//!
//! `Vector` solves eq (28) with these true positions: total force along z and the moments about
//! the x and y axes, sum_k N_k r_k = g sum_i m_i c_i; the system is derived at build time
//! (`normal_force_system` in `generated/model.rs`, moments taken about p1). `Printed` solves
//! eq (29) exactly as printed.

use crate::params::Physical;
use nalgebra::{Matrix3, Vector3};

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Variant {
    Vector,
    Printed,
}

impl Variant {
    /// The name used by `--normal-forces` and in file names.
    pub fn name(self) -> &'static str {
        match self {
            Variant::Vector => "vector",
            Variant::Printed => "printed",
        }
    }
}

/// [N1a, N1b, N2] in N at the steering angle with cos `c` and sin `s`, or None if the system
/// is singular.
#[inline]
pub fn normal_forces(
    variant: Variant,
    c: f64,
    s: f64,
    p: &Physical,
    d: f64,
    g: f64,
) -> Option<[f64; 3]> {
    let h2 = p.l2 - p.b2;
    let (a, rhs) = match variant {
        Variant::Vector => {
            let (a, r) = crate::model::dynamics::normal_force_system(c, s, p, d, g);
            (Matrix3::from_fn(|i, j| a[i][j]), Vector3::from(r))
        }
        Variant::Printed => (
            Matrix3::new(1.0, 1.0, 1.0, d, -d, -p.l2 * s, 0.0, 0.0, p.l1 - p.l2 * c),
            Vector3::new(
                p.m1 + p.m2,
                p.m2 * h2 * s,
                p.m1 * p.b1 + p.m2 * (p.l1 - p.l2 * c),
            ) * g,
        ),
    };
    let n = super::dynamics::solve3(&a, &rhs)?;
    n.iter().all(|x| x.is_finite()).then(|| [n[0], n[1], n[2]])
}
