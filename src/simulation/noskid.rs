//! The full constrained simulation of Section 2 (no skid), dimensional.
//!
//! State y = (x, y, theta, x', y', theta', W, D, int v1 dt): q without phi (prescribed), its
//! rates, the input work W = int tau phi' dt, the dissipation D (the rolling resistance's
//! q'^T D q' = 2R, and the skidding axles' friction in the hybrid model), and the integral of the
//! forward speed for per-period averages.
//!
//! With rolling resistance ([`Rolling`]) the generalised force -D(q) q' joins eq (7) in every
//! skid state; with none the right-hand side is exactly the ideal model's (no term is added).

use super::dynamics::{Accelerations, AxleRow, apply_rows, solve_with};
use super::input::Steering;
use super::integrator::{System, Tolerances, integrate};
use super::state::{GridRecorder, within_end};
use crate::model::dynamics::{self, Angles};
use crate::params::{Physical, Rolling};

pub use super::state::{DISSIPATION, INT_V1, N, WORK};

#[derive(Clone, Copy, Debug)]
pub struct Vehicle {
    pub p: Physical,
    pub steering: Steering,
    pub rolling: Rolling,
}

/// A state as the model functions take it: q, q' (phi and phi' from the input), phi'', and the
/// cos and sin of theta and phi, each computed once.
#[derive(Clone, Copy, Debug)]
pub struct Configuration {
    pub q: [f64; 4],
    pub qd: [f64; 4],
    pub phidd: f64,
    pub angles: Angles,
}

impl Vehicle {
    pub fn q_qd(&self, t: f64, y: &[f64; N]) -> ([f64; 4], [f64; 4], f64) {
        let (phi, phid, phidd) = self.steering.at(t);
        ([y[0], y[1], y[2], phi], [y[3], y[4], y[5], phid], phidd)
    }

    pub fn configuration(&self, t: f64, y: &[f64; N]) -> Configuration {
        let (q, qd, phidd) = self.q_qd(t, y);
        Configuration {
            q,
            qd,
            phidd,
            angles: Angles::of(&q),
        }
    }

    /// Rest as the paper starts: x = y = theta = 0, x' = 0, (y', theta') from W q' = 0 (eq 4).
    pub fn initial_state(&self) -> [f64; N] {
        let (phi, phid, _) = self.steering.at(0.0);
        let w = dynamics::constraint_rows(&[0.0, 0.0, 0.0, phi], &self.p);
        // [w_k1 w_k2] (y', theta') = -w_k3 phi'
        let m = nalgebra::Matrix2::new(w[0][1], w[0][2], w[1][1], w[1][2]);
        let r = nalgebra::Vector2::new(-w[0][3] * phid, -w[1][3] * phid);
        let s = m
            .lu()
            .solve(&r)
            .expect("initial constraint system is regular");
        let mut y = [0.0; N];
        (y[4], y[5]) = (s[0], s[1]);
        y
    }

    /// Derivative of the state in the given skid state, with the accelerations and sigma.
    #[inline(always)]
    pub fn derivative(
        &self,
        t: f64,
        y: &[f64; N],
        rows: [AxleRow; 2],
        dydt: &mut [f64; N],
    ) -> Option<(Accelerations, [f64; 2])> {
        self.derivative_at(&self.configuration(t, y), rows, dydt)
    }

    /// As [`Self::derivative`], at a configuration already evaluated.
    #[inline(always)]
    pub fn derivative_at(
        &self,
        c: &Configuration,
        rows: [AxleRow; 2],
        dydt: &mut [f64; N],
    ) -> Option<(Accelerations, [f64; 2])> {
        let (qd, phidd) = (c.qd, c.phidd);
        let (terms, rolling_power) = self.terms_at(c);
        let acc = solve_with(&terms, phidd, rows)?;
        let sigma = apply_rows(&terms.constraint_rows, &qd);
        dydt[..3].copy_from_slice(&qd[..3]);
        dydt[3..6].copy_from_slice(&acc.qdd[..3]);
        dydt[WORK] = acc.tau * qd[3];
        // lambda_k sigma_k is the power of a skidding axle's friction force (<= 0)
        let friction_power: f64 = rows
            .iter()
            .zip(acc.lambda)
            .zip(sigma)
            .map(|((r, l), s)| if *r == AxleRow::Sticking { 0.0 } else { -l * s })
            .sum();
        dydt[DISSIPATION] = friction_power + rolling_power;
        dydt[INT_V1] = terms.forward_speed;
        Some((acc, sigma))
    }

    /// The terms of eqs (7)-(9) at a configuration, the rolling drag D q' included in B, and the
    /// drag's power: what every solve of the accelerations and contact forces starts from.
    #[inline(always)]
    pub fn terms_at(&self, c: &Configuration) -> (dynamics::Terms, f64) {
        let mut terms = dynamics::constrained_terms_at(&c.angles, &c.qd, &self.p);
        let power = self.add_rolling_drag(&c.angles, &c.qd, &mut terms);
        (terms, power)
    }

    /// Adds the rolling drag D(q) q' to the velocity terms B (eq 7's left-hand side) and returns
    /// its dissipated power q'^T D q' = 2R (W); nothing without resistance.
    #[inline(always)]
    fn add_rolling_drag(&self, angles: &Angles, qd: &[f64; 4], terms: &mut dynamics::Terms) -> f64 {
        if self.rolling.is_none() {
            return 0.0;
        }
        let d = dynamics::damping_matrix_at(angles, &self.p, &self.rolling);
        let mut power = 0.0;
        for (i, row) in d.iter().enumerate() {
            let drag: f64 = row.iter().zip(qd).map(|(a, b)| a * b).sum();
            terms.velocity_terms[i] += drag;
            power += drag * qd[i];
        }
        power
    }

    pub fn sample(&self, t: f64, y: &[f64; N], rows: [AxleRow; 2]) -> Sample {
        let mut dydt = [0.0; N];
        let (acc, sigma) = self
            .derivative(t, y, rows, &mut dydt)
            .expect("regular system");
        let (q, qd, _) = self.q_qd(t, y);
        let sticking_residual = (0..2)
            .filter(|&k| rows[k] == AxleRow::Sticking)
            .map(|k| sigma[k].abs())
            .fold(0.0, f64::max);
        Sample {
            t,
            x: y[0],
            y: y[1],
            theta: y[2],
            phi: q[3],
            v1: dydt[INT_V1],
            sigma,
            lambda: acc.lambda,
            residual: sticking_residual,
            tau: acc.tau,
            work: y[WORK],
            dissipation: y[DISSIPATION],
            kinetic_energy: dynamics::kinetic_energy(&q, &qd, &self.p),
        }
    }
}

/// One output row.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Sample {
    pub t: f64,
    /// The position of link 1's centre of mass c1, m (q's x and y, eq 1).
    #[serde(rename = "c1_x")]
    pub x: f64,
    #[serde(rename = "c1_y")]
    pub y: f64,
    pub theta: f64,
    pub phi: f64,
    /// Rear-axle forward speed v1 = p1' . e1, m/s.
    pub v1: f64,
    pub sigma: [f64; 2],
    pub lambda: [f64; 2],
    /// Largest |sigma_k| over the sticking axles (the no-skid constraint residual), m/s.
    pub residual: f64,
    pub tau: f64,
    pub work: f64,
    pub dissipation: f64,
    pub kinetic_energy: f64,
}

struct NoSkid<'a>(&'a Vehicle);

impl System<N> for NoSkid<'_> {
    fn rhs(&self, t: f64, y: &[f64; N], dydt: &mut [f64; N]) {
        if self
            .0
            .derivative(t, y, [AxleRow::Sticking; 2], dydt)
            .is_none()
        {
            dydt.fill(f64::NAN);
        }
    }
}

pub struct Run {
    pub samples: Vec<Sample>,
    /// int v1 dt at t = k t_p, k = 0, 1, ...
    pub v1_integral_at_periods: Vec<f64>,
    pub evaluations: usize,
}

impl Run {
    /// The mean v1 over the run's last whole period (m/s), if it spans one.
    pub fn last_period_mean_v1(&self, period: f64) -> Option<f64> {
        match self.v1_integral_at_periods.as_slice() {
            [.., a, b] => Some((b - a) / period),
            _ => None,
        }
    }
}

/// Simulates from rest to `t_end`, output every `dt`.
pub fn simulate(
    vehicle: &Vehicle,
    t_end: f64,
    dt: f64,
    tol: Tolerances,
) -> Result<Run, super::integrator::IntegrationError> {
    let y0 = vehicle.initial_state();
    let mut rec = GridRecorder::new(dt, vehicle.steering.period(), y0);
    let (evaluations, _) = integrate(&NoSkid(vehicle), 0.0, t_end, y0, tol, &mut rec)?;
    let samples = rec
        .samples
        .iter()
        .filter(|(t, _)| within_end(*t, t_end))
        .map(|(t, y)| vehicle.sample(*t, y, [AxleRow::Sticking; 2]))
        .collect();
    Ok(Run {
        samples,
        v1_integral_at_periods: rec.period_states.iter().map(|y| y[INT_V1]).collect(),
        evaluations,
    })
}

/// The friction coefficient a no-skid run needs: the largest |lambda_i| / N_i over its samples,
/// lambda_i the lateral force the no-skid constraint of axle i carries (N) and N_i that axle's
/// static share of the weight. Above 1 no real wheel holds the motion without skidding.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RequiredFriction {
    pub mu: f64,
    /// Where it is reached: the sample's time (s) and the axle (1 rear, 2 front).
    pub t: f64,
    pub axle: usize,
    pub gravity: f64,
    pub meaning: &'static str,
}

pub const REQUIRED_FRICTION_MEANING: &str = "largest |lambda_i| / N_i over the output samples: lambda_i the lateral constraint force at axle i, N_i the axle's static normal force (eq 28 with the true wheel positions, the rear pair summed) under gravity g; a Coulomb contact with mu below this would skid. The no-skid model accelerates forever and its constraint forces grow with the speed: a longer run needs more";

/// The static normal forces [rear axle (both wheels), front axle] in N at steering angle phi,
/// from the derived eq (28) system. The rear wheels' half-track only splits the rear load
/// between them (the moment about the rear axle's line does not see it), so any positive one
/// gives the axle totals; link 1's length is used.
pub fn axle_loads(p: &Physical, phi: f64, gravity: f64) -> Option<[f64; 2]> {
    use super::normal_forces::{Variant, normal_forces};
    let [n1a, n1b, n2] = normal_forces(Variant::Vector, phi.cos(), phi.sin(), p, p.l1, gravity)?;
    Some([n1a + n1b, n2])
}

/// The friction coefficient `run` needs under `gravity` (None if an axle's static load is not
/// positive at some sample: the vehicle would tip, and no coefficient describes that).
pub fn required_friction(run: &Run, p: &Physical, gravity: f64) -> Option<RequiredFriction> {
    let mut worst = RequiredFriction {
        mu: 0.0,
        t: 0.0,
        axle: 1,
        gravity,
        meaning: REQUIRED_FRICTION_MEANING,
    };
    for s in &run.samples {
        let loads = axle_loads(p, s.phi, gravity)?;
        for (axle, (load, lambda)) in loads.iter().zip(s.lambda).enumerate() {
            if *load <= 0.0 {
                return None;
            }
            let mu = lambda.abs() / load;
            if mu > worst.mu {
                (worst.mu, worst.t, worst.axle) = (mu, s.t, axle + 1);
            }
        }
    }
    Some(worst)
}
