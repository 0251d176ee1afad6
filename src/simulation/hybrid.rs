//! Hybrid dynamics with Coulomb friction (Section 4): four skid states, their transitions, and
//! the steady periodic motion (Section 5).
//!
//! Each axle either sticks (eq 9 holds, |lambda_k| <= mu N_k) or skids with sign s of its skid
//! velocity sigma_k, carrying lambda_k = -mu N_k s (eq 30); N_k is the axle's total normal force
//! (N1 = N1a + N1b). The events of a mode are
//!
//! ```text
//!   sticking axle:  g_k = mu N_k - |lambda_k|   (the friction bound is reached)
//!   skidding axle:  g_k = s sigma_k             (the skid velocity reaches zero)
//! ```
//!
//! located on the integrator's interpolant where g_k falls through zero. At an event the next
//! mode is the first consistent one among the candidates, fewest skidding axles first: a
//! sticking axle needs |lambda_k| <= mu N_k, an axle that starts to skid with sign s needs
//! s sigma_k' > 0 (it really moves that way); an axle whose bound was just reached cannot stick,
//! one whose skid velocity just vanished cannot keep its sign. Switches are counted: more than
//! [`MAX_EVENTS_PER_PERIOD`] in one period stops the run as chattering.

use super::dynamics::{Accelerations, AxleRow, apply_rows, solve_with};
use super::integrator::{
    IntegrationError, Observer, StepOutcome, System, Tolerances, integrate, locate_root,
};
use super::normal_forces::{Variant, normal_forces};
use super::noskid::Vehicle;
use super::state::N;
use crate::model::dynamics;
use std::cell::Cell;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axle {
    Stick,
    /// Skidding; the sign of sigma.
    Skid(i8),
}

/// (rear, front)
pub type Mode = [Axle; 2];

pub const MODE_NAMES: [&str; 4] = ["no_skid", "rear_skid", "front_skid", "both_skid"];

pub fn mode_index(m: Mode) -> usize {
    match m {
        [Axle::Stick, Axle::Stick] => 0,
        [Axle::Skid(_), Axle::Stick] => 1,
        [Axle::Stick, Axle::Skid(_)] => 2,
        _ => 3,
    }
}

pub const MAX_EVENTS_PER_PERIOD: usize = 1000;

#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Friction {
    /// Coulomb coefficient.
    pub mu: f64,
    /// Half the rear axle's track (p1a,b = p1 +- d e1_perp), m.
    pub d: f64,
    /// Gravitational acceleration, m/s^2 (not eq (14)'s g(phi)).
    pub gravity: f64,
    pub normal_forces: Variant,
}

#[derive(Debug, thiserror::Error)]
pub enum HybridError {
    #[error(
        "the {axle} axle's total normal force reaches {n:.4} N at phi = {phi:.4} rad: the flat vehicle tips over (check --d and the geometry)"
    )]
    Tipping {
        axle: &'static str,
        n: f64,
        phi: f64,
    },
    #[error("the normal-force system (eq 28/29) is singular at phi = {phi:.4} rad")]
    SingularNormalForces { phi: f64 },
    #[error("the constrained system is singular at t = {t:.6} s in skid state {mode}")]
    Singular { t: f64, mode: &'static str },
    #[error("no consistent skid state at t = {t:.9} s (after {events} switches)")]
    NoConsistentMode { t: f64, events: usize },
    #[error(
        "chattering: {events} skid-state switches in one period (limit {limit}) before t = {t:.6} s; stopped"
    )]
    Chattering { t: f64, events: usize, limit: usize },
    #[error(
        "friction does not oppose the slip of the {axle} axle at t = {t:.9} s: s sigma = {s_sigma:.3e} m/s, lambda sigma = {lambda_sigma:.3e} W (a skidding axle must have s sigma >= 0 and lambda sigma <= 0)"
    )]
    SlipNotOpposed {
        t: f64,
        axle: &'static str,
        s_sigma: f64,
        lambda_sigma: f64,
    },
    #[error(transparent)]
    Integration(#[from] IntegrationError),
}

/// Slack of the dissipation check, relative to 1 + the largest |q'| of the state (m/s): the
/// sample right at a located event may sit a rounding error past it.
pub const SLIP_SIGN_TOLERANCE: f64 = 1e-9;

/// Checks that each skidding axle dissipates: it moves in its skid direction (s sigma >= 0) and
/// its friction force opposes that motion (lambda sigma <= 0). `sigma` are the skid velocities
/// (m/s), `lambda` the lateral axle forces (N).
pub fn check_dissipation(
    t: f64,
    mode: Mode,
    sigma: [f64; 2],
    lambda: [f64; 2],
    speed_scale: f64,
) -> Result<(), HybridError> {
    let slack = SLIP_SIGN_TOLERANCE * (1.0 + speed_scale);
    for k in 0..2 {
        if let Axle::Skid(s) = mode[k] {
            let (s_sigma, lambda_sigma) = (s as f64 * sigma[k], lambda[k] * sigma[k]);
            if s_sigma < -slack || lambda_sigma > slack * lambda[k].abs() {
                return Err(HybridError::SlipNotOpposed {
                    t,
                    axle: ["rear", "front"][k],
                    s_sigma,
                    lambda_sigma,
                });
            }
        }
    }
    Ok(())
}

pub struct HybridModel {
    pub vehicle: Vehicle,
    pub friction: Friction,
    /// More switches than this in one period stop the run as chattering
    /// ([`MAX_EVENTS_PER_PERIOD`] unless changed).
    pub max_events_per_period: usize,
    mode: Cell<Mode>,
}

/// Everything about one state in one mode.
#[derive(Clone, Copy, Debug)]
pub struct Evaluation {
    pub acc: Accelerations,
    pub sigma: [f64; 2],
    pub sigma_dot: [f64; 2],
    /// Axle totals (N1a + N1b, N2), N.
    pub normals: [f64; 2],
    pub terms_forward_speed: f64,
}

impl HybridModel {
    pub fn new(vehicle: Vehicle, friction: Friction) -> Self {
        HybridModel {
            vehicle,
            friction,
            max_events_per_period: MAX_EVENTS_PER_PERIOD,
            mode: Cell::new([Axle::Stick; 2]),
        }
    }

    /// [N1a, N1b, N2] at steering angle phi.
    pub fn wheel_forces(&self, phi: f64) -> Option<[f64; 3]> {
        let f = &self.friction;
        normal_forces(f.normal_forces, phi, &self.vehicle.p, f.d, f.gravity)
    }

    /// Checks the axle totals over one period of the input (they depend on phi only) and
    /// returns the fraction of the period with a rear wheel lifted (a negative wheel force).
    pub fn check_normal_forces(&self) -> Result<f64, HybridError> {
        const SAMPLES: usize = 4096;
        let mut lifted = 0;
        for i in 0..SAMPLES {
            let t = self.vehicle.steering.period() * i as f64 / SAMPLES as f64;
            let phi = self.vehicle.steering.at(t).0;
            let n = self
                .wheel_forces(phi)
                .ok_or(HybridError::SingularNormalForces { phi })?;
            for (axle, total) in [("rear", n[0] + n[1]), ("front", n[2])] {
                if total.is_nan() || total <= 0.0 {
                    return Err(HybridError::Tipping {
                        axle,
                        n: total,
                        phi,
                    });
                }
            }
            if n[0] < 0.0 || n[1] < 0.0 {
                lifted += 1;
            }
        }
        Ok(lifted as f64 / SAMPLES as f64)
    }

    /// Axle totals (N1a + N1b, N2) at time t.
    fn axle_normals(&self, t: f64) -> Option<[f64; 2]> {
        let n = self.wheel_forces(self.vehicle.steering.at(t).0)?;
        Some([n[0] + n[1], n[2]])
    }

    /// The rows of the constrained system in `mode`: a skidding axle carries -mu N_k s.
    pub fn rows(&self, t: f64, mode: Mode) -> Option<[AxleRow; 2]> {
        let normals = self.axle_normals(t)?;
        Some([0, 1].map(|k| match mode[k] {
            Axle::Stick => AxleRow::Sticking,
            Axle::Skid(s) => AxleRow::Force(-self.friction.mu * normals[k] * s as f64),
        }))
    }

    pub fn evaluate(&self, t: f64, y: &[f64; N], mode: Mode) -> Option<Evaluation> {
        let (q, qd, phidd) = self.vehicle.q_qd(t, y);
        let normals = self.axle_normals(t)?;
        let rows = self.rows(t, mode)?;
        let terms = dynamics::constrained_terms(&q, &qd, &self.vehicle.p);
        let acc = solve_with(&terms, phidd, rows)?;
        let w = &terms.constraint_rows;
        let sigma = apply_rows(w, &qd);
        let w_qdd = apply_rows(w, &acc.qdd);
        let sigma_dot = [0, 1].map(|k| w_qdd[k] + terms.constraint_drift[k]);
        Some(Evaluation {
            acc,
            sigma,
            sigma_dot,
            normals,
            terms_forward_speed: terms.forward_speed,
        })
    }

    /// The event functions of `mode` (they fall through zero at a transition).
    pub fn event_values(&self, e: &Evaluation, mode: Mode) -> [f64; 2] {
        [0, 1].map(|k| match mode[k] {
            Axle::Stick => self.friction.mu * e.normals[k] - e.acc.lambda[k].abs(),
            Axle::Skid(s) => s as f64 * e.sigma[k],
        })
    }

    /// The next mode after `old`, given which axles' events fired at (t, y).
    pub fn select_mode(&self, t: f64, y: &[f64; N], old: Mode, fired: [bool; 2]) -> Option<Mode> {
        let before = self.evaluate(t, y, old)?;
        let options = |k: usize| -> Vec<Axle> {
            match (old[k], fired[k]) {
                // at the bound the skid force equals the sticking force, so sigma' = 0 there: the
                // slip starts against the force, s = -sgn(lambda)
                (Axle::Stick, true) => {
                    vec![Axle::Skid(if before.acc.lambda[k] > 0.0 { -1 } else { 1 })]
                }
                (Axle::Stick, false) => vec![Axle::Stick, Axle::Skid(1), Axle::Skid(-1)],
                (Axle::Skid(s), true) => vec![Axle::Stick, Axle::Skid(-s)],
                (Axle::Skid(s), false) => vec![Axle::Skid(s)],
            }
        };
        let mut candidates: Vec<Mode> = options(0)
            .into_iter()
            .flat_map(|a| options(1).into_iter().map(move |b| [a, b]))
            .collect();
        let skids = |m: &Mode| m.iter().filter(|a| matches!(a, Axle::Skid(_))).count();
        let changes = |m: &Mode| (0..2).filter(|&k| m[k] != old[k]).count();
        candidates.sort_by_key(|m| (skids(m), changes(m)));
        let mu = self.friction.mu;
        candidates.into_iter().find(|&m| {
            let Some(e) = self.evaluate(t, y, m) else {
                return false;
            };
            (0..2).all(|k| match m[k] {
                Axle::Stick => e.acc.lambda[k].abs() <= mu * e.normals[k] * (1.0 + 1e-9),
                // the axle whose bound was just reached skids by the direction of its force
                Axle::Skid(_) if old[k] == Axle::Stick && fired[k] => true,
                // an axle that starts to skid otherwise, or reverses, must move in its direction
                Axle::Skid(s) if old[k] == Axle::Stick || fired[k] => {
                    s as f64 * e.sigma_dot[k] > 0.0
                }
                Axle::Skid(_) => true,
            })
        })
    }
}

impl System<N> for HybridModel {
    fn rhs(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        let rows = self.rows(t, self.mode.get());
        if rows
            .and_then(|rows| self.vehicle.derivative(t, y, rows, dydt))
            .is_none()
        {
            dydt.fill(f64::NAN);
        }
    }
}

/// A recorded state.
#[derive(Clone, Copy, Debug)]
pub struct Record {
    pub t: f64,
    pub y: [f64; N],
    pub mode: Mode,
}

/// Follows a hybrid run: switches modes at located events, records a uniform grid and the
/// states at period boundaries, accumulates the time in each mode per period, and stops once
/// the motion is periodic (if asked to).
struct Tracker<'a> {
    model: &'a HybridModel,
    period: f64,
    dt: f64,
    samples: Vec<Record>,
    period_states: Vec<Record>,
    /// Time spent in each mode, per period.
    mode_time: Vec<[f64; 4]>,
    events: usize,
    events_this_period: usize,
    g_prev: Option<[f64; 2]>,
    error: Option<HybridError>,
    /// Stop when two successive period states agree to this (relative), if set.
    periodic_tolerance: Option<f64>,
    converged_at: Option<usize>,
}

impl Tracker<'_> {
    fn accumulate_mode_time(&mut self, a: f64, b: f64, mode: Mode) {
        let mut t = a;
        while t < b {
            let k = (t / self.period + 1e-12).floor() as usize;
            let end = ((k + 1) as f64 * self.period).min(b);
            if self.mode_time.len() <= k {
                self.mode_time.resize(k + 1, [0.0; 4]);
            }
            self.mode_time[k][mode_index(mode)] += end - t;
            t = end;
        }
    }

    /// Records grid samples and period states in (a, b]; true when periodicity is reached or a
    /// sample fails the dissipation check (then `error` is set).
    fn record(&mut self, b: f64, mode: Mode, dense: &mut dyn FnMut(f64) -> [f64; N]) -> bool {
        let slack = 1e-12 * (1.0 + b.abs());
        loop {
            let t = self.samples.len() as f64 * self.dt;
            if t > b + slack {
                break;
            }
            let y = dense(t.min(b));
            if mode.iter().any(|a| matches!(a, Axle::Skid(_))) {
                let (q, qd, _) = self.model.vehicle.q_qd(t, &y);
                let sigma = apply_rows(&dynamics::constraint_rows(&q, &self.model.vehicle.p), &qd);
                let forces = self.model.rows(t, mode).map(|rows| {
                    rows.map(|r| match r {
                        AxleRow::Force(f) => f,
                        AxleRow::Sticking => 0.0,
                    })
                });
                let checked = match forces {
                    Some(lambda) => {
                        let scale = qd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                        check_dissipation(t, mode, sigma, lambda, scale)
                    }
                    None => Err(HybridError::SingularNormalForces {
                        phi: self.model.vehicle.steering.at(t).0,
                    }),
                };
                if let Err(e) = checked {
                    self.error = Some(e);
                    return true;
                }
            }
            self.samples.push(Record { t, y, mode });
        }
        loop {
            let k = self.period_states.len();
            let t = k as f64 * self.period;
            if t > b + slack {
                break;
            }
            self.period_states.push(Record {
                t,
                y: dense(t.min(b)),
                mode,
            });
            self.events_this_period = 0;
            if let Some(tol) = self.periodic_tolerance
                && k >= 2
                && periodic_gap(&self.period_states[k - 1], &self.period_states[k]) < tol
            {
                self.converged_at = Some(k);
                return true;
            }
        }
        false
    }
}

/// Body-frame velocities (v_x, v_y, theta') of a state.
pub fn body_velocity(y: &[f64; N]) -> [f64; 3] {
    let (s, c) = y[2].sin_cos();
    [c * y[3] + s * y[4], -s * y[3] + c * y[4], y[5]]
}

/// Relative difference of the body-frame states (and mode) of two records.
pub fn periodic_gap(a: &Record, b: &Record) -> f64 {
    if a.mode != b.mode {
        return f64::INFINITY;
    }
    let (u, v) = (body_velocity(&a.y), body_velocity(&b.y));
    let scale = v.iter().fold(1e-3f64, |m, x| m.max(x.abs()));
    (0..3).map(|i| (u[i] - v[i]).abs()).fold(0.0, f64::max) / scale
}

impl Observer<N> for Tracker<'_> {
    fn step(
        &mut self,
        t_prev: f64,
        t_curr: f64,
        y_curr: &[f64; N],
        dense: &mut dyn FnMut(f64) -> [f64; N],
    ) -> StepOutcome<N> {
        let model = self.model;
        let mode = model.mode.get();
        let Some(e_curr) = model.evaluate(t_curr, y_curr, mode) else {
            self.error = Some(HybridError::Singular {
                t: t_curr,
                mode: MODE_NAMES[mode_index(mode)],
            });
            return StepOutcome::Stop;
        };
        let g_curr = model.event_values(&e_curr, mode);
        let Some(g_prev) = self.g_prev.filter(|_| t_curr > t_prev) else {
            self.g_prev = Some(g_curr);
            return StepOutcome::Continue;
        };
        // the earliest event function falling through zero in this step
        let mut first: Option<(f64, usize)> = None;
        for k in 0..2 {
            if g_prev[k] > 0.0 && g_curr[k] <= 0.0 {
                let g = |t: f64| {
                    model
                        .evaluate(t, &dense(t), mode)
                        .map_or(f64::NAN, |e| model.event_values(&e, mode)[k])
                };
                let t = locate_root(g, t_prev, t_curr, g_prev[k], g_curr[k]);
                if first.is_none_or(|(t0, _)| t < t0) {
                    first = Some((t, k));
                }
            }
        }
        let t_end = first.map_or(t_curr, |(t, _)| t);
        self.accumulate_mode_time(t_prev, t_end, mode);
        if self.record(t_end, mode, dense) {
            return StepOutcome::Stop;
        }
        let Some((t_event, k)) = first else {
            self.g_prev = Some(g_curr);
            return StepOutcome::Continue;
        };
        let y = dense(t_event);
        let mut fired = [false; 2];
        fired[k] = true;
        let Some(next) = model.select_mode(t_event, &y, mode, fired) else {
            self.error = Some(HybridError::NoConsistentMode {
                t: t_event,
                events: self.events,
            });
            return StepOutcome::Stop;
        };
        self.events += 1;
        self.events_this_period += 1;
        if self.events_this_period > model.max_events_per_period {
            self.error = Some(HybridError::Chattering {
                t: t_event,
                events: self.events_this_period,
                limit: model.max_events_per_period,
            });
            return StepOutcome::Stop;
        }
        model.mode.set(next);
        let e = model
            .evaluate(t_event, &y, next)
            .expect("consistent mode evaluates");
        // a freshly skidding axle starts at sigma = 0, on its event surface: taken as just
        // positive, so that moving against its skid direction fires the event at once (and the
        // axle then sticks or reverses) instead of passing unseen
        let mut g = model.event_values(&e, next);
        for j in 0..2 {
            if next[j] != mode[j] && matches!(next[j], Axle::Skid(_)) {
                g[j] = f64::MIN_POSITIVE;
            }
        }
        self.g_prev = Some(g);
        StepOutcome::Restart(t_event, y)
    }
}

pub struct HybridRun {
    pub samples: Vec<Record>,
    pub period_states: Vec<Record>,
    pub mode_time: Vec<[f64; 4]>,
    pub events: usize,
    /// The period index at which the motion was found periodic (None: not converged).
    pub converged_at: Option<usize>,
    pub lifted_fraction: f64,
}

/// Simulates from rest (the no-skid initial state of the paper, all axles sticking) to `t_end`
/// or, with `periodic_tolerance`, until two successive period states agree.
pub fn simulate(
    model: &HybridModel,
    t_end: f64,
    dt: f64,
    tol: Tolerances,
    periodic_tolerance: Option<f64>,
) -> Result<HybridRun, HybridError> {
    let lifted_fraction = model.check_normal_forces()?;
    let y0 = model.vehicle.initial_state();
    let mode0 = model
        .select_mode(0.0, &y0, [Axle::Stick; 2], [false; 2])
        .ok_or(HybridError::NoConsistentMode { t: 0.0, events: 0 })?;
    model.mode.set(mode0);
    let mut tracker = Tracker {
        model,
        period: model.vehicle.steering.period(),
        dt,
        samples: vec![],
        period_states: vec![],
        mode_time: vec![],
        events: 0,
        events_this_period: 0,
        g_prev: None,
        error: None,
        periodic_tolerance,
        converged_at: None,
    };
    tracker.record(0.0, mode0, &mut |_| y0);
    integrate(model, 0.0, t_end, y0, tol, &mut tracker)?;
    if let Some(e) = tracker.error {
        return Err(e);
    }
    Ok(HybridRun {
        samples: tracker.samples,
        period_states: tracker.period_states,
        mode_time: tracker.mode_time,
        events: tracker.events,
        converged_at: tracker.converged_at,
        lifted_fraction,
    })
}
