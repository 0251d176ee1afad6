//! `generated/closed_forms.tex` and `coeffs --latex` say what the emitted code computes: a
//! LaTeX reader written here (independent of the build step's renderer) parses every formula,
//! and its value at random vehicles, angles and times is compared with the emitted function
//! that the formula's `% eval:` comment names. A formula with one sign flipped must fail, so the
//! comparison can tell a wrong formula from a right one. If `pdflatex` is on the PATH the
//! document is also compiled (skipped, saying so, where it is not; `.ci/run` installs it).

#[path = "../common/mod.rs"]
mod common;
mod tex;

use std::collections::HashMap;
use tex::*;
use twistcar::model::{determinants as d, expansion as e, reduced as r};
use twistcar::params::{Nondimensional, Resistance};

/// A point at which to compare: a vehicle, its rolling resistance, an angle and a time.
struct Point {
    p: Nondimensional,
    resistance: Resistance,
    phi: f64,
    t: f64,
}

/// The emitted function a label names, at `x` with the label's substitution applied.
fn emitted(label: &str, x: &Point) -> f64 {
    let mut words = label.split_whitespace();
    let name = words.next().unwrap();
    let mut p = x.p;
    let (mut row, mut column, mut at_angle) = (None, None, None);
    for w in words {
        let (k, v) = w.split_once('=').unwrap();
        let value = match v.split_once('/') {
            Some((a, b)) => a.parse::<f64>().unwrap() / b.parse::<f64>().unwrap(),
            None if v == "pi" => std::f64::consts::PI,
            None => v.parse().unwrap(),
        };
        match k {
            "alpha" => p.alpha = value,
            "beta1" => p.beta1 = value,
            "beta2" => p.beta2 = value,
            "eta1" => p.eta1 = value,
            "eta2" => p.eta2 = value,
            "kappa" => p.kappa = value,
            "row" => row = Some(value as usize),
            "column" => column = Some(value as usize),
            "phi" => at_angle = Some(value),
            other => panic!("unknown substitution `{other}` in `{label}`"),
        }
    }
    let phi = at_angle.unwrap_or(x.phi);
    let fourier = |terms: &[twistcar::model::series::FourierTerm]| -> f64 {
        terms.iter().map(|term| term.eval(x.t)).sum()
    };
    match name {
        "null_space" => r::null_space(phi, &p)[row.unwrap()][column.unwrap()],
        "g" => r::g(phi, &p),
        "f1" => r::f1(phi, &p),
        "f2" => r::f2(phi, &p),
        "f3" => r::f3(phi, &p),
        "rolling_c" => r::rolling_coefficients(phi, &p, &x.resistance)[0],
        "rolling_e" => r::rolling_coefficients(phi, &p, &x.resistance)[1],
        "steady_v2_phi0_0" => e::steady_v2_phi0_0(&p, &x.resistance),
        "steady_v1_v2_phi0_0" => e::steady_v1_v2_phi0_0(&p, &x.resistance),
        "rolling_c'" => rolling_c_slope(phi, &p, &x.resistance),
        "steady_v2_phi0_pi" => e::steady_v2_phi0_pi(&p, &x.resistance),
        "steady_v1_v2_phi0_pi" => e::steady_v1_v2_phi0_pi(&p, &x.resistance),
        "a2_phi0_0" => e::a2_phi0_0(&p),
        "b2_phi0_0" => e::b2_phi0_0(&p),
        "a4_phi0_0" => e::a4_phi0_0(&p),
        "b4_phi0_0" => e::b4_phi0_0(&p),
        "d4_phi0_0" => e::d4_phi0_0(&p),
        "a6_phi0_0" => e::a6_phi0_0(&p),
        "v1_a2_phi0_0" => e::v1_a2_phi0_0(&p),
        "v1_a4_phi0_0" => e::v1_a4_phi0_0(&p),
        "v1_a6_phi0_0" => e::v1_a6_phi0_0(&p),
        "v2_terms_phi0_0" => fourier(&e::v2_terms_phi0_0(&p)),
        "v4_terms_phi0_0" => fourier(&e::v4_terms_phi0_0(&p)),
        "a2_phi0_pi" => e::a2_phi0_pi(&p),
        "b2_phi0_pi" => e::b2_phi0_pi(&p),
        "a4_phi0_pi" => e::a4_phi0_pi(&p),
        "b4_phi0_pi" => e::b4_phi0_pi(&p),
        "d4_phi0_pi" => e::d4_phi0_pi(&p),
        "a6_phi0_pi" => e::a6_phi0_pi(&p),
        "v1_a2_phi0_pi" => e::v1_a2_phi0_pi(&p),
        "v1_a4_phi0_pi" => e::v1_a4_phi0_pi(&p),
        "v1_a6_phi0_pi" => e::v1_a6_phi0_pi(&p),
        "v2_terms_phi0_pi" => fourier(&e::v2_terms_phi0_pi(&p)),
        "v4_terms_phi0_pi" => fourier(&e::v4_terms_phi0_pi(&p)),
        "det_a" => d::det_a(phi, &p),
        "det_a_4" => d::det_a_4(phi, &p),
        "det_a_5" => d::det_a_5(phi, &p),
        "det_a_6" => d::det_a_6(phi, &p),
        "det_a_45" => d::det_a_45(phi, &p),
        "det_a_46" => d::det_a_46(phi, &p),
        "det_a_56" => d::det_a_56(phi, &p),
        "det_a_456" => d::det_a_456(phi, &p),
        other => panic!("no emitted function `{other}`"),
    }
}

/// dc/dphi by the complex step: Im c(phi + i h) / h, exact to rounding for h = 1e-20.
fn rolling_c_slope(phi: f64, p: &Nondimensional, resistance: &Resistance) -> f64 {
    let h = 1e-20;
    let angle = num_complex::Complex64::new(phi, h);
    r::rolling_coefficients_at(angle.cos(), angle.sin(), p, resistance)[0].im / h
}

fn points() -> Vec<Point> {
    let mut rng = common::rng(23);
    (0..6)
        .map(|k| {
            use rand::Rng;
            Point {
                p: common::random_nondimensional(&mut rng),
                resistance: Resistance {
                    rho1: rng.random_range(0.1..2.0),
                    rho2: rng.random_range(0.1..2.0),
                    delta1: rng.random_range(0.1..0.6),
                    delta2: rng.random_range(0.1..0.6),
                },
                phi: rng.random_range(-3.0..3.0) + 0.1 * k as f64,
                t: rng.random_range(0.0..10.0),
            }
        })
        .collect()
}

fn values(x: &Point) -> HashMap<String, f64> {
    let p = &x.p;
    HashMap::from([
        ("alpha".into(), p.alpha),
        ("beta1".into(), p.beta1),
        ("beta2".into(), p.beta2),
        ("eta1".into(), p.eta1),
        ("eta2".into(), p.eta2),
        ("kappa".into(), p.kappa),
        ("rho1".into(), x.resistance.rho1),
        ("rho2".into(), x.resistance.rho2),
        ("delta1".into(), x.resistance.delta1),
        ("delta2".into(), x.resistance.delta2),
        ("phi".into(), x.phi),
        ("t".into(), x.t),
    ])
}

/// The largest relative difference between a formula and its function over the points. A
/// formula that reads as exactly 0 (c'(pi)) is compared absolutely: its function is evaluated at
/// the double nearest the angle, where it is of the order of the angle's rounding (1e-16).
fn worst(f: &Formula, rhs: &str) -> f64 {
    points()
        .iter()
        .map(|x| {
            let read = evaluate(rhs, &values(x));
            let want = emitted(&f.eval, x);
            let scale = if read == 0.0 {
                1.0
            } else {
                want.abs().max(1e-300)
            };
            (read - want).abs() / scale
        })
        .fold(0.0, f64::max)
}

fn committed_tex() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/generated/closed_forms.tex"
    ))
    .unwrap()
}

/// Whether a continuation line has a sign after its first where a line could break: outside
/// every `{..}` and `\\left..\\right`.
fn breakable(line: &str) -> bool {
    let body = line
        .trim_start_matches("&\\quad {}")
        .trim_end_matches(" \\\\");
    let (mut braces, mut delimiters) = (0, 0);
    for (i, c) in body.char_indices().skip(2) {
        match c {
            '{' => braces += 1,
            '}' => braces -= 1,
            '\\' if body[i..].starts_with("\\left") => delimiters += 1,
            '\\' if body[i..].starts_with("\\right") => delimiters -= 1,
            '+' | '-' if braces == 0 && delimiters == 0 && body[..i].ends_with(' ') => return true,
            _ => {}
        }
    }
    false
}

#[test]
fn every_formula_of_the_tex_evaluates_to_its_emitted_function() {
    let tex = committed_tex();
    let formulas = tex_formulas(&tex);
    assert_eq!(
        formulas.len(),
        tex.matches("\\begin{align*}").count(),
        "every formula has an eval comment"
    );
    assert!(formulas.len() > 60, "{} formulas", formulas.len());
    for f in &formulas {
        let err = worst(f, &f.rhs);
        // rounding only: the formulas are exact rationals evaluated two ways in f64
        assert!(
            err < 1e-9,
            "{} ({}): relative difference {err:e}",
            f.lhs,
            f.eval
        );
    }
    // continuation lines fit a column of a two-column page, unless nothing in them could
    // be broken (a fraction's head)
    for line in tex.lines().filter(|l| l.starts_with("&\\quad")) {
        assert!(
            line.len() <= 100 || !breakable(line),
            "line of {} characters: {line}",
            line.len()
        );
    }
}

#[test]
fn a_formula_with_one_sign_flipped_is_told_apart() {
    let tex = committed_tex();
    let formulas = tex_formulas(&tex);
    let mut flipped = 0;
    for f in formulas.iter().filter(|f| f.rhs.contains(" + ")) {
        let wrong = f.rhs.replacen(" + ", " - ", 1);
        assert!(
            worst(f, &wrong) > 1e-6,
            "{} with a sign flipped still agrees",
            f.lhs
        );
        flipped += 1;
    }
    assert!(flipped > 40, "{flipped} formulas tried");
}

#[test]
fn coeffs_latex_prints_each_coefficient_symbolically_and_at_the_vehicle() {
    for (phi0, about) in [("0", "phi0_0"), ("pi", "phi0_pi")] {
        let out =
            common::cli::twistcar(&["coeffs", "--preset", "robot", "--phi0", phi0, "--latex"]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        let json = common::cli::json(&["coeffs", "--preset", "robot", "--phi0", phi0, "--json"]);
        let robot = Nondimensional::from_values(
            Nondimensional::NAMES.map(|n| json["parameters"][n].as_f64().unwrap()),
        );
        let mut seen = vec![];
        for block in text.split("\\begin{aligned}\n").skip(1) {
            let body = block.split_once("\n\\end{aligned}").unwrap().0;
            let (symbolic, value) = body.rsplit_once(" \\\\\n={}& ").expect("a value line");
            let name = match symbolic.split_once(" ={}& ").unwrap().0 {
                "a_2" => "a2",
                "a_4" => "a4",
                "a_6" => "a6",
                "a_2^{(v_1)}" => "v1_a2",
                "a_4^{(v_1)}" => "v1_a4",
                "a_6^{(v_1)}" => "v1_a6",
                other => panic!("unexpected coefficient {other}"),
            };
            let f = formula(&format!("{name}_{about}"), symbolic);
            let x = Point {
                p: robot,
                resistance: Resistance::NONE,
                phi: 0.0,
                t: 0.0,
            };
            let symbolic_value = evaluate(&f.rhs, &values(&x));
            let printed: f64 = {
                let v = value.replace(" \\times 10^{", "e").replace('}', "");
                v.parse().unwrap()
            };
            let reported = json[name].as_f64().unwrap();
            assert!(
                (symbolic_value - reported).abs() <= 1e-12 * reported.abs(),
                "{name}: {symbolic_value} read from the LaTeX, {reported} reported"
            );
            assert!(
                (printed - reported).abs() <= 1e-9 * reported.abs(),
                "{name}: printed {printed}, reported {reported}"
            );
            // every line but an unbreakable head fits the column
            for line in symbolic.lines().skip(1) {
                assert!(line.len() <= 100 || !breakable(line), "{name}: {line}");
            }
            seen.push(name);
        }
        assert_eq!(seen, ["a2", "a4", "a6", "v1_a2", "v1_a4", "v1_a6"]);
    }
}

#[test]
fn the_tex_compiles_as_a_standalone_document() {
    let Ok(status) = std::process::Command::new("pdflatex")
        .arg("--version")
        .output()
    else {
        // .ci/run installs it and sets this: there the test must not skip
        assert!(
            std::env::var("TWISTCAR_REQUIRE_PDFLATEX").is_err(),
            "TWISTCAR_REQUIRE_PDFLATEX is set but pdflatex is not on the PATH"
        );
        eprintln!("skipped: pdflatex is not on the PATH (Debian: texlive-latex-base)");
        return;
    };
    assert!(status.status.success());
    let dir = common::cli::scratch_dir("closed_forms_tex");
    std::fs::write(dir.join("closed_forms.tex"), committed_tex()).unwrap();
    let out = std::process::Command::new("pdflatex")
        .args([
            "-interaction=nonstopmode",
            "-halt-on-error",
            "closed_forms.tex",
        ])
        .current_dir(&dir)
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "pdflatex failed:\n{log}");
    assert!(dir.join("closed_forms.pdf").exists());
}
