//! Hybrid dynamics with Coulomb friction (Section 4): four skid states, their transitions, and
//! the steady periodic motion (Section 5).
//!
//! Each axle either sticks (eq 9 holds, |lambda_k| <= mu N_k) or skids with sign s of its skid
//! velocity sigma_k, carrying lambda_k = -mu N_k s (eq 30); N_k is the axle's total normal force
//! (N1 = N1a + N1b). The events of a mode are
//!
//! ```text
//!   sticking axle:  h_k = mu N_k - |lambda_k|   (the friction bound is reached)
//!   skidding axle:  h_k = s sigma_k             (the skid velocity reaches zero)
//! ```
//!
//! located on the integrator's interpolant where h_k falls through zero. At an event the next
//! mode is the first consistent one among the candidates, fewest skidding axles first: a
//! sticking axle needs |lambda_k| <= mu N_k, an axle that starts to skid with sign s needs
//! s sigma_k' > 0 (it really moves that way); an axle whose bound was just reached cannot stick,
//! one whose skid velocity just vanished cannot keep its sign. Switches are counted: more than
//! [`MAX_EVENTS_PER_PERIOD`] in one period stops the run as chattering.

mod model;
mod modes;
mod tracker;

pub use model::{Evaluation, Friction, HybridModel, MAX_EVENTS_PER_PERIOD};
pub use modes::{Axle, MODE_NAMES, Mode, SLIP_SIGN_TOLERANCE, check_dissipation, mode_index};
pub use tracker::{Record, Recording, body_velocity, periodic_gap};

use crate::simulation::integrator::{IntegrationError, Tolerances, integrate};
use tracker::Tracker;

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

pub struct HybridRun {
    pub samples: Vec<Record>,
    pub period_states: Vec<Record>,
    pub mode_time: Vec<[f64; 4]>,
    pub events: usize,
    /// The period index at which the motion was found periodic (None: not converged); the run
    /// goes on for one more period, the one a periodic report measures.
    pub converged_at: Option<usize>,
    pub lifted_fraction: f64,
}

/// Simulates from rest (the no-skid initial state of the paper, all axles sticking) to `t_end`
/// or, with `periodic_tolerance`, until one period after two successive period states agree.
/// Grid samples every `dt` as `recording` says.
pub fn simulate(
    model: &HybridModel,
    t_end: f64,
    dt: f64,
    tol: Tolerances,
    periodic_tolerance: Option<f64>,
    recording: Recording,
) -> Result<HybridRun, HybridError> {
    let lifted_fraction = model.check_normal_forces()?;
    let y0 = model.vehicle.initial_state();
    let (mode0, _) = model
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
        h_prev: None,
        error: None,
        periodic_tolerance,
        converged_at: None,
        recording,
        sample_from: match recording {
            Recording::Everything => 0.0,
            Recording::SteadyPeriod => t_end - model.vehicle.steering.period(),
        },
        next_sample: 0,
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
