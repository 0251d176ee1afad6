//! The audit of the contact law that every state of a run must pass.

use super::error::HybridError;
use super::modes::{AXLE_NAMES, Axle, FRICTION_BOUND_SLACK, Mode, SLIP_SIGN_TOLERANCE};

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
                    axle: AXLE_NAMES[k],
                    s_sigma,
                    lambda_sigma,
                });
            }
        }
    }
    Ok(())
}

/// Audits the contact law at one state of a run: each sticking axle within its friction bound,
/// |lambda_k| <= mu N_k (1 + [`FRICTION_BOUND_SLACK`]), and each skidding axle dissipating
/// ([`check_dissipation`]). `normals` are the axle totals (N).
pub fn audit(
    t: f64,
    mode: Mode,
    sigma: [f64; 2],
    lambda: [f64; 2],
    normals: [f64; 2],
    mu: f64,
    speed_scale: f64,
) -> Result<(), HybridError> {
    for k in 0..2 {
        if mode[k] == Axle::Stick {
            let ratio = lambda[k].abs() / (mu * normals[k]);
            if ratio.is_nan() || ratio > 1.0 + FRICTION_BOUND_SLACK {
                return Err(HybridError::FrictionBoundExceeded {
                    t,
                    axle: AXLE_NAMES[k],
                    ratio,
                });
            }
        }
    }
    check_dissipation(t, mode, sigma, lambda, speed_scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The slip-sign check allows rounding that grows with the run's speed scale, no more:
    /// a skid velocity a little against its sign passes at a large scale and fails at a small
    /// one, and a force that pushes along the slip fails.
    #[test]
    fn the_dissipation_check_scales_its_slack_with_the_speed() {
        let mode = [Axle::Skid(1), Axle::Stick];
        let against = -5.0 * SLIP_SIGN_TOLERANCE;
        assert!(check_dissipation(0.0, mode, [against, 0.0], [-1.0, 0.0], 10.0).is_ok());
        assert!(check_dissipation(0.0, mode, [against, 0.0], [-1.0, 0.0], 1.0).is_err());
        // friction along the slip (lambda sigma > 0) dissipates nothing: refused
        assert!(check_dissipation(0.0, mode, [0.5, 0.0], [1.0, 0.0], 1.0).is_err());
        assert!(check_dissipation(0.0, mode, [0.5, 0.0], [-1.0, 0.0], 1.0).is_ok());
        // a sticking axle is not checked here
        assert!(check_dissipation(0.0, [Axle::Stick; 2], [0.5, 0.5], [1.0, 1.0], 1.0).is_ok());
    }
}
