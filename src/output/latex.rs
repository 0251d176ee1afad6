//! `twistcar coeffs --latex`: the mean acceleration's coefficients a2, a4, a6 of v and of v1
//! as LaTeX, each an `aligned` block of the build step's closed form, broken into lines of
//! about 80 source characters (a column of a two-column page), followed by its value at the
//! vehicle. Each block's body is an emitted `*_LATEX` constant (the build step's
//! `emit::aligned_body`, as in `generated/closed_forms.tex`); `tests/closed_forms_tex.rs` parses
//! both back.

use crate::model::expansion as e;
use crate::params::{Nondimensional, Phi0};
use crate::results::series::CoefficientsResult;

/// (the closed form's `aligned` body, value) of each coefficient about `phi0`.
/// The coefficients the report can show, in its order (`coeffs --latex --only`).
pub const COEFFICIENT_NAMES: [&str; 6] = ["a2", "a4", "a6", "v1_a2", "v1_a4", "v1_a6"];

fn coefficients(phi0: Phi0, r: &CoefficientsResult) -> [(&'static str, f64); 6] {
    let c = &r.coefficients;
    let bodies = match phi0 {
        Phi0::Zero => [
            e::A2_PHI0_0_LATEX,
            e::A4_PHI0_0_LATEX,
            e::A6_PHI0_0_LATEX,
            e::V1_A2_PHI0_0_LATEX,
            e::V1_A4_PHI0_0_LATEX,
            e::V1_A6_PHI0_0_LATEX,
        ],
        Phi0::Pi => [
            e::A2_PHI0_PI_LATEX,
            e::A4_PHI0_PI_LATEX,
            e::A6_PHI0_PI_LATEX,
            e::V1_A2_PHI0_PI_LATEX,
            e::V1_A4_PHI0_PI_LATEX,
            e::V1_A6_PHI0_PI_LATEX,
        ],
    };
    let values = [c.a2, c.a4, c.a6, c.v1_a2, c.v1_a4, c.v1_a6];
    std::array::from_fn(|k| (bodies[k], values[k]))
}

/// `x` as LaTeX with 10 significant digits: `-1.234567890 \times 10^{-3}`.
pub fn number(x: f64) -> String {
    let text = format!("{x:.9e}");
    let (mantissa, exponent) = text.split_once('e').expect("exponent form");
    match exponent.parse::<i32>().expect("integer exponent") {
        0 => mantissa.to_string(),
        k => format!("{mantissa} \\times 10^{{{k}}}"),
    }
}

fn parameters(p: &Nondimensional) -> String {
    let latex_name = |n: &str| match n {
        "alpha" => "\\alpha".to_string(),
        "kappa" => "\\kappa".to_string(),
        other => {
            let (stem, index) = other.split_at(other.len() - 1);
            format!("\\{stem}_{{{index}}}")
        }
    };
    Nondimensional::NAMES
        .iter()
        .zip(p.values())
        .map(|(n, v)| format!("{} = {}", latex_name(n), crate::output::text::human(v)))
        .collect::<Vec<_>>()
        .join(",\\ ")
}

/// The `--latex` report: a comment header, the vehicle's parameters, and one `aligned` block
/// per coefficient whose last line is its value at the vehicle; of the coefficients in `only`
/// (names of [`COEFFICIENT_NAMES`]; empty: all six).
pub fn coefficient_report(phi0: Phi0, r: &CoefficientsResult, only: &[String]) -> String {
    let about = match phi0 {
        Phi0::Zero => "0",
        Phi0::Pi => "\\pi",
    };
    let mut s = format!(
        "% twistcar coeffs --latex: the mean acceleration abar = a2 eps^2 + a4 eps^4 + a6 eps^6 + ...\n\
         % of v (eq 13) and of the forward speed v1, phi = phi0 + eps sin t about phi0 = {phi0}\n\
         % (Section 3.2); nondimensional (eq 10), symbolic from the build step, then at this vehicle.\n\
         % Each block goes inside \\[ .. \\] or an equation (amsmath).\n\
         % at $\\phi_0 = {about}$: ${}$\n",
        parameters(&r.parameters)
    );
    let shown = COEFFICIENT_NAMES.map(|n| only.is_empty() || only.iter().any(|o| o == n));
    for ((body, value), _) in coefficients(phi0, r)
        .into_iter()
        .zip(shown)
        .filter(|(_, shown)| *shown)
    {
        s += &format!(
            "\\begin{{aligned}}\n{body} \\\\\n={{}}& {}\n\\end{{aligned}}\n",
            number(value)
        );
    }
    s
}
