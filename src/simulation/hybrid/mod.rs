//! Hybrid dynamics with Coulomb friction (Section 4): four skid states, their transitions, and
//! the steady periodic motion (Section 5).
//!
//! Each axle either sticks (eq 9 holds, |lambda_k| <= mu N_k) or skids with sign s of its skid
//! velocity sigma_k, carrying lambda_k = -mu N_k s (eq 30); N_k is the axle's total normal force
//! (N1 = N1a + N1b). The events of a mode, each scaled to a natural size of 1, are
//!
//! ```text
//!   sticking axle:  h_k = 1 - |lambda_k| / (mu N_k)   (the friction bound is reached)
//!   skidding axle:  h_k = s sigma_k / V               (the skid velocity reaches zero)
//! ```
//!
//! with V = l1 eps omega. They are located on the integrator's interpolant where h_k first
//! reaches zero, inside a step too: a dip below zero and back within one step, a tangent touch,
//! several crossings ([`crate::simulation::events`]). At an event, and at the start, the next
//! skid state is the solution of the Coulomb contact problem over the axles with zero skid
//! velocity ([`contact`]): unique, and decided by the second-order rule where the force sits on
//! its bound with zero slip acceleration. Every state the run passes through is audited
//! ([`audit`]): at every accepted step end, at each located event (before and after the switch)
//! and at every output sample, a sticking axle must be within its friction bound (relative slack
//! [`FRICTION_BOUND_SLACK`]) and a skidding one must dissipate; a violation stops the run with
//! an error naming the axle, the time and the ratio. Switches are counted: more than
//! [`MAX_EVENTS_PER_PERIOD`] located events in one period stop the run as chattering.

mod audit;
pub mod contact;
mod error;
mod model;
mod modes;
mod tracker;

pub use audit::{audit, check_dissipation};
pub use error::HybridError;
pub use model::{Evaluation, Friction, HybridModel, MAX_EVENTS_PER_PERIOD};
pub use modes::{Axle, FRICTION_BOUND_SLACK, MODE_NAMES, Mode, SLIP_SIGN_TOLERANCE, mode_index};
pub use tracker::{Record, Recording, Switch, body_velocity, periodic_gap};

use crate::simulation::integrator::{Tolerances, integrate};
use crate::simulation::state::N;
use tracker::Tracker;

pub struct HybridRun {
    pub samples: Vec<Record>,
    pub period_states: Vec<Record>,
    pub mode_time: Vec<[f64; 4]>,
    pub events: usize,
    /// Located events that left the skid state as it was: tangent touches, and crossings that
    /// the contact problem resolved back to the same state.
    pub touches: usize,
    /// Every switch of the skid state, in order.
    pub switches: Vec<Switch>,
    /// Per period, the largest |lambda_k| / (mu N_k) while axle k sticks, at step ends, events,
    /// grid samples (a local maximum of three refined by the parabola through them) and the
    /// event search's refined minima; None where the axle never sticks.
    pub friction_ratio: Vec<[Option<f64>; 2]>,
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
    let y0 = model.vehicle.initial_state();
    simulate_from(model, y0, t_end, dt, tol, periodic_tolerance, recording)
}

/// As [`simulate`], from the state y0 at t = 0: its skid state is that of the contact problem,
/// with each axle whose skid velocity is not zero skidding in its direction.
pub fn simulate_from(
    model: &HybridModel,
    y0: [f64; N],
    t_end: f64,
    dt: f64,
    tol: Tolerances,
    periodic_tolerance: Option<f64>,
    recording: Recording,
) -> Result<HybridRun, HybridError> {
    let lifted_fraction = model.check_normal_forces()?;
    let e0 = model
        .evaluate(0.0, &y0, [Axle::Stick; 2])
        .ok_or(HybridError::singular(0.0, [Axle::Stick; 2]))?;
    // an axle that already slips skids that way; the others are in contact
    let slipping = e0
        .sigma
        .map(|s| s.abs() > SLIP_SIGN_TOLERANCE * model.speed_scale());
    let start: Mode = [0, 1].map(|k| {
        if slipping[k] {
            Axle::Skid(if e0.sigma[k] > 0.0 { 1 } else { -1 })
        } else {
            Axle::Stick
        }
    });
    let (mode0, e, y0) = model.select_mode(0.0, &y0, start, [false; 2])?;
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
        touches: 0,
        switches: vec![],
        start: None,
        friction_ratio: vec![],
        recent_ratios: [vec![], vec![]],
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
    tracker.start = Some(tracker.ends_at(0.0, &y0, &e, mode0));
    tracker.record(0.0, mode0, &mut |_| y0);
    if let Some(e) = tracker.error {
        return Err(e);
    }
    integrate(model, 0.0, t_end, y0, tol, &mut tracker)?;
    if let Some(e) = tracker.error {
        return Err(e);
    }
    Ok(HybridRun {
        samples: tracker.samples,
        period_states: tracker.period_states,
        mode_time: tracker.mode_time,
        events: tracker.events,
        touches: tracker.touches,
        switches: tracker.switches,
        friction_ratio: tracker.friction_ratio,
        converged_at: tracker.converged_at,
        lifted_fraction,
    })
}

/// A recorded state with its contact solved again: the one per-sample contact evaluation behind
/// every hybrid table and time plot.
#[derive(Clone, Copy, Debug)]
pub struct ContactSample {
    pub record: Record,
    pub contact: Evaluation,
    /// The run's output row (position, speeds, constraint forces, energies) at this state.
    pub sample: crate::simulation::noskid::Sample,
}

impl ContactSample {
    /// How much of axle k's friction bound the contact uses, lambda_k / (mu N_k), signed.
    pub fn friction_use(&self, k: usize, mu: f64) -> f64 {
        self.contact.acc.lambda[k] / (mu * self.contact.normals[k])
    }
}

/// Every record of `records` with its contact, in order.
pub fn contact_samples(
    model: &HybridModel,
    records: &[Record],
) -> Result<Vec<ContactSample>, HybridError> {
    records
        .iter()
        .map(|r| {
            let singular = || HybridError::singular(r.t, r.mode);
            let rows = model.rows(r.t, r.mode).ok_or_else(singular)?;
            Ok(ContactSample {
                record: *r,
                contact: model.evaluate(r.t, &r.y, r.mode).ok_or_else(singular)?,
                sample: model.vehicle.sample(r.t, &r.y, rows),
            })
        })
        .collect()
}
