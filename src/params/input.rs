//! The steering input phi(t) = phi0 + eps sin(omega t) (or eps cos(omega t), Section 5): its
//! centre [`Phi0`] and a preset's [`Input`].

use std::fmt;

/// The steering oscillation centre: phi0 = 0 (folded) or pi (straightened).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub enum Phi0 {
    Zero,
    Pi,
}

impl Phi0 {
    pub fn radians(self) -> f64 {
        match self {
            Phi0::Zero => 0.0,
            Phi0::Pi => std::f64::consts::PI,
        }
    }
    /// zeta = cos phi0.
    pub fn zeta(self) -> f64 {
        match self {
            Phi0::Zero => 1.0,
            Phi0::Pi => -1.0,
        }
    }
}

impl fmt::Display for Phi0 {
    fn fmt(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(match self {
            Phi0::Zero => "0",
            Phi0::Pi => "pi",
        })
    }
}

/// In CSV as in text: `0` or `pi`.
impl crate::csv::CsvField for Phi0 {
    fn csv_field(&self) -> String {
        self.to_string()
    }
}

impl std::str::FromStr for Phi0 {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.trim().to_ascii_lowercase().as_str() {
            "0" | "0.0" => Ok(Phi0::Zero),
            "pi" | "3.141592653589793" => Ok(Phi0::Pi),
            other => Err(format!("`--phi0` must be 0 or pi, got `{other}`")),
        }
    }
}

/// Steering input of a preset: phi(t) = phi0 + eps sin(omega t), or eps cos(omega t) (Section 5).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Input {
    pub phi0: Phi0,
    pub eps: f64,
    pub omega: f64,
    pub cosine: bool,
}
