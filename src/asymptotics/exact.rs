//! The exact averaged dynamics: the mean acceleration at every amplitude, as one quadrature over
//! a period, and the roots where the direction of motion reverses.
//!
//! **Derivation.** With the input phi(t) = phi0 + eps sin t prescribed (nondimensional time, period
//! T = 2 pi), eq (16) is a linear ODE in v,
//!
//! ```text
//!   v' = f3(phi) phi' v + q(t),      q = f1(phi) phi'' + f2(phi) phi'^2.
//! ```
//!
//! Let G(t) = int_0^t f3(phi(s)) phi'(s) ds = H(phi(t)) - H(phi0) with H' = f3: G is T-periodic
//! (it depends on t through phi only). The integrating factor e^-G gives (e^-G v)' = e^-G q, so
//! from v(0) = v0
//!
//! ```text
//!   v(t) = e^G(t) [ v0 + Q(t) ],     Q(t) = int_0^t e^-G q ds = c t / T + P(t),
//! ```
//!
//! with c = Q(T) = int_0^T e^-G q ds and P periodic. The per-period averages
//! <v>_k = (1/T) int_{kT}^{(k+1)T} v dt then grow by exactly (c/T) int_0^T e^G ds per period,
//! so their slope, our mean acceleration (`crosscheck::mean_acceleration`), is for every eps
//!
//! ```text
//!   a_bar(eps) = <e^-G q> <e^G>,        <h> = (1/T) int_0^T h dt,
//! ```
//!
//! independent of v0. The forward speed is linear in (u, v) (eq 13), v1 = c_u(phi) u + c_v(phi) v
//! with u = phi'/g(phi) periodic, so likewise a_bar_v1(eps) = <e^-G q> <c_v(phi) e^G>.
//!
//! **Quadrature.** Both averages are of smooth periodic functions, so the trapezoidal rule on n
//! equally spaced nodes converges geometrically. G at the nodes comes from the spectral
//! integral of g = f3 phi' (its Fourier coefficients divided by i k; g has zero mean, and the
//! constant of G cancels in the product). n doubles from [`START_NODES`] until two successive
//! values agree to [`RELATIVE_TOLERANCE`] of the scale <|e^-G q|> <|c_v e^G|> (which stays
//! positive where a_bar changes sign); the last difference is the error estimate.
//!
//! The same formula holds for complex eps (phi complex, the generated f1, f2, f3 evaluated at
//! complex angles): [`series_coefficients`] reads the Taylor coefficients a_2k of the even function
//! a_bar(eps) off a Cauchy integral over a circle |eps| = r.
//!
//! **Radius of convergence.** f1, f2, f3 are singular where their denominators vanish: g(phi)
//! (eq 14, in f1 and f2) and w_v^T M_b w_v (F's denominator), both quadratics in cos phi
//! ([`singular_angles`]). The input reaches an angle phi* first at |eps| = |phi* - phi0|, so
//! a_bar is analytic at least within the nearest ([`singular_distance`], which sizes the Cauchy
//! circle). The zeros of g turn out removable for a_bar where checked (for the robot a circle
//! around one gives the same coefficients as one inside it, tests/exact.rs; a numerical finding,
//! not a proof), so the radius is taken as the distance to the nearest zero of w_v^T M_b w_v
//! ([`convergence_radius`]), which the ratio test on the coefficients confirms there. The same averaged formula expanded in eps by the build step gives a2, a4, a6 in
//! closed form (src/derivation/averaged.rs).

use super::reversal::Velocity;
use crate::model::reduced;
use crate::params::{Nondimensional, Phi0};
use num_complex::Complex64;
use rustfft::{Fft, FftPlanner};
use std::f64::consts::TAU;
use std::sync::Arc;

/// The first quadrature size.
pub const START_NODES: usize = 64;
/// The largest quadrature size before [`ExactError::NotConverged`].
pub const MAX_NODES: usize = 1 << 16;
/// Agreement of two successive quadratures that stops the doubling, relative to the scale.
pub const RELATIVE_TOLERANCE: f64 = 1e-14;

#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ExactError {
    #[error(
        "the quadrature of the mean acceleration did not converge with {nodes} nodes at eps = {eps} (last change {change:.1e} of its scale): the input passes close to a singular angle"
    )]
    NotConverged { eps: f64, nodes: usize, change: f64 },
    #[error("f1, f2, f3 are not finite at eps = {eps}: the input reaches a singular angle")]
    Singular { eps: f64 },
}

/// The mean acceleration at one amplitude with its quadrature error estimate.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct ExactMean {
    pub value: f64,
    /// |value(n) - value(n/2)|, an upper estimate of the quadrature error.
    pub error: f64,
    pub nodes: usize,
}

/// A number the quadrature can run on: f64 for real amplitudes, Complex64 for complex ones.
trait Field: Copy + std::ops::Mul<Output = Self> + std::ops::Add<Output = Self> {
    fn real(x: f64) -> Self;
    fn to_complex(self) -> Complex64;
    fn from_complex(z: Complex64) -> Self;
    fn magnitude(self) -> f64;
    /// (e^-G, e^G).
    fn exp_pair(g: Complex64) -> (Self, Self);
    /// (sin, cos) of the angle phi0 + eps sin t, and f1, f2, f3 and c_v there.
    fn model(phi0: f64, eps: Self, sin_t: f64, p: &Nondimensional) -> ([Self; 3], Self);
}

impl Field for f64 {
    fn real(x: f64) -> Self {
        x
    }
    fn to_complex(self) -> Complex64 {
        Complex64::new(self, 0.0)
    }
    fn from_complex(z: Complex64) -> Self {
        z.re
    }
    fn magnitude(self) -> f64 {
        self.abs()
    }
    fn exp_pair(g: Complex64) -> (f64, f64) {
        // G is real for a real amplitude (its imaginary part is rounding)
        let e = g.re.exp();
        (1.0 / e, e)
    }
    fn model(phi0: f64, eps: f64, sin_t: f64, p: &Nondimensional) -> ([f64; 3], f64) {
        let phi = phi0 + eps * sin_t;
        (
            reduced::f_coefficients(phi, p),
            reduced::forward_speed_per_v(phi, p),
        )
    }
}

impl Field for Complex64 {
    fn real(x: f64) -> Self {
        Complex64::new(x, 0.0)
    }
    fn to_complex(self) -> Complex64 {
        self
    }
    fn from_complex(z: Complex64) -> Self {
        z
    }
    fn magnitude(self) -> f64 {
        self.norm()
    }
    fn exp_pair(g: Complex64) -> (Complex64, Complex64) {
        let e = g.exp();
        (1.0 / e, e)
    }
    fn model(
        phi0: f64,
        eps: Complex64,
        sin_t: f64,
        p: &Nondimensional,
    ) -> ([Complex64; 3], Complex64) {
        let phi = eps * sin_t + phi0;
        let (s, c) = (phi.sin(), phi.cos());
        (
            reduced::f_coefficients_complex(c, s, p),
            reduced::forward_speed_per_v_complex(c, s, p),
        )
    }
}

/// The samples of one quadrature: q, g = f3 phi', c_v at t_j = 2 pi j / n, and the model
/// values (f1, f2, f3, c_v) they came from, for the next, twice finer quadrature.
struct Samples<T> {
    q: Vec<T>,
    g: Vec<Complex64>,
    per_v: Vec<T>,
    model: Vec<Option<([T; 3], T)>>,
}

/// (sin t_j, cos t_j) for j < n.
type NodeTable = std::rc::Rc<Vec<(f64, f64)>>;

/// The node table of size n, computed once per size and thread.
fn nodes(n: usize) -> NodeTable {
    use std::cell::RefCell;
    use std::collections::HashMap;
    thread_local! {
        static NODES: RefCell<HashMap<usize, NodeTable>> = RefCell::new(HashMap::new());
    }
    NODES.with(|cache| {
        cache
            .borrow_mut()
            .entry(n)
            .or_insert_with(|| {
                std::rc::Rc::new(
                    (0..n)
                        .map(|j| crate::model::sin_cos(TAU * j as f64 / n as f64))
                        .collect(),
                )
            })
            .clone()
    })
}

fn samples<T: Field>(
    p: &Nondimensional,
    phi0: f64,
    eps: T,
    n: usize,
    coarser: Option<&Samples<T>>,
) -> Samples<T> {
    let trig = nodes(n);
    // the coarser quadrature's nodes are the even ones here; t_j and pi - t_j (node
    // (n/2 - j) mod n) share phi, phi'' and phi'^2: f1, f2, f3 and c_v are evaluated once for
    // each (n is a multiple of 4)
    let mut model: Vec<Option<([T; 3], T)>> = vec![None; n];
    if let Some(c) = coarser {
        for (i, m) in c.model.iter().enumerate() {
            model[2 * i] = *m;
        }
    }
    let mut s = Samples {
        q: Vec::with_capacity(n),
        g: Vec::with_capacity(n),
        per_v: Vec::with_capacity(n),
        model: vec![],
    };
    for j in 0..n {
        let (sin_t, cos_t) = trig[j];
        let mirror = (n + n / 2 - j) % n;
        let ([f1, f2, f3], per_v) = match (model[j], model[mirror]) {
            (Some(m), _) | (None, Some(m)) => m,
            (None, None) => {
                let m = T::model(phi0, eps, sin_t, p);
                model[j] = Some(m);
                m
            }
        };
        let (phid, phidd) = (eps * T::real(cos_t), eps * T::real(-sin_t));
        s.q.push(f1 * phidd + f2 * phid * phid);
        s.g.push((f3 * phid).to_complex());
        s.per_v.push(per_v);
    }
    s.model = model;
    s
}

/// The forward and inverse FFTs of each size used so far, kept per thread: a map cell needs
/// six transforms of two or three sizes, and the planner's own lookup cost a tenth of a cell.
struct Plans {
    planner: FftPlanner<f64>,
    /// (size, forward, inverse)
    by_size: Vec<(usize, Plan, Plan)>,
}

type Plan = Arc<dyn Fft<f64>>;

impl Plans {
    fn new() -> Self {
        Plans {
            planner: FftPlanner::new(),
            by_size: vec![],
        }
    }

    fn get(&mut self, n: usize) -> (Plan, Plan) {
        if let Some((_, f, i)) = self.by_size.iter().find(|(m, _, _)| *m == n) {
            return (f.clone(), i.clone());
        }
        let (f, i) = (
            self.planner.plan_fft_forward(n),
            self.planner.plan_fft_inverse(n),
        );
        self.by_size.push((n, f.clone(), i.clone()));
        (f, i)
    }
}

/// G at the nodes, up to a constant, by the spectral integral of g.
fn integral(g: &[Complex64], plans: &mut Plans) -> Vec<Complex64> {
    let n = g.len();
    let (forward, inverse) = plans.get(n);
    let mut spectrum = g.to_vec();
    forward.process(&mut spectrum);
    for (k, c) in spectrum.iter_mut().enumerate() {
        // wavenumber in -n/2 < k < n/2; the mean and the Nyquist term carry no integral
        let wave = if k <= n / 2 {
            k as f64
        } else {
            k as f64 - n as f64
        };
        // c / (i k n), the 1/n of the inverse transform included
        *c = if k == 0 || 2 * k == n {
            Complex64::new(0.0, 0.0)
        } else {
            let w = wave * n as f64;
            Complex64::new(c.im / w, -c.re / w)
        };
    }
    inverse.process(&mut spectrum);
    spectrum
}

/// <e^-G q> <c e^G> (c = 1 for v, c_v for v1) on every `stride`-th sample, and its scale.
fn average<T: Field>(
    s: &Samples<T>,
    stride: usize,
    velocity: Velocity,
    plans: &mut Plans,
) -> (Complex64, f64) {
    let g: Vec<Complex64> = s.g.iter().step_by(stride).copied().collect();
    let big_g = integral(&g, plans);
    let m = g.len() as f64;
    let (mut a, mut b, mut scale_a, mut scale_b) = (T::real(0.0), T::real(0.0), 0.0, 0.0);
    for (i, gi) in big_g.iter().enumerate() {
        let j = i * stride;
        let (down, up) = T::exp_pair(*gi);
        let x = down * s.q[j];
        let y = match velocity {
            Velocity::V => up,
            Velocity::V1 => up * s.per_v[j],
        };
        a = a + x;
        b = b + y;
        scale_a += x.magnitude();
        scale_b += y.magnitude();
    }
    ((a * b).to_complex() / (m * m), scale_a * scale_b / (m * m))
}

fn mean_at<T: Field>(
    p: &Nondimensional,
    phi0: Phi0,
    eps: T,
    velocity: Velocity,
) -> Result<(T, f64, usize), ExactError> {
    thread_local! {
        static PLANS: std::cell::RefCell<Plans> = std::cell::RefCell::new(Plans::new());
    }
    PLANS.with(|plans| mean_with(p, phi0, eps, velocity, &mut plans.borrow_mut()))
}

fn mean_with<T: Field>(
    p: &Nondimensional,
    phi0: Phi0,
    eps: T,
    velocity: Velocity,
    plans: &mut Plans,
) -> Result<(T, f64, usize), ExactError> {
    let eps_size = eps.magnitude();
    let mut n = START_NODES;
    let mut previous: Option<(Complex64, Samples<T>)> = None;
    loop {
        let s = samples(p, phi0.radians(), eps, n, previous.as_ref().map(|x| &x.1));
        if !s.g.iter().all(|g| g.is_finite()) || !s.q.iter().all(|q| q.to_complex().is_finite()) {
            return Err(ExactError::Singular { eps: eps_size });
        }
        let (value, scale) = average(&s, 1, velocity, plans);
        let coarse = match &previous {
            Some((v, _)) => *v,
            None => average(&s, 2, velocity, plans).0,
        };
        let change = (value - coarse).norm();
        if change <= RELATIVE_TOLERANCE * scale || scale == 0.0 {
            return Ok((T::from_complex(value), change, n));
        }
        if n >= MAX_NODES {
            return Err(ExactError::NotConverged {
                eps: eps_size,
                nodes: n,
                change: change / scale,
            });
        }
        previous = Some((value, s));
        n *= 2;
    }
}

/// The exact mean acceleration of `velocity` at amplitude `eps` about `phi0` (nondimensional,
/// units of l1 omega^2).
pub fn mean_acceleration(
    p: &Nondimensional,
    phi0: Phi0,
    eps: f64,
    velocity: Velocity,
) -> Result<ExactMean, ExactError> {
    let (value, error, nodes) = mean_at(p, phi0, eps, velocity)?;
    Ok(ExactMean {
        value,
        error,
        nodes,
    })
}

/// The mean acceleration at a complex amplitude (the analytic continuation of a_bar).
pub fn mean_acceleration_complex(
    p: &Nondimensional,
    phi0: Phi0,
    eps: Complex64,
    velocity: Velocity,
) -> Result<Complex64, ExactError> {
    mean_at(p, phi0, eps, velocity).map(|(v, _, _)| v)
}

/// Points on the Cauchy circle.
pub const CAUCHY_POINTS: usize = 128;
/// The Cauchy circle's radius as a fraction of the distance to the nearest singular angle.
pub const CAUCHY_RADIUS_FRACTION: f64 = 0.5;

/// The Taylor coefficients a_2, a_4, ... of a_bar(eps) = sum_k a_2k eps^2k.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SeriesCoefficients {
    /// (order 2k, a_2k, error estimate: the change from a circle of 0.8 the radius).
    pub terms: Vec<(usize, f64, f64)>,
    /// The Cauchy circle's radius.
    pub circle: f64,
}

/// a_m = (1/M) sum_l a_bar(r w_l) (r w_l)^-m over the M-th roots of unity w_l, for even m.
///
/// The nodes are turned by `offset` steps (0 <= offset < 1): a test puts them off the rays
/// through the zeros of g, where the input's path meets a pole of f1 and f2.
pub fn cauchy_on_circle(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    max_order: usize,
    r: f64,
    offset: f64,
) -> Result<Vec<f64>, ExactError> {
    let angle = |l: usize| TAU * (l as f64 + offset) / CAUCHY_POINTS as f64;
    let values: Vec<Complex64> = (0..CAUCHY_POINTS)
        .map(|l| mean_acceleration_complex(p, phi0, Complex64::from_polar(r, angle(l)), velocity))
        .collect::<Result<_, _>>()?;
    Ok((1..=max_order / 2)
        .map(|k| {
            let m = 2 * k;
            let sum: Complex64 = values
                .iter()
                .enumerate()
                .map(|(l, v)| v * Complex64::from_polar(1.0, -(m as f64) * angle(l)))
                .sum();
            sum.re / CAUCHY_POINTS as f64 / r.powi(m as i32)
        })
        .collect())
}

/// a_2 .. a_max_order of the exact mean acceleration by Cauchy integrals on two circles inside
/// the disc of convergence ([`singular_distance`]); each error estimate is their difference.
pub fn series_coefficients(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    max_order: usize,
) -> Result<SeriesCoefficients, ExactError> {
    let r = CAUCHY_RADIUS_FRACTION * singular_distance(p, phi0).min(std::f64::consts::PI);
    let (a, b) = (
        cauchy_on_circle(p, phi0, velocity, max_order, r, 0.0)?,
        cauchy_on_circle(p, phi0, velocity, max_order, 0.8 * r, 0.0)?,
    );
    Ok(SeriesCoefficients {
        terms: a
            .iter()
            .zip(&b)
            .enumerate()
            .map(|(k, (x, y))| (2 * k + 2, *x, (x - y).abs()))
            .collect(),
        circle: r,
    })
}

/// The quadratic a c^2 + b c + d in c = cos(phi) that `f` is, from its values at c = 1, 0, -1;
/// None unless it also matches at two other angles (to 1e-12 of its size).
fn quadratic_in_cos(f: impl Fn(f64) -> f64) -> Option<[f64; 3]> {
    use std::f64::consts::{FRAC_PI_2, PI};
    let (at1, at0, at_minus1) = (f(0.0), f(FRAC_PI_2), f(PI));
    let d = at0;
    let (a, b) = (0.5 * (at1 + at_minus1) - d, 0.5 * (at1 - at_minus1));
    let size = a.abs() + b.abs() + d.abs();
    [0.7, 2.3]
        .iter()
        .all(|&phi: &f64| {
            let c = phi.cos();
            (a * c * c + b * c + d - f(phi)).abs() <= 1e-12 * size
        })
        .then_some([a, b, d])
}

/// Which denominator of f1, f2, f3 vanishes at a singular angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SingularSource {
    /// g(phi) of eq (14), in the denominators of f1 and f2.
    G,
    /// w_v^T M_b w_v, the denominator of F (eq 16) and so of f1, f2 and f3.
    Inertia,
}

#[derive(Clone, Copy, Debug)]
pub struct SingularAngle {
    pub angle: Complex64,
    pub source: SingularSource,
}

/// The complex angles where f1, f2, f3 are singular: the zeros of their denominators g(phi)
/// (eq 14) and w_v^T M_b w_v, both quadratics in cos(phi), nearest to phi0 first.
pub fn singular_angles(p: &Nondimensional, phi0: Phi0) -> Vec<SingularAngle> {
    let inertia = |phi: f64| {
        let (m, s) = (
            reduced::body_mass_matrix(phi, p),
            reduced::null_space(phi, p),
        );
        let w: Vec<f64> = (0..4).map(|i| s[i][1]).collect();
        (0..4)
            .map(|i| (0..4).map(|j| w[i] * m[i][j] * w[j]).sum::<f64>())
            .sum::<f64>()
    };
    let distance = |z: &Complex64| (z - phi0.radians()).norm();
    let mut angles = vec![];
    for (quadratic, source) in [
        (
            quadratic_in_cos(|phi| reduced::g(phi, p)),
            SingularSource::G,
        ),
        (quadratic_in_cos(inertia), SingularSource::Inertia),
    ] {
        let Some(quadratic) = quadratic else { continue };
        let [a, b, d] = quadratic.map(|x| Complex64::new(x, 0.0));
        let roots = if a.norm() > 1e-14 * (b.norm() + d.norm()) {
            let disc = (b * b - a * d * 4.0).sqrt();
            vec![(-b + disc) / (a * 2.0), (-b - disc) / (a * 2.0)]
        } else if b.norm() > 0.0 {
            vec![-d / b]
        } else {
            vec![]
        };
        for c in roots {
            // phi = +-acos(c) + 2 pi n: the one nearest phi0
            let principal = c.acos();
            let candidates = [principal, -principal, TAU - principal, principal - TAU];
            let angle = candidates
                .into_iter()
                .min_by(|x, y| distance(x).total_cmp(&distance(y)))
                .unwrap();
            angles.push(SingularAngle { angle, source });
        }
    }
    angles.sort_by(|x, y| distance(&x.angle).total_cmp(&distance(&y.angle)));
    angles
}

/// |phi* - phi0| for the nearest singular angle phi*: a_bar(eps) is analytic for |eps| below it
/// (the input phi0 + eps sin t reaches phi* first at |eps| = |phi* - phi0|).
pub fn singular_distance(p: &Nondimensional, phi0: Phi0) -> f64 {
    singular_angles(p, phi0)
        .first()
        .map_or(f64::INFINITY, |a| (a.angle - phi0.radians()).norm())
}

/// The radius of convergence of a_bar's series: the distance to the nearest zero of
/// w_v^T M_b w_v. The zeros of g, although poles of f1 and f2, were removable for a_bar where
/// checked (numerically, not proved; compare [`ratio_radius`] for a new vehicle): the
/// Cauchy integral on a circle around them gives the same coefficients as one inside them
/// (tests/exact.rs), and the ratio test agrees with this radius, not with [`singular_distance`]
/// (`twistcar reversal --preset robot --phi0 0` shows both).
pub fn convergence_radius(p: &Nondimensional, phi0: Phi0) -> f64 {
    singular_angles(p, phi0)
        .iter()
        .find(|a| a.source == SingularSource::Inertia)
        .map_or(f64::INFINITY, |a| (a.angle - phi0.radians()).norm())
}

/// The radius of convergence from the coefficients (Domb-Sykes): |a_2k / a_2k+2|^(1/2) for the
/// last pair whose error estimates are below a tenth of their values; None if there is none.
pub fn ratio_radius(series: &SeriesCoefficients) -> Option<f64> {
    series
        .terms
        .windows(2)
        .filter(|w| w[0].2 < 0.1 * w[0].1.abs() && w[1].2 < 0.1 * w[1].1.abs() && w[1].1 != 0.0)
        .map(|w| (w[0].1 / w[1].1).abs().sqrt())
        .next_back()
}

/// Amplitudes scanned for sign changes of the exact mean acceleration per unit of eps.
pub const ROOT_SCAN_PER_RAD: usize = 200;
/// The sign changes are located to this in eps.
pub const ROOT_TOLERANCE: f64 = 1e-12;

/// Every sign change of the exact mean acceleration in (0, eps_max], located to
/// [`ROOT_TOLERANCE`]; sign changes closer than the scan step (1/[`ROOT_SCAN_PER_RAD`] rad) can
/// be missed in pairs.
pub fn reversal_amplitudes(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    eps_max: f64,
) -> Result<Vec<f64>, ExactError> {
    let scan = ((eps_max * ROOT_SCAN_PER_RAD as f64).ceil() as usize).max(8);
    sign_changes(p, phi0, velocity, eps_max, scan, ROOT_TOLERANCE, usize::MAX)
}

/// The first `limit` sign changes of the exact mean acceleration on `scan` equal steps of
/// (0, eps_max], each refined by bisection to `tolerance` (1 + eps); sign changes closer than
/// one step can be missed in pairs.
pub fn sign_changes(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    eps_max: f64,
    scan: usize,
    tolerance: f64,
    limit: usize,
) -> Result<Vec<f64>, ExactError> {
    let at = |eps: f64| mean_acceleration(p, phi0, eps, velocity).map(|m| m.value);
    let step = |i: usize| eps_max * i as f64 / scan as f64;
    let mut roots = vec![];
    let mut previous = (step(1), at(step(1))?);
    for i in 2..=scan {
        if roots.len() >= limit {
            break;
        }
        let (e, a) = (step(i), at(step(i))?);
        if previous.1 == 0.0 {
            roots.push(previous.0);
        } else if previous.1 * a < 0.0 {
            let (mut lo, mut hi, sign) = (previous.0, e, previous.1.signum());
            while hi - lo > tolerance * (1.0 + hi) {
                let mid = 0.5 * (lo + hi);
                if at(mid)?.signum() == sign {
                    lo = mid
                } else {
                    hi = mid
                }
            }
            roots.push(0.5 * (lo + hi));
        }
        previous = (e, a);
    }
    Ok(roots)
}

/// The smallest positive root eps of the series truncated after a_order: sum_k a_2k eps^2k = 0
/// with eps > 0 (None if it has none).
pub fn truncated_root(coefficients: &[f64]) -> Option<f64> {
    // sum_{k>=1} a_2k x^k = x P(x), P(x) = a_2 + a_4 x + ..., x = eps^2
    let mut c: Vec<f64> = coefficients.to_vec();
    while c.last().is_some_and(|x| *x == 0.0) {
        c.pop();
    }
    let degree = c.len().checked_sub(1)?;
    if degree == 0 {
        return None;
    }
    let lead = c[degree];
    let companion = nalgebra::DMatrix::from_fn(degree, degree, |i, j| {
        if j == degree - 1 {
            -c[i] / lead
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    companion
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.re > 0.0 && z.im.abs() <= 1e-9 * z.re)
        .map(|z| z.re.sqrt())
        .min_by(f64::total_cmp)
}

/// What an exact map shows in each cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ExactMapKind {
    /// The sign of the exact mean acceleration at this amplitude.
    SignAt(f64),
    /// The first amplitude in (0, eps_max] where it changes sign, found on `scan` amplitudes
    /// and refined to [`MAP_ROOT_TOLERANCE`] (sign changes closer than eps_max/scan can be
    /// missed in pairs).
    Reversal { eps_max: f64, scan: usize },
}

/// The reversal amplitudes of a map are located to this, times 1 + eps (a map needs no more).
pub const MAP_ROOT_TOLERANCE: f64 = 1e-9;

/// One cell: the 4th-order picture (a2, a4) and the exact one.
#[derive(Clone, Copy, Debug)]
pub struct ExactCell {
    pub x: f64,
    pub y: f64,
    pub a2: f64,
    pub a4: f64,
    /// `SignAt`: Some(a_bar); `Reversal`: Some(first sign change) or None in range. Err: the
    /// quadrature failed (the input passes near a singular angle).
    pub exact: Result<Option<f64>, ()>,
}

pub struct ExactMap {
    pub spec: super::reversal::MapSpec,
    pub kind: ExactMapKind,
    /// Row-major, y outer.
    pub cells: Vec<ExactCell>,
}

/// The exact map over `spec`'s grid, rows in parallel; `progress(rows done, rows)`.
pub fn compute_map(
    spec: &super::reversal::MapSpec,
    kind: ExactMapKind,
    progress: impl Fn(usize, usize) + Sync,
) -> ExactMap {
    use super::reversal::{a2_a4, centre};
    let rows: Vec<usize> = (0..spec.ny).collect();
    let cells = crate::parallel::parallel_map(
        &rows,
        |&j| {
            let mut p = spec.base;
            let y = centre(spec.y_range, spec.ny, j);
            spec.y.set(&mut p, y);
            (0..spec.nx)
                .map(|i| {
                    let x = centre(spec.x_range, spec.nx, i);
                    spec.x.set(&mut p, x);
                    let (a2, a4) = a2_a4(&p, spec.phi0, spec.velocity);
                    let exact = match kind {
                        ExactMapKind::SignAt(eps) => {
                            mean_acceleration(&p, spec.phi0, eps, spec.velocity)
                                .map(|m| Some(m.value))
                        }
                        ExactMapKind::Reversal { eps_max, scan } => sign_changes(
                            &p,
                            spec.phi0,
                            spec.velocity,
                            eps_max,
                            scan,
                            MAP_ROOT_TOLERANCE,
                            1,
                        )
                        .map(|r| r.first().copied()),
                    }
                    .map_err(|_| ());
                    ExactCell {
                        x,
                        y,
                        a2,
                        a4,
                        exact,
                    }
                })
                .collect::<Vec<_>>()
        },
        progress,
    )
    .into_iter()
    .flatten()
    .collect();
    ExactMap {
        spec: spec.clone(),
        kind,
        cells,
    }
}

impl ExactMap {
    pub fn csv(&self) -> String {
        let column = match self.kind {
            ExactMapKind::SignAt(_) => "exact_mean_acceleration",
            ExactMapKind::Reversal { .. } => "exact_reversal_eps",
        };
        let mut s = format!(
            "{},{},a2,a4,series_reverses,{column},status\n",
            self.spec.x.name(),
            self.spec.y.name()
        );
        for c in &self.cells {
            let (value, status) = match c.exact {
                Ok(Some(v)) => (Some(v), "ok"),
                Ok(None) => (None, "no_reversal"),
                Err(()) => (None, "failed"),
            };
            s += &crate::csv_row!(
                c.x,
                c.y,
                c.a2,
                c.a4,
                u8::from(c.a2 * c.a4 < 0.0),
                value,
                status
            );
            s += "\n";
        }
        s
    }

    /// The columns of [`Self::csv`] with their units.
    pub fn csv_columns(&self) -> Vec<(&'static str, &'static str)> {
        let mut columns = self.spec.csv_columns();
        columns.push(("series_reverses", "0/1 (a2 a4 < 0)"));
        columns.push(match self.kind {
            ExactMapKind::SignAt(_) => (
                "exact_mean_acceleration",
                "l1 omega^2 (nondimensional, asymptotics::exact)",
            ),
            ExactMapKind::Reversal { .. } => (
                "exact_reversal_eps",
                "rad (first sign change, empty if none)",
            ),
        });
        columns.push(("status", "ok, no_reversal or failed"));
        columns
    }

    /// Cells where the quadrature failed.
    pub fn failed(&self) -> usize {
        self.cells.iter().filter(|c| c.exact.is_err()).count()
    }
}
