//! Stage 1b: the static normal-force balance of eq (28) for the flat vehicle.
//!
//! Rear wheels p1a,b = p1 +- d e1_perp and the front axle p2 carry N1a, N1b, N2; the masses sit
//! at their centres c1, c2. Vertical balance and the two horizontal components of the moment
//! balance about p1 give A N = g r:
//!
//! ```text
//!   N1a + N1b + N2                         = g (m1 + m2)
//!   sum_k N_k (r_k - p1) . u               = g sum_i m_i (c_i - p1) . u,   u = e1_perp, e1
//! ```
//!
//! written at theta = 0 (the body frame of link 1), from the same positions as the Lagrangian.

use crate::algebra::{Matrix, Vector, int, substitute};
use crate::lagrangian::{Mechanics, Planar, add, scale};
use crate::symbols::Symbols;
use symbolica::prelude::*;

/// A N = rhs with N = (N1a, N1b, N2).
pub struct NormalForceSystem {
    pub matrix: Matrix,
    pub rhs: Vector,
}

pub fn derive(s: &Symbols, mech: &Mechanics) -> NormalForceSystem {
    let (d, g) = (Atom::var(symbol!("d")), Atom::var(symbol!("g")));
    let pos = &mech.positions;
    let p = &s.physical;
    let body = s.body_frame();
    let relative = |r: &Planar| -> Planar {
        let minus_p1 = scale(&int(-1), &pos.p1);
        let rel = add(r, &minus_p1);
        [
            substitute(&rel[0], &body).expand(),
            substitute(&rel[1], &body).expand(),
        ]
    };
    let wheels = [
        relative(&add(&pos.p1, &scale(&d, &pos.e1_perp))),
        relative(&add(&pos.p1, &scale(&-&d, &pos.e1_perp))),
        relative(&pos.p2),
    ];
    let masses = [(&p.m1, relative(&pos.c1)), (&p.m2, relative(&pos.c2))];
    // rows: vertical force, moment component across link 1 (y), along link 1 (x)
    let mut matrix = vec![vec![int(1), int(1), int(1)]];
    let mut rhs = vec![(&g * (&p.m1 + &p.m2)).expand()];
    for component in [1, 0] {
        matrix.push(wheels.iter().map(|w| w[component].clone()).collect());
        rhs.push(
            masses
                .iter()
                .fold(int(0), |acc, (m, c)| acc + &g * *m * &c[component])
                .expand(),
        );
    }
    NormalForceSystem { matrix, rhs }
}
