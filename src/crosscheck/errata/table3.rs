//! Errata entries for Table 3: the conditions under which each determinant of eq (31) vanishes
//! (a skid state whose constrained dynamics is singular), one entry per row.
//!
//! Takes the generated determinants (`generated/determinants.rs`) and nalgebra's determinant of
//! A assembled from the generated M and W ([`numeric_minor`]); gives entries `table3.D`, ...,
//! `table3.D456`. A row is checked three ways:
//! - **sufficient**: each printed condition, imposed on generic vehicles and angles, makes the
//!   determinant vanish;
//! - **not over-constrained**: with any one equality of a condition dropped, the determinant no
//!   longer vanishes (otherwise that equality is reported as not needed);
//! - **complete**: a search for zeros over the admissible box (alpha in (0, 1), beta_i in
//!   [0, 1], eta_i and kappa in [0, 4], any phi; alpha kept [`ALPHA_MARGIN`] inside its open
//!   interval) finds none that no printed condition explains.
//!   The search minimises |Delta| / (Hadamard bound of the assembled matrix) by Nelder-Mead from
//!   [`SEARCH_STARTS`] seeded starts; a search can miss a family, so an `agrees` says that none
//!   was found, not that none exists.
//!
//! Nelder-Mead is written here (60 lines) rather than taken from a crate: the search needs one
//! unconstrained minimiser in 7 variables (the box is mapped smoothly onto R^7), and that does
//! not justify a general optimisation framework's dependencies.

use super::determinants::{
    VANISHING, assembled_minor, generated_determinant, numeric_minor, removed_indices,
};
use super::nelder_mead::nelder_mead;
use super::table3_conditions::Condition;
pub use super::table3_conditions::{MATCH, Part, table3_conditions, unprinted_families};
use super::verdict::{Entry, sample_points, verdict};
use crate::asymptotics::coefficients::{DETERMINANT_NAMES, determinants};
use crate::crosscheck::Sequence;
use crate::params::Nondimensional;

/// Seeded random starts of the zero search, per determinant.
pub const SEARCH_STARTS: usize = 120;
/// Function evaluations per Nelder-Mead run.
const SEARCH_EVALUATIONS: usize = 3000;
/// |Delta| / Hadamard bound below this at a search's end counts as a zero.
pub const ZERO: f64 = 1e-11;

/// |det| / (product of the column norms) of the assembled minor: 0 when singular, at most 1.
pub fn singularity_ratio(phi: f64, p: &Nondimensional, k: usize) -> f64 {
    let removed = removed_indices(DETERMINANT_NAMES[k]);
    let (det, hadamard) = minor_and_bound(phi, p, &removed);
    det.abs() / hadamard.max(1e-300)
}

/// The assembled minor's determinant and its Hadamard bound (the product of its column norms).
fn minor_and_bound(phi: f64, p: &Nondimensional, removed: &[usize]) -> (f64, f64) {
    let a = assembled_minor(phi, p, removed);
    let bound: f64 = a.column_iter().map(|c| c.norm()).product();
    (a.determinant(), bound)
}

/// The closed-form and the nalgebra determinant relative to the unconstrained point, after
/// imposing `cond` (all parts but `skip`) on the sample points at three angles; the largest.
fn residual(cond: &Condition, skip: Option<usize>) -> (f64, f64) {
    let k = cond.determinant;
    let removed = removed_indices(DETERMINANT_NAMES[k]);
    let (mut closed, mut numeric): (f64, f64) = (0.0, 0.0);
    for base in sample_points() {
        for phi0 in [0.4, 1.3, 2.2] {
            let (mut p, mut phi) = (base, phi0);
            cond.impose(&mut p, &mut phi, skip);
            let scale = determinants(phi0, &base)[k].abs().max(1e-300);
            closed = closed.max(determinants(phi, &p)[k].abs() / scale);
            numeric = numeric.max(numeric_minor(phi, &p, &removed).abs() / scale);
        }
    }
    (closed, numeric)
}

/// For each condition: the largest |Delta| / scale with the condition imposed, closed form and
/// nalgebra; ~1e-16 means the condition is a true singularity.
pub fn table3_residuals() -> Vec<(&'static str, f64, f64)> {
    table3_conditions()
        .iter()
        .map(|c| {
            let (a, b) = residual(c, None);
            (c.text, a, b)
        })
        .collect()
}

/// alpha stays this far inside (0, 1), the open interval of the paper's analysis.
pub const ALPHA_MARGIN: f64 = 0.01;

/// R^7 onto the admissible box: alpha in [0.01, 0.99], beta_i in [0, 1], eta_i, kappa in
/// [0, 4], phi.
fn to_box(x: &[f64; 7]) -> (Nondimensional, f64) {
    let unit = |t: f64| 0.5 + 0.5 * t.sin();
    let bounded = |t: f64| 4.0 * t.sin().powi(2);
    (
        Nondimensional {
            alpha: ALPHA_MARGIN + (1.0 - 2.0 * ALPHA_MARGIN) * unit(x[0]),
            beta1: unit(x[1]),
            beta2: unit(x[2]),
            eta1: bounded(x[3]),
            eta2: bounded(x[4]),
            kappa: bounded(x[5]),
        },
        x[6],
    )
}

/// Zeros of determinant k found by the search that no printed condition of its row explains.
fn unexplained_zeros(k: usize, conditions: &[&Condition]) -> (usize, Vec<(Nondimensional, f64)>) {
    let mut seq = Sequence(31 + k as u64);
    let f = |x: &[f64; 7]| {
        let (p, phi) = to_box(x);
        singularity_ratio(phi, &p, k)
    };
    let mut zeros = 0;
    let mut unexplained = vec![];
    for _ in 0..SEARCH_STARTS {
        let start: [f64; 7] = std::array::from_fn(|_| seq.next(-3.0, 3.0));
        let (x, value) = nelder_mead(&f, start, SEARCH_EVALUATIONS);
        if value < ZERO {
            zeros += 1;
            let (p, phi) = to_box(&x);
            // the closed form must vanish there too, or the zero is nalgebra's alone
            let closed = determinants(phi, &p)[k].abs()
                / minor_and_bound(phi, &p, &removed_indices(DETERMINANT_NAMES[k])).1;
            if !conditions.iter().any(|c| c.holds_at(&p, phi)) && closed < 1e3 * ZERO {
                unexplained.push((p, phi));
            }
        }
    }
    (zeros, unexplained)
}

fn fmt_point(p: &Nondimensional, phi: f64) -> String {
    format!(
        "(alpha, beta1, beta2, eta1, eta2, kappa, phi) = ({:.4}, {:.4}, {:.4}, {:.4}, {:.4}, {:.4}, {:.4})",
        p.alpha, p.beta1, p.beta2, p.eta1, p.eta2, p.kappa, phi
    )
}

/// One entry per row of Table 3.
pub fn entries() -> Vec<Entry> {
    let conditions = table3_conditions();
    let ids = [
        "table3.D",
        "table3.D4",
        "table3.D5",
        "table3.D6",
        "table3.D45",
        "table3.D46",
        "table3.D56",
        "table3.D456",
    ];
    (0..8)
        .map(|k| {
            let row: Vec<&Condition> = conditions.iter().filter(|c| c.determinant == k).collect();
            let mut insufficient = vec![];
            let mut extra = vec![];
            let mut backs = true;
            for c in &row {
                let (closed, numeric) = residual(c, None);
                backs &= (closed > VANISHING) == (numeric > VANISHING);
                if closed > VANISHING {
                    insufficient.push(format!("{} (|Delta|/scale {closed:.1e})", c.text));
                }
                for i in 0..c.parts.len() {
                    let (closed, numeric) = residual(c, Some(i));
                    backs &= (closed > VANISHING) == (numeric > VANISHING);
                    if closed <= VANISHING {
                        extra.push(format!(
                            "{}: still vanishes without its equality no. {} (|Delta|/scale {closed:.1e})",
                            c.text,
                            i + 1
                        ));
                    }
                }
            }
            let (zeros, unexplained) = unexplained_zeros(k, &row);
            let agree = insufficient.is_empty() && extra.is_empty() && unexplained.is_empty();
            let mut evidence = format!(
                "{} printed condition(s): {} not sufficient, {} equality(ies) not needed; zero search: {zeros} of {SEARCH_STARTS} starts reached |Delta| / Hadamard bound < {ZERO:.0e}, {} of them outside every printed condition (matched to {MATCH:.0e})",
                row.len(),
                insufficient.len(),
                extra.len(),
                unexplained.len()
            );
            if !insufficient.is_empty() {
                evidence += &format!("; not sufficient: {}", insufficient.join("; "));
            }
            if !extra.is_empty() {
                evidence += &format!("; over-constrained: {}", extra.join("; "));
            }
            // the unprinted families that hold (tested like a printed condition), each with the
            // search's zeros it explains
            let mut rest = unexplained.clone();
            for family in unprinted_families().iter().filter(|f| f.determinant == k) {
                let (closed, numeric) = residual(family, None);
                if closed > VANISHING || numeric > VANISHING {
                    continue;
                }
                let (inside, outside): (Vec<_>, Vec<_>) =
                    rest.into_iter().partition(|(p, phi)| family.holds_at(p, *phi));
                rest = outside;
                evidence += &format!(
                    "; a family the print lacks, {} (vanishes on generic points of it, |Delta|/scale {closed:.1e}): {} of the search's zeros{}",
                    family.text.split_once(": ").map_or(family.text, |t| t.1),
                    inside.len(),
                    inside.first().map_or(String::new(), |(p, phi)| format!(
                        ", e.g. {} (|Delta| / bound {:.1e})",
                        fmt_point(p, *phi),
                        singularity_ratio(*phi, p, k)
                    ))
                );
            }
            match rest.first() {
                Some((p, phi)) => {
                    evidence += &format!(
                        "; {} zero(s) no printed condition or named family explains, e.g. {} (|Delta| / bound {:.1e})",
                        rest.len(),
                        fmt_point(p, *phi),
                        singularity_ratio(*phi, p, k)
                    )
                }
                None if !unexplained.is_empty() => {
                    evidence += "; every zero outside the printed conditions lies in a named family"
                }
                None => {}
            }
            Entry {
                id: ids[k],
                status: verdict(agree, backs, !agree),
                printed: format!(
                    "Table 3, {}: {}",
                    DETERMINANT_NAMES[k].replace('D', "Delta"),
                    row.iter()
                        .map(|c| c.text.split_once(": ").map_or(c.text, |t| t.1))
                        .collect::<Vec<_>>()
                        .join("; or ")
                ),
                derived: format!(
                    "generated/determinants.rs `{}`, and nalgebra's determinant of the assembled A",
                    generated_determinant(k)
                ),
                evidence,
            }
        })
        .collect()
}
