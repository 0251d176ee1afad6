//! The vehicle: dimensional link parameters (SI) and the nondimensional ones of eq (10), with
//! their validation. Takes numbers; gives checked [`Physical`] and [`Nondimensional`] values or
//! a [`ParamError`] naming the parameter and its bound.

use super::Preset;

/// Dimensional link parameters, SI units: lengths l_i (m), axle-to-COM distances b_i (m),
/// masses m_i (kg), moments of inertia J_i about the COMs (kg m^2).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Physical {
    pub l1: f64,
    pub l2: f64,
    pub b1: f64,
    pub b2: f64,
    pub m1: f64,
    pub m2: f64,
    pub j1: f64,
    pub j2: f64,
}

/// Nondimensional parameters of eq (10): kappa = m2/m1, alpha = l2/l1, beta_i = b_i/l_i,
/// eta_i = J_i/(m_i l_i^2).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Nondimensional {
    pub alpha: f64,
    pub beta1: f64,
    pub beta2: f64,
    pub eta1: f64,
    pub eta2: f64,
    pub kappa: f64,
}

/// A parameter that is out of its bounds or missing.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum ParamError {
    #[error("`--{name}` must lie in {bound}, got {value}")]
    OutOfBounds {
        name: &'static str,
        bound: &'static str,
        value: f64,
    },
    #[error(
        "missing {}: {} (give them, or a `--preset` that sets them)",
        if names.len() == 1 { "parameter" } else { "parameters" },
        names.iter().map(|n| format!("`--{n}`")).collect::<Vec<_>>().join(", ")
    )]
    Missing { names: Vec<&'static str> },
    #[error(
        "`--{name}` must be below {bound} (link 1 is the longer link), got {value}: a vehicle whose front link is the longer one is the same vehicle with its links relabelled. Give the longer link's values as --l1 --b1 --m1 --j1 and the shorter's as --l2 --b2 --m2 --j2 (b_i measured from link i's own axle; alpha, beta_i, eta_i, kappa then follow by eq (10) with the new labels). Relabelled, phi changes sign (0 and pi stay the expansion points) and v1 is the other axle's speed along its own link: about phi0 = pi (straight) a positive v1 is then the opposite direction of travel, about 0 (folded) the same"
    )]
    LongerFront {
        name: &'static str,
        bound: String,
        value: f64,
    },
    #[error("unknown preset `{0}`; known presets: {known}", known = Preset::NAMES.join(", "))]
    UnknownPreset(String),
    #[error(
        "`--{name}` is a dimensional flag: give all of --l1 --l2 --b1 --b2 --m1 --m2 --j1 --j2, or a preset with dimensional values ({preset} has none)"
    )]
    NoDimensionalBase { name: &'static str, preset: String },
}

fn check(name: &'static str, value: f64, ok: bool, bound: &'static str) -> Result<(), ParamError> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(ParamError::OutOfBounds { name, bound, value })
    }
}

impl Nondimensional {
    /// The parameters' names, in the order of the indexed view ([`Self::values`], [`Self::get`],
    /// [`Self::set`], [`Self::from_values`]), the one place that order is written.
    pub const NAMES: [&'static str; 6] = ["alpha", "beta1", "beta2", "eta1", "eta2", "kappa"];

    /// The values in the order of [`Self::NAMES`].
    pub fn values(&self) -> [f64; 6] {
        [
            self.alpha, self.beta1, self.beta2, self.eta1, self.eta2, self.kappa,
        ]
    }

    /// The vehicle with these values, in the order of [`Self::NAMES`].
    pub fn from_values(v: [f64; 6]) -> Self {
        let [alpha, beta1, beta2, eta1, eta2, kappa] = v;
        Nondimensional {
            alpha,
            beta1,
            beta2,
            eta1,
            eta2,
            kappa,
        }
    }

    /// Parameter `i` of [`Self::NAMES`].
    pub fn get(&self, i: usize) -> f64 {
        self.values()[i]
    }

    /// Sets parameter `i` of [`Self::NAMES`].
    pub fn set(&mut self, i: usize, value: f64) {
        let mut v = self.values();
        v[i] = value;
        *self = Self::from_values(v);
    }

    /// The bounds of the paper's analysis: alpha in (0, 1), beta_i in [0, 1], eta_i, kappa >= 0.
    pub fn validate(&self) -> Result<(), ParamError> {
        if self.alpha >= 1.0 && self.alpha.is_finite() {
            return Err(ParamError::LongerFront {
                name: "alpha",
                bound: "1".into(),
                value: self.alpha,
            });
        }
        check(
            "alpha",
            self.alpha,
            self.alpha > 0.0 && self.alpha < 1.0,
            "(0, 1)",
        )?;
        check(
            "beta1",
            self.beta1,
            (0.0..=1.0).contains(&self.beta1),
            "[0, 1]",
        )?;
        check(
            "beta2",
            self.beta2,
            (0.0..=1.0).contains(&self.beta2),
            "[0, 1]",
        )?;
        check("eta1", self.eta1, self.eta1 >= 0.0, "[0, inf)")?;
        check("eta2", self.eta2, self.eta2 >= 0.0, "[0, inf)")?;
        check("kappa", self.kappa, self.kappa >= 0.0, "[0, inf)")?;
        Ok(())
    }

    /// The dimensional vehicle with l1 = 1 m, m1 = 1 kg that has these ratios.
    pub fn to_physical_unit(&self) -> Physical {
        self.to_physical(1.0, 1.0)
    }

    /// The dimensional vehicle with link 1's length `l1` (m) and mass `m1` (kg) that has these
    /// ratios (eq 10 inverted).
    pub fn to_physical(&self, l1: f64, m1: f64) -> Physical {
        let (l2, m2) = (self.alpha * l1, self.kappa * m1);
        Physical {
            l1,
            l2,
            b1: self.beta1 * l1,
            b2: self.beta2 * l2,
            m1,
            m2,
            j1: self.eta1 * m1 * l1 * l1,
            j2: self.eta2 * m2 * l2 * l2,
        }
    }
}

impl Physical {
    pub fn validate(&self) -> Result<(), ParamError> {
        check("l1", self.l1, self.l1 > 0.0, "(0, inf) m")?;
        if self.l2 >= self.l1 && self.l2.is_finite() {
            return Err(ParamError::LongerFront {
                name: "l2",
                bound: format!("--l1 = {} m", self.l1),
                value: self.l2,
            });
        }
        check(
            "l2",
            self.l2,
            self.l2 > 0.0 && self.l2 < self.l1,
            "(0, l1) m",
        )?;
        check(
            "b1",
            self.b1,
            self.b1 >= 0.0 && self.b1 <= self.l1,
            "[0, l1] m",
        )?;
        check(
            "b2",
            self.b2,
            self.b2 >= 0.0 && self.b2 <= self.l2,
            "[0, l2] m",
        )?;
        check("m1", self.m1, self.m1 > 0.0, "(0, inf) kg")?;
        check("m2", self.m2, self.m2 >= 0.0, "[0, inf) kg")?;
        check("j1", self.j1, self.j1 >= 0.0, "[0, inf) kg m^2")?;
        check("j2", self.j2, self.j2 >= 0.0, "[0, inf) kg m^2")?;
        // eq (10)'s eta2 = J2/(m2 l2^2): a massless link has no inertia to keep
        if self.m2 == 0.0 && self.j2 > 0.0 {
            return Err(ParamError::OutOfBounds {
                name: "j2",
                bound: "{0} kg m^2 when m2 = 0 (a massless link has no inertia)",
                value: self.j2,
            });
        }
        Ok(())
    }

    /// Eq (10).
    pub fn nondimensional(&self) -> Nondimensional {
        let eta = |j: f64, m: f64, l: f64| if m > 0.0 { j / (m * l * l) } else { 0.0 };
        Nondimensional {
            alpha: self.l2 / self.l1,
            beta1: self.b1 / self.l1,
            beta2: self.b2 / self.l2,
            eta1: eta(self.j1, self.m1, self.l1),
            eta2: eta(self.j2, self.m2, self.l2),
            kappa: self.m2 / self.m1,
        }
    }
}
