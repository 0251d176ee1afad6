//! Table 3's printed singularity conditions as equalities to impose and check, and the families
//! the paper does not print (the errata of [`super::table3`] test both).

use crate::params::Nondimensional;

/// A zero satisfies a printed equality when its residual is below this.
pub const MATCH: f64 = 1e-3;

/// One equality of a printed condition.
#[derive(Clone, Copy)]
pub enum Part {
    /// A parameter (index into alpha, beta1, beta2, eta1, eta2, kappa) takes a value.
    Param(usize, f64),
    /// A relation with the angle: its residual at (p, phi), and how to impose it.
    Relation {
        residual: fn(&Nondimensional, f64) -> f64,
        impose: fn(&mut Nondimensional, &mut f64),
    },
}

/// One singularity condition of Table 3: which determinant, its text, its equalities.
pub struct Condition {
    pub determinant: usize,
    pub text: &'static str,
    pub parts: Vec<Part>,
}

impl Condition {
    /// Imposes every part except `skip` on (p, phi), parameters first.
    pub fn impose(&self, p: &mut Nondimensional, phi: &mut f64, skip: Option<usize>) {
        for (i, part) in self.parts.iter().enumerate() {
            if let (Part::Param(k, v), false) = (part, skip == Some(i)) {
                p.set(*k, *v);
            }
        }
        for (i, part) in self.parts.iter().enumerate() {
            if let (Part::Relation { impose, .. }, false) = (part, skip == Some(i)) {
                impose(p, phi);
            }
        }
    }

    /// Whether (p, phi) satisfies every part to [`MATCH`].
    pub fn holds_at(&self, p: &Nondimensional, phi: f64) -> bool {
        self.parts.iter().all(|part| match part {
            Part::Param(k, v) => (p.get(*k) - v).abs() < MATCH,
            Part::Relation { residual, .. } => residual(p, phi).abs() < MATCH,
        })
    }
}

const BETA1: usize = 1;
const BETA2: usize = 2;
const ETA1: usize = 3;
const ETA2: usize = 4;
const KAPPA: usize = 5;

fn sin_phi_zero() -> Part {
    Part::Relation {
        residual: |_, phi| phi.sin(),
        impose: |_, phi| *phi = 0.0,
    }
}

/// The conditions of Table 3 as printed.
pub fn table3_conditions() -> Vec<Condition> {
    use Part::Param;
    let c = |determinant: usize, text: &'static str, parts: Vec<Part>| Condition {
        determinant,
        text,
        parts,
    };
    vec![
        c(
            0,
            "Delta = 0: kappa = eta1 = beta1 = 0",
            vec![Param(KAPPA, 0.0), Param(ETA1, 0.0), Param(BETA1, 0.0)],
        ),
        c(
            0,
            "Delta = 0: eta1 = eta2 = beta1 = beta2 = sin phi = 0",
            vec![
                Param(ETA1, 0.0),
                Param(ETA2, 0.0),
                Param(BETA1, 0.0),
                Param(BETA2, 0.0),
                sin_phi_zero(),
            ],
        ),
        c(
            1,
            "Delta4 = 0: kappa = eta1 = beta1 = 0, alpha = cos phi",
            vec![
                Param(KAPPA, 0.0),
                Param(ETA1, 0.0),
                Param(BETA1, 0.0),
                Part::Relation {
                    residual: |p, phi| p.alpha - phi.cos(),
                    impose: |p, phi| *phi = p.alpha.acos(),
                },
            ],
        ),
        c(
            2,
            "Delta5 = 0: kappa = eta1 = 0",
            vec![Param(KAPPA, 0.0), Param(ETA1, 0.0)],
        ),
        c(
            2,
            "Delta5 = 0: eta1 = 0, beta1 = 1",
            vec![Param(ETA1, 0.0), Param(BETA1, 1.0)],
        ),
        c(
            2,
            "Delta5 = 0: eta1 = eta2 = beta1 = beta2 = sin phi = 0",
            vec![
                Param(ETA1, 0.0),
                Param(ETA2, 0.0),
                Param(BETA1, 0.0),
                Param(BETA2, 0.0),
                sin_phi_zero(),
            ],
        ),
        c(
            4,
            "Delta45 = 0: kappa = eta1 = 0, alpha = (1 - beta1) cos phi",
            vec![
                Param(KAPPA, 0.0),
                Param(ETA1, 0.0),
                Part::Relation {
                    residual: |p, phi| p.alpha - (1.0 - p.beta1) * phi.cos(),
                    impose: |p, phi| {
                        p.beta1 = 0.2;
                        *phi = (p.alpha / (1.0 - p.beta1)).acos()
                    },
                },
            ],
        ),
        c(
            4,
            "Delta45 = 0: eta1 = eta2 = beta2 = phi = 0, beta1 = 1 - alpha",
            vec![
                Param(ETA1, 0.0),
                Param(ETA2, 0.0),
                Param(BETA2, 0.0),
                sin_phi_zero(),
                Part::Relation {
                    residual: |p, _| p.beta1 - (1.0 - p.alpha),
                    impose: |p, _| p.beta1 = 1.0 - p.alpha,
                },
            ],
        ),
        c(3, "Delta6 = 0: kappa = 0", vec![Param(KAPPA, 0.0)]),
        c(
            3,
            "Delta6 = 0: eta2 = 0, beta2 = 1",
            vec![Param(ETA2, 0.0), Param(BETA2, 1.0)],
        ),
        c(
            3,
            "Delta6 = 0: eta1 = eta2 = beta1 = 0, sin phi = 0",
            vec![
                Param(ETA1, 0.0),
                Param(ETA2, 0.0),
                Param(BETA1, 0.0),
                sin_phi_zero(),
            ],
        ),
        c(
            5,
            "Delta46 = 0: kappa = eta1 = beta1 = 0",
            vec![Param(KAPPA, 0.0), Param(ETA1, 0.0), Param(BETA1, 0.0)],
        ),
        c(6, "Delta56 = 0: kappa = 0", vec![Param(KAPPA, 0.0)]),
        c(
            6,
            "Delta56 = 0: eta1 = eta2 = 0, sin phi = 0",
            vec![Param(ETA1, 0.0), Param(ETA2, 0.0), sin_phi_zero()],
        ),
        c(
            6,
            "Delta56 = 0: eta1 = eta2 = 0, beta1 = 1",
            vec![Param(ETA1, 0.0), Param(ETA2, 0.0), Param(BETA1, 1.0)],
        ),
        c(
            6,
            "Delta56 = 0: eta1 = eta2 = 0, beta2 = 1",
            vec![Param(ETA1, 0.0), Param(ETA2, 0.0), Param(BETA2, 1.0)],
        ),
        c(
            6,
            "Delta56 = 0: eta1 = 0, beta1 = 1 (kappa, eta2 != 0)",
            vec![Param(ETA1, 0.0), Param(BETA1, 1.0)],
        ),
        c(
            6,
            "Delta56 = 0: eta2 = 0, beta2 = 1 (kappa, eta1 != 0)",
            vec![Param(ETA2, 0.0), Param(BETA2, 1.0)],
        ),
        c(
            7,
            "Delta456 = 0: kappa = beta1 = eta1 = 0",
            vec![Param(KAPPA, 0.0), Param(BETA1, 0.0), Param(ETA1, 0.0)],
        ),
    ]
}

/// Families of zeros Table 3 does not print, each a hypothesis this module tests like a printed
/// condition (it must make the determinant vanish on generic points of the family) before it
/// names the zeros of the search it explains.
pub fn unprinted_families() -> Vec<Condition> {
    use Part::Param;
    vec![
        Condition {
            determinant: 7,
            text: "Delta456 = 0: eta1 = eta2 = 0, beta1 = beta2 = 1 (both centres of mass point masses at the joint; any phi)",
            parts: vec![
                Param(ETA1, 0.0),
                Param(ETA2, 0.0),
                Param(BETA1, 1.0),
                Param(BETA2, 1.0),
            ],
        },
        Condition {
            determinant: 7,
            text: "Delta456 = 0: eta1 = eta2 = 0, phi = 0, l1 - b1 = l2 - b2 (folded, the centres of mass coincide)",
            parts: vec![
                Param(ETA1, 0.0),
                Param(ETA2, 0.0),
                Part::Relation {
                    residual: |_, phi| if phi.cos() > 0.0 { phi.sin() } else { 1.0 },
                    impose: |_, phi| *phi = 0.0,
                },
                Part::Relation {
                    residual: |p, _| (1.0 - p.beta1) - p.alpha * (1.0 - p.beta2),
                    impose: |p, _| p.beta1 = 1.0 - p.alpha * (1.0 - p.beta2),
                },
            ],
        },
    ]
}
