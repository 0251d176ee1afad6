//! The emitted closed forms behind one interface: expansion coefficients and determinants.

use crate::asymptotics::reversal::Velocity;
use crate::model::series::FourierTerm;
use crate::model::{determinants as det, expansion as ex};
use crate::params::{Nondimensional, Phi0};

/// Coefficients of the expansion about phi0 (eqs 20-23), from rest. a2 ... d4 and a6 refer to v,
/// the constraint-free velocity of eq (13); v1_a2, v1_a4, v1_a6 to the rear-axle forward speed
/// v1. The mean acceleration is the slope of the per-period average:
/// a_bar = a2 eps^2 + a4 eps^4 + a6 eps^6 + O(eps^8). a6 comes from the averaged formula
/// (derive/src/averaged.rs), the rest from the time-domain expansion.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Coefficients {
    pub a2: f64,
    pub b2: f64,
    pub a4: f64,
    pub b4: f64,
    pub d4: f64,
    pub v1_a2: f64,
    pub v1_a4: f64,
    pub a6: f64,
    pub v1_a6: f64,
}

impl Coefficients {
    pub fn new(p: &Nondimensional, phi0: Phi0) -> Self {
        match phi0 {
            Phi0::Zero => Coefficients {
                a2: ex::a2_phi0_0(p),
                b2: ex::b2_phi0_0(p),
                a4: ex::a4_phi0_0(p),
                b4: ex::b4_phi0_0(p),
                d4: ex::d4_phi0_0(p),
                v1_a2: ex::v1_a2_phi0_0(p),
                v1_a4: ex::v1_a4_phi0_0(p),
                a6: ex::a6_phi0_0(p),
                v1_a6: ex::v1_a6_phi0_0(p),
            },
            Phi0::Pi => Coefficients {
                a2: ex::a2_phi0_pi(p),
                b2: ex::b2_phi0_pi(p),
                a4: ex::a4_phi0_pi(p),
                b4: ex::b4_phi0_pi(p),
                d4: ex::d4_phi0_pi(p),
                v1_a2: ex::v1_a2_phi0_pi(p),
                v1_a4: ex::v1_a4_phi0_pi(p),
                a6: ex::a6_phi0_pi(p),
                v1_a6: ex::v1_a6_phi0_pi(p),
            },
        }
    }

    /// [a2, a4, a6] of the mean acceleration of `velocity`.
    pub fn of(&self, velocity: Velocity) -> [f64; 3] {
        match velocity {
            Velocity::V => [self.a2, self.a4, self.a6],
            Velocity::V1 => [self.v1_a2, self.v1_a4, self.v1_a6],
        }
    }

    /// The mean acceleration of `velocity` by its series truncated after eps^order (2, 4 or 6).
    pub fn series(&self, velocity: Velocity, eps: f64, order: usize) -> f64 {
        series_sum(&self.of(velocity), eps, order)
    }

    /// Critical amplitude of eq (25), where a2 eps^2 + a4 eps^4 changes sign (if a2 a4 < 0).
    pub fn critical_amplitude(&self) -> Option<f64> {
        (self.a2 * self.a4 < 0.0).then(|| (self.a2 / self.a4).abs().sqrt())
    }
}

/// The series a2 eps^2 + a4 eps^4 + ... truncated after eps^order, from [a2, a4, a6, ...]: the
/// one place the truncated series is summed.
pub fn series_sum(coefficients: &[f64], eps: f64, order: usize) -> f64 {
    coefficients
        .iter()
        .take(order / 2)
        .enumerate()
        .map(|(j, a)| a * eps.powi(2 * j as i32 + 2))
        .sum()
}

/// Every term of v2(t) and v4(t).
pub fn v2_v4_terms(p: &Nondimensional, phi0: Phi0) -> (Vec<FourierTerm>, Vec<FourierTerm>) {
    match phi0 {
        Phi0::Zero => (
            ex::v2_terms_phi0_0(p).to_vec(),
            ex::v4_terms_phi0_0(p).to_vec(),
        ),
        Phi0::Pi => (
            ex::v2_terms_phi0_pi(p).to_vec(),
            ex::v4_terms_phi0_pi(p).to_vec(),
        ),
    }
}

/// Delta and its principal minors (Table 2), in the order of [`DETERMINANT_NAMES`].
pub fn determinants(phi: f64, p: &Nondimensional) -> [f64; 8] {
    [
        det::det_a(phi, p),
        det::det_a_4(phi, p),
        det::det_a_5(phi, p),
        det::det_a_6(phi, p),
        det::det_a_45(phi, p),
        det::det_a_46(phi, p),
        det::det_a_56(phi, p),
        det::det_a_456(phi, p),
    ]
}

pub const DETERMINANT_NAMES: [&str; 8] = ["D", "D4", "D5", "D6", "D45", "D46", "D56", "D456"];

#[cfg(test)]
mod tests {
    use super::*;

    /// The sum stops after eps^order, whatever the coefficients given beyond it.
    #[test]
    fn the_series_sum_stops_at_its_order() {
        let a = [3.0, -5.0, 7.0, 11.0];
        let eps: f64 = 0.5;
        assert_eq!(series_sum(&a, eps, 2), 3.0 * 0.25);
        assert_eq!(series_sum(&a, eps, 4), 3.0 * 0.25 - 5.0 * 0.0625);
        assert_eq!(
            series_sum(&a, eps, 6),
            3.0 * 0.25 - 5.0 * 0.0625 + 7.0 * eps.powi(6)
        );
        assert_eq!(series_sum(&a[..2], eps, 8), series_sum(&a, eps, 4));
    }
}
