//! Adaptive integration with dense output and event location.
//!
//! Steps use Verner's "most efficient" 9(8) pair with its 9th-order interpolant (16 stages, 10
//! more for the interpolant), with the coefficients of the `differential-equations` crate
//! (`ButcherTableau::rkv989e`). The stepping loop is our own, for two reasons: the crate
//! evaluates the 10 interpolant stages after every accepted step, although an observer here
//! needs the interpolant only in the few steps that hold an output time or an event (about one
//! step in fifty in a periodic run), which made a third of all right-hand-side calls wasted; and
//! its dense output for DOP853 is wrong away from the step's end and midpoint in version 0.6.1
//! (3e-8 at a quarter step for y'' = -y at rtol 1e-12). `tests/integrator.rs` guards the
//! interpolant and the event location.
//!
//! After each accepted step an [`Observer`] sees the step's interpolant on [t_prev, t_curr]: it
//! samples output, accumulates, and locates events. An event is a function g(t, y) whose sign
//! change inside the step is located by [`locate_root`] on the interpolant; the observer may
//! then restart the integration from the located state (a hybrid reset: the state stays, the
//! right-hand side changes), which discards the rest of the step.

use differential_equations::tableau::ButcherTableau;
use std::sync::LazyLock;

/// What to do after a step.
pub enum StepOutcome<const N: usize> {
    Continue,
    /// Restart from (t, y): the part of the step after t is discarded.
    Restart(f64, [f64; N]),
    Stop,
}

/// Sees every accepted step. `dense(t)` evaluates the interpolant for t in [t_prev, t_curr].
pub trait Observer<const N: usize> {
    fn step(
        &mut self,
        t_prev: f64,
        t_curr: f64,
        y_curr: &[f64; N],
        dense: &mut dyn FnMut(f64) -> [f64; N],
    ) -> StepOutcome<N>;
}

/// dy/dt = f(t, y).
pub trait System<const N: usize> {
    fn rhs(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]);
}

#[derive(Clone, Copy, Debug)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
}

/// The tolerances of the paper's runs: Section 2's no-skid runs and every periodic run from
/// rest of Section 5 (its sweeps, Figures 6-9). One set, named once.
pub const RUN_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-10,
    atol: 1e-12,
};

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            rtol: 1e-12,
            atol: 1e-12,
        }
    }
}

#[derive(Debug, thiserror::Error)]
pub enum IntegrationError {
    #[error("integration failed at t = {t}: {message}")]
    Failed { t: f64, message: String },
}

const STAGES: usize = 16;
const ALL_STAGES: usize = 26;
const ORDER: usize = 9;
/// Step-size control: h_new = h * clamp(SAFETY * err^(-1/9), MIN_SCALE, MAX_SCALE).
const SAFETY: f64 = 0.9;
const MIN_SCALE: f64 = 0.2;
const MAX_SCALE: f64 = 10.0;
/// A step shorter than this fraction of |t| (or of 1) counts as a failure.
const MIN_RELATIVE_STEP: f64 = 1e-14;
const MAX_STEPS: usize = 50_000_000;

/// The tableau with each row's nonzero coefficients listed, so a stage costs only its terms.
struct Method {
    c: [f64; ALL_STAGES],
    rows: Vec<Vec<(usize, f64)>>,
    b: [f64; STAGES],
    /// b - b_hat: the error estimate's weights.
    e: [f64; STAGES],
    /// Interpolant weights: stage i's weight at s = (t - t_prev)/h is s * sum_j bi[i][j] s^j.
    bi: [[f64; ALL_STAGES]; ALL_STAGES],
}

static VERNER: LazyLock<Method> = LazyLock::new(|| {
    let t = ButcherTableau::<f64, STAGES, ALL_STAGES>::rkv989e();
    let rows =
        t.a.iter()
            .map(|row| {
                row.iter()
                    .enumerate()
                    .filter(|(_, a)| **a != 0.0)
                    .map(|(j, a)| (j, *a))
                    .collect()
            })
            .collect();
    let bh = t.bh.expect("an embedded pair");
    Method {
        c: t.c,
        rows,
        b: t.b,
        e: std::array::from_fn(|i| t.b[i] - bh[i]),
        bi: t.bi.expect("an interpolant"),
    }
});

/// One accepted step's data, enough for the interpolant.
struct Step<'a, const N: usize, S> {
    system: &'a S,
    method: &'a Method,
    t: f64,
    h: f64,
    y: [f64; N],
    k: [[f64; N]; ALL_STAGES],
    /// Whether the interpolant's extra stages of this step have been evaluated.
    extended: bool,
    /// The interpolant as a polynomial, y(t + s h) = y + s sum_j s^j poly_j, once `extended`:
    /// a step that holds many output times or an event search evaluates it many times.
    poly: [[f64; N]; ORDER],
    evaluations: usize,
}

impl<const N: usize, S: System<N>> Step<'_, N, S> {
    /// y + h sum_j a_ij k_j for row i.
    fn stage_state(&self, i: usize) -> [f64; N] {
        let mut y = self.y;
        for &(j, a) in &self.method.rows[i] {
            let ah = a * self.h;
            for (yn, kn) in y.iter_mut().zip(&self.k[j]) {
                *yn += ah * kn;
            }
        }
        y
    }

    fn stage(&mut self, i: usize) {
        let y = self.stage_state(i);
        let t = self.t + self.method.c[i] * self.h;
        self.system.rhs(t, &y, &mut self.k[i]);
        self.evaluations += 1;
    }

    fn dense(&mut self, t: f64) -> [f64; N] {
        if !self.extended {
            for i in STAGES..ALL_STAGES {
                self.stage(i);
            }
            self.poly = [[0.0; N]; ORDER];
            for (i, bi) in self.method.bi.iter().enumerate() {
                for (j, &b) in bi[..ORDER].iter().enumerate() {
                    if b != 0.0 {
                        let bh = b * self.h;
                        for (pn, kn) in self.poly[j].iter_mut().zip(&self.k[i]) {
                            *pn += bh * kn;
                        }
                    }
                }
            }
            self.extended = true;
        }
        let s = ((t - self.t) / self.h).clamp(0.0, 1.0);
        let mut acc = [0.0; N];
        for pj in self.poly.iter().rev() {
            for (a, p) in acc.iter_mut().zip(pj) {
                *a = *a * s + p;
            }
        }
        std::array::from_fn(|n| self.y[n] + s * acc[n])
    }
}

/// The error norm of Hairer, Norsett and Wanner (Solving ODEs I, II.4), as DOP853 and SciPy
/// use it: the root mean square of err_n / (atol + rtol max(|y_n|, |y_new_n|)).
fn error_norm<const N: usize>(
    y: &[f64; N],
    y_new: &[f64; N],
    err: &[f64; N],
    tol: Tolerances,
) -> f64 {
    let sum: f64 = (0..N)
        .map(|n| (err[n] / (tol.atol + tol.rtol * y[n].abs().max(y_new[n].abs()))).powi(2))
        .sum();
    (sum / N as f64).sqrt()
}

/// Hairer's starting step (Solving ODEs I, II.4): an Euler step estimates the second
/// derivative, and h^9 max(|f|, |f'|) = 0.01 in the error norm.
fn initial_step<const N: usize, S: System<N>>(
    system: &S,
    t0: f64,
    y0: &[f64; N],
    f0: &[f64; N],
    interval: f64,
    tol: Tolerances,
) -> f64 {
    let scale: [f64; N] = std::array::from_fn(|n| tol.atol + tol.rtol * y0[n].abs());
    let norm = |v: &[f64; N]| (0..N).map(|n| (v[n] / scale[n]).powi(2)).sum::<f64>();
    let (dnf, dny) = (norm(f0), norm(y0));
    let h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        0.01 * (dny / dnf).sqrt()
    };
    let y1: [f64; N] = std::array::from_fn(|n| y0[n] + h * f0[n]);
    let mut f1 = [0.0; N];
    system.rhs(t0 + h, &y1, &mut f1);
    let diff: [f64; N] = std::array::from_fn(|n| f1[n] - f0[n]);
    let der2 = norm(&diff).sqrt() / h;
    let der12 = dnf.sqrt().max(der2);
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(1.0 / ORDER as f64)
    };
    (100.0 * h).min(h1).min(interval)
}

/// Integrates from (t0, y0) to tf. Returns the number of right-hand-side evaluations and
/// whether the observer stopped early.
pub fn integrate<const N: usize, S: System<N>, O: Observer<N>>(
    system: &S,
    t0: f64,
    tf: f64,
    y0: [f64; N],
    tol: Tolerances,
    observer: &mut O,
) -> Result<(usize, bool), IntegrationError> {
    let method: &Method = &VERNER;
    let fail = |t: f64, message: &str| IntegrationError::Failed {
        t,
        message: message.to_string(),
    };
    let mut step = Step {
        system,
        method,
        t: t0,
        h: 0.0,
        y: y0,
        k: [[0.0; N]; ALL_STAGES],
        extended: false,
        poly: [[0.0; N]; ORDER],
        evaluations: 0,
    };
    let mut f0 = [0.0; N];
    system.rhs(t0, &y0, &mut f0);
    // After a reset the solution has a kink, and another event may follow soon: each restart
    // begins with the (cautious) starting step of t0, as the crate's solver did.
    let h_start = initial_step(system, t0, &y0, &f0, tf - t0, tol);
    step.h = h_start;
    step.evaluations += 2;
    let mut restart = false;
    let mut steps = 0;
    while step.t < tf {
        if restart {
            system.rhs(step.t, &step.y, &mut f0);
            step.h = h_start;
            step.evaluations += 1;
            restart = false;
        }
        steps += 1;
        if steps > MAX_STEPS {
            return Err(fail(step.t, "too many steps"));
        }
        if step.h < MIN_RELATIVE_STEP * step.t.abs().max(1.0) {
            return Err(fail(step.t, "the step size fell below its minimum"));
        }
        let last = step.t + step.h >= tf;
        if last {
            step.h = tf - step.t;
        }
        step.k[0] = f0;
        step.extended = false;
        for i in 1..STAGES {
            step.stage(i);
        }
        let mut y_new = step.y;
        let mut err = [0.0; N];
        for i in 0..STAGES {
            let (b, e) = (method.b[i] * step.h, method.e[i] * step.h);
            for n in 0..N {
                y_new[n] += b * step.k[i][n];
                err[n] += e * step.k[i][n];
            }
        }
        let norm = error_norm(&step.y, &y_new, &err, tol);
        if y_new.iter().any(|v| !v.is_finite()) || norm.is_nan() {
            // an undefined right-hand side does not fail the step control: stop here
            return Err(fail(
                step.t,
                "the state became non-finite in the next step (the right-hand side is undefined there)",
            ));
        }
        let scale = (SAFETY * norm.powf(-1.0 / ORDER as f64)).clamp(MIN_SCALE, MAX_SCALE);
        if norm > 1.0 {
            step.h *= scale.min(1.0);
            continue;
        }
        let (t_prev, t_curr) = (step.t, if last { tf } else { step.t + step.h });
        let mut f_new = [0.0; N];
        system.rhs(t_curr, &y_new, &mut f_new);
        step.evaluations += 1;
        let outcome = {
            let mut dense = |t: f64| if t >= t_curr { y_new } else { step.dense(t) };
            observer.step(t_prev, t_curr, &y_new, &mut dense)
        };
        match outcome {
            StepOutcome::Continue => {
                (step.t, step.y, f0) = (t_curr, y_new, f_new);
                step.h *= scale;
            }
            StepOutcome::Restart(t, y) => {
                (step.t, step.y) = (t, y);
                restart = true;
            }
            StepOutcome::Stop => return Ok((step.evaluations, true)),
        }
    }
    Ok((step.evaluations, false))
}

/// The root of g in [a, b] given g(a) and g(b) of opposite signs, by the Illinois variant of
/// regula falsi (always bracketing, superlinear), to |b - a| <= 1e-15 (1 + |t|). Returns the
/// end of the final bracket that lies past the crossing (where g has the sign of g(b) on entry).
pub fn locate_root(mut g: impl FnMut(f64) -> f64, a: f64, b: f64, ga: f64, gb: f64) -> f64 {
    debug_assert!(ga * gb <= 0.0, "no sign change in [{a}, {b}]");
    if gb == 0.0 {
        return b;
    }
    // `far` keeps the sign of g(b) on entry, `near` the other one
    let (mut near, mut g_near, mut far, mut g_far) = (a, ga, b, gb);
    for _ in 0..200 {
        if (far - near).abs() <= 1e-15 * (1.0 + near.abs().max(far.abs())) || g_near == 0.0 {
            break;
        }
        let mut c = (near * g_far - far * g_near) / (g_far - g_near);
        if !(c > near.min(far) && c < near.max(far)) {
            c = 0.5 * (near + far);
        }
        let gc = g(c);
        if gc == 0.0 {
            return c;
        }
        if gc * g_far > 0.0 {
            // c replaces `far`; `near` is retained again, so halve its weight (Illinois)
            (far, g_far) = (c, gc);
            g_near *= 0.5;
        } else {
            (near, g_near) = (c, gc);
            g_far *= 0.5;
        }
    }
    far
}
