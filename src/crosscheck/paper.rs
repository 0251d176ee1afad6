//! The paper's printed formulas, typed as printed (OCR damage read as docs/paper-notes.md says), so that
//! the errata report can test them. These are claims under test; the runtime never takes one
//! of these functions (the one printed formula a run can use, eq (29) behind
//! `--normal-forces printed`, is solved in `simulation::normal_forces`).
//! zeta = cos phi0.

use crate::params::Nondimensional;

// The printed formulas as text, each the one its function below evaluates (tests/printed_formulas.rs
// parses every text and compares it with its function): what the errata report shows as read.
// zeta = cos phi0; J_i = beta_i^2 + eta_i.

pub const TABLE1_A2_TEXT: &str = "alpha [(beta1^2 + eta1 + beta2 kappa) + zeta alpha (kappa beta2^2 + beta1 + eta2 kappa)] / [2 (alpha + 1)^3 (kappa + 1)]";
pub const TABLE1_B2_TEXT: &str = "[alpha (beta2 kappa - eta1 + 2 beta1^2 kappa + beta1^2 + 2) + zeta alpha^2 (beta1 - kappa beta2^2 + 2 kappa - eta2 kappa)] / [4 (1 - alpha zeta)^3 (kappa + 1)]";
pub const TABLE1_A4_TEXT: &str = "{alpha^2 kappa (2 + beta1 + 2 beta2 + 2 eta1 - 4 eta2 + 2 beta1^2 - 4 beta2^2 + 5 beta1^2 beta2^2 - beta1 beta2 + beta2 eta1 + 5 eta1 eta2) + alpha^2 (4 eta1 - 4 beta1 + 4 beta1 eta1 + 4 beta1^2 + 4 beta1^3 + kappa^2 (4 beta2 + eta2) + kappa (beta1^2 beta2 + 5 beta1^2 eta2 + 5 beta2^2 eta1)) + alpha^4 kappa (beta2^2 + eta2 - 1) (5 kappa beta1^2 + 3 beta1 + 5 eta2 kappa + 2) + zeta alpha (beta1^2 + eta1 - 1) (5 beta1^2 + 5 eta1 + 2 kappa + 3 beta2 kappa) + zeta alpha^3 (4 beta1 + eta1 + kappa^2 (4 beta2 eta2 - 4 beta2 + 4 eta2 + 4 beta2^2 + 4 beta2^3) + kappa (2 + 2 beta1 + beta2 - 4 eta1 + 2 eta2 - 4 beta1^2)) + zeta kappa alpha^3 (2 beta2^2 + 5 beta1^2 beta2^2 - beta1 beta2 + beta1 eta2 + 5 eta1 eta2 + beta1 beta2^2 + 5 beta1^2 eta2 + 5 beta2^2 eta1)} / [16 (alpha + 1)^5 (kappa + 1)^2]";
pub const EQ24_A2_TEXT: &str = "alpha [4 beta1 (alpha - beta1) - 4 eta1 - kappa (2 - alpha) + 4 alpha eta2 kappa] / [8 (alpha + 1)^2 (kappa + 1)]";
pub const EQ26_A2_TEXT: &str = "alpha (1 - alpha kappa) / [2 (1 + alpha)^3 (1 + kappa)]";
pub const EQ26_A4_TEXT: &str =
    "alpha^2 [kappa (1 - 4 alpha) + 4 + alpha] / [16 (1 + alpha)^5 (1 + kappa)]";
/// Table 2's Delta, Delta4, Delta5, Delta6, Delta45, Delta46, Delta56, Delta456, as
/// [`table2`] reads them.
pub const TABLE2_TEXT: [&str; 8] = [
    "alpha^2 [(kappa cos^2 phi + 1) J1 + kappa sin^2 phi (J1 J2 + 1) + kappa (cos^2 phi + kappa) J2]",
    "sin^2 phi (J1 + kappa alpha^2 J2) + kappa (1 - alpha cos phi)^2 + (alpha - cos phi)^2",
    "alpha^2 [(1 + kappa) eta1 (kappa J2 + 1) + kappa (1 - beta1)^2 ((kappa + cos^2 phi) J2 + sin^2 phi)]",
    "alpha^2 kappa [(kappa + 1) eta2 (J1 + kappa) + (1 - beta2)^2 (J1 (kappa cos^2 phi + 1) + kappa sin^2 phi)]",
    "(kappa + 1) (eta1 + eta2 alpha^2 kappa) + alpha^2 beta2^2 kappa^2 + kappa (alpha^2 beta2^2 + (alpha - (1 - beta1))^2 + 2 alpha (1 - beta1) (1 - cos phi)) + (alpha - (1 - beta1) cos phi)^2",
    "(kappa + 1) (eta1 + eta2 alpha^2 kappa) + kappa^2 (1 - (1 - beta2) alpha cos phi)^2 + beta1^2 + kappa ((1 - (1 - beta2) alpha)^2 + 2 alpha (1 - beta2) (1 - cos phi) + beta1^2)",
    "alpha^2 kappa [(kappa + 1)^2 eta1 eta2 + (kappa + 1) ((1 - beta2)^2 eta1 + kappa (1 - beta1)^2 eta2) + kappa sin^2 phi (1 - beta1)^2 (1 - beta2)^2]",
    "(kappa + 1) (eta1 + eta2 alpha^2 kappa + beta1^2) + kappa ((1 - alpha (1 - beta2))^2 + 2 alpha (1 - cos phi) (1 - beta2)) + kappa^2 (1 - alpha (1 - beta2) cos phi)^2",
];

/// Table 1, a2.
pub fn table1_a2(p: &Nondimensional, zeta: f64) -> f64 {
    let Nondimensional {
        alpha: a,
        beta1: b1,
        beta2: b2,
        eta1: e1,
        eta2: e2,
        kappa: k,
    } = *p;
    a * ((b1 * b1 + e1 + b2 * k) + zeta * a * (k * b2 * b2 + b1 + e2 * k))
        / (2.0 * (a + 1.0).powi(3) * (k + 1.0))
}

/// Table 1, b2.
pub fn table1_b2(p: &Nondimensional, zeta: f64) -> f64 {
    let Nondimensional {
        alpha: a,
        beta1: b1,
        beta2: b2,
        eta1: e1,
        eta2: e2,
        kappa: k,
    } = *p;
    (a * (b2 * k - e1 + 2.0 * b1 * b1 * k + b1 * b1 + 2.0)
        + zeta * a * a * (b1 - k * b2 * b2 + 2.0 * k - e2 * k))
        / (4.0 * (1.0 - a * zeta).powi(3) * (k + 1.0))
}

/// Table 1, a4, read from its first (unmangled) printed lines; the mangled duplicate line is
/// dropped.
pub fn table1_a4(p: &Nondimensional, zeta: f64) -> f64 {
    let Nondimensional {
        alpha: a,
        beta1: b1,
        beta2: b2,
        eta1: e1,
        eta2: e2,
        kappa: k,
    } = *p;
    let (a2, a3, a4) = (a * a, a * a * a, a.powi(4));
    let (b1s, b2s) = (b1 * b1, b2 * b2);
    let bracket = a2
        * k
        * (2.0 + b1 + 2.0 * b2 + 2.0 * e1 - 4.0 * e2 + 2.0 * b1s - 4.0 * b2s + 5.0 * b1s * b2s
            - b1 * b2
            + b2 * e1
            + 5.0 * e1 * e2)
        + a2 * (4.0 * e1 - 4.0 * b1
            + 4.0 * b1 * e1
            + 4.0 * b1s
            + 4.0 * b1.powi(3)
            + k * k * (4.0 * b2 + e2)
            + k * (b1s * b2 + 5.0 * b1s * e2 + 5.0 * b2s * e1))
        + a4 * k * (b2s + e2 - 1.0) * (5.0 * k * b1s + 3.0 * b1 + 5.0 * e2 * k + 2.0)
        + zeta * a * (b1s + e1 - 1.0) * (5.0 * b1s + 5.0 * e1 + 2.0 * k + 3.0 * b2 * k)
        + zeta
            * a3
            * (4.0 * b1
                + e1
                + k * k * (4.0 * b2 * e2 - 4.0 * b2 + 4.0 * e2 + 4.0 * b2s + 4.0 * b2.powi(3))
                + k * (2.0 + 2.0 * b1 + b2 - 4.0 * e1 + 2.0 * e2 - 4.0 * b1s))
        + zeta
            * k
            * a3
            * (2.0 * b2s + 5.0 * b1s * b2s - b1 * b2
                + b1 * e2
                + 5.0 * e1 * e2
                + b1 * b2s
                + 5.0 * b1s * e2
                + 5.0 * b2s * e1);
    bracket / (16.0 * (a + 1.0).powi(5) * (k + 1.0).powi(2))
}

/// Eq (24): a2 for phi0 = pi, beta2 = 1/2.
pub fn eq24_a2(p: &Nondimensional) -> f64 {
    let Nondimensional {
        alpha: a,
        beta1: b1,
        eta1: e1,
        eta2: e2,
        kappa: k,
        ..
    } = *p;
    a * (4.0 * b1 * (a - b1) - 4.0 * e1 - k * (2.0 - a) + 4.0 * a * e2 * k)
        / (8.0 * (a + 1.0).powi(2) * (k + 1.0))
}

/// Eq (26): the Landshark (eta_i = 1, beta_i = 0) about phi0 = pi.
pub fn eq26_a2(alpha: f64, kappa: f64) -> f64 {
    alpha * (1.0 - alpha * kappa) / (2.0 * (1.0 + alpha).powi(3) * (1.0 + kappa))
}

pub fn eq26_a4(alpha: f64, kappa: f64) -> f64 {
    alpha * alpha * (kappa * (1.0 - 4.0 * alpha) + 4.0 + alpha)
        / (16.0 * (1.0 + alpha).powi(5) * (1.0 + kappa))
}

/// Table 2, in the order D, D4, D5, D6, D45, D46, D56, D456.
pub fn table2(phi: f64, p: &Nondimensional) -> [f64; 8] {
    let Nondimensional {
        alpha: a,
        beta1: b1,
        beta2: b2,
        eta1: e1,
        eta2: e2,
        kappa: k,
    } = *p;
    let (s, c) = phi.sin_cos();
    let (s2, c2) = (s * s, c * c);
    let (j1, j2) = (b1 * b1 + e1, b2 * b2 + e2);
    let d = a * a * ((k * c2 + 1.0) * j1 + k * s2 * (j1 * j2 + 1.0) + k * (c2 + k) * j2);
    let d4 = s2 * (j1 + k * a * a * j2) + k * (1.0 - a * c).powi(2) + (a - c).powi(2);
    let d5 =
        a * a * ((1.0 + k) * e1 * (k * j2 + 1.0) + k * (1.0 - b1).powi(2) * ((k + c2) * j2 + s2));
    let d6 = a
        * a
        * k
        * ((k + 1.0) * e2 * (j1 + k) + (1.0 - b2).powi(2) * (j1 * (k * c2 + 1.0) + k * s2));
    let d56 = a
        * a
        * k
        * ((k + 1.0).powi(2) * e1 * e2
            + (k + 1.0) * ((1.0 - b2).powi(2) * e1 + k * (1.0 - b1).powi(2) * e2)
            + k * s2 * (1.0 - b1).powi(2) * (1.0 - b2).powi(2));
    let d45 = (k + 1.0) * (e1 + e2 * a * a * k)
        + a * a * b2 * b2 * k * k
        + k * (a * a * b2 * b2 + (a - (1.0 - b1)).powi(2) + 2.0 * a * (1.0 - b1) * (1.0 - c))
        + (a - (1.0 - b1) * c).powi(2);
    let d46 = (k + 1.0) * (e1 + e2 * a * a * k)
        + k * k * (1.0 - (1.0 - b2) * a * c).powi(2)
        + b1 * b1
        + k * ((1.0 - (1.0 - b2) * a).powi(2) + 2.0 * a * (1.0 - b2) * (1.0 - c) + b1 * b1);
    let d456 = (k + 1.0) * (e1 + e2 * a * a * k + b1 * b1)
        + k * ((1.0 - a * (1.0 - b2)).powi(2) + 2.0 * a * (1.0 - c) * (1.0 - b2))
        + k * k * (1.0 - a * (1.0 - b2) * c).powi(2);
    [d, d4, d5, d6, d45, d46, d56, d456]
}

/// Section 5.1: Delta theta read off Figures 6 and 7 (omega = 2.5 and 6 rad/s), deg.
pub const SECTION5_DELTA_THETA_DEG: [f64; 2] = [124.0, 38.0];
/// Section 5.2: "both wheels skid" from about this frequency, rad/s.
pub const SECTION5_BOTH_SKID_ONSET: f64 = 3.25;
/// Section 5.2: the no-skid state is gone by about this frequency, rad/s.
pub const SECTION5_NO_SKID_GONE: f64 = 3.5;
