//! The paper's vehicles as presets, and [`ParameterSpec`]: parameters as a user gives them
//! (a preset, dimensional flags, nondimensional flags), resolved into one vehicle.

use super::{Contact, Input, Nondimensional, ParamError, Phi0, Physical};

/// The vehicles of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Section 2's robot: l1 = 0.36, l2 = 0.19, b1 = 0.206, b2 = l2/2, m1 = 2.3, m2 = 0.23,
    /// J_i = m_i l_i^2/12; phi0 = pi, eps = 0.6, omega = 1.
    Robot,
    /// Section 5's robot: m1 = 2.29, m2 = 0.229, l1 = 0.362, l2 = 0.19, b1 = 0.1249, b2 = l2/2,
    /// J_i = m_i l_i^2/12; phi0 = 0, eps = 0.6 (phi = eps cos omega t), mu = 0.3, d = 0.1.
    RobotHybrid,
    /// Bazzi et al.'s Landshark: eta1 = eta2 = 1, beta1 = beta2 = 0; alpha, kappa given.
    Landshark,
    /// Section 1.2.1's point-mass vehicle: l1 = 0.5, l2 = 0.1, b1 = 0.3, m2 = 0, J1 = J2 = 0.
    PointMass,
    /// Section 2's robot with the added disc on link 1: m1 = 4.3, J1 = 0.025, b1 = 0.1.
    Disc,
}

impl Preset {
    pub const NAMES: [&'static str; 5] =
        ["robot", "robot-hybrid", "landshark", "point-mass", "disc"];

    pub fn parse(name: &str) -> Result<Self, ParamError> {
        Ok(match name {
            "robot" => Preset::Robot,
            "robot-hybrid" => Preset::RobotHybrid,
            "landshark" => Preset::Landshark,
            "point-mass" => Preset::PointMass,
            "disc" => Preset::Disc,
            other => return Err(ParamError::UnknownPreset(other.to_string())),
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            Preset::Robot => "robot",
            Preset::RobotHybrid => "robot-hybrid",
            Preset::Landshark => "landshark",
            Preset::PointMass => "point-mass",
            Preset::Disc => "disc",
        }
    }

    /// Dimensional values, where the paper gives them.
    pub fn physical(self) -> Option<Physical> {
        let uniform = |m: f64, l: f64| m * l * l / 12.0;
        match self {
            Preset::Robot => {
                let (l1, l2, m1, m2) = (0.36, 0.19, 2.3, 0.23);
                Some(Physical {
                    l1,
                    l2,
                    b1: 0.206,
                    b2: 0.5 * l2,
                    m1,
                    m2,
                    j1: uniform(m1, l1),
                    j2: uniform(m2, l2),
                })
            }
            Preset::Disc => {
                let robot = Preset::Robot.physical().unwrap();
                Some(Physical {
                    m1: 4.3,
                    j1: 0.025,
                    b1: 0.1,
                    ..robot
                })
            }
            Preset::RobotHybrid => {
                let (l1, l2, m1, m2) = (0.362, 0.19, 2.29, 0.229);
                Some(Physical {
                    l1,
                    l2,
                    b1: 0.1249,
                    b2: 0.5 * l2,
                    m1,
                    m2,
                    j1: uniform(m1, l1),
                    j2: uniform(m2, l2),
                })
            }
            Preset::PointMass => Some(Physical {
                l1: 0.5,
                l2: 0.1,
                b1: 0.3,
                b2: 0.05,
                m1: 1.0,
                m2: 0.0,
                j1: 0.0,
                j2: 0.0,
            }),
            Preset::Landshark => None,
        }
    }

    /// Nondimensional values; `None` entries must come from flags.
    pub fn nondimensional(self) -> [Option<f64>; 6] {
        match self.physical() {
            Some(p) => {
                let n = p.nondimensional();
                [n.alpha, n.beta1, n.beta2, n.eta1, n.eta2, n.kappa].map(Some)
            }
            None => [None, Some(0.0), Some(0.0), Some(1.0), Some(1.0), None],
        }
    }

    pub fn input(self) -> Input {
        match self {
            Preset::RobotHybrid => Input {
                phi0: Phi0::Zero,
                eps: 0.6,
                omega: 2.5,
                cosine: true,
            },
            _ => Input {
                phi0: Phi0::Pi,
                eps: 0.6,
                omega: 1.0,
                cosine: false,
            },
        }
    }

    /// Section 5's friction values; the other vehicles have none in the paper.
    pub fn contact(self) -> Option<Contact> {
        (self == Preset::RobotHybrid).then_some(Contact {
            mu: 0.3,
            d: 0.1,
            gravity: super::STANDARD_GRAVITY,
        })
    }
}

/// Parameters as a user gives them: a preset, dimensional flags, nondimensional flags.
/// Precedence: nondimensional flags > dimensional flags > preset.
#[derive(Clone, Debug, Default)]
pub struct ParameterSpec {
    pub preset: Option<String>,
    /// l1, l2, b1, b2, m1, m2, j1, j2
    pub physical: [Option<f64>; 8],
    /// alpha, beta1, beta2, eta1, eta2, kappa
    pub nondimensional: [Option<f64>; 6],
}

pub const PHYSICAL_NAMES: [&str; 8] = ["l1", "l2", "b1", "b2", "m1", "m2", "j1", "j2"];

impl ParameterSpec {
    pub fn preset(&self) -> Result<Option<Preset>, ParamError> {
        self.preset.as_deref().map(Preset::parse).transpose()
    }

    /// The nondimensional flags given on top of a dimensional vehicle: `physical` converts them
    /// by eq (10), keeping l1 and m1.
    pub fn converted_flags(&self) -> Result<Vec<&'static str>, ParamError> {
        Ok(if self.dimensional_base()?.is_some() {
            (0..6)
                .filter(|&i| self.nondimensional[i].is_some())
                .map(|i| Nondimensional::NAMES[i])
                .collect()
        } else {
            vec![]
        })
    }

    /// The dimensional vehicle, if the spec determines one. Nondimensional flags win: they are
    /// converted by eq (10) keeping the vehicle's l1 and m1 (see [`Self::converted_flags`]).
    pub fn physical(&self) -> Result<Option<Physical>, ParamError> {
        let Some(base) = self.dimensional_base()? else {
            return Ok(None);
        };
        if self.nondimensional.iter().all(Option::is_none) {
            return Ok(Some(base));
        }
        let p = self.nondimensional()?.to_physical(base.l1, base.m1);
        p.validate()?;
        Ok(Some(p))
    }

    /// The dimensional vehicle of the preset and the dimensional flags alone.
    fn dimensional_base(&self) -> Result<Option<Physical>, ParamError> {
        let preset = self.preset()?;
        let base = preset.and_then(Preset::physical);
        if base.is_none() && self.physical.iter().all(Option::is_none) {
            return Ok(None);
        }
        let b = base.map(|p| [p.l1, p.l2, p.b1, p.b2, p.m1, p.m2, p.j1, p.j2]);
        let mut v = [0.0; 8];
        let mut missing = vec![];
        for i in 0..8 {
            v[i] = match (self.physical[i], b) {
                (Some(x), _) => x,
                (None, Some(b)) => b[i],
                (None, None) => match preset {
                    Some(p) => {
                        return Err(ParamError::NoDimensionalBase {
                            name: PHYSICAL_NAMES[i],
                            preset: p.name().into(),
                        });
                    }
                    None => {
                        missing.push(PHYSICAL_NAMES[i]);
                        continue;
                    }
                },
            };
        }
        if !missing.is_empty() {
            return Err(ParamError::Missing { names: missing });
        }
        let p = Physical {
            l1: v[0],
            l2: v[1],
            b1: v[2],
            b2: v[3],
            m1: v[4],
            m2: v[5],
            j1: v[6],
            j2: v[7],
        };
        p.validate()?;
        Ok(Some(p))
    }

    pub fn nondimensional(&self) -> Result<Nondimensional, ParamError> {
        let from_physical = self
            .dimensional_base()?
            .map(|p| p.nondimensional().values());
        let from_preset = self.preset()?.map(Preset::nondimensional);
        let mut v = [0.0; 6];
        let mut missing = vec![];
        for i in 0..6 {
            match self.nondimensional[i]
                .or(from_physical.map(|p| p[i]))
                .or(from_preset.and_then(|p| p[i]))
            {
                Some(x) => v[i] = x,
                None => missing.push(Nondimensional::NAMES[i]),
            }
        }
        if !missing.is_empty() {
            return Err(ParamError::Missing { names: missing });
        }
        let n = Nondimensional::from_values(v);
        n.validate()?;
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_give_the_papers_nondimensional_values() {
        let robot = Preset::Robot.physical().unwrap().nondimensional();
        assert!((robot.eta1 - 1.0 / 12.0).abs() < 1e-15 && (robot.eta2 - 1.0 / 12.0).abs() < 1e-15);
        assert!((robot.kappa - 0.1).abs() < 1e-15 && (robot.beta2 - 0.5).abs() < 1e-15);
        // Section 3.3 case (iii): eta1 = 1/22 for the added disc
        let disc = Preset::Disc.physical().unwrap().nondimensional();
        assert!((disc.eta1 - 1.0 / 22.0).abs() < 1e-3, "{}", disc.eta1);
        let spec = ParameterSpec {
            preset: Some("landshark".into()),
            nondimensional: [Some(0.57), None, None, None, None, Some(1.8)],
            ..Default::default()
        };
        let l = spec.nondimensional().unwrap();
        assert_eq!((l.eta1, l.eta2, l.beta1, l.beta2), (1.0, 1.0, 0.0, 0.0));
    }

    #[test]
    fn bounds_name_the_parameter() {
        let mut spec = ParameterSpec {
            preset: Some("robot".into()),
            ..Default::default()
        };
        spec.nondimensional[0] = Some(0.0);
        assert_eq!(
            spec.nondimensional(),
            Err(ParamError::OutOfBounds {
                name: "alpha",
                bound: "(0, 1)",
                value: 0.0
            })
        );
        // alpha = 1: the refusal says how to relabel a vehicle whose front link is longer
        spec.nondimensional[0] = Some(1.0);
        assert!(matches!(
            spec.nondimensional(),
            Err(ParamError::LongerFront { name: "alpha", .. })
        ));
        let mut spec = ParameterSpec {
            preset: Some("robot".into()),
            ..Default::default()
        };
        spec.physical[4] = Some(-1.0);
        assert!(matches!(
            spec.nondimensional(),
            Err(ParamError::OutOfBounds { name: "m1", .. })
        ));
        let mut spec = ParameterSpec {
            preset: Some("landshark".into()),
            ..Default::default()
        };
        spec.physical[0] = Some(1.0);
        assert!(matches!(
            spec.nondimensional(),
            Err(ParamError::NoDimensionalBase { name: "l2", .. })
        ));
    }
}
