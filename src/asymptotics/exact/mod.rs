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
//! closed form (derive/src/averaged.rs).

mod map;
mod roots;
mod series;
mod singular;
mod spectral;

pub use map::*;
pub use roots::*;
pub use series::*;
pub use singular::*;
pub use spectral::*;

use super::quadrature::nodes;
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
/// Agreement of two successive quadratures that stops the doubling, relative to the scale,
pub const RELATIVE_TOLERANCE: f64 = 1e-14;
/// or two changes in turn below this, the second not a tenth of the first (the larger is then
/// the error estimate): a converging quadrature squares its change when n doubles, so a change
/// that stalls is the floor that the rounding of the samples sets (f1, f2 near a singular angle
/// lose digits to cancellation).
pub const ROUNDING_FLOOR: f64 = 1e-9;

#[derive(Clone, Copy, Debug, thiserror::Error, PartialEq)]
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
    /// f1, f2, f3 at the angle phi0 + eps sin t, and c_v there if `per_v` (else 1: the mean
    /// acceleration of v does not use it).
    fn model(
        phi0: f64,
        eps: Self,
        sin_t: f64,
        p: &Nondimensional,
        per_v: bool,
    ) -> ([Self; 3], Self);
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
    fn model(phi0: f64, eps: f64, sin_t: f64, p: &Nondimensional, per_v: bool) -> ([f64; 3], f64) {
        // one sin_cos for both (f_coefficients and forward_speed_per_v each take their own)
        let (s, c) = crate::model::sin_cos(phi0 + eps * sin_t);
        (
            reduced::f_coefficients_at(c, s, p),
            if per_v {
                reduced::forward_speed_per_v_at(c, s, p)
            } else {
                1.0
            },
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
        per_v: bool,
    ) -> ([Complex64; 3], Complex64) {
        let phi = eps * sin_t + phi0;
        let (s, c) = (phi.sin(), phi.cos());
        (
            reduced::f_coefficients_at(c, s, p),
            if per_v {
                reduced::forward_speed_per_v_at(c, s, p)
            } else {
                Complex64::new(1.0, 0.0)
            },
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

fn samples<T: Field>(
    p: &Nondimensional,
    phi0: f64,
    eps: T,
    n: usize,
    coarser: Option<&Samples<T>>,
    per_v: bool,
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
                let m = T::model(phi0, eps, sin_t, p, per_v);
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
pub(crate) struct Plans {
    planner: FftPlanner<f64>,
    /// (size, forward, inverse)
    by_size: Vec<(usize, Plan, Plan)>,
}

pub(crate) type Plan = Arc<dyn Fft<f64>>;

impl Plans {
    fn new() -> Self {
        Plans {
            planner: FftPlanner::new(),
            by_size: vec![],
        }
    }

    pub(crate) fn get(&mut self, n: usize) -> (Plan, Plan) {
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
pub(crate) fn integral(g: &[Complex64], plans: &mut Plans) -> Vec<Complex64> {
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

/// The calling thread's FFT plans.
pub(crate) fn with_plans<R>(f: impl FnOnce(&mut Plans) -> R) -> R {
    thread_local! {
        static PLANS: std::cell::RefCell<Plans> = std::cell::RefCell::new(Plans::new());
    }
    PLANS.with(|plans| f(&mut plans.borrow_mut()))
}

fn mean_at<T: Field>(
    p: &Nondimensional,
    phi0: Phi0,
    eps: T,
    velocity: Velocity,
) -> Result<(T, f64, usize), ExactError> {
    with_plans(|plans| mean_with(p, phi0, eps, velocity, plans))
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
    let mut previous_change = None;
    loop {
        let s = samples(
            p,
            phi0.radians(),
            eps,
            n,
            previous.as_ref().map(|x| &x.1),
            velocity == Velocity::V1,
        );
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
        if let Some(c) = previous_change
            && change >= c / 10.0
            && change.max(c) <= ROUNDING_FLOOR * scale
        {
            return Ok((T::from_complex(value), change.max(c), n));
        }
        previous_change = Some(change);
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
