//! Adaptive integration with dense output and event location.
//!
//! Steps are taken by the `differential-equations` crate's Verner 9(8) pair `rkv989e` with its
//! 9th-order interpolant. (Its DOP853 was the first choice, but in version 0.6.1 the DOP853
//! dense output is wrong away from the step's end and midpoint: 3e-8 at a quarter step for
//! y'' = -y at rtol 1e-12, against 5e-13 for rkv989e; `tests/integrator.rs` guards the
//! interpolant.) After each accepted step an [`Observer`] sees the step's
//! interpolant on [t_prev, t_curr]: it samples output, accumulates, and locates events. An event
//! is a function g(t, y) whose sign change inside the step is located by [`locate_root`] on the
//! interpolant; the observer may then restart the integration from the located state (a hybrid
//! reset: the state stays, the right-hand side changes), which discards the rest of the step.

use differential_equations::prelude::*;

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

struct Ode<'a, S>(&'a S);

impl<const N: usize, S: System<N>> ODE<f64, [f64; N]> for Ode<'_, S> {
    fn diff(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        self.0.rhs(t, y, dydt);
    }
}

struct Adapter<'a, O> {
    observer: &'a mut O,
    stopped: &'a mut bool,
    /// The last time with a finite state, once a step produced a non-finite one.
    non_finite_after: &'a mut Option<f64>,
}

impl<const N: usize, O: Observer<N>> Solout<f64, [f64; N]> for Adapter<'_, O> {
    fn solout<I>(
        &mut self,
        t_curr: f64,
        t_prev: f64,
        y_curr: &[f64; N],
        _y_prev: &[f64; N],
        interpolator: &mut I,
        _solution: &mut Solution<f64, [f64; N]>,
    ) -> ControlFlag<f64, [f64; N]>
    where
        I: Interpolation<f64, [f64; N]> + ?Sized,
    {
        // a NaN right-hand side (an undefined model) does not fail the step control: stop here
        if y_curr.iter().any(|v| !v.is_finite()) {
            *self.non_finite_after = Some(t_prev);
            return ControlFlag::Terminate;
        }
        let mut dense = |t: f64| {
            if t >= t_curr {
                *y_curr
            } else {
                interpolator
                    .interpolate(t.max(t_prev))
                    .expect("time inside the step")
            }
        };
        match self.observer.step(t_prev, t_curr, y_curr, &mut dense) {
            StepOutcome::Continue => ControlFlag::Continue,
            StepOutcome::Restart(t, y) => ControlFlag::ModifyState(t, y),
            StepOutcome::Stop => {
                *self.stopped = true;
                ControlFlag::Terminate
            }
        }
    }
}

#[derive(Clone, Copy, Debug)]
pub struct Tolerances {
    pub rtol: f64,
    pub atol: f64,
}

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
    let mut stopped = false;
    let mut non_finite_after = None;
    let method = ExplicitRungeKutta::rkv989e()
        .rtol(tol.rtol)
        .atol(tol.atol)
        .max_steps(usize::MAX / 2);
    let ode = Ode(system);
    let result = IVP::ode(&ode, t0, tf, y0)
        .solout(Adapter {
            observer,
            stopped: &mut stopped,
            non_finite_after: &mut non_finite_after,
        })
        .method(method)
        .solve();
    if let Some(t) = non_finite_after {
        return Err(IntegrationError::Failed {
            t,
            message: "the state became non-finite in the next step (the right-hand side is undefined there)".into(),
        });
    }
    match result {
        Ok(solution) => Ok((solution.evals.function, stopped)),
        Err(e) => {
            let (t, message) = match e {
                Error::MaxSteps { t, .. } => (t, "too many steps".to_string()),
                Error::StepSize { t, .. } => (t, "the step size fell below its minimum".into()),
                Error::Stiffness { t, .. } => (t, "the problem looks stiff".into()),
                Error::LinearAlgebra { t, msg, .. } => (t, msg),
                Error::OutOfBounds { t_curr, .. } => (t_curr, "interpolation out of bounds".into()),
                // raised before the first step
                other => (t0, format!("{other:?}")),
            };
            Err(IntegrationError::Failed { t, message })
        }
    }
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
