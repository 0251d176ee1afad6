//! The generator's fixture tests, in the manner of prost-build's: `derive/src/fixtures.rs` runs a
//! cart-pendulum through the generator's machinery and out through every emitter path, and the
//! build step writes the files (Symbolica runs only there). Each committed file in
//! `derive/fixtures/` must be what a fresh derivation emits (with the `derive` feature; on a
//! mismatch the fresh file is written there so that `git diff` shows the change), and each must
//! say what the model is:
//!
//! - the Rust (f64 bodies, a body generic over real and complex angles, the series emitter's
//!   `[FourierTerm; n]`) against the equations typed here by hand, and the series against the
//!   exact motion with its error shrinking at the predicted order;
//! - the LaTeX document and the `_LATEX` constant read back by the independent LaTeX reader of
//!   `tests/closed_forms_tex/` and compared with the Rust each `% eval:` comment names.

#[path = "closed_forms_tex/tex.rs"]
#[allow(dead_code)]
mod tex;

/// What the emitted fixture calls `crate::model`.
mod model {
    pub use twistcar::model::{Number, series};
}

#[allow(dead_code)]
mod fixture {
    include!("../derive/fixtures/cart_pendulum.rs");
}

use num_complex::Complex64;
use std::collections::HashMap;
use twistcar::model::series;

const FIXTURES: [&str; 3] = ["cart_pendulum.rs", "cart_pendulum.md", "cart_pendulum.tex"];

fn committed(name: &str) -> String {
    let path = format!("{}/derive/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(path).unwrap()
}

#[cfg(feature = "derive")]
#[test]
fn every_committed_fixture_is_what_the_generator_emits() {
    let mut stale = vec![];
    for name in FIXTURES {
        let fresh =
            std::fs::read_to_string(format!("{}/fixtures/{name}", env!("OUT_DIR"))).unwrap();
        if committed(name) != fresh {
            let path = format!("{}/derive/fixtures/{name}", env!("CARGO_MANIFEST_DIR"));
            std::fs::write(path, fresh).unwrap();
            stale.push(name);
        }
    }
    assert!(
        stale.is_empty(),
        "derive/fixtures/{stale:?} were stale and have been rewritten: review the diff"
    );
}

/// A point of the model: angle, angular velocity, cart mass, bob inertia.
#[derive(Clone, Copy)]
struct State {
    theta: f64,
    thetad: f64,
    kappa: f64,
    eta: f64,
}

const STATES: [State; 3] = [
    State {
        theta: 0.3,
        thetad: -1.2,
        kappa: 1.7,
        eta: 0.2,
    },
    State {
        theta: 2.9,
        thetad: 0.4,
        kappa: 0.3,
        eta: 1.5,
    },
    State {
        theta: -1.7,
        thetad: 2.5,
        kappa: 4.0,
        eta: 0.0,
    },
];

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-14 * (1.0 + b.abs())
}

/// The accelerations typed by hand: M (x'', theta'') = -dV/dq - B with
/// M = [[kappa + 1, cos], [cos, 1 + eta]], B = (-sin theta'^2, 0), -dV/dq = (0, -sin), in any
/// number type (Cramer's rule).
fn accelerations_by_hand(c: Complex64, s: Complex64, x: State) -> [Complex64; 2] {
    let (m11, m22) = (x.kappa + 1.0, 1.0 + x.eta);
    let rhs = [s * x.thetad * x.thetad, -s];
    let det = m11 * m22 - c * c;
    [
        (rhs[0] * m22 - c * rhs[1]) / det,
        (rhs[1] * m11 - c * rhs[0]) / det,
    ]
}

#[test]
fn the_f64_bodies_are_the_cart_pendulums_equations() {
    for x in STATES {
        let State {
            theta,
            thetad,
            kappa,
            eta,
        } = x;
        let (s, c) = theta.sin_cos();
        let m = fixture::mass_matrix(theta, thetad, kappa, eta);
        let b = fixture::velocity_terms(theta, thetad, kappa, eta);
        let force = fixture::generalized_force(theta, thetad, kappa, eta);
        let expected_m = [[kappa + 1.0, c], [c, 1.0 + eta]];
        for i in 0..2 {
            for j in 0..2 {
                assert!(close(m[i][j], expected_m[i][j]), "M[{i}][{j}] at {theta}");
            }
        }
        assert!(
            close(b[0], -s * thetad * thetad) && b[1] == 0.0,
            "B at {theta}"
        );
        assert!(force[0] == 0.0 && close(force[1], -s), "force at {theta}");
    }
}

#[test]
fn the_generic_body_is_the_accelerations_at_real_and_complex_angles() {
    for x in STATES {
        // real: the generic body in f64 against the hand formula
        let (s, c) = x.theta.sin_cos();
        let real = fixture::accelerations_at(c, s, x.thetad, x.kappa, x.eta);
        let want = accelerations_by_hand(c.into(), s.into(), x);
        for k in 0..2 {
            assert!(close(real[k], want[k].re), "a[{k}] at {}", x.theta);
        }
        // complex: the same body in Complex64 at theta + 0.4 i
        let z = Complex64::new(x.theta, 0.4);
        let complex = fixture::accelerations_at(z.cos(), z.sin(), x.thetad, x.kappa, x.eta);
        let want = accelerations_by_hand(z.cos(), z.sin(), x);
        for k in 0..2 {
            assert!(
                (complex[k] - want[k]).norm() <= 1e-14 * (1.0 + want[k].norm()),
                "a[{k}] at {z}"
            );
        }
    }
}

/// With theta = eps sin t prescribed and (kappa + 1) x' + cos theta theta' = 0 from rest at 0,
/// x = -sin(eps sin t) / (kappa + 1) exactly; the emitted eps x1 + eps^3 x3 leaves O(eps^5).
#[test]
fn the_series_emitter_gives_the_cart_motion_to_order_eps_cubed() {
    let kappa = 0.8;
    let (x1, x3) = (fixture::x1_terms(kappa), fixture::x3_terms(kappa));
    let worst = |eps: f64| {
        (0..200)
            .map(|k| {
                let t = 0.05 * k as f64;
                let exact = -(eps * t.sin()).sin() / (kappa + 1.0);
                let series = eps * series::eval(&x1, t) + eps.powi(3) * series::eval(&x3, t);
                (series - exact).abs()
            })
            .fold(0.0, f64::max)
    };
    let order = (worst(0.2) / worst(0.1)).log2();
    assert!((order - 5.0).abs() < 0.1, "error order {order}");
    // the integral of x1'^2, with its secular term, against Simpson's rule on x1' = -cos t/(1+kappa)
    let action = fixture::action_terms(kappa);
    let (t_end, n) = (7.3, 2000);
    let h = t_end / n as f64;
    let speed2 = |t: f64| (t.cos() / (kappa + 1.0)).powi(2);
    let simpson: f64 = (0..=n)
        .map(|i| {
            let w = if i == 0 || i == n {
                1.0
            } else if i % 2 == 1 {
                4.0
            } else {
                2.0
            };
            w * speed2(i as f64 * h)
        })
        .sum::<f64>()
        * h
        / 3.0;
    let emitted = series::eval(&action, t_end);
    assert!((emitted - simpson).abs() < 1e-11, "{emitted} vs {simpson}");
}

/// The fixture function a `% eval:` label names, at `x` and time `t`.
fn emitted(label: &str, x: State, t: f64) -> f64 {
    let mut words = label.split_whitespace();
    let name = words.next().unwrap();
    let mut index = HashMap::new();
    for w in words {
        let (k, v) = w.split_once('=').unwrap();
        index.insert(k, v.parse::<usize>().unwrap());
    }
    let State {
        theta,
        thetad,
        kappa,
        eta,
    } = x;
    let (s, c) = theta.sin_cos();
    match name {
        "mass_matrix" => {
            fixture::mass_matrix(theta, thetad, kappa, eta)[index["row"]][index["column"]]
        }
        "velocity_terms" => fixture::velocity_terms(theta, thetad, kappa, eta)[index["row"]],
        "accelerations" => fixture::accelerations_at(c, s, thetad, kappa, eta)[index["row"]],
        "x1_terms" => series::eval(&fixture::x1_terms(kappa), t),
        "x3_terms" => series::eval(&fixture::x3_terms(kappa), t),
        "action_terms" => series::eval(&fixture::action_terms(kappa), t),
        other => panic!("no fixture function `{other}`"),
    }
}

fn values(x: State, t: f64) -> HashMap<String, f64> {
    HashMap::from([
        ("theta".into(), x.theta),
        ("thetad".into(), x.thetad),
        ("kappa".into(), x.kappa),
        ("eta".into(), x.eta),
        ("t".into(), t),
    ])
}

#[test]
fn the_latex_fixture_reads_back_as_the_rust_fixture() {
    let document = committed("cart_pendulum.tex");
    let formulas = tex::tex_formulas(&document);
    assert_eq!(formulas.len(), document.matches("\\begin{align*}").count());
    assert_eq!(formulas.len(), 9, "every fixture formula");
    for f in &formulas {
        for (k, x) in STATES.into_iter().enumerate() {
            let t = 1.3 + k as f64;
            let read = tex::evaluate(&f.rhs, &values(x, t));
            let want = emitted(&f.eval, x, t);
            assert!(
                (read - want).abs() <= 1e-13 * (1.0 + want.abs()),
                "{} ({}): {read} vs {want}",
                f.lhs,
                f.eval
            );
        }
    }
    // the `_LATEX` constant (`coeffs --latex`'s form) is theta'' too
    let constant = tex::formula("", fixture::THETA_ACCELERATION_LATEX);
    for x in STATES {
        let read = tex::evaluate(&constant.rhs, &values(x, 0.0));
        let want = emitted("accelerations row=1", x, 0.0);
        assert!((read - want).abs() <= 1e-13 * (1.0 + want.abs()));
    }
}

/// The Markdown holds the same formulas as the LaTeX, one display each (a vector in one).
#[test]
fn the_markdown_fixture_has_a_display_for_each_call() {
    let markdown = committed("cart_pendulum.md");
    let displays = markdown.matches("$$\n").count() / 2;
    // M12, M22, B, q'', x1, x3, I2
    assert_eq!(displays, 7, "{markdown}");
    for lhs in [
        "M_{12} = \\cos\\theta",
        "\\ddot q = \\begin{pmatrix}",
        "I_2(t) = ",
    ] {
        assert!(markdown.contains(lhs), "`{lhs}` in the Markdown");
    }
}
