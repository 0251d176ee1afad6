//! The symbols of the derivation: coordinates, physical parameters and the nondimensional
//! parameters of eq (10).

use super::algebra::{Coordinate, int};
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

pub struct Symbols {
    /// q = (x, y, theta, phi): (x, y) = c1, theta the heading of link 1, phi the steering angle.
    pub coords: Vec<Coordinate>,
    pub physical: Physical,
    pub nondim: Nondimensional,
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

    /// Eq (10) as substitutions: lengths in units of l1, masses in units of m1 (time in units of
    /// 1/omega is implicit: the equations are homogeneous in time).
    pub fn nondimensionalisation(&self) -> Vec<(Atom, Atom)> {
        let n = &self.nondim;
        let (alpha, kappa) = (Atom::var(n.alpha), Atom::var(n.kappa));
        let p = &self.physical;
        vec![
            (p.l1.clone(), int(1)),
            (p.m1.clone(), int(1)),
            (p.l2.clone(), alpha.clone()),
            (p.b1.clone(), Atom::var(n.beta1)),
            (p.b2.clone(), &alpha * Atom::var(n.beta2)),
            (p.m2.clone(), kappa.clone()),
            (p.j1.clone(), Atom::var(n.eta1)),
            (p.j2.clone(), &kappa * alpha.pow(int(2)) * Atom::var(n.eta2)),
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
