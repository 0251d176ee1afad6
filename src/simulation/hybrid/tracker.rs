//! The event tracker: follows a hybrid run step by step, locates the events on the
//! integrator's interpolant (inside the step too, [`crate::simulation::events`]), switches the
//! skid state by the contact problem, records a uniform grid and the states at period
//! boundaries, audits the contact law at every step end, event and sample, and stops once the
//! motion repeats.

use super::audit::audit;
use super::error::HybridError;
use super::model::{Evaluation, HybridModel};
use super::modes::{Axle, Mode, mode_index};
use crate::simulation::events::{Ends, Found, Open, first_event};
use crate::simulation::integrator::{Observer, StepOutcome};
use crate::simulation::state::{N, period_index, time_slack};

/// A recorded state.
#[derive(Clone, Copy, Debug)]
pub struct Record {
    pub t: f64,
    pub y: [f64; N],
    pub mode: Mode,
}

/// A switch of the skid state: its time, the states before and after, and the axle whose event
/// function reached zero (0 rear, 1 front; the contact problem may switch the other one too).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Switch {
    pub t: f64,
    pub from: Mode,
    pub to: Mode,
    pub fired: usize,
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
    /// Located events that left the skid state as it was (tangent touches, and crossings that
    /// the contact problem resolved back to the same state).
    pub(super) touches: usize,
    pub(super) switches: Vec<Switch>,
    /// The event functions at the current step's start.
    pub(super) start: Option<EventEnds>,
    /// Per period, the largest |lambda_k| / (mu N_k) while axle k sticks (None: it never does).
    pub(super) friction_ratio: Vec<[Option<f64>; 2]>,
    /// Each axle's friction ratio at the last grid samples since the last event.
    pub(super) recent_ratios: [Vec<f64>; 2],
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
            let k = period_index(t, self.period);
            let end = ((k + 1) as f64 * self.period).min(b);
            if self.mode_time.len() <= k {
                self.mode_time.resize(k + 1, [0.0; 4]);
            }
            self.mode_time[k][mode_index(mode)] += end - t;
            t = end;
        }
    }

    /// Records grid samples and period states in (a, b]; true when the run is to stop (one
    /// period after periodicity was reached) or a sample fails the audit of the contact law
    /// (then `error` is set).
    pub(super) fn record(
        &mut self,
        b: f64,
        mode: Mode,
        dense: &mut dyn FnMut(f64) -> [f64; N],
    ) -> bool {
        let slack = time_slack(b);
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

    /// Records the grid samples in (a, b] from `sample_from` on; true if one fails the audit of
    /// the contact law.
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
            let Some(e) = self.evaluate_or_stop(t, &y, mode) else {
                return true;
            };
            if self.audit_state(t, &y, mode, &e) {
                return true;
            }
            self.note_sample_ratios(t, mode, &e);
            self.samples.push(Record { t, y, mode });
        }
    }

    /// Refines each sticking axle's largest friction ratio between grid samples: where the
    /// middle one of three consecutive samples (no event among them) is the largest, the vertex
    /// of the parabola through them.
    fn note_sample_ratios(&mut self, t: f64, mode: Mode, e: &Evaluation) {
        let mu = self.model.friction.mu;
        for (k, axle) in mode.iter().enumerate() {
            if *axle != Axle::Stick {
                self.recent_ratios[k].clear();
                continue;
            }
            let recent = &mut self.recent_ratios[k];
            recent.push(e.acc.lambda[k].abs() / (mu * e.normals[k]));
            if recent.len() > 3 {
                recent.remove(0);
            }
            if let [r0, r1, r2] = recent[..] {
                let curvature = r0 - 2.0 * r1 + r2;
                if r1 >= r0 && r1 >= r2 && curvature < 0.0 {
                    let vertex = r1 - (r0 - r2).powi(2) / (8.0 * curvature);
                    self.note_ratio(t - self.dt, k, vertex);
                }
            }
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

impl Tracker<'_> {
    /// The event functions and their rates at a state of the current mode.
    pub(super) fn ends_at(&self, t: f64, y: &[f64; N], e: &Evaluation, mode: Mode) -> EventEnds {
        EventEnds {
            t,
            h: self.model.event_values(e, mode),
            d: self.model.event_rates(t, y, e, mode),
        }
    }

    /// The evaluation at (t, y) in `mode`; None with `error` set if the system is singular there.
    fn evaluate_or_stop(&mut self, t: f64, y: &[f64; N], mode: Mode) -> Option<Evaluation> {
        let e = self.model.evaluate(t, y, mode);
        if e.is_none() {
            self.error = Some(HybridError::singular(t, mode));
        }
        e
    }

    /// Audits the contact law at a state and notes each sticking axle's friction ratio.
    fn audit_state(&mut self, t: f64, y: &[f64; N], mode: Mode, e: &Evaluation) -> bool {
        let (_, qd, _) = self.model.vehicle.q_qd(t, y);
        let scale = qd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let mu = self.model.friction.mu;
        for (k, axle) in mode.iter().enumerate() {
            if *axle == Axle::Stick {
                self.note_ratio(t, k, e.acc.lambda[k].abs() / (mu * e.normals[k]));
            }
        }
        match audit(t, mode, e.sigma, e.acc.lambda, e.normals, mu, scale) {
            Ok(()) => false,
            Err(err) => {
                self.error = Some(err);
                true
            }
        }
    }

    fn note_ratio(&mut self, t: f64, k: usize, ratio: f64) {
        let p = period_index(t, self.period);
        if self.friction_ratio.len() <= p {
            self.friction_ratio.resize(p + 1, [None; 2]);
        }
        let r = &mut self.friction_ratio[p][k];
        *r = Some(r.map_or(ratio, |x: f64| x.max(ratio)));
    }
}

/// The event functions h_k and their time derivatives at one time (the start or end of a step).
#[derive(Clone, Copy, Debug)]
pub(super) struct EventEnds {
    pub(super) t: f64,
    pub(super) h: [f64; 2],
    pub(super) d: [f64; 2],
}

/// A refined minimum below this (in the units of the event functions, natural size 1) that does
/// not reach zero is a tangent touch: the contact problem is solved there as at a crossing.
pub const TOUCH_TOLERANCE: f64 = 1e-12;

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
        let Some(e_curr) = self.evaluate_or_stop(t_curr, y_curr, mode) else {
            return StepOutcome::Stop;
        };
        let end = self.ends_at(t_curr, y_curr, &e_curr, mode);
        if t_curr <= t_prev {
            return StepOutcome::Continue;
        }
        // the step's start is the last step's end or the restart state; anything else (never
        // expected) is evaluated afresh rather than left unsearched
        let start = match self.start.filter(|s| s.t == t_prev) {
            Some(s) => s,
            None => {
                let y = dense(t_prev);
                let Some(e) = self.evaluate_or_stop(t_prev, &y, mode) else {
                    return StepOutcome::Stop;
                };
                self.ends_at(t_prev, &y, &e, mode)
            }
        };
        let open = if model.interior_search {
            Open::Screen
        } else {
            Open::Never
        };
        let searches = [0, 1].map(|k| {
            let ends = Ends {
                a: t_prev,
                b: t_curr,
                ha: start.h[k],
                hb: end.h[k],
                da: start.d[k],
                db: end.d[k],
            };
            let h = |t: f64| {
                model
                    .evaluate(t, &dense(t), mode)
                    .map_or(f64::NAN, |e| model.event_values(&e, mode)[k])
            };
            first_event(h, &ends, TOUCH_TOLERANCE, open)
        });
        // the earliest event of either axle in this step
        let first: Option<(Found, usize)> = (0..2)
            .filter_map(|k| searches[k].found.map(|f| (f, k)))
            .min_by(|a, b| a.0.time().total_cmp(&b.0.time()));
        let t_end = first.map_or(t_curr, |(f, _)| f.time());
        for (k, search) in searches.iter().enumerate() {
            if mode[k] == Axle::Stick && search.argmin <= t_end {
                self.note_ratio(search.argmin, k, 1.0 - search.min);
            }
        }
        self.accumulate_mode_time(t_prev, t_end, mode);
        if self.record(t_end, mode, dense) {
            return StepOutcome::Stop;
        }
        let Some((found, k)) = first else {
            if self.audit_state(t_curr, y_curr, mode, &e_curr) {
                return StepOutcome::Stop;
            }
            self.start = Some(end);
            return StepOutcome::Continue;
        };
        let t_event = found.time();
        let y = dense(t_event);
        match self.evaluate_or_stop(t_event, &y, mode) {
            Some(e) if !self.audit_state(t_event, &y, mode, &e) => {}
            _ => return StepOutcome::Stop,
        }
        let mut fired = [false; 2];
        fired[k] = true;
        let (next, e, y) = match model.select_mode(t_event, &y, mode, fired) {
            Ok(selected) => selected,
            Err(err) => {
                self.error = Some(err);
                return StepOutcome::Stop;
            }
        };
        if next == mode {
            self.touches += 1;
        } else {
            self.events += 1;
            self.switches.push(Switch {
                t: t_event,
                from: mode,
                to: next,
                fired: k,
            });
        }
        self.events_this_period += 1;
        if self.events_this_period > model.max_events_per_period {
            self.error = Some(HybridError::Chattering {
                t: t_event,
                events: self.events_this_period,
                limit: model.max_events_per_period,
            });
            return StepOutcome::Stop;
        }
        if self.audit_state(t_event, &y, next, &e) {
            return StepOutcome::Stop;
        }
        model.mode.set(next);
        self.recent_ratios = [vec![], vec![]];
        self.start = Some(self.ends_at(t_event, &y, &e, next));
        StepOutcome::Restart(t_event, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (v_x, v_y) of the rear link's frame: the inertial velocity turned by -theta.
    #[test]
    fn body_velocity_turns_the_inertial_velocity_into_the_rear_links_frame() {
        let mut y = [0.0; N];
        let theta = 0.3f64;
        let (s, c) = theta.sin_cos();
        // moving along e1 = (cos theta, sin theta) at 2 m/s, turning at 0.7 rad/s
        (y[2], y[3], y[4], y[5]) = (theta, 2.0 * c, 2.0 * s, 0.7);
        let v = body_velocity(&y);
        assert!(
            (v[0] - 2.0).abs() < 1e-15 && v[1].abs() < 1e-15 && v[2] == 0.7,
            "{v:?}"
        );
        // along e1_perp = (-sin theta, cos theta)
        (y[3], y[4]) = (-s, c);
        let v = body_velocity(&y);
        assert!(v[0].abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15, "{v:?}");
    }
}
