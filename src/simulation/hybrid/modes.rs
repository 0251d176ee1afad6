//! The four skid states (which axle sticks, which skids and which way), their names, and the
//! slack the contact-law audit ([`super::audit`]) allows.

/// Relative slack of the friction bound |lambda| <= mu N that the audit allows a sticking axle:
/// at a located transition the force sits on the bound up to rounding.
pub const FRICTION_BOUND_SLACK: f64 = 1e-9;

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

/// (rear, front), as the errors name them.
pub const AXLE_NAMES: [&str; 2] = ["rear", "front"];
