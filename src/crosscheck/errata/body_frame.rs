//! Errata entries for the body-frame equations of Section 3.1, eqs (12)-(17).
//!
//! Takes the generated body-frame model (`generated/reduced.rs`) and the printed formulas below;
//! gives one [`Entry`] per equation. The independent path for eq (12) rebuilds the body-frame
//! terms numerically from the inertial model at a heading theta != 0,
//! M_b = R^T M R and B_b = R^T (M R' v_b + B) (the definitions printed in eq 12), so it does not
//! use the symbolic reduction. The other entries evaluate the printed claims on the generated
//! functions at seeded pseudo-random states.

use super::verdict::{Entry, RELATIVE_TOLERANCE, relative_difference, sample_points, verdict};
use crate::crosscheck::Sequence;
use crate::model::{dynamics, reduced};
use crate::params::Nondimensional;

/// States at which the body-frame claims are evaluated (a fixed pseudo-random sequence).
const STATES: usize = 200;

/// Eq (12) as printed: B_b = B(theta = 0) + the column printed after it, with delta_i = 1 - beta_i.
pub fn printed_body_velocity_terms(phi: f64, vb: &[f64; 4], p: &Nondimensional) -> [f64; 4] {
    body_velocity_terms_with(phi, vb, p, 1.0 - p.beta2)
}

/// The printed form of eq (12)'s B_b with `d2` in place of delta2 (to test a reading of it).
fn body_velocity_terms_with(phi: f64, vb: &[f64; 4], p: &Nondimensional, d2: f64) -> [f64; 4] {
    let b = dynamics::velocity_terms(&[0.0, 0.0, 0.0, phi], vb, &p.to_physical_unit());
    let [vx, vy, thd, _] = *vb;
    let d1 = 1.0 - p.beta1;
    let (s, c) = phi.sin_cos();
    let k = p.kappa;
    [
        b[0] - (1.0 + k) * thd * vy,
        b[1] + (1.0 + k) * thd * vx,
        b[2] + k * thd * (vx * (d1 - d2 * c) - vy * d2 * s),
        b[3] - k * thd * d2 * (vx * c + vy * s),
    ]
}

/// Eqs (13), (14) as printed: (w_u, w_v) and g.
pub fn printed_null_space(phi: f64, p: &Nondimensional) -> ([f64; 4], [f64; 4], f64) {
    let (s, c) = phi.sin_cos();
    let (a, b1) = (p.alpha, p.beta1);
    let g = (a - c).powi(2) + (1.0 + b1 * b1) * s * s;
    let w_v = [c - a, b1 * s, s, 0.0];
    let w_u = [-a * s * (1.0 + b1 * b1), -a * b1 * (a - c), -a * (a - c), g];
    (w_u, w_v, g)
}

/// The body-frame terms rebuilt from the inertial model at heading `theta`:
/// M_b = R^T M R, B_b = R^T (M R' v_b + B) with q' = R v_b (eq 11, 12).
pub fn numeric_body_terms(
    theta: f64,
    phi: f64,
    vb: &[f64; 4],
    p: &Nondimensional,
) -> ([[f64; 4]; 4], [f64; 4]) {
    let phys = p.to_physical_unit();
    let (s, c) = theta.sin_cos();
    let r = nalgebra::Matrix4::new(
        c, -s, 0.0, 0.0, s, c, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0,
    );
    let r_dot = vb[2]
        * nalgebra::Matrix4::new(
            -s, -c, 0.0, 0.0, c, -s, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
        );
    let v = nalgebra::Vector4::from(*vb);
    let qd = r * v;
    let q = [0.3, -0.2, theta, phi];
    let m = nalgebra::Matrix4::from_fn(|i, j| dynamics::mass_matrix(&q, &phys)[i][j]);
    let b = nalgebra::Vector4::from(dynamics::velocity_terms(
        &q,
        &[qd[0], qd[1], qd[2], qd[3]],
        &phys,
    ));
    let mb = r.transpose() * m * r;
    let bb = r.transpose() * (m * r_dot * v + b);
    (
        std::array::from_fn(|i| std::array::from_fn(|j| mb[(i, j)])),
        [bb[0], bb[1], bb[2], bb[3]],
    )
}

/// A random state (phi, v_b) and heading for the checks.
fn random_state(seq: &mut Sequence) -> (f64, f64, [f64; 4]) {
    let phi = seq.next(-3.0, 3.0);
    let theta = seq.next(-3.0, 3.0);
    let vb = [
        seq.next(-1.0, 1.0),
        seq.next(-1.0, 1.0),
        seq.next(-2.0, 2.0),
        seq.next(-2.0, 2.0),
    ];
    (theta, phi, vb)
}

fn max_scaled_gap(a: &[f64], b: &[f64]) -> f64 {
    let scale = a.iter().chain(b).fold(1e-300f64, |m, x| m.max(x.abs()));
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
        / scale
}

fn eq12_entry() -> Entry {
    let mut seq = Sequence(12);
    let names = ["B_b,1 (x)", "B_b,2 (y)", "B_b,3 (theta)", "B_b,4 (phi)"];
    let mut printed_gap = [0.0f64; 4];
    // delta2 read as h2/l1 = alpha (1 - beta2), the nondimensional h2
    let mut reread_gap = 0.0f64;
    let (mut derived_numeric, mut mass_gap, mut rows_gap) = (0.0f64, 0.0f64, 0.0f64);
    for p in sample_points() {
        for _ in 0..STATES / 3 {
            let (theta, phi, vb) = random_state(&mut seq);
            let (mb_num, bb_num) = numeric_body_terms(theta, phi, &vb, &p);
            let derived = reduced::body_velocity_terms(phi, &vb, &p);
            let printed = printed_body_velocity_terms(phi, &vb, &p);
            derived_numeric = derived_numeric.max(max_scaled_gap(&derived, &bb_num));
            for k in 0..4 {
                printed_gap[k] = printed_gap[k].max(relative_difference(printed[k], derived[k]));
            }
            let reread = body_velocity_terms_with(phi, &vb, &p, p.alpha * (1.0 - p.beta2));
            reread_gap = reread_gap.max(max_scaled_gap(&reread, &derived));
            // M_b = M(theta = 0) and W_b = W(theta = 0) as printed
            let q0 = [0.0, 0.0, 0.0, phi];
            let phys = p.to_physical_unit();
            let m0 = dynamics::mass_matrix(&q0, &phys);
            let mb = reduced::body_mass_matrix(phi, &p);
            for i in 0..4 {
                mass_gap = mass_gap.max(max_scaled_gap(&m0[i], &mb[i]));
                mass_gap = mass_gap.max(max_scaled_gap(&mb_num[i], &mb[i]));
            }
            let w0 = dynamics::constraint_rows(&q0, &phys);
            let wb = reduced::body_constraint_rows(phi, &p);
            for i in 0..2 {
                rows_gap = rows_gap.max(max_scaled_gap(&w0[i], &wb[i]));
            }
        }
    }
    let differing: Vec<String> = (0..4)
        .filter(|&k| printed_gap[k] > RELATIVE_TOLERANCE)
        .map(|k| format!("{} (up to {:.1e} relative)", names[k], printed_gap[k]))
        .collect();
    let backs = derived_numeric < RELATIVE_TOLERANCE
        && mass_gap < RELATIVE_TOLERANCE
        && rows_gap < RELATIVE_TOLERANCE;
    Entry {
        id: "eq12",
        status: verdict(differing.is_empty(), backs, !differing.is_empty()),
        printed: "(12): M_b = M(theta = 0), W_b = W(theta = 0), B_b = B(theta = 0) + [-(1 + kappa) theta' v_y; (1 + kappa) theta' v_x; kappa theta' (v_x (delta1 - delta2 cos phi) - v_y delta2 sin phi); -kappa theta' delta2 (v_x cos phi + v_y sin phi)], delta_i = 1 - beta_i".into(),
        derived: "generated/reduced.rs `body_mass_matrix`, `body_velocity_terms`, `body_constraint_rows` (M_b R'(0) v_b + B(theta = 0))".into(),
        evidence: format!(
            "at {} states of {} vehicles: R^T M R and R^T (M R' v_b + B) rebuilt from the inertial model at theta != 0 equal the derived M_b, B_b to {:.1e} and {derived_numeric:.1e} of their scale, W(theta = 0) equals W_b to {rows_gap:.1e}, and M(theta = 0) equals M_b (tolerance {RELATIVE_TOLERANCE:.0e}). Printed B_b entries that differ from the derived ones: {}",
            3 * (STATES / 3),
            sample_points().len(),
            mass_gap,
            if differing.is_empty() {
                "none".to_string()
            } else {
                format!(
                    "{}; with delta2 read as alpha (1 - beta2) (the nondimensional h2) the printed B_b and the derived one differ by {reread_gap:.1e} of their scale, so {}",
                    differing.join(", "),
                    if reread_gap < RELATIVE_TOLERANCE {
                        "the printed column lacks that factor alpha"
                    } else {
                        "that reading does not explain the difference"
                    }
                )
            }
        ),
    }
}

/// Eq (13) and the claims under it, eq (14) and eq (15)'s statement about tau.
fn null_space_entries() -> Vec<Entry> {
    let mut seq = Sequence(13);
    let (mut w_gap, mut g_gap, mut orthogonal, mut in_kernel, mut tau_row) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut count = 0;
    for p in sample_points() {
        for _ in 0..STATES / 3 {
            let phi = seq.next(-3.0, 3.0);
            let s = reduced::null_space(phi, &p);
            let (w_u, w_v): ([f64; 4], [f64; 4]) = (
                std::array::from_fn(|i| s[i][0]),
                std::array::from_fn(|i| s[i][1]),
            );
            let (pu, pv, pg) = printed_null_space(phi, &p);
            w_gap = w_gap
                .max(max_scaled_gap(&w_u, &pu))
                .max(max_scaled_gap(&w_v, &pv));
            g_gap = g_gap.max(relative_difference(reduced::g(phi, &p), pg));
            let dot = |a: &[f64; 4], b: &[f64; 4]| (0..4).map(|i| a[i] * b[i]).sum::<f64>();
            let norm = |a: &[f64; 4]| dot(a, a).sqrt();
            orthogonal = orthogonal.max(dot(&w_u, &w_v).abs() / (norm(&w_u) * norm(&w_v)));
            let wb = reduced::body_constraint_rows(phi, &p);
            for row in &wb {
                let scale = norm(row);
                in_kernel = in_kernel
                    .max(dot(row, &w_u).abs() / (scale * norm(&w_u)))
                    .max(dot(row, &w_v).abs() / (scale * norm(&w_v)));
            }
            // E = (0, 0, 0, 1): the second row of S^T E tau is w_v[3] tau
            tau_row = tau_row.max(w_v[3].abs() / norm(&w_v));
            count += 1;
        }
    }
    let tol = RELATIVE_TOLERANCE;
    let holds = |x: f64| x < tol;
    vec![
        Entry {
            id: "eq13",
            status: verdict(holds(w_gap), holds(orthogonal) && holds(in_kernel), !holds(w_gap)),
            printed: "(13): w_v = (cos phi - alpha, beta1 sin phi, sin phi, 0), w_u = (-alpha sin phi (1 + beta1^2), -alpha beta1 (alpha - cos phi), -alpha (alpha - cos phi), (alpha - cos phi)^2 + (1 + beta1^2) sin^2 phi); w_u . w_v = 0, W_b w_u = W_b w_v = 0".into(),
            derived: "generated/reduced.rs `null_space` (null vectors of W_b by cross products)".into(),
            evidence: format!(
                "at {count} angles and {} vehicles: printed and derived w_u, w_v differ by at most {w_gap:.1e} of their scale; |w_u . w_v| / (|w_u| |w_v|) <= {orthogonal:.1e}; |W_b w| / (|W_b row| |w|) <= {in_kernel:.1e} (tolerance {tol:.0e})",
                sample_points().len()
            ),
        },
        Entry {
            id: "eq14",
            status: verdict(holds(g_gap), holds(in_kernel), !holds(g_gap)),
            printed: "(14): phi' = ((alpha - cos phi)^2 + sin^2 phi (1 + beta1^2)) u = g(phi) u".into(),
            derived: "generated/reduced.rs `g` (the phi' component of w_u)".into(),
            evidence: format!(
                "at {count} angles: printed and derived g differ by at most {g_gap:.1e} relative; the derived w_u, whose phi' component is g, lies in the kernel of W_b to {in_kernel:.1e} (tolerance {tol:.0e})"
            ),
        },
        Entry {
            id: "eq15",
            status: verdict(holds(tau_row), holds(in_kernel), !holds(tau_row)),
            printed: "(15): S^T M_b S v_f' + S^T M_b S' v_f + S^T B_b = S^T E tau; tau does not appear in the second row".into(),
            derived: "the second row of S^T E is w_v . E = w_v[4] (E = (0, 0, 0, 1))".into(),
            evidence: format!(
                "at {count} angles: |w_v[4]| / |w_v| <= {tau_row:.1e} (tolerance {tol:.0e}): {}",
                if holds(tau_row) {
                    "tau drops out of the second row"
                } else {
                    "tau does NOT drop out of the second row"
                }
            ),
        },
    ]
}

/// Eqs (16) and (17) are claims about F itself, so they are evaluated on the derived F.
const DERIVED_F_NOTE: &str = " (evaluated on the derived F, which tests/reduced_f.rs checks against a path through the inertial DAE that does not use the body-frame algebra)";

/// Eq (16)'s structure (F linear in v and phi'', quadratic in phi') and eq (17)'s evenness,
/// from finite differences of the generated F (exact for polynomials of the stated degree).
fn structure_entries() -> Vec<Entry> {
    let mut seq = Sequence(16);
    let (mut v_curv, mut phidd_curv, mut phid_cubic, mut phid_quad) =
        (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let (mut even0, mut even_pi) = (0.0f64, 0.0f64);
    let mut count = 0;
    for p in sample_points() {
        for _ in 0..STATES / 3 {
            let (v, phi, phid, phidd) = (
                seq.next(-1.0, 1.0),
                seq.next(-3.0, 3.0),
                seq.next(-1.0, 1.0),
                seq.next(-1.0, 1.0),
            );
            // keep away from the kinematic singularity g(phi) = 0 of eq (14)
            if reduced::g(phi, &p) < 0.05 {
                continue;
            }
            let f = |v: f64, phi: f64, phid: f64, phidd: f64| {
                reduced::reduced_f(v, phi, phid, phidd, &p)
            };
            let f0 = f(v, phi, phid, phidd);
            let h = 0.5;
            let scale = [f0, f(v + h, phi, phid, phidd), f(v, phi, phid + h, phidd)]
                .iter()
                .fold(1e-300f64, |m, x| m.max(x.abs()));
            let second = |g: &dyn Fn(f64) -> f64| g(h) - 2.0 * g(0.0) + g(-h);
            let third = |g: &dyn Fn(f64) -> f64| g(2.0 * h) - 3.0 * g(h) + 3.0 * g(0.0) - g(-h);
            v_curv = v_curv.max(second(&|d| f(v + d, phi, phid, phidd)).abs() / scale);
            phidd_curv = phidd_curv.max(second(&|d| f(v, phi, phid, phidd + d)).abs() / scale);
            phid_cubic = phid_cubic.max(third(&|d| f(v, phi, phid + d, phidd)).abs() / scale);
            phid_quad = phid_quad.max(second(&|d| f(v, phi, phid + d, phidd)).abs() / scale);
            even0 = even0.max((f(v, -phi, -phid, -phidd) - f0).abs() / scale);
            let pi = std::f64::consts::PI;
            let mirrored = f(v, 2.0 * pi - phi, -phid, -phidd);
            even_pi = even_pi.max((mirrored - f0).abs() / scale);
            count += 1;
        }
    }
    // finite differences of an exact polynomial carry rounding of ~1e-15 of the scale
    let tol = RELATIVE_TOLERANCE;
    let structure_holds = v_curv < tol && phidd_curv < tol && phid_cubic < tol && phid_quad > tol;
    // these claims are about F itself: they are evaluated on the derived F, which
    // tests/reduced_f.rs checks against a path that does not use the body-frame algebra
    let derived_f_checked = true;
    vec![
        Entry {
            id: "eq16",
            status: verdict(structure_holds, derived_f_checked, !structure_holds),
            printed: "(16): v' = F(v, phi, phi', phi''), F quadratic in phi', linear in phi'' and v".into(),
            derived: "generated/reduced.rs `reduced_f`".into(),
            evidence: format!(
                "at {count} states (g(phi) >= 0.05): second differences in v and phi'' and the third difference in phi' are at most {v_curv:.1e}, {phidd_curv:.1e}, {phid_cubic:.1e} of F's scale, the second difference in phi' reaches {phid_quad:.1e} (tolerance {tol:.0e}): {}",
                if structure_holds {
                    "F is linear in v and phi'' and exactly quadratic in phi'"
                } else {
                    "the stated structure does not hold"
                }
            ) + DERIVED_F_NOTE,
        },
        Entry {
            id: "eq17",
            status: verdict(
                even0 < tol && even_pi < tol,
                derived_f_checked,
                even0 >= tol || even_pi >= tol,
            ),
            printed: "(17): F(v, phi, phi', phi'') = F(v, -phi, -phi', -phi''), and likewise about phi = pi".into(),
            derived: "generated/reduced.rs `reduced_f`".into(),
            evidence: format!(
                "at {count} states: |F(v, -phi, -phi', -phi'') - F| <= {even0:.1e} and |F(v, 2 pi - phi, -phi', -phi'') - F| <= {even_pi:.1e} of F's scale (tolerance {tol:.0e})"
            ) + DERIVED_F_NOTE,
        },
    ]
}

/// Entries eq12 ... eq17.
pub fn entries() -> Vec<Entry> {
    let mut out = vec![eq12_entry()];
    out.extend(null_space_entries());
    out.extend(structure_entries());
    out
}
