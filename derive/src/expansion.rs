//! Stage 3: the perturbation expansion of Section 3.2
//!
//! phi = phi0 + eps sin t, phi' = eps cos t, phi'' = -eps sin t (time in units of 1/omega),
//! v = eps^2 v2(t) + eps^4 v4(t) from rest (v0 = 0). F is expanded in eps through a truncated
//! power series of its numerator and denominator (cos(phi0 + d) = zeta cos d, sin = zeta sin d,
//! zeta = cos phi0 = +-1), the odd orders are checked to vanish, and
//! v2' = F2(t), v4' = F4(t, v2(t)) are integrated exactly from v(0) = 0.
//! Every term is kept: v2 and v4 are full Fourier polynomials in t.

use crate::algebra::{coefficients, int, numerator_denominator, rational, simplify, substitute};
use crate::fourier::{FourierPoly, Term, Wave, sin_cos_monomial};
use crate::reduction::Reduction;
use crate::symbols::Symbols;
use std::collections::HashMap;
use symbolica::prelude::*;

/// The order in eps of the time-domain expansion (v2, v4).
pub const ORDER: usize = 4;

/// Coefficients of eps^0 .. eps^order (the length fixes the order).
pub type Series = Vec<Atom>;

/// The product of two series of one order, truncated there.
pub fn series_mul(a: &Series, b: &Series) -> Series {
    (0..a.len())
        .map(|k| {
            (0..=k)
                .fold(int(0), |acc, j| acc + &a[j] * &b[k - j])
                .expand()
        })
        .collect()
}

fn series_pow(base: &Series, k: u32, cache: &mut HashMap<u32, Series>) -> Series {
    if let Some(s) = cache.get(&k) {
        return s.clone();
    }
    let s = if k == 0 {
        let mut one = vec![int(0); base.len()];
        one[0] = int(1);
        one
    } else {
        series_mul(&series_pow(base, k - 1, cache), base)
    };
    cache.insert(k, s.clone());
    s
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Phi0 {
    Zero,
    Pi,
}

impl Phi0 {
    pub fn zeta(self) -> i64 {
        match self {
            Phi0::Zero => 1,
            Phi0::Pi => -1,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Phi0::Zero => "0",
            Phi0::Pi => "pi",
        }
    }
}

pub struct Expansion {
    pub phi0: Phi0,
    /// v2(t) and v4(t), all terms.
    pub v2: FourierPoly,
    pub v4: FourierPoly,
    /// eps^2 and eps^4 parts of the rear-axle forward speed v1(t).
    pub v1_2: FourierPoly,
    pub v1_4: FourierPoly,
}

impl Expansion {
    pub fn a2(&self) -> Atom {
        self.v2.coefficient(Term::new(1, 0, Wave::Cos))
    }
    pub fn b2(&self) -> Atom {
        self.v2.coefficient(Term::new(0, 2, Wave::Sin))
    }
    pub fn a4(&self) -> Atom {
        self.v4.coefficient(Term::new(1, 0, Wave::Cos))
    }
    pub fn b4(&self) -> Atom {
        self.v4.coefficient(Term::new(0, 2, Wave::Sin))
    }
    pub fn d4(&self) -> Atom {
        self.v4.coefficient(Term::new(1, 2, Wave::Cos))
    }
    /// Mean-acceleration coefficients of v1: the t-coefficient of its non-oscillating part
    /// (the slope of its per-period average).
    pub fn v1_a2(&self) -> Atom {
        self.v1_2.coefficient(Term::new(1, 0, Wave::Cos))
    }
    pub fn v1_a4(&self) -> Atom {
        self.v1_4.coefficient(Term::new(1, 0, Wave::Cos))
    }
}

/// Series in eps of the model's expressions along the input phi = phi0 + eps sin t.
pub struct Expander<'a> {
    s: &'a Symbols,
    red: &'a Reduction,
    /// The series are kept through eps^order.
    order: usize,
    zeta: Atom,
    /// sin t and cos t.
    pub st: Symbol,
    pub ct: Symbol,
    v2: Symbol,
    v4: Symbol,
}

impl<'a> Expander<'a> {
    pub fn new(s: &'a Symbols, red: &'a Reduction, phi0: Phi0, order: usize) -> Self {
        Expander {
            s,
            red,
            order,
            zeta: int(phi0.zeta()),
            st: symbol!("sint"),
            ct: symbol!("cost"),
            v2: symbol!("V2"),
            v4: symbol!("V4"),
        }
    }

    /// The eps-series of the input substitutions: cos(phi0 + d) = zeta cos d and
    /// sin(phi0 + d) = zeta sin d with d = eps sin t, phi' = eps cos t, phi'' = -eps sin t, and
    /// v = eps^2 V2 + eps^4 V4.
    fn input_series(&self) -> [(Symbol, Series); 5] {
        let ph = self.s.phi();
        let (st, ct) = (Atom::var(self.st), Atom::var(self.ct));
        let z = &self.zeta;
        let mut cos = vec![int(0); self.order + 1];
        let mut sin = vec![int(0); self.order + 1];
        let mut factorial = 1i64;
        for k in 0..=self.order {
            if k > 0 {
                factorial *= k as i64;
            }
            // (-1)^floor(k/2) (eps sin t)^k / k!
            let sign = if (k / 2) % 2 == 0 { 1 } else { -1 };
            let term = z * st.pow(int(k as i64)) * rational(sign, factorial);
            if k % 2 == 0 {
                cos[k] = term;
            } else {
                sin[k] = term;
            }
        }
        let at = |k: usize, a: Atom| {
            let mut series = vec![int(0); self.order + 1];
            if k <= self.order {
                series[k] = a;
            }
            series
        };
        let mut v = at(2, Atom::var(self.v2));
        if self.order >= 4 {
            v[4] = Atom::var(self.v4);
        }
        [
            (ph.trig.unwrap().0, cos),
            (ph.trig.unwrap().1, sin),
            (ph.qd, at(1, ct.clone())),
            (ph.qdd, at(1, -&st)),
            (self.red.v, v),
        ]
    }

    /// Series of a polynomial in (cos phi, sin phi, phi', phi'', v) with parameter coefficients.
    fn polynomial_series(&self, p: &Atom) -> Series {
        let inputs = self.input_series();
        let vars: Vec<Symbol> = inputs.iter().map(|(s, _)| *s).collect();
        let min_order = [0u32, 1, 1, 1, 2];
        let mut caches: Vec<HashMap<u32, Series>> = vec![HashMap::new(); inputs.len()];
        let mut total = vec![int(0); self.order + 1];
        for (exps, coeff) in coefficients(p, &vars) {
            let order: u32 = exps.iter().zip(min_order).map(|(e, m)| e * m).sum();
            if order as usize > self.order {
                continue;
            }
            let mut term = vec![int(0); self.order + 1];
            term[0] = coeff;
            for (i, e) in exps.iter().enumerate() {
                if *e > 0 {
                    term = series_mul(&term, &series_pow(&inputs[i].1, *e, &mut caches[i]));
                }
            }
            total = total.iter().zip(&term).map(|(a, b)| a + b).collect();
        }
        total.iter().map(|a| a.expand()).collect()
    }

    /// Series of a rational function N/D by f_k = (N_k - sum_{j>=1} D_j f_{k-j}) / D_0.
    pub fn rational_series(&self, f: &Atom) -> Series {
        let (n, d) = numerator_denominator(f);
        let (ns, ds) = (self.polynomial_series(&n), self.polynomial_series(&d));
        assert!(
            !simplify(&ds[0]).is_zero(),
            "F's denominator vanishes at phi0"
        );
        let mut out: Series = Vec::with_capacity(self.order + 1);
        for k in 0..=self.order {
            let known = (1..=k).fold(int(0), |acc, j| acc + &ds[j] * &out[k - j]);
            out.push(simplify(&((&ns[k] - known) / &ds[0])));
        }
        out
    }

    /// A polynomial in sin t, cos t and the symbols v2, v4 as a Fourier polynomial, with v2, v4
    /// replaced by the given Fourier polynomials.
    fn to_fourier(&self, p: &Atom, v2: &FourierPoly, v4: &FourierPoly) -> FourierPoly {
        let vars = [self.st, self.ct, self.v2, self.v4];
        let mut out = FourierPoly::default();
        for (e, coeff) in coefficients(&simplify(p).expand(), &vars) {
            let f = sin_cos_monomial(e[0], e[1])
                .mul(&v2.pow(e[2]))
                .mul(&v4.pow(e[3]));
            out = out.add(&f.scale(&coeff));
        }
        out.simplified()
    }
}

pub fn derive(s: &Symbols, red: &Reduction, phi0: Phi0) -> Expansion {
    let ex = Expander::new(s, red, phi0, ORDER);
    let f = ex.rational_series(&red.f);
    for k in [0, 1, 3] {
        assert!(
            f[k].is_zero(),
            "F must be even in eps (eq 17): order {k} is {}",
            f[k]
        );
    }
    let zero = FourierPoly::default();
    for k in [2, 4] {
        assert!(
            !f[k].contains_symbol(ex.v4),
            "v4 cannot enter F at order {k}"
        );
    }
    assert!(!f[2].contains_symbol(ex.v2), "v2 cannot enter F at order 2");
    let v2 = ex.to_fourier(&f[2], &zero, &zero).integrate().simplified();
    let v4 = ex.to_fourier(&f[4], &v2, &zero).integrate().simplified();

    // v1 = w_u[0] u + w_v[0] v with u = phi'/g
    let u_sub = [(Atom::var(red.u), Atom::var(s.phi().qd) / &red.g)];
    let v1 = simplify(&substitute(&red.forward_speed_uv, &u_sub));
    let v1s = ex.rational_series(&v1);
    let v1_2 = ex.to_fourier(&v1s[2], &v2, &v4);
    let v1_4 = ex.to_fourier(&v1s[4], &v2, &v4);
    for f in [&v2, &v4, &v1_2, &v1_4] {
        assert!(
            f.terms.keys().all(|t| t.t_power <= 1),
            "no t^2 growth expected through eps^4"
        );
    }
    Expansion {
        phi0,
        v2,
        v4,
        v1_2,
        v1_4,
    }
}
