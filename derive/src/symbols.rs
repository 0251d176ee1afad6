//! The symbols of the derivation: coordinates, physical parameters and the nondimensional
//! parameters of eq (10).

use crate::algebra::{Coordinate, int};
use symbolica::prelude::*;

/// Dimensional link parameters (SI units): lengths l_i, axle-to-COM distances b_i, masses m_i,
/// moments of inertia J_i about the COMs.
pub struct Physical {
    pub l1: Atom,
    pub l2: Atom,
    pub b1: Atom,
    pub b2: Atom,
    pub m1: Atom,
    pub m2: Atom,
    pub j1: Atom,
    pub j2: Atom,
}

/// Nondimensional parameters of eq (10): kappa = m2/m1, alpha = l2/l1, beta_i = b_i/l_i,
/// eta_i = J_i/(m_i l_i^2).
pub struct Nondimensional {
    pub alpha: Symbol,
    pub beta1: Symbol,
    pub beta2: Symbol,
    pub eta1: Symbol,
    pub eta2: Symbol,
    pub kappa: Symbol,
}

/// Viscous rolling resistance (SI): wheel pair i resists its rolling speed with k_i (N s/m) and
/// turns on a half-track d_i (m); nondimensional rho_i = k_i/(m1 omega), delta_i = d_i/l1.
pub struct Rolling {
    pub k1: Atom,
    pub k2: Atom,
    pub d1: Atom,
    pub d2: Atom,
    pub rho1: Symbol,
    pub rho2: Symbol,
    pub delta1: Symbol,
    pub delta2: Symbol,
}

pub struct Symbols {
    /// q = (x, y, theta, phi): (x, y) = c1, theta the heading of link 1, phi the steering angle.
    pub coords: Vec<Coordinate>,
    pub physical: Physical,
    pub nondim: Nondimensional,
    pub rolling: Rolling,
}

impl Default for Symbols {
    fn default() -> Self {
        Self::new()
    }
}

impl Symbols {
    pub fn new() -> Self {
        let p = |n: &str| Atom::var(symbol!(n));
        Symbols {
            coords: vec![
                Coordinate::new("x", false),
                Coordinate::new("y", false),
                Coordinate::new("theta", true),
                Coordinate::new("phi", true),
            ],
            physical: Physical {
                l1: p("l1"),
                l2: p("l2"),
                b1: p("b1"),
                b2: p("b2"),
                m1: p("m1"),
                m2: p("m2"),
                j1: p("j1"),
                j2: p("j2"),
            },
            nondim: Nondimensional {
                alpha: symbol!("alpha"),
                beta1: symbol!("beta1"),
                beta2: symbol!("beta2"),
                eta1: symbol!("eta1"),
                eta2: symbol!("eta2"),
                kappa: symbol!("kappa"),
            },
            rolling: Rolling {
                k1: p("k1"),
                k2: p("k2"),
                d1: p("d1"),
                d2: p("d2"),
                rho1: symbol!("rho1"),
                rho2: symbol!("rho2"),
                delta1: symbol!("delta1"),
                delta2: symbol!("delta2"),
            },
        }
    }

    pub fn theta(&self) -> &Coordinate {
        &self.coords[2]
    }

    pub fn phi(&self) -> &Coordinate {
        &self.coords[3]
    }

    /// The (cos, sin) symbol pairs of both angles, for trig reduction.
    pub fn trig_pairs(&self) -> Vec<(Symbol, Symbol)> {
        self.coords.iter().filter_map(|c| c.trig).collect()
    }

    /// Eq (10) as substitutions: lengths in units of l1, masses in units of m1, time in units of
    /// 1/omega. Time is implicit in the inertial terms (homogeneous of degree 2 in it); the
    /// rolling drag, of degree 1, carries one 1/omega: k_i -> rho_i = k_i/(m1 omega), so omega
    /// no longer scales out once k_i > 0.
    pub fn nondimensionalisation(&self) -> Vec<(Atom, Atom)> {
        let n = &self.nondim;
        let (alpha, kappa) = (Atom::var(n.alpha), Atom::var(n.kappa));
        let (p, r) = (&self.physical, &self.rolling);
        vec![
            (p.l1.clone(), int(1)),
            (p.m1.clone(), int(1)),
            (p.l2.clone(), alpha.clone()),
            (p.b1.clone(), Atom::var(n.beta1)),
            (p.b2.clone(), &alpha * Atom::var(n.beta2)),
            (p.m2.clone(), kappa.clone()),
            (p.j1.clone(), Atom::var(n.eta1)),
            (p.j2.clone(), &kappa * alpha.pow(int(2)) * Atom::var(n.eta2)),
            (r.k1.clone(), Atom::var(r.rho1)),
            (r.k2.clone(), Atom::var(r.rho2)),
            (r.d1.clone(), Atom::var(r.delta1)),
            (r.d2.clone(), Atom::var(r.delta2)),
        ]
    }

    /// theta = 0: the body frame of link 1 (cos theta = 1, sin theta = 0).
    pub fn body_frame(&self) -> Vec<(Atom, Atom)> {
        let th = self.theta();
        vec![
            (th.cos(), int(1)),
            (th.sin(), int(0)),
            (Atom::var(th.q), int(0)),
        ]
    }
}
