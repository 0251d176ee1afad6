//! The generator's fixtures, in the manner of prost-build's: a small model run through the same
//! machinery as the Twistcar (Lagrange's equations of [`lagrangian::equations_of_motion`], the
//! trig rules and determinants of [`algebra`], the Fourier polynomials of [`fourier`]) and out
//! through every emitter path:
//!
//! - f64 bodies ([`RustFile::append_computed`]) and a body generic over real and complex angles
//!   ([`RustFile::append_computed_generic`]);
//! - the series emitter ([`append_fourier`]: `[FourierTerm; n]` and its closed form);
//! - the Markdown and the LaTeX document ([`ClosedForms`]: headings, paragraphs, equations,
//!   vectors, broken lines) and a `_LATEX` constant ([`emit_latex_lines`]).
//!
//! Symbolica may run on one thread of one process at a time (its unlicensed mode), so the
//! fixtures run where the derivation runs, in twistcar's build script, which writes them beside
//! the generated files; `tests/derivation.rs` compares them with the committed `derive/fixtures/`
//! and evaluates each against the model's equations typed by hand.
//!
//! The model, nondimensional (lengths in the pendulum's length, masses in the bob's, time in
//! sqrt(length / gravity)): a cart (mass ratio `kappa`) on a line (x) carrying a pendulum, a bob
//! with its own inertia `eta` about its centre, at angle theta from the downward vertical:
//! T = 1/2 (kappa + 1) x'^2 + x' theta' cos theta + 1/2 (1 + eta) theta'^2, V = -cos theta.

use crate::algebra::{self, Coordinate, determinant, int, rational, simplify};
use crate::display::checked_plain;
use crate::emit::{self, ClosedForms, RustFile};
use crate::emit_series::{append_fourier, emit_latex_lines};
use crate::fourier::sin_cos_monomial;
use crate::lagrangian;
use symbolica::prelude::*;

/// The fixture files, as (file name, contents).
pub fn all() -> Vec<(&'static str, String)> {
    let (rust, doc) = cart_pendulum();
    vec![
        ("cart_pendulum.rs", rust),
        ("cart_pendulum.md", doc.md.clone()),
        ("cart_pendulum.tex", doc.tex()),
    ]
}

fn cart_pendulum() -> (String, ClosedForms) {
    let coords = [Coordinate::new("x", false), Coordinate::new("theta", true)];
    let [kappa, eta] = ["kappa", "eta"].map(|n| Atom::var(symbol!(n)));
    let (x, theta) = (&coords[0], &coords[1]);
    let half = rational(1, 2);
    let kinetic_energy = &half * (&kappa + int(1)) * x.velocity().pow(int(2))
        + x.velocity() * theta.velocity() * theta.cos()
        + &half * (int(1) + &eta) * theta.velocity().pow(int(2));
    let potential = -theta.cos();
    let pairs = [theta.trig.expect("an angle")];
    let reduce = |a: &Atom| algebra::reduce_trig_polynomial(a, &pairs);
    let (mass_matrix, velocity_terms) =
        lagrangian::equations_of_motion(&kinetic_energy, &coords, reduce);
    let generalized_force: Vec<Atom> = coords
        .iter()
        .map(|c| reduce(&-c.partial(&potential)))
        .collect();
    // M a = force - B by Cramer's rule: the generic body's division (det M = kappa + sin^2 theta
    // + eta (kappa + 1))
    let rhs: Vec<Atom> = (0..2)
        .map(|i| &generalized_force[i] - &velocity_terms[i])
        .collect();
    let det = reduce(&determinant(&mass_matrix));
    let accelerations: Vec<Atom> = (0..2)
        .map(|k| {
            let mut replaced = mass_matrix.clone();
            for (row, r) in replaced.iter_mut().zip(&rhs) {
                row[k] = r.clone();
            }
            simplify(&(reduce(&determinant(&replaced)) / &det))
        })
        .collect();

    let mut f =
        RustFile::new("Fixture of the generator (derive/src/fixtures.rs): a cart-pendulum.");
    f.append_raw("use crate::model::series::{FourierTerm, Wave};\n");
    let mut doc = ClosedForms::default();
    doc.heading(1, "Cart-pendulum fixture");
    doc.paragraph(
        "Nondimensional: `kappa` the cart's mass and `eta` the bob's inertia, in the bob's units.",
    );
    let args = "theta: f64, thetad: f64, kappa: f64, eta: f64";
    let prelude = "let (stheta, ctheta) = theta.sin_cos();";
    let flat: Vec<Atom> = mass_matrix.iter().flatten().cloned().collect();
    f.append_computed(
        &format!("M(theta); M[0][1] = {}.", checked_plain(&mass_matrix[0][1])),
        "mass_matrix",
        args,
        "[[f64; 2]; 2]",
        prelude,
        &flat,
        |o| emit::matrix_of(o, 2),
    );
    f.append_computed(
        &format!(
            "B(theta, theta'); B[0] = {}.",
            checked_plain(&velocity_terms[0])
        ),
        "velocity_terms",
        args,
        "[f64; 2]",
        prelude,
        &velocity_terms,
        emit::vector_of,
    );
    f.append_computed(
        "-dV/dq.",
        "generalized_force",
        args,
        "[f64; 2]",
        prelude,
        &generalized_force,
        emit::vector_of,
    );
    doc.heading(2, "Equations of motion");
    doc.equation("M_{12}", &mass_matrix[0][1], "mass_matrix row=0 column=1");
    doc.equation("M_{22}", &mass_matrix[1][1], "mass_matrix row=1 column=1");
    doc.vector("B", &velocity_terms, "velocity_terms");
    let shown: Vec<Atom> = accelerations
        .iter()
        .map(algebra::factor_for_display)
        .collect();
    f.append_computed_generic(
        "(x'', theta'') at an angle given by its cos and sin, real or complex.",
        "accelerations_at",
        "ctheta: T, stheta: T, thetad: f64, kappa: f64, eta: f64",
        "[T; 2]",
        "",
        &shown,
        &["ctheta", "stheta"],
        emit::vector_of,
    );
    doc.vector("\\ddot q", &shown, "accelerations");
    emit_latex_lines(&mut f, "theta_acceleration", "\\ddot\\theta", &shown[1]);

    // theta = eps sin t prescribed: the cart moves so that (kappa + 1) x' + cos theta theta' = 0,
    // and cos theta = 1 - eps^2 sin^2 t / 2 + O(eps^4), theta' = eps cos t
    doc.heading(2, "Series in eps for theta = eps sin t");
    let rate = -(int(1) / (&kappa + int(1)));
    let x1 = sin_cos_monomial(0, 1).scale(&rate).integrate().simplified();
    let x3 = sin_cos_monomial(2, 1)
        .scale(&(-(&half * &rate)))
        .integrate()
        .simplified();
    // the time integral of x1'^2: a secular term beside the harmonics
    let action = sin_cos_monomial(0, 2)
        .scale(&rate.pow(int(2)))
        .integrate()
        .simplified();
    let series_args = ("kappa: f64", "");
    for (name, fp, lhs, what) in [
        (
            "x1_terms",
            &x1,
            "x_1(t)",
            "x1(t): x = eps x1 + eps^3 x3 + O(eps^5), from rest at x = 0",
        ),
        (
            "x3_terms",
            &x3,
            "x_3(t)",
            "x3(t), the order-eps^3 term of x",
        ),
        (
            "action_terms",
            &action,
            "I_2(t)",
            "the integral from 0 to t of x1'^2",
        ),
    ] {
        doc.paragraph(&format!("Every term of ${lhs}$:"));
        append_fourier(&mut f, &mut doc, what, name, series_args, lhs, fp);
    }
    (f.finish(), doc)
}
