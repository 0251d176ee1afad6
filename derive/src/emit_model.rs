//! The emitted model: M, B, W, W' q' and the normal-force system (`generated/model.rs`), and the
//! body-frame reduction (`generated/reduced.rs`) with its closed forms.

use crate::*;

/// The inertial model in h_i = l_i - b_i (the paper's form of eq 8: fewer terms to evaluate).
fn in_h(a: &Atom, s: &symbols::Symbols) -> Atom {
    let p = &s.physical;
    let (h1, h2) = (Atom::var(symbol!("h1")), Atom::var(symbol!("h2")));
    let rules = [(p.l1.clone(), &h1 + &p.b1), (p.l2.clone(), &h2 + &p.b2)];
    algebra::reduce_trig_polynomial(&algebra::substitute(a, &rules), &s.trig_pairs())
}

pub(crate) fn emit_model(
    mech: &lagrangian::Mechanics,
    normals: &normal_forces::NormalForceSystem,
) -> String {
    let s = symbols::Symbols::new();
    let h = |a: &Atom| in_h(a, &s);
    let hm = |m: &Matrix| algebra::map_matrix(m, h);
    let hv = |v: &[Atom]| algebra::map_vector(v, h);
    let mut f = RustFile::new(
        "Dimensional equations of motion in inertial coordinates q = (x, y, theta, phi).",
    );
    f.append_raw("use crate::params::{Physical, Rolling};\n");
    f.append_raw(
        "/// M, B, W, W' q' and v1 at one state, evaluated together (the trig functions once).\n\
         #[derive(Clone, Copy, Debug)]\npub struct Terms {\npub mass_matrix: [[f64; 4]; 4],\npub velocity_terms: [f64; 4],\n    \
         pub constraint_rows: [[f64; 4]; 2],\npub constraint_drift: [f64; 2],\npub forward_speed: f64,\n}\n",
    );
    f.append_raw(
        "/// cos and sin of the state's angles theta and phi: computed once per state and shared by\n\
         /// the functions that take them (they are the only way the angles enter the model).\n\
         #[derive(Clone, Copy, Debug)]\npub struct Angles {\npub ctheta: f64,\npub stheta: f64,\npub cphi: f64,\npub sphi: f64,\n}\n\
         impl Angles {\n/// The angles of q = (x, y, theta, phi).\npub fn of(q: &[f64; 4]) -> Self {\n\
         let (stheta, ctheta) = crate::model::sin_cos(q[2]);\nlet (sphi, cphi) = crate::model::sin_cos(q[3]);\n\
         Angles { ctheta, stheta, cphi, sphi }\n}\n}\n",
    );
    let q_args = "q: &[f64; 4], p: &Physical";
    let qqd_args = "q: &[f64; 4], qd: &[f64; 4], p: &Physical";
    let both = format!("{PHYSICAL}\n{H}\n{Q}\n{QD}");
    f.append_computed(
        "Kinetic energy T(q, q') of eq (6), J.\n\nT = 1/2 sum_i (m_i |c_i'|^2 + J_i omega_i^2), omega_1 = theta', omega_2 = theta' + phi'; h_i = l_i - b_i.",
        "kinetic_energy", qqd_args, "f64", &both, &[h(&mech.kinetic_energy)], |o| o[0].clone());
    let flat = |m: &Matrix| hm(m).into_iter().flatten().collect::<Vec<_>>();
    let mut all = flat(&mech.mass_matrix);
    all.extend(hv(&mech.velocity_terms));
    all.extend(flat(&mech.constraint_rows));
    all.extend(hv(&mech.constraint_drift));
    all.push(h(&mech.forward_speed));
    f.append_computed(
        "The terms of eqs (7)-(9) at one state (its angles given by their cos and sin), evaluated together (common subexpressions once):\n\n- M(q), eqs (6)-(8): M_ij = d^2 T / dq'_i dq'_j, rows/columns (x, y, theta, phi);\n- B(q, q'), eq (7), from Euler-Lagrange: B_i = sum_j d(dT/dq'_i)/dq_j q'_j - dT/dq_i;\n- W(q) = [w_1 w_2]^T, eqs (3)-(4): the skid velocities sigma_i = p_i' . e_i_perp = w_i(q) . q';\n- W'(q, q') q', eq (9): sum_j d(W q')/dq_j q'_j;\n- the rear-axle forward speed v1 = p_1' . e_1, m/s.\n\nSI units; h_i = l_i - b_i.",
        "constrained_terms_at", "angles: &Angles, qd: &[f64; 4], p: &Physical", "Terms",
        &format!("{PHYSICAL}\n{H}\n{ANGLES}\n{QD}"), &all,
        |o| format!(
            "Terms {{ mass_matrix: {}, velocity_terms: {}, constraint_rows: {}, constraint_drift: {}, forward_speed: {} }}",
            emit::matrix_of(&o[..16], 4),
            emit::vector_of(&o[16..20]),
            emit::matrix_of(&o[20..28], 4),
            emit::vector_of(&o[28..30]),
            o[30]
        ));
    f.append_fn(
        "As [`constrained_terms_at`], with the angles' cos and sin computed from q.",
        "constrained_terms",
        qqd_args,
        "Terms",
        "",
        "constrained_terms_at(&Angles::of(q), qd, p)",
    );
    for (name, what, args, ret) in [
        ("mass_matrix", "M(q)", q_args, "[[f64; 4]; 4]"),
        ("velocity_terms", "B(q, q')", qqd_args, "[f64; 4]"),
        ("constraint_rows", "W(q)", q_args, "[[f64; 4]; 2]"),
        ("constraint_drift", "W'(q, q') q'", qqd_args, "[f64; 2]"),
        ("forward_speed", "v1 = p_1' . e_1", qqd_args, "f64"),
    ] {
        let qd = if args == q_args { "&[0.0; 4]" } else { "qd" };
        f.append_fn(
            &format!("{what} alone: the `{name}` of [`constrained_terms`]."),
            name,
            args,
            ret,
            "",
            &format!("constrained_terms(q, {qd}, p).{name}"),
        );
    }
    f.append_computed(
        "The rolling resistance's damping matrix D(q) = d^2 R / dq'^2 at one state's angles (R the Rayleigh\n\
         function 1/2 sum_i k_i (u_i^2 + d_i^2 omega_i^2), u_i = p_i' . e_i, omega_1 = theta',\n\
         omega_2 = theta' + phi'): the generalised force -D q' joins eq (7), and q'^T D q' = 2R is the\n\
         dissipated power, W. SI units; h_i = l_i - b_i.",
        "damping_matrix_at",
        "angles: &Angles, p: &Physical, r: &Rolling",
        "[[f64; 4]; 4]",
        &format!("{PHYSICAL}\n{H}\n{ANGLES}\n{ROLLING}"),
        &flat(&mech.damping_matrix),
        |o| emit::matrix_of(o, 4),
    );
    let (a, r) = (hm(&normals.matrix), hv(&normals.rhs));
    f.append_computed(
        "The normal-force balance of eq (28) at theta = 0: A N = rhs for N = (N1a, N1b, N2), N.\n\n\
         Rows: vertical forces; moments about p1 across link 1 (y) and along it (x), with the rear \
         wheels at p1 +- d e1_perp, the front axle at p2 and the masses at c1, c2; d = half the rear \
         track (m), g gravity (m/s^2).",
        "normal_force_system",
        "cphi: f64, sphi: f64, p: &Physical, d: f64, g: f64",
        "([[f64; 3]; 3], [f64; 3])",
        &format!("{PHYSICAL}\n{H}"),
        &a.iter().flatten().chain(&r).cloned().collect::<Vec<_>>(),
        |o| format!("({}, {})", emit::matrix_of(&o[..9], 3), emit::vector_of(&o[9..])),
    );
    // the text in l_i, b_i as the paper prints (29), each entry factored
    let shown = |x: &Atom| readable(&factor_for_display(x));
    let join = |v: &[Atom], sep: &str| v.iter().map(shown).collect::<Vec<_>>().join(sep);
    let rows: Vec<String> = normals
        .matrix
        .iter()
        .map(|row| format!("[{}]", join(row, ", ")))
        .collect();
    f.append_raw(&format!(
        "/// `normal_force_system` as plain text: the matrix A, rows separated by `;`.\npub const NORMAL_FORCE_MATRIX_TEXT: &str = {:?};\n",
        rows.join("; ")
    ));
    f.append_raw(&format!(
        "/// `normal_force_system` as plain text: the right-hand side.\npub const NORMAL_FORCE_RHS_TEXT: &str = {:?};\n",
        format!("[{}]", join(&normals.rhs, "; "))
    ));
    f.finish()
}

/// Plain text with the trig symbols spelled out (cos(phi), sin(phi)), for reports.
fn readable(a: &Atom) -> String {
    let rename = |n: &str| match n {
        "cphi" => "cos(phi)".to_string(),
        "sphi" => "sin(phi)".to_string(),
        "ctheta" => "cos(theta)".to_string(),
        "stheta" => "sin(theta)".to_string(),
        other => other.to_string(),
    };
    Display {
        dialect: Dialect::Plain,
        rename: &rename,
        long_factor: None,
    }
    .render(a)
}

pub(crate) fn emit_reduced(red: &reduction::Reduction, doc: &mut ClosedForms) -> String {
    let mut f = RustFile::new(
        "Nondimensional body-frame model (theta = 0) and the reduced ODE v' = F(v, phi, phi', phi'').",
    );
    f.append_raw("use crate::params::{Nondimensional, Resistance};\n");
    let phi_args = "phi: f64, p: &Nondimensional";
    let pre = format!("{NONDIM}\n{PHI}");
    let flat = |m: &Matrix| m.iter().flatten().cloned().collect::<Vec<_>>();
    f.append_computed(
        "Body-frame inertia matrix M_b(phi) = M(theta = 0) of eq (12), nondimensional (eq 10).",
        "body_mass_matrix",
        phi_args,
        "[[f64; 4]; 4]",
        &pre,
        &flat(&red.body_mass_matrix),
        |o| emit::matrix_of(o, 4),
    );
    f.append_computed(
        "Body-frame velocity terms B_b(phi, v_b) = M_b R'(0) v_b + B(theta = 0, q' = v_b) of eq (12),\nv_b = (v_x, v_y, theta', phi'), nondimensional.",
        "body_velocity_terms", "phi: f64, vb: &[f64; 4], p: &Nondimensional", "[f64; 4]",
        &format!("{pre}\nlet [vx, vy, thetad, phid] = *vb;"), &red.body_velocity_terms, emit::vector_of);
    f.append_computed(
        "Body-frame constraint rows W_b(phi) = W(theta = 0) of eq (12); the skid velocities are sigma = W_b v_b.",
        "body_constraint_rows", phi_args, "[[f64; 4]; 2]", &pre, &flat(&red.body_constraint_rows),
        |o| emit::matrix_of(o, 4));
    let s_matrix: Vec<Atom> = (0..4)
        .flat_map(|i| [red.w_u[i].clone(), red.w_v[i].clone()])
        .collect();
    f.append_computed(
        "S(phi) = [w_u w_v] of eq (13): v_b = S (u, v)^T spans the body velocities that satisfy the constraints.\nw_v: null vector of W_b with phi' = 0; w_u: orthogonal to W_b's rows and to w_v, phi' component g = |w_v|^2.",
        "null_space", phi_args, "[[f64; 2]; 4]", &pre, &s_matrix, |o| emit::matrix_of(o, 2));
    f.append_computed(
        &format!("g(phi) = phi'/u of eq (14): g = {}.", readable(&red.g)),
        "g",
        phi_args,
        "f64",
        &pre,
        std::slice::from_ref(&red.g),
        |o| o[0].clone(),
    );
    // the zeros of g and of w_v^T M_b w_v are the singular angles of F (asymptotics::exact)
    let pair = red.phi_pair;
    for (name, what, value) in [
        ("g_cos_quadratic", "g(phi) of eq (14)", &red.g),
        (
            "inertia_cos_quadratic",
            "w_v^T M_b w_v, the denominator of F (eq 16),",
            &red.inertia,
        ),
    ] {
        f.append_computed(
            &format!("(a, b, d) with {what} = a cos^2 phi + b cos phi + d."),
            name,
            "p: &Nondimensional",
            "[f64; 3]",
            NONDIM,
            &reduction::cos_quadratic(value, pair),
            emit::vector_of,
        );
    }
    // one generic body for f64 and Complex64 angles (the mean acceleration at complex amplitude,
    // asymptotics::exact); factored, so that the evaluator sees the shared denominators g and
    // w_v^T M_b w_v
    let angle = ["cphi", "sphi"];
    f.append_computed_generic(
        "(f1, f2, f3) of eq (16) at an angle given by its cos and sin, real or complex.",
        "f_coefficients_at",
        "cphi: T, sphi: T, p: &Nondimensional",
        "[T; 3]",
        NONDIM,
        &red.f123.clone().map(|f| factor_for_display(&f)),
        &angle,
        emit::vector_of,
    );
    f.append_fn(
        "(f1, f2, f3)(phi) of eq (16): F = f1 phi'' + f2 phi'^2 + f3 phi' v, with v the velocity\ncoordinate of eq (13) along w_v. Nondimensional (eq 10); the closed forms are in closed_forms.md.",
        "f_coefficients",
        phi_args,
        "[f64; 3]",
        PHI,
        "f_coefficients_at(cphi, sphi, p)",
    );
    for (k, what) in ["phi''", "phi'^2", "phi' v"].iter().enumerate() {
        f.append_fn(
            &format!(
                "f{}(phi) of eq (16): the coefficient of {what} in F.",
                k + 1
            ),
            &format!("f{}", k + 1),
            phi_args,
            "f64",
            "",
            &format!("f_coefficients(phi, p)[{k}]"),
        );
    }
    f.append_fn(
        "F(v, phi, phi', phi'') of eq (16): v' = F, with v the velocity coordinate of eq (13) along w_v.\nAll quantities nondimensional (eq 10), time in units of 1/omega.",
        "reduced_f", "v: f64, phi: f64, phid: f64, phidd: f64, p: &Nondimensional", "f64", "",
        "let [f1, f2, f3] = f_coefficients(phi, p);\nf1 * phidd + f2 * phid * phid + f3 * phid * v");
    f.append_computed_generic(
        "(c, e) of the rolling drag at an angle given by its cos and sin, real or complex:\n\
         v' = F - c(phi) v + e(phi) phi', c = w_v^T D_b w_v / (w_v^T M_b w_v) >= 0,\n\
         e = -w_v^T D_b w_u / (g w_v^T M_b w_v).",
        "rolling_coefficients_at",
        "cphi: T, sphi: T, p: &Nondimensional, r: &Resistance",
        "[T; 2]",
        &format!("{NONDIM}\n{RESISTANCE}"),
        &red.rolling.clone().map(|f| factor_for_display(&f)),
        &angle,
        emit::vector_of,
    );
    f.append_fn(
        "(c, e)(phi) of the rolling drag: v' = F - c v + e phi' (nondimensional; closed forms in\nclosed_forms.md).",
        "rolling_coefficients",
        "phi: f64, p: &Nondimensional, r: &Resistance",
        "[f64; 2]",
        PHI,
        "rolling_coefficients_at(cphi, sphi, p, r)",
    );
    f.append_computed(
        "Rear-axle forward speed v1 = p_1' . e_1 in units of l1 omega, from (phi, u, v) of eq (13).",
        "forward_speed_uv", "phi: f64, u: f64, v: f64, p: &Nondimensional", "f64", &pre,
        std::slice::from_ref(&red.forward_speed_uv), |o| o[0].clone());
    // v1 = c_u u + c_v v: the exact averaged dynamics need c_v (asymptotics::exact)
    let per_v = simplify(&red.forward_speed_uv.derivative(red.v));
    assert!(
        simplify(&(per_v.derivative(red.v))).is_zero()
            && simplify(&per_v.derivative(red.u)).is_zero(),
        "v1 is not linear in (u, v)"
    );
    f.append_computed_generic(
        "c_v = dv1/dv at an angle given by its cos and sin, real or complex: v1 = c_u(phi) u + c_v(phi) v is\nlinear in (u, v) (eq 13).",
        "forward_speed_per_v_at",
        "cphi: T, sphi: T, p: &Nondimensional",
        "T",
        NONDIM,
        std::slice::from_ref(&per_v),
        &angle,
        |o| o[0].clone(),
    );
    // v1 = (c_u/g) phi' + c_v v along the exact steady motion (asymptotics::steady)
    let per_u_over_g = simplify(&(red.forward_speed_uv.derivative(red.u) / &red.g));
    f.append_computed_generic(
        "c_u/g at an angle given by its cos and sin, real or complex: on the constraint,\n\
         v1 = (c_u/g) phi' + c_v v (eq 13).",
        "forward_speed_per_phid_at",
        "cphi: T, sphi: T, p: &Nondimensional",
        "T",
        NONDIM,
        std::slice::from_ref(&factor_for_display(&per_u_over_g)),
        &angle,
        |o| o[0].clone(),
    );
    f.append_fn(
        "c_v(phi) = dv1/dv of [`forward_speed_per_v_at`] at a real angle.",
        "forward_speed_per_v",
        phi_args,
        "f64",
        PHI,
        "forward_speed_per_v_at(cphi, sphi, p)",
    );

    doc.heading(2, "Reduction (eqs 13-16)");
    for (column, (name, w)) in [("w_u", &red.w_u), ("w_v", &red.w_v)]
        .into_iter()
        .enumerate()
    {
        let entries: Vec<Atom> = w.iter().map(factor_for_display).collect();
        doc.vector(
            &format!("\\mathbf{{{name}}}"),
            &entries,
            &format!("null_space column={column}"),
        );
    }
    doc.equation("g(\\phi)", &red.g, "g");
    doc.paragraph("$F = f_1(\\phi)\\,\\ddot\\phi + f_2(\\phi)\\,\\dot\\phi^2 + f_3(\\phi)\\,\\dot\\phi\\, v$ (eq 16), with");
    for (k, fk) in red.f123.iter().enumerate() {
        doc.equation(
            &format!("f_{}(\\phi)", k + 1),
            &factor_for_display(fk),
            &format!("f{}", k + 1),
        );
    }
    doc.heading(2, "Rolling resistance");
    doc.paragraph(
        "Rayleigh function $R = \\tfrac12 \\sum_i k_i (u_i^2 + d_i^2 \\omega_i^2)$, $u_i = \\dot p_i \\cdot e_i$, \
         $\\omega_1 = \\dot\\theta$, $\\omega_2 = \\dot\\theta + \\dot\\phi$; nondimensional \
         $\\rho_i = k_i/(m_1 \\omega)$, $\\delta_i = d_i/l_1$. The reduced equation becomes \
         $\\dot v = F - c(\\phi)\\, v + e(\\phi)\\, \\dot\\phi$, with",
    );
    for (k, (name, label)) in [("c(\\phi)", "rolling_c"), ("e(\\phi)", "rolling_e")]
        .into_iter()
        .enumerate()
    {
        doc.equation(name, &factor_for_display(&red.rolling[k]), label);
    }
    f.finish()
}
