//! The exact mean acceleration at every amplitude of (0, eps_max] at once, from one Chebyshev
//! expansion in the angle per vehicle, and its sign changes (the reversal amplitudes).
//!
//! **Why it works.** In a_bar = <e^-G q> <c e^G> (see [`super`]) every factor depends on t
//! through phi = phi0 + eps sin t only, apart from the powers of phi' and phi''. With t = pi/2 -
//! theta (sin t = cos theta) and H(phi) = int_phi0^phi f3, G = H(phi):
//!
//! ```text
//!   <e^-G q>  = -eps (1/pi) int_0^pi K1(phi0 + eps cos th) cos th dth
//!               + eps^2 (1/pi) int_0^pi K2(phi0 + eps cos th) sin^2 th dth,
//!   <c e^G>   =      (1/pi) int_0^pi L(phi0 + eps cos th) dth,
//! ```
//!
//! with K1 = e^-H f1, K2 = e^-H f2 and L = e^H c (c = 1 for v, c_v for v1): functions of the
//! angle alone, the same for every amplitude. Expanded once in Chebyshev polynomials of
//! x = (phi - phi0) / eps_max on [-1, 1], K1 = sum a_k T_k(x) and so on, each integral is a sum of
//! universal moments of T_k(r cos th), r = eps / eps_max:
//!
//! ```text
//!   <e^-G q> / eps^2 = sum_k odd  -(a_k / eps_max) nu_k(r) + sum_k even  b_k mu_k(r),
//!   <c e^G>          = sum_k even  l_k lambda_k(r),
//!   nu_k = (1/pi) int T_k(r cos th) cos th dth / r,   mu_k = (1/pi) int T_k(r cos th) sin^2 th dth,
//!   lambda_k = (1/pi) int T_k(r cos th) dth,
//! ```
//!
//! polynomials in r^2 of degree k/2 (Gauss-Chebyshev quadrature computes them exactly). Both
//! factors are therefore Chebyshev series in 2 r^2 - 1 of half the degree, valid on all of
//! (0, eps_max], and a_bar / eps^2 (its double zero at eps = 0 divided out, a2 at 0) is their
//! product. The moments' coefficient tables depend only on the degree and are computed once.
//!
//! **Cost.** One expansion takes n + 1 evaluations of f1, f2, f3 (and c_v) and four FFTs of size
//! 2n; the scan it replaces took a full quadrature (64 to 256 evaluations) per amplitude.
//!
//! **Resolution.** H comes from the spectral integral of f3's series. The degree n doubles from
//! [`START_DEGREE`] (reusing every value) until the last three coefficients of f3, K1, K2 and L
//! are below a tail of their largest ([`TAIL`]; for roots, [`root_tail`] of the tolerance asked
//! for); a vehicle whose input passes near a singular angle
//! (slow decay) and stays unresolved at [`MAX_DEGREE`] is reported as such, and
//! [`reversals`] scans it with the quadrature instead.
//!
//! **Roots.** Sign changes of the product are bracketed on [`BRACKET_POINTS`] equal steps of r
//! and refined by the Illinois method on the series; each root's error is estimated from the
//! neglected coefficients and the slope, and a root whose estimate exceeds the tolerance asked
//! for is polished on the quadrature. The expansion, not this scan, is what is checked against
//! the quadrature (tests/exact.rs, tests/reversal_engine.rs).

mod chebyshev;
mod roots;

pub use chebyshev::{MAX_DEGREE, START_DEGREE};
pub use roots::*;

use super::*;
use chebyshev::*;

/// An expansion is resolved when its last three coefficients are below this times the largest
/// ([`Expansion::new`]; [`reversals`] asks for [`root_tail`] instead),
pub const TAIL: f64 = 1e-13;
/// The loosest tail [`reversals`] accepts.
pub const LOOSEST_ROOT_TAIL: f64 = 1e-10;

/// The tail [`reversals`] resolves its expansion to for roots to `tolerance`: a tenth of it,
/// between [`TAIL`] and [`LOOSEST_ROOT_TAIL`]. Finer would add nothing the roots need: each
/// root's error is estimated from the neglected coefficients, and a root whose estimate exceeds
/// the tolerance is polished on the quadrature. (The map's 1e-9 thus needs 1e-10, where 1e-13
/// took degree 1024 for 3% of the bench's cells and a quarter of its time.)
pub fn root_tail(tolerance: f64) -> f64 {
    (tolerance / 10.0).clamp(TAIL, LOOSEST_ROOT_TAIL)
}
/// or below this at two degrees in turn, the second not a tenth of the first: a resolving
/// series squares its tail when the degree doubles, so a tail that stalls is the floor that the
/// rounding of the values sets (f1, f2 near a singular angle lose digits to cancellation).
pub const FLOOR: f64 = 1e-9;
/// Equal steps of r = eps / eps_max on which sign changes of the series are bracketed (the
/// reference scan of tests/reversal_engine.rs uses as many amplitudes).
pub const BRACKET_POINTS: usize = 512;

/// The mean acceleration over (0, eps_max] as two Chebyshev series in t = 2 (eps/eps_max)^2 - 1.
#[derive(Clone, Debug)]
pub struct Expansion {
    pub eps_max: f64,
    /// The degree of the expansion in the angle.
    pub degree: usize,
    /// <e^-G q> / eps^2.
    first: Vec<f64>,
    /// <c e^G>.
    second: Vec<f64>,
    /// The error model: the neglected terms are taken as large as the last three kept,
    /// (k, |weight| times `spread`) of each series, plus a bound on the rounding and the
    /// dropped weights (absolute).
    first_tail: Vec<(usize, f64)>,
    second_tail: Vec<(usize, f64)>,
    first_rounding: f64,
    second_rounding: f64,
    tables: &'static Moments,
    /// Whether the sign of a_bar is the sign of `first` alone (v: <e^G> > 0).
    first_only: bool,
}

/// Why a vehicle has no expansion.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Unresolved {
    /// f1, f2, f3 or e^H is not finite at an angle in reach.
    Singular,
    /// The coefficients still decay too slowly at [`MAX_DEGREE`], by this much of their largest.
    Tail(f64),
    /// A root of the expansion whose bracket the quadrature did not confirm.
    Unconfirmed,
    /// The expansion was resolved over part of the range only.
    Beyond,
}

impl Expansion {
    /// The expansion of `velocity`'s mean acceleration over (0, eps_max] about `phi0`.
    pub fn new(
        p: &Nondimensional,
        phi0: Phi0,
        velocity: Velocity,
        eps_max: f64,
    ) -> Result<Expansion, Unresolved> {
        Self::resolved_to(p, phi0, velocity, eps_max, TAIL)
    }

    /// [`Self::new`], resolved until the last three coefficients are below `tail` of the
    /// largest (or at the rounding floor).
    pub fn resolved_to(
        p: &Nondimensional,
        phi0: Phi0,
        velocity: Velocity,
        eps_max: f64,
        tail: f64,
    ) -> Result<Expansion, Unresolved> {
        with_plans(|plans| Self::with(p, phi0, velocity, eps_max, tail, plans))
    }

    fn with(
        p: &Nondimensional,
        phi0: Phi0,
        velocity: Velocity,
        eps_max: f64,
        tail: f64,
        plans: &mut Plans,
    ) -> Result<Expansion, Unresolved> {
        let per_v = velocity == Velocity::V1;
        let mut n = START_DEGREE;
        let mut previous: Option<NodeValues> = None;
        let mut previous_tail = None;
        loop {
            // the nodes x >= 0 (k <= n/2); the others by the mirror symmetry phi0 + y ->
            // phi0 - y, under which f1, f3 are odd and f2, c even
            let x = chebyshev_nodes(n);
            let mut values = NodeValues {
                f: std::array::from_fn(|_| vec![0.0; n + 1]),
            };
            for (k, &xk) in x.iter().enumerate() {
                let m = match &previous {
                    Some(v) if k % 2 == 0 => std::array::from_fn(|i| v.f[i][k / 2]),
                    _ => {
                        let ([f1, f2, f3], c) = f64::model(phi0.radians(), eps_max, xk, p, per_v);
                        [f1, f2, f3, c]
                    }
                };
                for (i, (column, v)) in values.f.iter_mut().zip(m).enumerate() {
                    column[k] = v;
                    column[n - k] = if i == 0 || i == 2 { -v } else { v };
                }
            }
            values.f[0][n / 2] = 0.0;
            values.f[2][n / 2] = 0.0;
            if !values.f.iter().flatten().all(|v| v.is_finite()) {
                return Err(Unresolved::Singular);
            }
            match Self::from_values(&values, previous_tail, n, eps_max, velocity, tail, plans) {
                Err(Unresolved::Tail(t)) if n < MAX_DEGREE => {
                    previous = Some(values);
                    previous_tail = Some(t);
                    n *= 2;
                }
                result => return result,
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn from_values(
        values: &NodeValues,
        previous_tail: Option<f64>,
        n: usize,
        eps_max: f64,
        velocity: Velocity,
        tail: f64,
        plans: &mut Plans,
    ) -> Result<Expansion, Unresolved> {
        let [f1, f2, f3, c] = &values.f;
        let (f3_series, big_h) = exponent(f3, n, eps_max, plans).ok_or(Unresolved::Singular)?;
        let (mut k12, mut l) = (Vec::with_capacity(n + 1), Vec::with_capacity(n + 1));
        for i in 0..=n {
            let e = big_h[i].re.exp();
            k12.push(Complex64::new(f1[i] / e, f2[i] / e));
            l.push(Complex64::new(e * c[i], 0.0));
        }
        let k12 = chebyshev_coefficients(&k12, plans);
        let l = chebyshev_coefficients(&l, plans);
        // H's error is the relative error of e^-H and e^H; K1 / eps_max and K2 enter one sum
        let h_scale = big_h.iter().fold(1.0f64, |m, g| m.max(g.re.abs()));
        let worst = [
            eps_max * tail_of(f3_series.iter().map(|c| c.re), n) / h_scale,
            tail_of(k12.iter().map(|c| c.re.abs().max(c.im.abs() * eps_max)), n)
                / largest(k12.iter().map(|c| c.re.abs().max(c.im.abs() * eps_max))),
            tail_of(l.iter().map(|c| c.re), n) / largest(l.iter().map(|c| c.re)),
        ]
        .into_iter()
        .map(|t| if t.is_nan() { 0.0 } else { t })
        .fold(0.0, f64::max);
        let at_floor = previous_tail.is_some_and(|t| worst >= t / 10.0 && worst.max(t) <= FLOOR);
        if worst > tail && !at_floor {
            return Err(Unresolved::Tail(worst));
        }
        // the weights of the moments: -a_k / eps_max (odd k), b_k (even k); l_k (even k)
        let w: Vec<f64> = (0..=n)
            .map(|k| {
                if k % 2 == 1 {
                    -k12[k].re / eps_max
                } else {
                    k12[k].im
                }
            })
            .collect();
        // the error model: the neglected terms as large as the last three kept (times sqrt(n + 1)
        // at a rounding floor, where every coefficient carries an error of that size), and the
        // rounding of the sums; weights far below it change nothing and are dropped (their sum
        // joins the rounding)
        let spread = if worst > tail {
            ((n + 1) as f64).sqrt()
        } else {
            1.0
        };
        let rounding = 16.0 * n as f64 * f64::EPSILON;
        let weighted = |k: usize| w[k].abs() * (0.5 * k as f64).max(1.0);
        let even_l: Vec<f64> = l.iter().step_by(2).map(|c| c.re).collect();
        let mut first_rounding = rounding * (0..=n).map(weighted).sum::<f64>();
        let mut second_rounding = rounding * even_l.iter().map(|c| c.abs()).sum::<f64>();
        let first_tail: Vec<(usize, f64)> = (n - 2..=n).map(|k| (k, spread * w[k].abs())).collect();
        let second_tail: Vec<(usize, f64)> = [n - 2, n]
            .iter()
            .map(|&k| (k, spread * l[k].re.abs()))
            .collect();
        let first_bound = first_rounding + spread * (n - 2..=n).map(weighted).sum::<f64>();
        let second_bound = second_rounding + second_tail.iter().map(|t| t.1).sum::<f64>();
        let mut used = n + 1;
        while used > 1 && weighted(used - 1) <= 1e-3 * first_bound / n as f64 {
            used -= 1;
            first_rounding += weighted(used);
        }
        let mut used_l = even_l.len();
        while used_l > 1 && even_l[used_l - 1].abs() <= 1e-3 * second_bound / n as f64 {
            used_l -= 1;
            second_rounding += even_l[used_l].abs();
        }
        let tables = moments(n);
        let (first, second) = moment_sums(tables, n, &w[..used], &even_l[..used_l]);
        let (first, first_rounding) = chop(first, first_rounding, first_bound);
        let (second, second_rounding) = chop(second, second_rounding, second_bound);
        Ok(Expansion {
            eps_max,
            degree: n,
            first,
            second,
            first_tail,
            second_tail,
            first_rounding,
            second_rounding,
            tables,
            first_only: velocity == Velocity::V,
        })
    }

    /// a_bar(eps) / eps^2 for eps in [0, eps_max] (a2 at 0).
    pub fn scaled_mean(&self, eps: f64) -> f64 {
        let t = 2.0 * (eps / self.eps_max).powi(2) - 1.0;
        evaluate(&self.first, t) * evaluate(&self.second, t)
    }

    /// a_bar(eps) for eps in [0, eps_max].
    pub fn mean_acceleration(&self, eps: f64) -> f64 {
        eps * eps * self.scaled_mean(eps)
    }

    /// What decides the sign at r = eps / eps_max.
    fn sign_function(&self, r: f64) -> f64 {
        let t = 2.0 * r * r - 1.0;
        let a = evaluate(&self.first, t);
        if self.first_only {
            return a;
        }
        a * evaluate(&self.second, t)
    }

    /// The error estimate of [`Self::sign_function`] at r.
    fn sign_error(&self, r: f64) -> f64 {
        let t = 2.0 * r * r - 1.0;
        let (first_error, second_error) = self.errors(t);
        if self.first_only {
            return first_error;
        }
        first_error * evaluate(&self.second, t).abs()
            + second_error * evaluate(&self.first, t).abs()
    }

    /// The estimated errors of the two series at t.
    fn errors(&self, t: f64) -> (f64, f64) {
        let n = self.degree;
        let d = n / 2;
        let column = |table: &[f64], width: usize, k: usize| {
            let c: Vec<f64> = (0..=d).map(|j| table[j * width + k]).collect();
            evaluate(&c, t).abs()
        };
        let first = self
            .first_tail
            .iter()
            .map(|&(k, w)| w * column(&self.tables.first, n + 1, k))
            .sum::<f64>();
        let second = self
            .second_tail
            .iter()
            .map(|&(k, l)| l * column(&self.tables.second, d + 1, k / 2))
            .sum::<f64>();
        (first + self.first_rounding, second + self.second_rounding)
    }

    /// The signs' deciding function at LANES values of r.
    fn sign_lanes(&self, r: &[f64; LANES]) -> [f64; LANES] {
        let t = r.map(|r| 2.0 * r * r - 1.0);
        let a = evaluate_lanes(&self.first, &t);
        if self.first_only {
            return a;
        }
        let b = evaluate_lanes(&self.second, &t);
        std::array::from_fn(|l| a[l] * b[l])
    }

    /// The first `limit` sign changes in (0, eps_max], each with its estimated error in eps.
    pub fn sign_changes(&self, limit: usize) -> Vec<(f64, f64)> {
        // |T_j| <= 1 on [-1, 1]: a series whose first coefficient outweighs all the others has
        // no zero there, and the scan below would find no sign change
        let no_zero = |c: &[f64]| c[0].abs() > c[1..].iter().map(|x| x.abs()).sum::<f64>();
        if no_zero(&self.first) && (self.first_only || no_zero(&self.second)) {
            return vec![];
        }
        let s = BRACKET_POINTS;
        let mut roots = vec![];
        let mut previous = (0.0, self.sign_function(0.0));
        for chunk in 0..s.div_ceil(LANES) {
            let r: [f64; LANES] =
                std::array::from_fn(|l| ((chunk * LANES + l + 1).min(s)) as f64 / s as f64);
            let f = self.sign_lanes(&r);
            for l in 0..LANES {
                if roots.len() >= limit {
                    return roots;
                }
                if r[l] <= previous.0 {
                    continue;
                }
                if previous.1 * f[l] < 0.0 || (f[l] == 0.0 && previous.1 != 0.0) {
                    let (root, slope) = self.refine(previous, (r[l], f[l]));
                    let error = self.sign_error(root) / slope.max(f64::MIN_POSITIVE);
                    roots.push((root * self.eps_max, error * self.eps_max));
                }
                previous = (r[l], f[l]);
            }
        }
        roots
    }

    /// A sign change in [a, b] by the Illinois method on the series; the root and the mean
    /// slope of the bracket.
    fn refine(&self, (mut a, mut fa): (f64, f64), (mut b, mut fb): (f64, f64)) -> (f64, f64) {
        let slope = ((fb - fa) / (b - a)).abs();
        // (a, b) brackets the root throughout, in either order; b is the newest iterate
        for _ in 0..100 {
            if fb == 0.0 || (b - a).abs() <= 4.0 * f64::EPSILON * b.abs().max(a.abs()) {
                break;
            }
            let c = b - fb * (b - a) / (fb - fa);
            let fc = self.sign_function(c);
            if fc * fb < 0.0 {
                (a, fa) = (b, fb);
            } else {
                fa *= 0.5;
            }
            (b, fb) = (c, fc);
        }
        (if fb == 0.0 { b } else { 0.5 * (a + b) }, slope)
    }
}

#[cfg(test)]
mod tests;
