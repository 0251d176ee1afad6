//! Why a hybrid run stops: the vehicle tips, a system is singular, the contact law is broken,
//! the skid state chatters, or the integration fails.

use super::modes::{FRICTION_BOUND_SLACK, MODE_NAMES, Mode, mode_index};
use crate::simulation::integrator::IntegrationError;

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
    #[error(
        "the {axle} axle sticks beyond its friction bound at t = {t:.9} s: |lambda| / (mu N) = {ratio:.9} (allowed 1 + {FRICTION_BOUND_SLACK:e}); a transition was missed"
    )]
    FrictionBoundExceeded {
        t: f64,
        axle: &'static str,
        ratio: f64,
    },
    #[error(
        "chattering: {events} located events (skid-state switches and touches) in one period (limit {limit}) before t = {t:.6} s; stopped"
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

impl HybridError {
    /// The constrained system has no solution at time t in `mode`.
    pub fn singular(t: f64, mode: Mode) -> Self {
        HybridError::Singular {
            t,
            mode: MODE_NAMES[mode_index(mode)],
        }
    }
}
