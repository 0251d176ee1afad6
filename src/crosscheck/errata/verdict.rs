//! The one verdict rule and the evidence types every errata entry is built from: the printed,
//! derived and numeric values of a comparison ([`Comparison`]), the independent numeric paths
//! ([`NumericPath`]) and the sample points.

use crate::crosscheck::mean_acceleration::{
    FIT_A2_TOLERANCE, FIT_A4_TOLERANCE, FIT_B2_TOLERANCE, fitted_a2_a4, fitted_b2,
};
use crate::params::{Nondimensional, Phi0, Preset};

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Agrees,
    Disagrees,
    Unresolved,
}

/// The verdict from the formula comparison and the independent numerical evidence.
pub fn verdict(
    formulas_agree: bool,
    evidence_backs_derived: bool,
    evidence_rejects_printed: bool,
) -> Status {
    match (
        formulas_agree,
        evidence_backs_derived,
        evidence_rejects_printed,
    ) {
        (true, true, _) => Status::Agrees,
        (false, true, true) => Status::Disagrees,
        _ => Status::Unresolved,
    }
}

/// One quantity three ways: printed, derived, and by the independent numerical path.
#[derive(Clone, Copy, Debug)]
pub struct Comparison {
    pub printed: f64,
    pub derived: f64,
    pub numeric: f64,
    /// Relative accuracy of the numerical path.
    pub tolerance: f64,
}

impl Comparison {
    pub fn backs_derived(&self) -> bool {
        relative_difference(self.numeric, self.derived) <= self.tolerance
    }
    pub fn rejects_printed(&self) -> bool {
        relative_difference(self.numeric, self.printed) > self.tolerance
    }
    /// "printed P, derived D, <what> N: N is within/outside T of D (gap), outside/within T of P (gap)".
    pub fn describe(&self, what: &str) -> String {
        let (gd, gp) = (
            relative_difference(self.numeric, self.derived),
            relative_difference(self.numeric, self.printed),
        );
        let side = |gap: f64| {
            if gap <= self.tolerance {
                "within"
            } else {
                "outside"
            }
        };
        format!(
            "printed {:.9e}, derived {:.9e}, {what} {:.9e}: the {what} is {} the tolerance {:.0e} of the derived value ({gd:.1e} relative) and {} it of the printed one ({gp:.1e})",
            self.printed,
            self.derived,
            self.numeric,
            side(gd),
            self.tolerance,
            side(gp),
        )
    }
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct Entry {
    pub id: &'static str,
    pub status: Status,
    pub printed: String,
    pub derived: String,
    pub evidence: String,
}

/// Parameter points at which printed and derived formulas are compared (generic values inside
/// the paper's bounds, plus Section 2's robot).
pub fn sample_points() -> Vec<Nondimensional> {
    vec![
        Nondimensional {
            alpha: 0.4,
            beta1: 0.3,
            beta2: 0.6,
            eta1: 0.1,
            eta2: 0.2,
            kappa: 0.5,
        },
        Nondimensional {
            alpha: 0.7,
            beta1: 0.8,
            beta2: 0.2,
            eta1: 0.05,
            eta2: 0.3,
            kappa: 1.3,
        },
        Preset::Robot.physical().unwrap().nondimensional(),
    ]
}

pub const RELATIVE_TOLERANCE: f64 = 1e-9;

pub fn relative_difference(a: f64, b: f64) -> f64 {
    (a - b).abs() / a.abs().max(b.abs()).max(1e-300)
}

pub(super) fn fmt_point(p: &Nondimensional) -> String {
    format!(
        "(alpha, beta1, beta2, eta1, eta2, kappa) = ({}, {}, {}, {}, {}, {})",
        p.alpha, p.beta1, p.beta2, p.eta1, p.eta2, p.kappa
    )
}

/// The independent numerical value of a coefficient at a parameter point, and its tolerance.
pub struct NumericPath {
    pub name: &'static str,
    pub value: fn(&Nondimensional, Phi0) -> f64,
    pub tolerance: f64,
}

pub const FIT_A2: NumericPath = NumericPath {
    name: "reduced-ODE fit (no series used)",
    value: |p, phi0| fitted_a2_a4(p, phi0).0,
    tolerance: FIT_A2_TOLERANCE,
};
pub const FIT_A4: NumericPath = NumericPath {
    name: "reduced-ODE fit (no series used)",
    value: |p, phi0| fitted_a2_a4(p, phi0).1,
    tolerance: FIT_A4_TOLERANCE,
};
pub const FIT_B2: NumericPath = NumericPath {
    name: "sin(2t) projection of the reduced-ODE run",
    value: fitted_b2,
    tolerance: FIT_B2_TOLERANCE,
};

/// Printed against derived at every sample point for one phi0; the numerical path at the first
/// point where they differ (or at the first point if they agree everywhere).
pub(super) fn compare_at_phi0(
    phi0: Phi0,
    points: &[Nondimensional],
    printed_fn: &dyn Fn(&Nondimensional, Phi0) -> f64,
    derived_fn: &dyn Fn(&Nondimensional, Phi0) -> f64,
    numeric: &NumericPath,
) -> (bool, Comparison, String) {
    let differs = |p: &Nondimensional| {
        relative_difference(printed_fn(p, phi0), derived_fn(p, phi0)) > RELATIVE_TOLERANCE
    };
    let failing = points.iter().filter(|p| differs(p)).count();
    let at = points.iter().find(|p| differs(p)).unwrap_or(&points[0]);
    let c = Comparison {
        printed: printed_fn(at, phi0),
        derived: derived_fn(at, phi0),
        numeric: (numeric.value)(at, phi0),
        tolerance: numeric.tolerance,
    };
    let text = format!(
        "phi0 = {phi0}: printed and derived differ (relative > {RELATIVE_TOLERANCE:.0e}) at {failing} of {} points; at {}: {}",
        points.len(),
        fmt_point(at),
        c.describe(numeric.name)
    );
    (failing == 0, c, text)
}

/// The verdict over several comparisons, each with whether its formulas agreed.
pub(super) fn combined_verdict(parts: &[(bool, Comparison)]) -> Status {
    let agree = parts.iter().all(|(a, _)| *a);
    let backs = parts.iter().all(|(_, c)| c.backs_derived());
    let rejects = parts
        .iter()
        .filter(|(a, _)| !a)
        .all(|(_, c)| c.rejects_printed());
    verdict(agree, backs, rejects)
}
