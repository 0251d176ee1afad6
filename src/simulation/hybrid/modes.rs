//! The four skid states (which axle sticks, which skids and which way), the candidates for
//! the next state at an event, and the dissipation check a skidding axle must pass.

use super::HybridError;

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

/// The candidates for the next mode after `old` when the axles in `fired` reached their event,
/// fewest skidding axles first, then fewest changes. `lambda` are the lateral axle forces just
/// before the event.
pub fn candidates(old: Mode, fired: [bool; 2], lambda: [f64; 2]) -> Vec<Mode> {
    let options = |k: usize| -> Vec<Axle> {
        match (old[k], fired[k]) {
            // at the bound the skid force equals the sticking force, so sigma' = 0 there: the
            // slip starts against the force, s = -sgn(lambda)
            (Axle::Stick, true) => vec![Axle::Skid(if lambda[k] > 0.0 { -1 } else { 1 })],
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
    candidates
}
