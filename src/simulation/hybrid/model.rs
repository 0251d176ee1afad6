//! The hybrid model: the vehicle with Coulomb friction at its axles, evaluated in a given skid
//! state (accelerations, skid velocities and their rates, axle normal forces, event functions),
//! and the choice of the next skid state at an event.

use super::contact::{Contact, classify, first_order_mode};
use super::error::HybridError;
use super::modes::{Axle, Mode};
use crate::simulation::dynamics::{
    Accelerations, AxleRow, apply_rows, contact_space, solve_with, zero_slip_velocity,
};
use crate::simulation::integrator::System;
use crate::simulation::normal_forces::{Variant, normal_forces};
use crate::simulation::noskid::{Configuration, Vehicle};
use crate::simulation::state::N;
use std::cell::Cell;

/// Located events (skid-state switches, and touches that leave the state as it was) allowed in
/// one period before a run stops as chattering.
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

pub struct HybridModel {
    pub vehicle: Vehicle,
    pub friction: Friction,
    /// More switches than this in one period stop the run as chattering
    /// ([`MAX_EVENTS_PER_PERIOD`] unless changed).
    pub max_events_per_period: usize,
    /// Search each step's interior for zeros of the event functions ([`crate::simulation::events`]).
    /// On by default; off, only sign changes at the step's ends are located, as before this
    /// search existed (to show what it finds: the friction audit then catches the misses).
    pub interior_search: bool,
    /// The mode the integrator's right-hand side is in; the tracker switches it at events.
    pub(super) mode: Cell<Mode>,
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
            interior_search: true,
            mode: Cell::new([Axle::Stick; 2]),
        }
    }

    /// [N1a, N1b, N2] at the steering angle with cos `cphi` and sin `sphi`.
    pub fn wheel_forces(&self, cphi: f64, sphi: f64) -> Option<[f64; 3]> {
        let f = &self.friction;
        normal_forces(f.normal_forces, cphi, sphi, &self.vehicle.p, f.d, f.gravity)
    }

    /// Checks the axle totals over one period of the input (they depend on phi only) and
    /// returns the fraction of the period with a rear wheel lifted (a negative wheel force).
    pub fn check_normal_forces(&self) -> Result<f64, HybridError> {
        const SAMPLES: usize = 4096;
        let mut lifted = 0;
        for i in 0..SAMPLES {
            let t = self.vehicle.steering.period() * i as f64 / SAMPLES as f64;
            let phi = self.vehicle.steering.at(t).0;
            let (sphi, cphi) = crate::model::sin_cos(phi);
            let n = self
                .wheel_forces(cphi, sphi)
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

    /// Axle totals (N1a + N1b, N2) at a configuration.
    fn axle_normals(&self, c: &Configuration) -> Option<[f64; 2]> {
        let n = self.wheel_forces(c.angles.cphi, c.angles.sphi)?;
        Some([n[0] + n[1], n[2]])
    }

    /// The rows of the constrained system in `mode`: a skidding axle carries -mu N_k s.
    fn rows_with(&self, normals: [f64; 2], mode: Mode) -> [AxleRow; 2] {
        [0, 1].map(|k| match mode[k] {
            Axle::Stick => AxleRow::Sticking,
            Axle::Skid(s) => AxleRow::Force(-self.friction.mu * normals[k] * s as f64),
        })
    }

    /// As [`Self::rows_with`], at time t (the normal forces depend on phi(t) only).
    pub fn rows(&self, t: f64, mode: Mode) -> Option<[AxleRow; 2]> {
        let (sphi, cphi) = crate::model::sin_cos(self.vehicle.steering.at(t).0);
        let n = self.wheel_forces(cphi, sphi)?;
        Some(self.rows_with([n[0] + n[1], n[2]], mode))
    }

    pub fn evaluate(&self, t: f64, y: &[f64; N], mode: Mode) -> Option<Evaluation> {
        let c = self.vehicle.configuration(t, y);
        let (qd, phidd) = (c.qd, c.phidd);
        let normals = self.axle_normals(&c)?;
        let rows = self.rows_with(normals, mode);
        let (terms, _) = self.vehicle.terms_at(&c);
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

    /// The speed that scales a skidding axle's event function (m/s): l1 times the largest
    /// steering rate eps omega, the speed the steering drives (never below 1 mm/s).
    pub fn speed_scale(&self) -> f64 {
        let s = &self.vehicle.steering;
        (self.vehicle.p.l1 * s.eps.abs() * s.omega.abs()).max(1e-3)
    }

    /// The event functions of `mode`, positive while it holds and of natural size 1: a sticking
    /// axle's friction margin 1 - |lambda_k| / (mu N_k), a skidding axle's s sigma_k over
    /// [`Self::speed_scale`]. A transition is where one falls through zero.
    pub fn event_values(&self, e: &Evaluation, mode: Mode) -> [f64; 2] {
        [0, 1].map(|k| match mode[k] {
            Axle::Stick => 1.0 - e.acc.lambda[k].abs() / (self.friction.mu * e.normals[k]),
            Axle::Skid(s) => s as f64 * e.sigma[k] / self.speed_scale(),
        })
    }

    /// The time derivatives of [`Self::event_values`] along the flow of `mode` at (t, y): a
    /// skidding axle's from sigma_k' exactly, a sticking axle's by a forward difference over
    /// [`RATE_STEP`] of the period (they only screen a step for interior minima).
    pub fn event_rates(&self, t: f64, y: &[f64; N], e: &Evaluation, mode: Mode) -> [f64; 2] {
        let h = self.event_values(e, mode);
        let ahead = mode.contains(&Axle::Stick).then(|| {
            let dt = RATE_STEP * self.vehicle.steering.period();
            let ya = advance(y, &e.acc.qdd, dt);
            self.evaluate(t + dt, &ya, mode)
                .map(|ea| (self.event_values(&ea, mode), dt))
        });
        [0, 1].map(|k| match mode[k] {
            Axle::Skid(s) => s as f64 * e.sigma_dot[k] / self.speed_scale(),
            Axle::Stick => match ahead {
                Some(Some((ha, dt))) => (ha[k] - h[k]) / dt,
                _ => f64::NAN,
            },
        })
    }

    /// The Coulomb contact problem at (t, y) over the axles `in_contact` (sigma_k = 0), the
    /// others skidding as in `old` ([`super::contact`]).
    pub fn contact(
        &self,
        t: f64,
        y: &[f64; N],
        old: Mode,
        in_contact: [bool; 2],
    ) -> Option<[Option<Contact>; 2]> {
        let c = self.vehicle.configuration(t, y);
        let normals = self.axle_normals(&c)?;
        let (terms, _) = self.vehicle.terms_at(&c);
        let (a, mut free) = contact_space(&terms, c.phidd)?;
        let mu = self.friction.mu;
        // the forces of the axles that keep skidding are part of the free accelerations
        for j in 0..2 {
            if let (false, Axle::Skid(s)) = (in_contact[j], old[j]) {
                let f = -mu * normals[j] * s as f64;
                for k in 0..2 {
                    free[k] += a[k][j] * f;
                }
            }
        }
        Some(classify(&a, &free, &normals.map(|n| mu * n), in_contact))
    }

    /// The skid state at (t, y) after `old`, where `fired` are the axles whose event function
    /// just reached zero: the solution of the contact problem over the sticking axles and those
    /// whose skid velocity vanished, with the second-order rule at degenerate axles
    /// ([`super::contact`]). The axles in contact are first put exactly on sigma = 0 by the
    /// lateral impulse that does it ([`zero_slip_velocity`]): a located event lies a rounding
    /// error past the zero, and a skid restarted from the wrong side of it would fire again at
    /// once. Returns the mode, its evaluation and the state it holds from.
    pub fn select_mode(
        &self,
        t: f64,
        y: &[f64; N],
        old: Mode,
        fired: [bool; 2],
    ) -> Result<(Mode, Evaluation, [f64; N]), HybridError> {
        let singular = || HybridError::singular(t, old);
        let in_contact = [0, 1].map(|k| old[k] == Axle::Stick || fired[k]);
        let y = &self.zero_slip(t, y, in_contact).ok_or_else(singular)?;
        let contact = self.contact(t, y, old, in_contact).ok_or_else(singular)?;
        let mut mode = first_order_mode(old, contact);
        let degenerate =
            |c: &[Option<Contact>; 2], k: usize| matches!(c[k], Some(Contact::Degenerate(_)));
        if (0..2).any(|k| degenerate(&contact, k)) {
            let e = self.evaluate(t, y, mode).ok_or_else(singular)?;
            let mut open = [0, 1].map(|k| degenerate(&contact, k));
            for fraction in LOOK_AHEAD {
                let dt = fraction * self.vehicle.steering.period();
                let ahead = self
                    .contact(t + dt, &advance(y, &e.acc.qdd, dt), old, in_contact)
                    .ok_or_else(singular)?;
                for k in 0..2 {
                    if open[k] {
                        match ahead[k] {
                            Some(Contact::Stick) => (mode[k], open[k]) = (Axle::Stick, false),
                            Some(Contact::Skid(s)) => (mode[k], open[k]) = (Axle::Skid(s), false),
                            _ => {}
                        }
                    }
                }
                if !open.contains(&true) {
                    break;
                }
            }
        }
        let e = self.evaluate(t, y, mode).ok_or_else(singular)?;
        Ok((mode, e, *y))
    }

    /// y with the skid velocities of the axles `in_contact` set to zero ([`zero_slip_velocity`]).
    pub fn zero_slip(&self, t: f64, y: &[f64; N], in_contact: [bool; 2]) -> Option<[f64; N]> {
        let c = self.vehicle.configuration(t, y);
        let (terms, _) = self.vehicle.terms_at(&c);
        let v = zero_slip_velocity(&terms, &c.qd, in_contact)?;
        let mut out = *y;
        out[3..6].copy_from_slice(&v);
        Some(out)
    }
}

/// Forward-difference step of a sticking axle's event rate, as a fraction of the period.
pub const RATE_STEP: f64 = 1e-7;

/// The look-ahead times of the second-order rule, as fractions of the period.
pub const LOOK_AHEAD: [f64; 2] = [1e-6, 1e-4];

/// The state a time dt later along the flow with accelerations `qdd` (first order).
fn advance(y: &[f64; N], qdd: &[f64; 4], dt: f64) -> [f64; N] {
    let mut ya = *y;
    for i in 0..3 {
        ya[i] += dt * y[3 + i];
        ya[3 + i] += dt * qdd[i];
    }
    ya
}

impl System<N> for HybridModel {
    fn rhs(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        let c = self.vehicle.configuration(t, y);
        let derivative = self.axle_normals(&c).and_then(|normals| {
            let rows = self.rows_with(normals, self.mode.get());
            self.vehicle.derivative_at(&c, rows, dydt)
        });
        if derivative.is_none() {
            dydt.fill(f64::NAN);
        }
    }
}
