//! The emitted series: the expansion coefficients about phi0 = 0 and pi with their families and
//! specialisations (`generated/expansion.rs`), and the determinants of eq (31)
//! (`generated/determinants.rs`), each with its closed forms.

use super::*;

fn wave_name(w: Wave) -> &'static str {
    match w {
        Wave::Cos => "Cos",
        Wave::Sin => "Sin",
    }
}

fn fourier_latex(fp: &FourierPoly) -> String {
    let parts: Vec<String> = fp
        .terms
        .iter()
        .map(|(t, c)| {
            let time = match t.t_power {
                0 => String::new(),
                1 => "\\, t".into(),
                p => format!("\\, t^{{{p}}}"),
            };
            let wave = match (t.harmonic, t.wave) {
                (0, _) => String::new(),
                (1, w) => format!("\\, \\{}(t)", wave_name(w).to_lowercase()),
                (n, w) => format!("\\, \\{}({n}t)", wave_name(w).to_lowercase()),
            };
            format!(
                "\\left({}\\right){time}{wave}",
                latex(&factor_for_display(c))
            )
        })
        .collect();
    parts.join("\n + ")
}

pub(super) fn emit_expansion(
    expansions: &[Expansion],
    averaged: &[averaged::Averaged],
    md: &mut MarkdownFile,
) -> String {
    let mut f = RustFile::new(
        "Perturbation expansion of Section 3.2: phi = phi0 + eps sin t from rest, v = eps^2 v2 + eps^4 v4.",
    );
    f.append_raw(
        "use crate::params::Nondimensional;\nuse crate::model::series::{FourierTerm, Wave};\n",
    );
    let args = "p: &Nondimensional";
    md.heading(2, "Perturbation expansion (Section 3.2)");
    for (e, avg) in expansions.iter().zip(averaged) {
        let at = e.phi0.name();
        let label = if at == "pi" { "\\pi" } else { "0" };
        md.heading(3, &format!("About $\\phi_0 = {label}$"));
        let named = [
            (
                "a2",
                e.a2(),
                "a_2",
                "secular (t) coefficient of v2: mean acceleration of v at order eps^2",
            ),
            ("b2", e.b2(), "b_2", "coefficient of sin(2t) in v2"),
            (
                "a4",
                e.a4(),
                "a_4",
                "secular (t) coefficient of v4: mean acceleration of v at order eps^4",
            ),
            ("b4", e.b4(), "b_4", "coefficient of sin(2t) in v4"),
            ("d4", e.d4(), "d_4", "coefficient of t cos(2t) in v4"),
            (
                "v1_a2",
                e.v1_a2(),
                "a_2^{(v_1)}",
                "mean acceleration of the forward speed v1 at order eps^2 (slope of its per-period average)",
            ),
            (
                "v1_a4",
                e.v1_a4(),
                "a_4^{(v_1)}",
                "mean acceleration of the forward speed v1 at order eps^4 (slope of its per-period average)",
            ),
        ];
        for (name, value, tex, what) in &named {
            let shown = factor_for_display(value);
            f.append_computed(
                &format!("{name} about phi0 = {at} (Section 3.2): {what}.\nNondimensional (eq 10); the closed form is in closed_forms.md."),
                &format!("{name}_phi0_{at}"), args, "f64", NONDIM, std::slice::from_ref(&shown), |o| o[0].clone());
            // the short ones as text too, for the errata report
            if ["a2", "b2"].contains(name) {
                f.append_raw(&format!(
                    "/// `{name}_phi0_{at}` as plain text.\npub const {}_PHI0_{}_TEXT: &str = {:?};\n",
                    name.to_uppercase(),
                    at.to_uppercase(),
                    plain(&shown)
                ));
            }
            md.equation(tex, &latex(&shown));
        }
        let mut sixth = vec![];
        for (name, value, what) in [
            ("a6", &avg.v[2], "v"),
            ("v1_a6", &avg.v1[2], "the forward speed v1"),
        ] {
            let shown = factor_for_display(value);
            f.append_computed(
                &format!("{name} about phi0 = {at}: the mean acceleration of {what} at order eps^6, from the averaged formula <e^-G q> <e^G> expanded in eps (src/derivation/averaged.rs; its a2, a4 equal the time-domain ones).\nNondimensional (eq 10); too long for closed_forms.md, whose family forms are shorter."),
                &format!("{name}_phi0_{at}"), args, "f64", NONDIM, std::slice::from_ref(&shown), |o| o[0].clone());
            sixth.push(format!(
                "`{name}_phi0_{at}` ({} characters)",
                plain(&shown).len()
            ));
        }
        md.paragraph(&format!(
            "$a_6$ and $a_6^{{(v_1)}}$ are in `generated/expansion.rs`: {} of plain text, too long \
             to read; the Landshark and point-mass families below are short.",
            sixth.join(" and ")
        ));
        for (name, fp) in [("v2", &e.v2), ("v4", &e.v4)] {
            let coefficients: Vec<Atom> = fp.terms.values().map(factor_for_display).collect();
            let terms = |o: &[String]| {
                let terms: Vec<String> = fp
                    .terms
                    .iter()
                    .zip(o)
                    .map(|((t, _), c)| {
                        format!(
                            "FourierTerm {{ t_power: {}, harmonic: {}, wave: Wave::{}, coeff: {c} }}",
                            t.t_power,
                            t.harmonic,
                            wave_name(t.wave),
                        )
                    })
                    .collect();
                format!("[{}]", terms.join(", "))
            };
            f.append_computed(
                &format!("Every term of {name}(t) about phi0 = {at} (Section 3.2): sum of coeff t^t_power cos|sin(harmonic t)."),
                &format!("{name}_terms_phi0_{at}"), args, &format!("[FourierTerm; {}]", fp.terms.len()), NONDIM,
                &coefficients, terms);
            md.paragraph(&format!("All terms of ${name}(t)$:"));
            md.equation(
                &format!("{}_{{{}}}(t)", &name[..1], &name[1..]),
                &fourier_latex(fp),
            );
        }
    }
    emit_specialisations(&expansions[1], &mut f, md);
    emit_families(averaged, md);
    f.finish()
}

/// The mean acceleration to eps^6 for the Landshark (eta_i = 1, beta_i = 0, eq 26) and the
/// point mass (eta1 = kappa = 0, Section 1.2.1), about both expansion points: the extension of
/// eq (26) and of Table 1.
fn emit_families(averaged: &[averaged::Averaged], md: &mut MarkdownFile) {
    let n = symbols::Symbols::new().nondim;
    let var = |s: Symbol| Atom::var(s);
    let families = [
        (
            "Landshark",
            "\\eta_1 = \\eta_2 = 1$, $\\beta_1 = \\beta_2 = 0",
            vec![
                (var(n.eta1), algebra::int(1)),
                (var(n.eta2), algebra::int(1)),
                (var(n.beta1), algebra::int(0)),
                (var(n.beta2), algebra::int(0)),
            ],
        ),
        (
            "point mass",
            "\\eta_1 = \\kappa = 0",
            vec![
                (var(n.eta1), algebra::int(0)),
                (var(n.kappa), algebra::int(0)),
            ],
        ),
    ];
    md.heading(
        3,
        "Mean acceleration to $\\varepsilon^6$ for two families (extends eq 26 and Table 1)",
    );
    md.paragraph(
        "From the averaged formula $\\bar a = \\langle e^{-G} q\\rangle \\langle e^{G}\\rangle$ \
         expanded in $\\varepsilon$ (src/derivation/averaged.rs); $\\bar a = a_2 \\varepsilon^2 + \
         a_4 \\varepsilon^4 + a_6 \\varepsilon^6 + O(\\varepsilon^8)$.",
    );
    for (family, condition, rules) in &families {
        for a in averaged {
            let at = if a.phi0.name() == "pi" { "\\pi" } else { "0" };
            md.paragraph(&format!(
                "{family} (${condition}$), about $\\phi_0 = {at}$:"
            ));
            for (series, sup) in [(&a.v, ""), (&a.v1, "^{(v_1)}")] {
                for (k, value) in series.iter().enumerate() {
                    let shown = factor_for_display(&algebra::substitute(value, rules));
                    md.equation(&format!("a_{}{sup}", 2 * k + 2), &latex(&shown));
                }
            }
        }
    }
}

/// The special cases the paper prints separately, about phi0 = pi: eq (24) (beta2 = 1/2) and
/// eq (26) (the Landshark, eta_i = 1, beta_i = 0), as functions and as plain-text formulas.
fn emit_specialisations(about_pi: &Expansion, f: &mut RustFile, md: &mut MarkdownFile) {
    let n = symbols::Symbols::new().nondim;
    let var = |s: Symbol| Atom::var(s);
    let half_beta2 = [(var(n.beta2), algebra::rational(1, 2))];
    let landshark = [
        (var(n.eta1), algebra::int(1)),
        (var(n.eta2), algebra::int(1)),
        (var(n.beta1), algebra::int(0)),
        (var(n.beta2), algebra::int(0)),
    ];
    let cases = [
        (
            "a2_beta2_half_phi0_pi",
            "a2 about phi0 = pi with beta2 = 1/2 (the case of eq 24)",
            about_pi.a2(),
            &half_beta2[..],
            "a_2|_{\\beta_2 = 1/2}",
        ),
        (
            "v1_a2_beta2_half_phi0_pi",
            "v1_a2 about phi0 = pi with beta2 = 1/2 (the case of eq 24)",
            about_pi.v1_a2(),
            &half_beta2[..],
            "a_2^{(v_1)}|_{\\beta_2 = 1/2}",
        ),
        (
            "landshark_a2_phi0_pi",
            "Landshark a2 about phi0 = pi: eta1 = eta2 = 1, beta1 = beta2 = 0 (eq 26)",
            about_pi.a2(),
            &landshark[..],
            "a_2^{\\rm Landshark}",
        ),
        (
            "landshark_a4_phi0_pi",
            "Landshark a4 about phi0 = pi: eta1 = eta2 = 1, beta1 = beta2 = 0 (eq 26)",
            about_pi.a4(),
            &landshark[..],
            "a_4^{\\rm Landshark}",
        ),
    ];
    md.heading(
        3,
        "Special cases printed in the paper (about $\\phi_0 = \\pi$)",
    );
    for (name, what, value, rules, tex) in cases {
        // only the text: the runtime evaluates the general closed form at the case's values
        let shown = factor_for_display(&algebra::substitute(&value, rules));
        f.append_raw(&format!(
            "/// {what}, as plain text; nondimensional (eq 10).\npub const {}_TEXT: &str = {:?};\n",
            name.to_uppercase(),
            plain(&shown)
        ));
        md.equation(tex, &latex(&shown));
    }
}

pub(super) fn emit_determinants(
    dets: &[determinants::Determinant],
    md: &mut MarkdownFile,
) -> String {
    let mut f = RustFile::new(
        "Determinants of the constrained-dynamics matrix A of eq (31) and its principal minors (Table 2).",
    );
    f.append_raw("use crate::params::Nondimensional;\n");
    md.heading(2, "Determinants of eq (31) (Table 2)");
    md.paragraph("$A = [M, -W^T; W, 0]$ nondimensional at $\\theta = 0$; $\\Delta_{ijk}$ removes rows and columns $i, j, k$.");
    for d in dets {
        let name = if d.removed.is_empty() {
            "det_a".to_string()
        } else {
            format!("det_a_{}", d.removed)
        };
        let what = if d.removed.is_empty() {
            "Delta = det A".to_string()
        } else {
            format!(
                "Delta_{} = det of A without rows/columns {}",
                d.removed,
                d.removed
                    .chars()
                    .map(String::from)
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        };
        let shown = factor_for_display(&d.value);
        f.append_computed(
            &format!("{what}; A of eq (31), nondimensional, theta = 0 (Table 2)."),
            &name,
            "phi: f64, p: &Nondimensional",
            "f64",
            &format!("{NONDIM}\n{PHI}"),
            std::slice::from_ref(&shown),
            |o| o[0].clone(),
        );
        let tex = if d.removed.is_empty() {
            "\\Delta".into()
        } else {
            format!("\\Delta_{{{}}}", d.removed)
        };
        md.equation(&tex, &latex(&shown));
    }
    f.finish()
}
