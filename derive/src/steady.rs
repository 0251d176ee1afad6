//! Stage 4: the steady mean speed with rolling resistance at leading order in eps
//!
//! With v' = f1 phi'' + f2 phi'^2 + f3 phi' v - c v + e phi' (derive/src/reduction.rs),
//! phi = phi0 + eps sin t and v = eps v_1(t) + eps^2 v_2(t) + ..., the steady (periodic)
//! solution has, order by order (a subscript 0 is the value at phi0, ' is d/dphi):
//!
//! ```text
//!   eps^1:  v_1' = -c0 v_1 - f1_0 sin t + e0 cos t   =>   v_1 = A sin t + B cos t,
//!           A = (e0 - c0 f1_0) / (1 + c0^2),   B = (f1_0 + c0 e0) / (1 + c0^2);
//!   eps^2:  the mean of v_2' vanishes:  0 = -c0 <v_2> - c'_0 A/2 - f1'_0/2 + f2_0/2 + f3_0 B/2,
//!           V2 = <v_2> = (f2_0 - f1'_0 + f3_0 B - c'_0 A) / (2 c0).
//! ```
//!
//! The forward speed v1 = c_u u + c_v v with u = phi'/g: (c_u/g)(phi) phi' is the derivative of a
//! periodic function, so <v1> = eps^2 (c_v0 V2 + c_v'_0 A/2) + O(eps^4). With c -> 0 the
//! numerator tends to 2 a2 (Section 3.2's mean acceleration), the steady speed to a2 eps^2 / c0.

use crate::algebra::{int, simplify, substitute};
use crate::expansion::Phi0;
use crate::reduction::Reduction;
use crate::symbols::Symbols;
use symbolica::prelude::*;

pub struct SteadySpeed {
    pub phi0: Phi0,
    /// c(phi0), c'(phi0).
    pub drag: [Atom; 2],
    /// V2 of v and of v1: <v> = V2 eps^2 + O(eps^4).
    pub v2: Atom,
    pub v1_v2: Atom,
}

pub fn derive(s: &Symbols, red: &Reduction, phi0: Phi0) -> SteadySpeed {
    let ph = s.phi();
    let (cphi, sphi) = red.phi_pair;
    let at_phi0 = [
        (Atom::var(cphi), int(phi0.zeta())),
        (Atom::var(sphi), int(0)),
    ];
    let value = |a: &Atom| simplify(&substitute(a, &at_phi0));
    let slope = |a: &Atom| value(&ph.partial(a));
    let [f1, f2, f3] = &red.f123;
    let [c, e] = &red.rolling;
    let per_v = simplify(&red.forward_speed_uv.derivative(red.v));
    let (f1_0, f1p, f2_0, f3_0) = (value(f1), slope(f1), value(f2), value(f3));
    let (c0, cp, e0) = (value(c), slope(c), value(e));
    let one_plus = int(1) + c0.pow(int(2));
    let a = simplify(&((&e0 - &c0 * &f1_0) / &one_plus));
    let b = simplify(&((&f1_0 + &c0 * &e0) / &one_plus));
    let v2 = simplify(&((&f2_0 - &f1p + &f3_0 * &b - &cp * &a) / (int(2) * &c0)));
    let v1_v2 = simplify(&(value(&per_v) * &v2 + slope(&per_v) * &a / int(2)));
    SteadySpeed {
        phi0,
        drag: [c0, cp],
        v2,
        v1_v2,
    }
}
