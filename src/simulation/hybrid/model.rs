//! The hybrid model: the vehicle with Coulomb friction at its axles, evaluated in a given skid
//! state (accelerations, skid velocities and their rates, axle normal forces, event functions),
//! and the choice of the next skid state at an event.

use super::HybridError;
use super::modes::{Axle, Mode, candidates};
use crate::model::dynamics;
use crate::simulation::dynamics::{Accelerations, AxleRow, apply_rows, solve_with};
use crate::simulation::integrator::System;
use crate::simulation::normal_forces::{Variant, normal_forces};
use crate::simulation::noskid::{Configuration, Vehicle};
use crate::simulation::state::N;
use std::cell::Cell;

/// Relative slack of the friction bound |lambda| <= mu N when a sticking state is tested at an
/// event: there the force sits on the bound up to rounding.
pub const FRICTION_BOUND_SLACK: f64 = 1e-9;

/// Skid-state switches allowed in one period before a run stops as chattering.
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
        let terms = dynamics::constrained_terms_at(&c.angles, &qd, &self.vehicle.p);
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

    /// The next mode after `old`, given which axles' events fired at (t, y): the first
    /// consistent candidate, with its evaluation. A sticking axle needs |lambda_k| <= mu N_k; an
    /// axle that starts to skid (other than by reaching its bound) or reverses must move in its
    /// skid direction, s sigma_k' > 0.
    pub fn select_mode(
        &self,
        t: f64,
        y: &[f64; N],
        old: Mode,
        fired: [bool; 2],
    ) -> Option<(Mode, Evaluation)> {
        let before = self.evaluate(t, y, old)?;
        let mu = self.friction.mu;
        candidates(old, fired, before.acc.lambda)
            .into_iter()
            .find_map(|m| {
                let e = self.evaluate(t, y, m)?;
                let consistent = (0..2).all(|k| match m[k] {
                    Axle::Stick => {
                        e.acc.lambda[k].abs() <= mu * e.normals[k] * (1.0 + FRICTION_BOUND_SLACK)
                    }
                    // the axle whose bound was just reached skids by the direction of its force
                    Axle::Skid(_) if old[k] == Axle::Stick && fired[k] => true,
                    Axle::Skid(s) if old[k] == Axle::Stick || fired[k] => {
                        s as f64 * e.sigma_dot[k] > 0.0
                    }
                    Axle::Skid(_) => true,
                });
                consistent.then_some((m, e))
            })
    }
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
