//! The emitted series: the expansion coefficients about phi0 = 0 and pi with their families and
//! specialisations (`generated/expansion.rs`), and the determinants of eq (31)
//! (`generated/determinants.rs`), each with its closed forms.

use crate::*;

fn wave_name(w: Wave) -> &'static str {
    match w {
        Wave::Cos => "Cos",
        Wave::Sin => "Sin",
    }
}

/// The time factor of a Fourier term: `\\, t^{2}\\, \\sin(2t)`.
fn time_factor(t: &fourier::Term) -> String {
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
    format!("{time}{wave}")
}

fn fourier_latex(fp: &FourierPoly) -> String {
    let parts: Vec<String> = fp
        .terms
        .iter()
        .map(|(t, c)| {
            format!(
                "\\left({}\\right){}",
                latex(&factor_for_display(c)),
                time_factor(t)
            )
        })
        .collect();
    parts.join("\n + ")
}

/// The coefficients `coeffs --latex` prints, besides a6 and v1_a6.
const LATEX_FOR_CLI: [&str; 4] = ["a2", "a4", "v1_a2", "v1_a4"];

/// `<NAME>_LATEX`: `lhs = shown` as the body of an `aligned` block in lines of about
/// [`latex::LINE_WIDTH`] characters, as `closed_forms.tex` has it, for `coeffs --latex`.
pub fn emit_latex_lines(f: &mut RustFile, name: &str, lhs: &str, shown: &Atom) {
    f.append_raw(&format!(
        "/// `{name}` as the body of a LaTeX `aligned` block, `{lhs} ={{}}& ...` in lines of about {} characters.\npub const {}_LATEX: &str = {:?};\n",
        latex::LINE_WIDTH,
        name.to_uppercase(),
        emit::aligned_body(lhs, &latex_lines(shown))
    ));
}

/// `name=value ...` of a substitution, for an `% eval:` comment.
fn substitution_text(rules: &[(Atom, Atom)]) -> String {
    let parts: Vec<String> = rules
        .iter()
        .map(|(k, v)| format!("{}={v}", plain(k)))
        .collect();
    parts.join(" ")
}

/// The LaTeX lines of a Fourier polynomial: each term's coefficient in `\bigl[..\bigr]`, broken
/// by [`latex_lines`], and the term's time factor after it.
fn fourier_lines(fp: &FourierPoly) -> Vec<String> {
    let mut lines = vec![];
    for (i, (t, c)) in fp.terms.iter().enumerate() {
        // room for the bracket and the time factor the first and last lines get
        let width = latex::LINE_WIDTH - 24;
        let mut coefficient = latex::latex_lines_within(&factor_for_display(c), width);
        let sign = if i == 0 { "" } else { "+ " };
        coefficient[0] = format!("{sign}\\bigl[{}", coefficient[0]);
        let last = coefficient.len() - 1;
        coefficient[last] = format!("{}\\bigr]{}", coefficient[last], time_factor(t));
        lines.extend(coefficient);
    }
    lines
}

/// The series emitter: every term of a Fourier polynomial as a function returning
/// `[FourierTerm; n]` (the file imports `FourierTerm` and `Wave`), and its closed form
/// `lhs = ...` in both documents. `(args, prelude)` are the function's arguments and first lines.
pub fn append_fourier(
    f: &mut RustFile,
    doc: &mut ClosedForms,
    summary: &str,
    name: &str,
    (args, prelude): (&str, &str),
    lhs: &str,
    fp: &FourierPoly,
) {
    let coefficients: Vec<Atom> = fp.terms.values().map(factor_for_display).collect();
    let terms = |o: &[String]| {
        let terms: Vec<String> = fp
            .terms
            .keys()
            .zip(o)
            .map(|(t, c)| {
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
    let ret = format!("[FourierTerm; {}]", fp.terms.len());
    f.append_computed(summary, name, args, &ret, prelude, &coefficients, terms);
    doc.equation_lines(lhs, &fourier_latex(fp), &fourier_lines(fp), name);
}

pub(crate) fn emit_expansion(
    expansions: &[Expansion],
    averaged: &[averaged::Averaged],
    steady: &[steady::SteadySpeed],
    doc: &mut ClosedForms,
) -> String {
    let mut f = RustFile::new(
        "Perturbation expansion of Section 3.2: phi = phi0 + eps sin t from rest, v = eps^2 v2 + eps^4 v4.",
    );
    f.append_raw(
        "use crate::params::{Nondimensional, Resistance};\nuse crate::model::series::{FourierTerm, Wave};\n",
    );
    let args = "p: &Nondimensional";
    doc.heading(2, "Perturbation expansion (Section 3.2)");
    for (e, avg) in expansions.iter().zip(averaged) {
        let at = e.phi0.name();
        let label = if at == "pi" { "\\pi" } else { "0" };
        doc.heading(3, &format!("About $\\phi_0 = {label}$"));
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
            if LATEX_FOR_CLI.contains(name) {
                emit_latex_lines(&mut f, &format!("{name}_phi0_{at}"), tex, &shown);
            }
            doc.equation(tex, &shown, &format!("{name}_phi0_{at}"));
        }
        let mut sixth = vec![];
        for (name, value, what, tex) in [
            ("a6", &avg.v[2], "v", "a_6"),
            ("v1_a6", &avg.v1[2], "the forward speed v1", "a_6^{(v_1)}"),
        ] {
            let shown = factor_for_display(value);
            f.append_computed(
                &format!("{name} about phi0 = {at}: the mean acceleration of {what} at order eps^6, from the averaged formula <e^-G q> <e^G> expanded in eps (derive/src/averaged.rs; its a2, a4 equal the time-domain ones).\nNondimensional (eq 10); too long for closed_forms.md, whose family forms are shorter."),
                &format!("{name}_phi0_{at}"), args, "f64", NONDIM, std::slice::from_ref(&shown), |o| o[0].clone());
            emit_latex_lines(&mut f, &format!("{name}_phi0_{at}"), tex, &shown);
            sixth.push(format!(
                "`{name}_phi0_{at}` ({} characters)",
                plain(&shown).len()
            ));
        }
        doc.paragraph(&format!(
            "$a_6$ and $a_6^{{(v_1)}}$ are in `generated/expansion.rs`: {} of plain text, too long \
             to read; the Landshark and point-mass families below are short.",
            sixth.join(" and ")
        ));
        for (name, fp) in [("v2", &e.v2), ("v4", &e.v4)] {
            doc.paragraph(&format!("All terms of ${name}(t)$:"));
            append_fourier(
                &mut f,
                doc,
                &format!(
                    "Every term of {name}(t) about phi0 = {at} (Section 3.2): sum of coeff t^t_power cos|sin(harmonic t)."
                ),
                &format!("{name}_terms_phi0_{at}"),
                (args, NONDIM),
                &format!("{}_{{{}}}(t)", &name[..1], &name[1..]),
                fp,
            );
        }
    }
    emit_specialisations(&expansions[1], &mut f, doc);
    emit_families(averaged, doc);
    emit_steady(steady, &mut f, doc);
    f.finish()
}

/// The steady mean speed with rolling resistance at order eps^2 (derive/src/steady.rs).
fn emit_steady(steady: &[steady::SteadySpeed], f: &mut RustFile, doc: &mut ClosedForms) {
    doc.heading(
        2,
        "Steady speed with rolling resistance (order $\\varepsilon^2$)",
    );
    doc.paragraph(
        "The steady (periodic) motion's mean speed is $\\langle v \\rangle = V_2 \\varepsilon^2 + \
         O(\\varepsilon^4)$, with, at $\\phi_0$ ($c_0 = c(\\phi_0)$, $' = d/d\\phi$), \
         $A = (e_0 - c_0 f_{1,0})/(1 + c_0^2)$, $B = (f_{1,0} + c_0 e_0)/(1 + c_0^2)$ and \
         $V_2 = (f_{2,0} - f_{1,0}' + f_{3,0} B - c_0' A)/(2 c_0)$; the forward speed's is \
         $V_2^{(v_1)} = c_{v,0} V_2 + c_{v,0}' A/2$. About $\\phi_0 = 0, \\pi$, $e_0 = 0$.",
    );
    let args = "p: &Nondimensional, r: &Resistance";
    let prelude = format!("{NONDIM}\n{RESISTANCE}");
    for st in steady {
        let at = st.phi0.name();
        let label = if at == "pi" { "\\pi" } else { "0" };
        doc.heading(3, &format!("About $\\phi_0 = {label}$"));
        // c_0 and c_0' for the reader; the runtime has c(phi) (`rolling_coefficients`), which
        // their eval comments name at phi0 (`'`: the derivative in phi)
        for (k, tex) in ["c_0", "c_0'"].into_iter().enumerate() {
            let tick = if k == 1 { "'" } else { "" };
            let shown = factor_for_display(&st.drag[k]);
            doc.equation(tex, &shown, &format!("rolling_c{tick} phi={at}"));
        }
        for (name, value, tex, what) in [
            (
                "steady_v2",
                &st.v2,
                "V_2",
                "V2: the steady mean of v is V2 eps^2 + O(eps^4)",
            ),
            (
                "steady_v1_v2",
                &st.v1_v2,
                "V_2^{(v_1)}",
                "V2 of the forward speed v1: its steady mean is V2 eps^2 + O(eps^4)",
            ),
        ] {
            let shown = factor_for_display(value);
            let fn_name = format!("{name}_phi0_{at}");
            f.append_computed(
                &format!("{what}, about phi0 = {at}, with rolling resistance (derive/src/steady.rs).\nNondimensional (eq 10, rho_i = k_i/(m1 omega), delta_i = d_i/l1)."),
                &fn_name, args, "f64", &prelude, std::slice::from_ref(&shown), |o| o[0].clone());
            doc.equation(tex, &shown, &fn_name);
        }
    }
}

/// The mean acceleration to eps^6 for the Landshark (eta_i = 1, beta_i = 0, eq 26) and the
/// point mass (eta1 = kappa = 0, Section 1.2.1), about both expansion points: the extension of
/// eq (26) and of Table 1.
fn emit_families(averaged: &[averaged::Averaged], doc: &mut ClosedForms) {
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
    doc.heading(
        3,
        "Mean acceleration to $\\varepsilon^6$ for two families (extends eq 26 and Table 1)",
    );
    doc.paragraph(
        "From the averaged formula $\\bar a = \\langle e^{-G} q\\rangle \\langle e^{G}\\rangle$ \
         expanded in $\\varepsilon$ (derive/src/averaged.rs); $\\bar a = a_2 \\varepsilon^2 + \
         a_4 \\varepsilon^4 + a_6 \\varepsilon^6 + O(\\varepsilon^8)$.",
    );
    for (family, condition, rules) in &families {
        for a in averaged {
            let at = if a.phi0.name() == "pi" { "\\pi" } else { "0" };
            doc.paragraph(&format!(
                "{family} (${condition}$), about $\\phi_0 = {at}$:"
            ));
            for (series, sup, function) in [(&a.v, "", "a"), (&a.v1, "^{(v_1)}", "v1_a")] {
                for (k, value) in series.iter().enumerate() {
                    let shown = factor_for_display(&algebra::substitute(value, rules));
                    let eval = format!(
                        "{function}{}_phi0_{} {}",
                        2 * k + 2,
                        a.phi0.name(),
                        substitution_text(rules)
                    );
                    doc.equation(&format!("a_{}{sup}", 2 * k + 2), &shown, &eval);
                }
            }
        }
    }
}

/// The special cases the paper prints separately, about phi0 = pi: eq (24) (beta2 = 1/2) and
/// eq (26) (the Landshark, eta_i = 1, beta_i = 0), as functions and as plain-text formulas.
fn emit_specialisations(about_pi: &Expansion, f: &mut RustFile, doc: &mut ClosedForms) {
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
    doc.heading(
        3,
        "Special cases printed in the paper (about $\\phi_0 = \\pi$)",
    );
    for (name, what, value, rules, tex) in cases {
        let general = if name.contains("a4") {
            "a4"
        } else if name.starts_with("v1_") {
            "v1_a2"
        } else {
            "a2"
        };
        // only the text: the runtime evaluates the general closed form at the case's values
        let shown = factor_for_display(&algebra::substitute(&value, rules));
        f.append_raw(&format!(
            "/// {what}, as plain text; nondimensional (eq 10).\npub const {}_TEXT: &str = {:?};\n",
            name.to_uppercase(),
            plain(&shown)
        ));
        let eval = format!("{general}_phi0_pi {}", substitution_text(rules));
        doc.equation(tex, &shown, &eval);
    }
}

pub(crate) fn emit_determinants(
    dets: &[determinants::Determinant],
    doc: &mut ClosedForms,
) -> String {
    let mut f = RustFile::new(
        "Determinants of the constrained-dynamics matrix A of eq (31) and its principal minors (Table 2).",
    );
    f.append_raw("use crate::params::Nondimensional;\n");
    doc.heading(2, "Determinants of eq (31) (Table 2)");
    doc.paragraph("$A = [M, -W^T; W, 0]$ nondimensional at $\\theta = 0$; $\\Delta_{ijk}$ removes rows and columns $i, j, k$.");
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
        doc.equation(&tex, &shown, &name);
    }
    f.finish()
}
