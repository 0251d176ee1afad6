//! The steady motion with rolling resistance, exactly (issue 22).
//!
//! **Derivation.** With the rolling drag the reduced equation (eq 16 plus the terms of
//! derive/src/reduction.rs) is still linear in v with 2 pi-periodic coefficients,
//!
//! ```text
//!   v' = a(t) v + q(t),    a = f3(phi) phi' - c(phi),    q = f1 phi'' + f2 phi'^2 + e(phi) phi'.
//! ```
//!
//! Write a = a_bar + (a - a_bar) with a_bar = `<a> = -<c>` (f3(phi) phi' is a derivative of a
//! periodic function, so its mean is zero) and let A(t) be the periodic integral of a - a_bar.
//! Then v = e^A w turns the equation into w' = a_bar w + h with h = e^-A q periodic: in Fourier
//! modes w_k = h_k / (i k - a_bar), one division per mode. For a_bar < 0 (every k_i > 0) this is
//! the unique periodic solution v_p = e^A w, and every other solution approaches it as
//! v - v_p = (v(0) - v_p(0)) e^(a_bar t + A(t) - A(0)): after each period the deviation is
//! multiplied by the Floquet multiplier
//!
//! ```text
//!   Lambda = exp(int_0^T a dt) = exp(-int_0^T c dt) < 1,
//! ```
//!
//! whatever the start (Bizyaev, Borisov and Mamaev's Proposition 2 for this model: one periodic
//! motion, attracting). The integrating factor P = e^(-(a_bar t + A)) of the issue is the same
//! quadrature written without splitting off the mean. The settling time is the time a
//! deviation takes to shrink by [`SETTLE_FACTOR`] over whole periods, T ln(1e-6) / ln(Lambda).
//! The forward speed is linear in (u, v) (eq 13): v1 = c_u(phi) u + c_v(phi) v, u = phi'/g.
//!
//! **Quadrature.** On n equally spaced nodes the spectral integral (as in [`super::exact`], by
//! real FFTs of the `realfft` crate since every sequence here is real) and
//! the division by i k - a_bar are exact for band-limited data and converge geometrically for
//! smooth periodic data. The same samples at every second node give the n/2 solution; n doubles
//! from [`START_NODES`] until the two means agree to the asked tolerance of the scale `<|v|>`,
//! and the last difference is the error estimate. Samples are reused from the coarser
//! quadrature, and nodes where phi repeats (t and pi - t for a sine input) are evaluated once.

use crate::model::reduced;
use crate::params::{Nondimensional, Resistance};
use num_complex::Complex64;
use std::f64::consts::TAU;

/// The input phi = phi0 + eps sin t (or eps cos t) in nondimensional time, the simulation's
/// `Steering` at omega = 1.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Oscillation {
    pub phi0: f64,
    pub eps: f64,
    pub cosine: bool,
}

impl Oscillation {
    /// (phi, phi', phi'') where (sin t, cos t) = (s, c).
    fn at_sin_cos(&self, s: f64, c: f64) -> (f64, f64, f64) {
        let e = self.eps;
        if self.cosine {
            (self.phi0 + e * c, -e * s, -e * c)
        } else {
            (self.phi0 + e * s, e * c, -e * s)
        }
    }

    /// The node with the same phi as node j of n: t_j and pi - t_j for sin, t_j and -t_j for cos.
    fn mirror(&self, j: usize, n: usize) -> usize {
        if self.cosine {
            (n - j) % n
        } else {
            (n + n / 2 - j) % n
        }
    }
}

/// The first quadrature size.
pub const START_NODES: usize = 64;
/// The largest quadrature size before [`SteadyError::NotConverged`].
pub const MAX_NODES: usize = 1 << 15;
/// The default agreement of two successive quadratures, relative to `<|v|>`.
pub const RELATIVE_TOLERANCE: f64 = 1e-13;
/// The factor by which a deviation from the steady motion has shrunk at the settling time.
pub const SETTLE_FACTOR: f64 = 1e-6;

#[derive(Clone, Copy, Debug, thiserror::Error, PartialEq)]
pub enum SteadyError {
    #[error(
        "no rolling resistance (give `--rolling K1,K2` with K1 + K2 > 0): the ideal model has no steady motion, it accelerates (see `meanacc`)"
    )]
    NoResistance,
    #[error("the model is not finite at eps = {eps}: the input reaches a singular angle")]
    Singular { eps: f64 },
    #[error(
        "the steady motion's quadrature did not converge with {nodes} nodes (last change {change:.1e} of its scale): the input passes close to a singular angle"
    )]
    NotConverged { nodes: usize, change: f64 },
}

/// The periodic motion every run approaches, nondimensional (velocities in l1 omega, time in
/// 1/omega).
#[derive(Clone, Debug, serde::Serialize)]
pub struct SteadyMotion {
    /// `<v>` and `<v1>` over a period.
    pub mean_v: f64,
    pub mean_v1: f64,
    /// `<c>`, the mean drag rate: the multiplier is exp(-2 pi `<c>`).
    pub mean_drag: f64,
    /// The Floquet multiplier exp(-int_0^T c dt) of one period.
    pub multiplier: f64,
    /// T ln(SETTLE_FACTOR) / ln(multiplier), in units of 1/omega.
    pub settle_time: f64,
    /// `|<v>(n) - <v>(n/2)|`, an upper estimate of the quadrature error of `mean_v`.
    pub error: f64,
    pub nodes: usize,
    /// v_p and v1 at t_j = 2 pi j / n.
    #[serde(skip)]
    pub v: Vec<f64>,
    #[serde(skip)]
    pub v1: Vec<f64>,
}

impl SteadyMotion {
    /// The node times t_j = 2 pi j / n.
    pub fn times(&self) -> Vec<f64> {
        (0..self.nodes)
            .map(|j| TAU * j as f64 / self.nodes as f64)
            .collect()
    }
}

/// What the solution needs at one node.
#[derive(Clone, Copy, Debug)]
struct Node {
    a: f64,
    q: f64,
    drag: f64,
    /// v1 = along_u + per_v v.
    along_u: f64,
    per_v: f64,
}

/// The model at phi: (f1, f2, f3, c, e, c_u / g, c_v), shared by the nodes with this phi.
type AtAngle = [f64; 7];

fn at_angle(phi: f64, p: &Nondimensional, r: &Resistance) -> AtAngle {
    let (s, c) = crate::model::sin_cos(phi);
    let [f1, f2, f3] = reduced::f_coefficients_at(c, s, p);
    let [drag, e] = reduced::rolling_coefficients_at(c, s, p, r);
    let per_phid = reduced::forward_speed_per_phid_at(c, s, p);
    let per_v = reduced::forward_speed_per_v_at(c, s, p);
    [f1, f2, f3, drag, e, per_phid, per_v]
}

struct Quadrature {
    nodes: Vec<Node>,
    angles: Vec<Option<AtAngle>>,
}

fn quadrature(
    p: &Nondimensional,
    r: &Resistance,
    s: &Oscillation,
    n: usize,
    coarser: Option<&Quadrature>,
) -> Quadrature {
    let mut angles: Vec<Option<AtAngle>> = vec![None; n];
    if let Some(c) = coarser {
        for (i, m) in c.angles.iter().enumerate() {
            angles[2 * i] = *m;
        }
    }
    let mut nodes = Vec::with_capacity(n);
    let trig = super::quadrature::nodes(n);
    for (j, &(sin_t, cos_t)) in trig.iter().enumerate() {
        let (phi, phid, phidd) = s.at_sin_cos(sin_t, cos_t);
        let m = match (angles[j], angles[s.mirror(j, n)]) {
            (Some(m), _) | (None, Some(m)) => m,
            (None, None) => {
                let m = at_angle(phi, p, r);
                angles[j] = Some(m);
                m
            }
        };
        let [f1, f2, f3, drag, e, per_u, per_v] = m;
        nodes.push(Node {
            a: f3 * phid - drag,
            q: f1 * phidd + f2 * phid * phid + e * phid,
            drag,
            along_u: per_u * phid,
            per_v,
        });
    }
    Quadrature { nodes, angles }
}

type RealPlans = (
    std::sync::Arc<dyn realfft::RealToComplex<f64>>,
    std::sync::Arc<dyn realfft::ComplexToReal<f64>>,
);

/// The real FFT plans of each size used so far and the buffers of one solve, kept per thread
/// (a map cell solves twice; allocating them each time cost a tenth of a cell). The data are
/// real, so the transforms are real-to-complex: half the work of the complex ones.
#[derive(Default)]
struct Work {
    planner: realfft::RealFftPlanner<f64>,
    plans: Vec<(usize, RealPlans)>,
    real: Vec<f64>,
    spectrum: Vec<Complex64>,
    up: Vec<f64>,
    scratch: Vec<Complex64>,
}

impl Work {
    fn plans(&mut self, n: usize) -> RealPlans {
        if let Some((_, p)) = self.plans.iter().find(|(m, _)| *m == n) {
            return p.clone();
        }
        let p = (
            self.planner.plan_fft_forward(n),
            self.planner.plan_fft_inverse(n),
        );
        self.plans.push((n, p.clone()));
        p
    }
}

/// The periodic solution on every `stride`-th node, v_p into `v`: (`<v>`, `<v1>`, `<c>`, `<|v|>`).
fn solve(q: &Quadrature, stride: usize, work: &mut Work, v: &mut Vec<f64>) -> [f64; 4] {
    let n = q.nodes.len() / stride;
    let nf = n as f64;
    let nodes = || q.nodes.iter().step_by(stride);
    let a_bar = nodes().map(|x| x.a).sum::<f64>() / nf;
    let (forward, inverse) = work.plans(n);
    let scratch_len = forward.get_scratch_len().max(inverse.get_scratch_len());
    let Work {
        real,
        spectrum,
        up,
        scratch,
        ..
    } = work;
    scratch.resize(scratch_len, Complex64::new(0.0, 0.0));
    spectrum.resize(n / 2 + 1, Complex64::new(0.0, 0.0));
    let transform_error = "real FFT buffers of the planned sizes";
    // A: the spectral integral of a - a_bar (its mean and Nyquist term carry no integral)
    real.clear();
    real.extend(nodes().map(|x| x.a));
    forward
        .process_with_scratch(real, spectrum, scratch)
        .expect(transform_error);
    for (k, c) in spectrum.iter_mut().enumerate() {
        *c = if k == 0 || 2 * k == n {
            Complex64::new(0.0, 0.0)
        } else {
            // c / (i k n), the 1/n of the inverse transform included
            let w = k as f64 * nf;
            Complex64::new(c.im / w, -c.re / w)
        };
    }
    inverse
        .process_with_scratch(spectrum, real, scratch)
        .expect(transform_error);
    // e^A once per node; e^-A q as a division
    up.clear();
    up.extend(real.iter().map(|ai| ai.exp()));
    real.clear();
    real.extend(nodes().zip(up.iter()).map(|(x, e)| x.q / e));
    forward
        .process_with_scratch(real, spectrum, scratch)
        .expect(transform_error);
    for (k, hk) in spectrum.iter_mut().enumerate() {
        // the Nyquist mode has no derivative on the grid: it is left out, as in A
        *hk = if 2 * k == n {
            Complex64::new(0.0, 0.0)
        } else {
            // h_k / (i k - a_bar), the 1/n of the inverse transform included
            let wave = k as f64;
            let scale = 1.0 / ((a_bar * a_bar + wave * wave) * nf);
            *hk * Complex64::new(-a_bar * scale, -wave * scale)
        };
    }
    inverse
        .process_with_scratch(spectrum, real, scratch)
        .expect(transform_error);
    v.clear();
    v.extend(real.iter().zip(up.iter()).map(|(w, e)| e * w));
    let (mut mean_v, mut mean_v1, mut mean_drag, mut scale) = (0.0, 0.0, 0.0, 0.0);
    for (x, vi) in nodes().zip(v.iter()) {
        mean_v += vi;
        mean_v1 += x.along_u + x.per_v * vi;
        mean_drag += x.drag;
        scale += vi.abs();
    }
    [mean_v / nf, mean_v1 / nf, mean_drag / nf, scale / nf]
}

/// The steady motion of the vehicle `p` with resistance `r` under the input `s`, to
/// [`RELATIVE_TOLERANCE`].
pub fn steady_motion(
    p: &Nondimensional,
    r: &Resistance,
    s: &Oscillation,
) -> Result<SteadyMotion, SteadyError> {
    steady_motion_to(p, r, s, RELATIVE_TOLERANCE)
}

/// As [`steady_motion`], with the two successive means to agree to `tolerance` of `<|v|>`.
pub fn steady_motion_to(
    p: &Nondimensional,
    r: &Resistance,
    s: &Oscillation,
    tolerance: f64,
) -> Result<SteadyMotion, SteadyError> {
    if r.is_none() {
        return Err(SteadyError::NoResistance);
    }
    thread_local! {
        static WORK: std::cell::RefCell<Work> = std::cell::RefCell::new(Work::default());
    }
    WORK.with(|work| steady_with(p, r, s, tolerance, &mut work.borrow_mut()))
}

fn steady_with(
    p: &Nondimensional,
    r: &Resistance,
    s: &Oscillation,
    tolerance: f64,
    work: &mut Work,
) -> Result<SteadyMotion, SteadyError> {
    {
        let mut n = START_NODES;
        let mut v = Vec::new();
        let mut coarse = Vec::new();
        let mut coarser: Option<Quadrature> = None;
        let mut coarser_means: Option<(f64, f64)> = None;
        let mut previous_change = f64::INFINITY;
        loop {
            let q = quadrature(p, r, s, n, coarser.as_ref());
            let finite = q
                .nodes
                .iter()
                .all(|x| [x.a, x.q, x.along_u, x.per_v].iter().all(|y| y.is_finite()));
            if !finite {
                return Err(SteadyError::Singular { eps: s.eps });
            }
            let [mean_v, mean_v1, mean_drag, scale] = solve(&q, 1, work, &mut v);
            // the n/2 solution: the previous quadrature's, or this one's every second node
            let (coarse_v, coarse_v1) = coarser_means.unwrap_or_else(|| {
                let [coarse_v, coarse_v1, ..] = solve(&q, 2, work, &mut coarse);
                (coarse_v, coarse_v1)
            });
            let change = (mean_v - coarse_v).abs().max((mean_v1 - coarse_v1).abs());
            // a change that stalls above the tolerance is the floor rounding sets
            let stalled = change >= previous_change / 10.0 && change <= 1e-9 * scale;
            if change <= tolerance * scale || scale == 0.0 || stalled {
                let multiplier = (-TAU * mean_drag).exp();
                let v1 = q
                    .nodes
                    .iter()
                    .zip(&v)
                    .map(|(x, vi)| x.along_u + x.per_v * vi)
                    .collect();
                return Ok(SteadyMotion {
                    mean_v,
                    mean_v1,
                    mean_drag,
                    multiplier,
                    settle_time: TAU * SETTLE_FACTOR.ln() / multiplier.ln(),
                    error: change.max(if stalled { previous_change } else { 0.0 }),
                    nodes: n,
                    v,
                    v1,
                });
            }
            if n >= MAX_NODES {
                return Err(SteadyError::NotConverged {
                    nodes: n,
                    change: change / scale,
                });
            }
            previous_change = change;
            coarser_means = Some((mean_v, mean_v1));
            coarser = Some(q);
            n *= 2;
        }
    }
}
