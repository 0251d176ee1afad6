//! Algebra helpers on Symbolica atoms used by every derivation stage.
//!
//! Angles never appear inside `sin`/`cos` functions: each angle `a` is carried by two plain
//! symbols `ca = cos a`, `sa = sin a`, so every quantity is a polynomial (or rational function)
//! in those symbols. Derivatives with respect to an angle use the chain rule
//! `d/da = -sa d/dca + ca d/dsa`, and `sa^2 + ca^2 = 1` is applied by [`reduce_trig`].

use symbolica::prelude::*;

pub type Vector = Vec<Atom>;
pub type Matrix = Vec<Vec<Atom>>;

pub fn int(n: i64) -> Atom {
    Atom::num(n)
}

pub fn rational(num: i64, den: i64) -> Atom {
    Atom::num(num) / den
}

pub fn dot(a: &[Atom], b: &[Atom]) -> Atom {
    a.iter().zip(b).fold(int(0), |acc, (x, y)| acc + x * y)
}

pub fn mat_vec(m: &Matrix, v: &[Atom]) -> Vector {
    m.iter().map(|row| dot(row, v)).collect()
}

pub fn map_vector(v: &[Atom], f: impl Fn(&Atom) -> Atom) -> Vector {
    v.iter().map(f).collect()
}

pub fn map_matrix(m: &Matrix, f: impl Fn(&Atom) -> Atom) -> Matrix {
    m.iter().map(|row| map_vector(row, &f)).collect()
}

/// Substitutes plain symbols by expressions, all at once.
pub fn substitute(a: &Atom, rules: &[(Atom, Atom)]) -> Atom {
    let replacements: Vec<Replacement> = rules
        .iter()
        .map(|(from, to)| Replacement::new(from.to_pattern(), to.clone()))
        .collect();
    a.replace_multiple(&replacements)
}

/// A generalised coordinate with its velocity and acceleration symbols. An angle also carries
/// the cosine/sine symbols through which it enters every expression.
#[derive(Clone)]
pub struct Coordinate {
    pub q: Symbol,
    pub qd: Symbol,
    pub qdd: Symbol,
    pub trig: Option<(Symbol, Symbol)>,
}

impl Coordinate {
    pub fn new(name: &str, is_angle: bool) -> Self {
        let trig = is_angle.then(|| (symbol!(format!("c{name}")), symbol!(format!("s{name}"))));
        Coordinate {
            q: symbol!(name),
            qd: symbol!(format!("{name}d")),
            qdd: symbol!(format!("{name}dd")),
            trig,
        }
    }

    pub fn cos(&self) -> Atom {
        Atom::var(self.trig.expect("angle").0)
    }

    pub fn sin(&self) -> Atom {
        Atom::var(self.trig.expect("angle").1)
    }

    pub fn velocity(&self) -> Atom {
        Atom::var(self.qd)
    }

    /// Partial derivative with respect to the coordinate, through its trig symbols if an angle.
    pub fn partial(&self, f: &Atom) -> Atom {
        let explicit = f.derivative(self.q);
        match self.trig {
            None => explicit,
            Some((c, s)) => {
                explicit - f.derivative(c) * Atom::var(s) + f.derivative(s) * Atom::var(c)
            }
        }
    }
}

/// Total time derivative of `f(q, qdot)`: sum_j (df/dq_j qd_j + df/dqd_j qdd_j).
pub fn time_derivative(f: &Atom, coords: &[Coordinate]) -> Atom {
    coords.iter().fold(int(0), |acc, c| {
        acc + c.partial(f) * Atom::var(c.qd) + f.derivative(c.qd) * Atom::var(c.qdd)
    })
}

/// Exponents of `vars` in a monomial such as `x^2*y` (any other factor is an error).
pub fn monomial_exponents(monomial: &Atom, vars: &[Symbol]) -> Vec<u32> {
    let mut exps = vec![0; vars.len()];
    let mut visit = |factor: AtomView| {
        let (base, exp) = match factor {
            AtomView::Var(_) => (factor, 1),
            AtomView::Pow(p) => {
                let (b, e) = p.get_base_exp();
                (b, natural_number(e).expect("natural exponent") as u32)
            }
            AtomView::Num(_) => return,
            other => panic!("unexpected factor {other} in monomial {monomial}"),
        };
        let sym = base.get_symbol().expect("symbol base");
        let k = vars.iter().position(|v| *v == sym).expect("known variable");
        exps[k] += exp;
    };
    match monomial.as_atom_view() {
        AtomView::Mul(m) => m.iter().for_each(&mut visit),
        other => visit(other),
    }
    exps
}

/// The value of an integer-valued number atom.
pub fn natural_number(a: AtomView) -> Option<i64> {
    match a {
        AtomView::Num(n) => match n.get_coeff_view() {
            CoefficientView::Natural(num, 1, 0, _) => Some(num),
            _ => None,
        },
        _ => None,
    }
}

/// Coefficients of a polynomial in `vars`, keyed by exponent vector.
pub fn coefficients(p: &Atom, vars: &[Symbol]) -> Vec<(Vec<u32>, Atom)> {
    let var_atoms: Vec<Atom> = vars.iter().map(|v| Atom::var(*v)).collect();
    p.expand()
        .coefficient_list::<u16>(&var_atoms)
        .into_iter()
        .map(|(mon, coeff)| (monomial_exponents(&mon, vars), coeff))
        .collect()
}

/// Canonical form of a rational function: numerator and denominator expanded and coprime.
pub fn simplify(a: &Atom) -> Atom {
    let r: RationalPolynomial<IntegerRing, u16> = a.to_rational_polynomial(&Q, &Z, None);
    r.to_expression()
}

/// Numerator and denominator of the canonical form of `a`.
pub fn numerator_denominator(a: &Atom) -> (Atom, Atom) {
    let r: RationalPolynomial<IntegerRing, u16> = a.to_rational_polynomial(&Q, &Z, None);
    (r.numerator.to_expression(), r.denominator.to_expression())
}

/// Applies `s^2 = 1 - c^2` for each (c, s) pair until every sine enters at most linearly.
pub fn reduce_trig_polynomial(p: &Atom, pairs: &[(Symbol, Symbol)]) -> Atom {
    let mut out = p.expand();
    for &(c, s) in pairs {
        let one_minus_c2 = int(1) - Atom::var(c).pow(int(2));
        out = coefficients(&out, &[s])
            .into_iter()
            .fold(int(0), |acc, (e, coeff)| {
                acc + coeff
                    * Atom::var(s).pow(int((e[0] % 2) as i64))
                    * one_minus_c2.pow(int((e[0] / 2) as i64))
            });
        out = out.expand();
    }
    out
}

/// Canonical form of a rational function in trig symbols, reduced modulo `s^2 + c^2 = 1`.
pub fn reduce_trig(a: &Atom, pairs: &[(Symbol, Symbol)]) -> Atom {
    let (n, d) = numerator_denominator(a);
    simplify(&(reduce_trig_polynomial(&n, pairs) / reduce_trig_polynomial(&d, pairs)))
}

/// Determinant by cofactor expansion along the first row (the matrices here are at most 6x6 and
/// sparse, so this is cheap and keeps every entry a polynomial).
pub fn determinant(m: &Matrix) -> Atom {
    let n = m.len();
    if n == 1 {
        return m[0][0].clone();
    }
    let mut det = int(0);
    for (j, entry) in m[0].iter().enumerate() {
        if entry.is_zero() {
            continue;
        }
        let minor: Matrix = m[1..]
            .iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|(k, _)| *k != j)
                    .map(|(_, a)| a.clone())
                    .collect()
            })
            .collect();
        let sign = if j % 2 == 0 { 1 } else { -1 };
        det += int(sign) * entry * determinant(&minor);
    }
    det.expand()
}

/// The matrix with the given (0-based) rows and columns removed.
pub fn principal_minor_matrix(m: &Matrix, removed: &[usize]) -> Matrix {
    m.iter()
        .enumerate()
        .filter(|(i, _)| !removed.contains(i))
        .map(|(_, row)| {
            row.iter()
                .enumerate()
                .filter(|(j, _)| !removed.contains(j))
                .map(|(_, a)| a.clone())
                .collect()
        })
        .collect()
}

/// The factored form, for printing: rational in the parameters, numerator and denominator
/// factored over the integers.
pub fn factor_for_display(a: &Atom) -> Atom {
    simplify(a).factor()
}
