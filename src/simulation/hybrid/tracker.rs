//! The event tracker: follows a hybrid run step by step, locates the events on the
//! integrator's interpolant, switches the skid state, records a uniform grid and the states at
//! period boundaries, checks that skidding axles dissipate, and stops once the motion repeats.

use super::HybridError;
use super::model::HybridModel;
use super::modes::{Axle, MODE_NAMES, Mode, check_dissipation, mode_index};
use crate::model::dynamics;
use crate::simulation::dynamics::{AxleRow, apply_rows};
use crate::simulation::integrator::{Observer, StepOutcome, locate_root};
use crate::simulation::state::N;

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
pub(super) struct Tracker<'a> {
    pub(super) model: &'a HybridModel,
    pub(super) period: f64,
    pub(super) dt: f64,
    pub(super) samples: Vec<Record>,
    pub(super) period_states: Vec<Record>,
    /// Time spent in each mode, per period.
    pub(super) mode_time: Vec<[f64; 4]>,
    pub(super) events: usize,
    pub(super) events_this_period: usize,
    pub(super) h_prev: Option<[f64; 2]>,
    pub(super) error: Option<HybridError>,
    /// Stop one period after two successive period states agree to this (relative), if set.
    pub(super) periodic_tolerance: Option<f64>,
    pub(super) converged_at: Option<usize>,
    pub(super) recording: Recording,
    /// Grid samples are kept from this time on (see [`Recording`]).
    pub(super) sample_from: f64,
    /// Index of the next grid sample, at `next_sample * dt`.
    pub(super) next_sample: usize,
}

/// Which grid samples a run keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Recording {
    /// Every sample from t = 0 (time plots).
    Everything,
    /// Only the samples of the period a periodic report measures: the one after the motion was
    /// found periodic, or the last one. The run's steps and states are those of `Everything`;
    /// it skips the interpolant in the periods before (a sweep needs nothing from them).
    SteadyPeriod,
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

    /// Records grid samples and period states in (a, b]; true when the run is to stop (one
    /// period after periodicity was reached) or a sample fails the dissipation check (then
    /// `error` is set).
    pub(super) fn record(
        &mut self,
        b: f64,
        mode: Mode,
        dense: &mut dyn FnMut(f64) -> [f64; N],
    ) -> bool {
        let slack = 1e-12 * (1.0 + b.abs());
        if self.record_samples(b, slack, mode, dense) {
            return true;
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
            if let Some(converged) = self.converged_at {
                // the period after convergence has been recorded
                if k > converged {
                    return true;
                }
            } else if let Some(tol) = self.periodic_tolerance
                && k >= 2
                && periodic_gap(&self.period_states[k - 1], &self.period_states[k]) < tol
            {
                self.converged_at = Some(k);
                if self.recording == Recording::SteadyPeriod {
                    // the measured period starts here, with its sample at t
                    self.sample_from = t;
                    self.next_sample = self.first_kept_sample(slack);
                    if self.record_samples(b, slack, mode, dense) {
                        return true;
                    }
                }
            }
        }
        false
    }

    fn first_kept_sample(&self, slack: f64) -> usize {
        ((self.sample_from - slack) / self.dt).ceil().max(0.0) as usize
    }

    /// Records the grid samples in (a, b] from `sample_from` on; true if one fails the
    /// dissipation check.
    fn record_samples(
        &mut self,
        b: f64,
        slack: f64,
        mode: Mode,
        dense: &mut dyn FnMut(f64) -> [f64; N],
    ) -> bool {
        self.next_sample = self.next_sample.max(self.first_kept_sample(slack));
        loop {
            let t = super::super::state::grid_time(self.next_sample, self.dt);
            if t > b + slack {
                return false;
            }
            self.next_sample += 1;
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
    }
}

/// Body-frame velocities (v_x, v_y, theta') of a state.
pub fn body_velocity(y: &[f64; N]) -> [f64; 3] {
    let (s, c) = crate::model::sin_cos(y[2]);
    [c * y[3] + s * y[4], -s * y[3] + c * y[4], y[5]]
}

/// The smallest velocity scale of [`periodic_gap`] (m/s, rad/s): a vehicle at rest is not
/// measured relative to zero.
pub const PERIODIC_GAP_SPEED_FLOOR: f64 = 1e-3;

/// Relative difference of the body-frame states (and mode) of two records.
pub fn periodic_gap(a: &Record, b: &Record) -> f64 {
    if a.mode != b.mode {
        return f64::INFINITY;
    }
    let (u, v) = (body_velocity(&a.y), body_velocity(&b.y));
    let scale = v
        .iter()
        .fold(PERIODIC_GAP_SPEED_FLOOR, |m, x| m.max(x.abs()));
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
        let h_curr = model.event_values(&e_curr, mode);
        let Some(h_prev) = self.h_prev.filter(|_| t_curr > t_prev) else {
            self.h_prev = Some(h_curr);
            return StepOutcome::Continue;
        };
        // the earliest event function falling through zero in this step
        let mut first: Option<(f64, usize)> = None;
        for k in 0..2 {
            if h_prev[k] > 0.0 && h_curr[k] <= 0.0 {
                let h = |t: f64| {
                    model
                        .evaluate(t, &dense(t), mode)
                        .map_or(f64::NAN, |e| model.event_values(&e, mode)[k])
                };
                let t = locate_root(h, t_prev, t_curr, h_prev[k], h_curr[k]);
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
            // every step end in a skid state passes the dissipation check, recorded or not
            if mode.iter().any(|a| matches!(a, Axle::Skid(_))) {
                let (_, qd, _) = model.vehicle.q_qd(t_curr, y_curr);
                let scale = qd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                if let Err(e) =
                    check_dissipation(t_curr, mode, e_curr.sigma, e_curr.acc.lambda, scale)
                {
                    self.error = Some(e);
                    return StepOutcome::Stop;
                }
            }
            self.h_prev = Some(h_curr);
            return StepOutcome::Continue;
        };
        let y = dense(t_event);
        let mut fired = [false; 2];
        fired[k] = true;
        let Some((next, e)) = model.select_mode(t_event, &y, mode, fired) else {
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
        // a freshly skidding axle starts at sigma = 0, on its event surface: taken as just
        // positive, so that moving against its skid direction fires the event at once (and the
        // axle then sticks or reverses) instead of passing unseen
        let mut h = model.event_values(&e, next);
        for j in 0..2 {
            if next[j] != mode[j] && matches!(next[j], Axle::Skid(_)) {
                h[j] = f64::MIN_POSITIVE;
            }
        }
        self.h_prev = Some(h);
        StepOutcome::Restart(t_event, y)
    }
}
