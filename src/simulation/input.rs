//! The prescribed steering angle phi(t) = phi0 + eps sin(omega t) (or eps cos(omega t)).

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    Sin,
    Cos,
}

#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Steering {
    /// rad
    pub phi0: f64,
    /// rad
    pub eps: f64,
    /// rad/s (1 for nondimensional time)
    pub omega: f64,
    pub phase: Phase,
}

/// Whether phi = phi0 + eps sin(omega t) passes 0 (mod 2 pi) ([`Steering::links_fold`]).
pub fn links_fold(phi0: f64, eps: f64) -> bool {
    let tau = std::f64::consts::TAU;
    let k = ((phi0 - eps) / tau).ceil();
    k * tau <= phi0 + eps
}

impl Steering {
    /// A preset's input (Section 2 or 5) at the steering frequency `omega` (rad/s).
    pub fn from_input(input: &crate::params::Input, omega: f64) -> Steering {
        Steering {
            phi0: input.phi0.radians(),
            eps: input.eps,
            omega,
            phase: if input.cosine { Phase::Cos } else { Phase::Sin },
        }
    }

    /// Whether phi(t) passes 0 (mod 2 pi), where the links lie over each other: the front axle
    /// p2 = joint - l2 e2 then lies back along the rear link (phi = pi is the straightened
    /// vehicle, Section 2). The model has no contact between the links: they pass each other.
    pub fn links_fold(&self) -> bool {
        links_fold(self.phi0, self.eps)
    }

    /// (phi, phi', phi'') at time t.
    /// The input in nondimensional time (omega t), as the exact steady motion takes it.
    pub fn oscillation(&self) -> crate::asymptotics::steady::Oscillation {
        crate::asymptotics::steady::Oscillation {
            phi0: self.phi0,
            eps: self.eps,
            cosine: self.phase == Phase::Cos,
        }
    }

    pub fn at(&self, t: f64) -> (f64, f64, f64) {
        let (s, c) = crate::model::sin_cos(self.omega * t);
        let w = self.omega;
        match self.phase {
            Phase::Sin => (
                self.phi0 + self.eps * s,
                self.eps * w * c,
                -self.eps * w * w * s,
            ),
            Phase::Cos => (
                self.phi0 + self.eps * c,
                -self.eps * w * s,
                -self.eps * w * w * c,
            ),
        }
    }

    pub fn period(&self) -> f64 {
        std::f64::consts::TAU / self.omega
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steering(phi0: f64, eps: f64) -> Steering {
        Steering {
            phi0,
            eps,
            omega: 1.0,
            phase: Phase::Sin,
        }
    }

    /// phi = phi0 + eps sin(omega t) folds where [phi0 - eps, phi0 + eps] holds a multiple of
    /// 2 pi (the mutant `+` -> `*` in `links_fold` was missed: 6 +- 0.5 reaches 2 pi, 6 * 0.5
    /// does not).
    #[test]
    fn the_links_fold_where_the_swing_reaches_a_multiple_of_two_pi() {
        let pi = std::f64::consts::PI;
        for (phi0, eps, folds) in [
            (pi, 0.5, false),
            (pi, 3.5, true),
            (0.3, 0.5, true),
            (2.0, 0.5, false),
            (6.0, 0.5, true),
            (-6.0, 0.5, true),
            (6.0, 0.2, false),
        ] {
            assert_eq!(
                steering(phi0, eps).links_fold(),
                folds,
                "phi0 = {phi0}, eps = {eps}"
            );
        }
    }
}
