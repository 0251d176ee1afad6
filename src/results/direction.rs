//! Which way the vehicle goes, in words. The conventions (the README's, `figures/vehicle.svg`):
//! e1 points from the rear axle p1 along link 1 to the joint and the forward speed is
//! v1 = p1' . e1, so v1 > 0 is the vehicle travelling front-axle first (the rear axle moving
//! towards the joint) and v1 < 0 rear-axle first. v, eq (13)'s velocity coordinate, is not the
//! direction of travel: about phi0 = pi, v1_a2 = -(1 + alpha) a2, so the two grow with opposite
//! signs.
//!
//! ```
//! use twistcar::results::direction::Direction;
//!
//! assert_eq!(Direction::of_forward(2e-4, 1e-12), Direction::FrontAxleFirst);
//! assert_eq!(Direction::of_forward(-2e-4, 1e-12), Direction::RearAxleFirst);
//! // within its error bound the sign is not known
//! assert_eq!(Direction::of_forward(1e-13, 1e-12), Direction::Undecided);
//! assert_eq!(Direction::RearAxleFirst.words(), "rear-axle first");
//! ```

use serde::Serialize;

/// The direction of travel from the sign of a forward-speed quantity (v1, its mean, its mean
/// acceleration from rest).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Direction {
    /// v1 > 0: the rear axle moves towards the joint.
    FrontAxleFirst,
    /// v1 < 0: the rear axle leads, moving away from the joint.
    RearAxleFirst,
    /// The sign is within the quantity's error bound (or the quantity is unknown).
    Undecided,
}

/// What `direction` means, for every output that carries one.
pub const DIRECTION_MEANING: &str = "the direction of travel, from the sign of the forward speed v1 = p1' . e1 (e1 from the rear axle p1 to the joint): front_axle_first where v1 grows (the rear axle moves towards the joint), rear_axle_first where it falls; v (eq 13) is not the direction";

impl Direction {
    /// From a forward-speed quantity and a bound on its error.
    pub fn of_forward(value: f64, error: f64) -> Self {
        if value > error {
            Direction::FrontAxleFirst
        } else if value < -error {
            Direction::RearAxleFirst
        } else {
            Direction::Undecided
        }
    }

    /// The other way (Undecided stays).
    pub fn reversed(self) -> Self {
        match self {
            Direction::FrontAxleFirst => Direction::RearAxleFirst,
            Direction::RearAxleFirst => Direction::FrontAxleFirst,
            Direction::Undecided => Direction::Undecided,
        }
    }

    pub fn words(self) -> &'static str {
        match self {
            Direction::FrontAxleFirst => "front-axle first",
            Direction::RearAxleFirst => "rear-axle first",
            Direction::Undecided => "undecided (within the error bound)",
        }
    }
}

/// The direction over an interval of amplitudes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DirectionOver {
    pub eps_from: f64,
    pub eps_to: f64,
    pub direction: Direction,
}

/// The direction over (0, eps_max] from its direction at small amplitude and the amplitudes
/// where v1's mean acceleration changes sign (each a sign change: the direction alternates).
pub fn intervals(small: Direction, reversals: &[f64], eps_max: f64) -> Vec<DirectionOver> {
    let mut bounds = vec![0.0];
    bounds.extend_from_slice(reversals);
    bounds.push(eps_max);
    let mut direction = small;
    bounds
        .windows(2)
        .map(|w| {
            let over = DirectionOver {
                eps_from: w[0],
                eps_to: w[1],
                direction,
            };
            direction = direction.reversed();
            over
        })
        .collect()
}
