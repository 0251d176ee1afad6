//! Exact Fourier polynomials in time: sums of c * t^p cos(n t) and c * t^p sin(n t) with symbolic
//! coefficients c. Symbolica has no trigonometric integrator, and the expansion only ever needs
//! products and integrals from 0 of such terms, which this module does by the product-to-sum
//! formulas and integration by parts.

use crate::algebra::{int, rational, simplify};
use std::collections::BTreeMap;
use symbolica::prelude::*;

#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
pub enum Wave {
    Cos,
    Sin,
}

/// t^t_power * cos|sin(harmonic * t)
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Debug)]
pub struct Term {
    pub t_power: u32,
    pub harmonic: u32,
    pub wave: Wave,
}

impl Term {
    pub fn new(t_power: u32, harmonic: u32, wave: Wave) -> Self {
        Term {
            t_power,
            harmonic,
            wave,
        }
    }
}

#[derive(Clone, Default)]
pub struct FourierPoly {
    pub terms: BTreeMap<Term, Atom>,
}

impl FourierPoly {
    pub fn constant(c: Atom) -> Self {
        let mut f = FourierPoly::default();
        f.add_term(Term::new(0, 0, Wave::Cos), c);
        f
    }

    pub fn add_term(&mut self, term: Term, coeff: Atom) {
        if term.wave == Wave::Sin && term.harmonic == 0 {
            return;
        }
        let entry = self.terms.entry(term).or_insert_with(|| int(0));
        *entry = &*entry + coeff;
    }

    pub fn add(&self, other: &FourierPoly) -> FourierPoly {
        let mut out = self.clone();
        for (t, c) in &other.terms {
            out.add_term(*t, c.clone());
        }
        out
    }

    pub fn scale(&self, k: &Atom) -> FourierPoly {
        FourierPoly {
            terms: self.terms.iter().map(|(t, c)| (*t, k * c)).collect(),
        }
    }

    pub fn mul(&self, other: &FourierPoly) -> FourierPoly {
        let mut out = FourierPoly::default();
        let half = rational(1, 2);
        for (a, ca) in &self.terms {
            for (b, cb) in &other.terms {
                let c = &half * ca * cb;
                let p = a.t_power + b.t_power;
                let (m, n) = (a.harmonic as i64, b.harmonic as i64);
                let sum = (m + n) as u32;
                let diff = (m - n).unsigned_abs() as u32;
                let diff_sign = int(if m >= n { 1 } else { -1 });
                match (a.wave, b.wave) {
                    (Wave::Cos, Wave::Cos) => {
                        out.add_term(Term::new(p, diff, Wave::Cos), c.clone());
                        out.add_term(Term::new(p, sum, Wave::Cos), c);
                    }
                    (Wave::Sin, Wave::Sin) => {
                        out.add_term(Term::new(p, diff, Wave::Cos), c.clone());
                        out.add_term(Term::new(p, sum, Wave::Cos), -c);
                    }
                    // sin(m t) cos(n t) = (sin((m+n)t) + sin((m-n)t)) / 2
                    (Wave::Sin, Wave::Cos) => {
                        out.add_term(Term::new(p, sum, Wave::Sin), c.clone());
                        out.add_term(Term::new(p, diff, Wave::Sin), diff_sign * c);
                    }
                    (Wave::Cos, Wave::Sin) => {
                        out.add_term(Term::new(p, sum, Wave::Sin), c.clone());
                        out.add_term(Term::new(p, diff, Wave::Sin), -diff_sign * c);
                    }
                }
            }
        }
        out
    }

    pub fn pow(&self, k: u32) -> FourierPoly {
        (0..k).fold(FourierPoly::constant(int(1)), |acc, _| acc.mul(self))
    }

    /// The integral from 0 to t.
    pub fn integrate(&self) -> FourierPoly {
        let mut out = FourierPoly::default();
        for (term, c) in &self.terms {
            out = out.add(&integral_of_term(*term).scale(c));
        }
        out
    }

    /// Coefficients in canonical form, zero terms dropped.
    pub fn simplified(&self) -> FourierPoly {
        FourierPoly {
            terms: self
                .terms
                .iter()
                .map(|(t, c)| (*t, simplify(c)))
                .filter(|(_, c)| !c.is_zero())
                .collect(),
        }
    }

    pub fn coefficient(&self, term: Term) -> Atom {
        self.terms.get(&term).cloned().unwrap_or_else(|| int(0))
    }
}

fn integral_of_term(term: Term) -> FourierPoly {
    let Term {
        t_power: p,
        harmonic: n,
        wave,
    } = term;
    let mut out = FourierPoly::default();
    if n == 0 {
        out.add_term(Term::new(p + 1, 0, Wave::Cos), rational(1, (p + 1) as i64));
        return out;
    }
    let inv_n = rational(1, n as i64);
    match wave {
        Wave::Cos => {
            out.add_term(Term::new(p, n, Wave::Sin), inv_n.clone());
            if p > 0 {
                let rest = integral_of_term(Term::new(p - 1, n, Wave::Sin));
                out = out.add(&rest.scale(&(-int(p as i64) * &inv_n)));
            }
        }
        Wave::Sin => {
            out.add_term(Term::new(p, n, Wave::Cos), -&inv_n);
            if p == 0 {
                out.add_term(Term::new(0, 0, Wave::Cos), inv_n.clone());
            } else {
                let rest = integral_of_term(Term::new(p - 1, n, Wave::Cos));
                out = out.add(&rest.scale(&(int(p as i64) * &inv_n)));
            }
        }
    }
    out
}

/// sin(t)^a cos(t)^b as a Fourier polynomial, exactly: with z = e^{it},
/// sin^a cos^b = (z - 1/z)^a (z + 1/z)^b / ((2i)^a 2^b).
pub fn sin_cos_monomial(a: u32, b: u32) -> FourierPoly {
    let n = (a + b) as usize;
    // p[k + n] = coefficient of z^k
    let mut p = vec![0i128; 2 * n + 1];
    p[n] = 1;
    for factor_sign in
        std::iter::repeat_n(-1i128, a as usize).chain(std::iter::repeat_n(1, b as usize))
    {
        let mut next = vec![0i128; 2 * n + 1];
        for k in 0..=2 * n {
            if p[k] != 0 {
                next[k + 1] += p[k];
                next[k - 1] += factor_sign * p[k];
            }
        }
        p = next;
    }
    let denom = (1i128 << n) * if (a / 2).is_multiple_of(2) { 1 } else { -1 };
    let mut out = FourierPoly::default();
    for k in 0..=n {
        let (plus, minus) = (p[n + k], p[n - k]);
        let (wave, num) = if a.is_multiple_of(2) {
            (Wave::Cos, if k == 0 { plus } else { plus + minus })
        } else {
            (Wave::Sin, plus - minus)
        };
        if num != 0 {
            let c = Atom::num(num as i64) / (denom as i64);
            out.add_term(Term::new(0, k as u32, wave), c);
        }
    }
    out
}
