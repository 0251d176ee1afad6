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
    /// The expansion point an input's mean angle is, if it is 0 or pi modulo 2 pi (to 1e-12
    /// turns): the one test of whether a series or the exact formula applies to a run.
    pub fn expansion_point(phi0: f64) -> Option<Phi0> {
        let turns = phi0 / std::f64::consts::TAU;
        let frac = turns - turns.round();
        if frac.abs() < 1e-12 {
            Some(Phi0::Zero)
        } else if (frac.abs() - 0.5).abs() < 1e-12 {
            Some(Phi0::Pi)
        } else {
            None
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

/// The expansion point: any spelling of 0 or pi that [`parse_angle`] reads (`folded`,
/// `straight`, `180deg`, `pi`, `3.141592653589793`).
impl std::str::FromStr for Phi0 {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let refused = || {
            format!(
                "`{s}`: the series are expanded about 0 (folded) or pi (straight) only; a simulation (`simulate --phi0`) takes any angle"
            )
        };
        let angle = parse_angle(s).map_err(|_| refused())?;
        if angle == 0.0 {
            Ok(Phi0::Zero)
        } else if (angle - std::f64::consts::PI).abs() <= 4.0 * f64::EPSILON {
            Ok(Phi0::Pi)
        } else {
            Err(refused())
        }
    }
}

/// An angle in rad: a number, pi, pi/N or N*pi, each with an optional minus sign, or a number
/// of degrees with the suffix `deg` (`180deg`); `folded` is 0 and `straight` is pi (phi turns
/// e1 into e2, both pointing towards the joint: at 0 the links lie folded over each other, at
/// pi in a straight line).
pub fn parse_angle(s: &str) -> Result<f64, String> {
    let t = s.trim().to_ascii_lowercase();
    let pi = std::f64::consts::PI;
    match t.as_str() {
        "folded" => return Ok(0.0),
        "straight" => return Ok(pi),
        _ => {}
    }
    let (sign, body) = match t.strip_prefix('-') {
        Some(rest) => (-1.0, rest),
        None => (1.0, t.as_str()),
    };
    let number = |x: &str| x.trim().parse::<f64>().ok().filter(|v| v.is_finite());
    let value = if body == "pi" {
        Some(pi)
    } else if let Some(n) = body.strip_prefix("pi/") {
        number(n).filter(|n| *n != 0.0).map(|n| pi / n)
    } else if let Some(n) = body.strip_suffix("*pi") {
        number(n).map(|n| n * pi)
    } else if let Some(n) = body.strip_suffix("deg") {
        // 180deg is pi exactly
        number(n).map(|n| if n == 180.0 { pi } else { n.to_radians() })
    } else {
        number(body)
    };
    value.map(|v| sign * v).ok_or_else(|| {
        format!(
            "`{s}` is not an angle (a number in rad, pi, pi/N, N*pi, a number with `deg`, folded or straight)"
        )
    })
}

/// Steering input of a preset: phi(t) = phi0 + eps sin(omega t), or eps cos(omega t) (Section 5).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Input {
    pub phi0: Phi0,
    pub eps: f64,
    pub omega: f64,
    pub cosine: bool,
}
