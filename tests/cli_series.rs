//! `coeffs`, `dets`, `errata`, `verify`, `meanacc` and `reversal`: the series commands' output contract.
mod common;
use common::cli::*;

#[test]
fn coeffs_json_reports_the_coefficients_under_their_names() {
    use twistcar::asymptotics::coefficients::Coefficients;
    use twistcar::params::Phi0;
    let p = robot_parameters();
    for (phi0, label) in [(Phi0::Zero, "0"), (Phi0::Pi, "pi")] {
        let mut args = vec!["coeffs"];
        args.extend(ROBOT);
        args.extend(["--phi0", label, "--json"]);
        let v = json(&args);
        let c = Coefficients::new(&p, phi0);
        for (key, expected) in [
            ("a2", c.a2),
            ("b2", c.b2),
            ("a4", c.a4),
            ("b4", c.b4),
            ("d4", c.d4),
            ("v1_a2", c.v1_a2),
            ("v1_a4", c.v1_a4),
            ("a6", c.a6),
            ("v1_a6", c.v1_a6),
        ] {
            assert_eq!(v[key].as_f64(), Some(expected), "{key} about {label}: {v}");
        }
    }
}

#[test]
fn presets_and_dimensional_flags_agree() {
    let by_preset = json(&["coeffs", "--preset", "robot", "--json"]);
    let by_flags = json(&[
        "coeffs",
        "--l1",
        "0.36",
        "--l2",
        "0.19",
        "--b1",
        "0.206",
        "--b2",
        "0.095",
        "--m1",
        "2.3",
        "--m2",
        "0.23",
        "--j1",
        "0.02484",
        "--j2",
        "0.000691916666666667",
        "--phi0",
        "pi",
        "--json",
    ]);
    let (a, b) = (
        by_preset["a2"].as_f64().unwrap(),
        by_flags["a2"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-9 * a.abs());
    // explicit flags override the preset
    let overridden = json(&["coeffs", "--preset", "robot", "--kappa", "0.3", "--json"]);
    assert_eq!(overridden["parameters"]["kappa"].as_f64(), Some(0.3));
    let landshark = json(&[
        "coeffs",
        "--preset",
        "landshark",
        "--alpha",
        "0.57",
        "--kappa",
        "1.8",
        "--phi0",
        "pi",
        "--json",
    ]);
    assert!(landshark["a2"].as_f64().unwrap() * landshark["a4"].as_f64().unwrap() < 0.0);
    for preset in ["robot-hybrid", "point-mass", "disc"] {
        json(&["coeffs", "--preset", preset, "--phi0", "0", "--json"]);
    }
}

/// Each minor under its name, against nalgebra's determinant of eq (31)'s A assembled from M
/// and W with the named rows and columns removed (not the closed forms `dets` prints).
#[test]
fn dets_json_gives_each_minor_under_its_name() {
    use twistcar::crosscheck::errata::numeric_minor;
    let mut args = vec!["dets"];
    args.extend(ROBOT);
    args.extend(["--phi", "0.4", "--json"]);
    let v = json(&args);
    let p = robot_parameters();
    assert_eq!(v["phi"].as_f64(), Some(0.4));
    for key in ["D", "D4", "D5", "D6", "D45", "D46", "D56", "D456"] {
        let removed: Vec<usize> = key[1..]
            .chars()
            .map(|c| c.to_digit(10).unwrap() as usize)
            .collect();
        let expected = numeric_minor(0.4, &p, &removed);
        let got = v[key].as_f64().unwrap();
        assert!(
            (got - expected).abs() <= 1e-9 * expected.abs(),
            "{key}: {got} vs {expected}"
        );
    }
}

/// `errata --json` is the report `twistcar figures` writes (`figures/errata.json`, which
/// tests/figures.rs compares with a fresh run), entry for entry.
#[test]
fn errata_json_is_the_committed_report() {
    let v = json(&["errata", "--json"]);
    let committed: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/figures/errata.json"))
            .unwrap(),
    )
    .unwrap();
    assert_eq!(v, committed);
}

#[test]
fn verify_ends_with_one_verdict_line() {
    let out = twistcar(&["verify", "--preset", "robot", "--phi0", "pi"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let last = text.lines().last().unwrap();
    assert!(
        last.starts_with("verdict: passed: every measured error slope is within 0.3")
            && last.ends_with("(16 slopes measured, 0 not resolved)"),
        "{last}"
    );
}

#[test]
fn verify_json_has_the_contract_keys_and_good_slopes() {
    let v = json(&["verify", "--preset", "robot", "--phi0", "pi", "--json"]);
    for key in ["eps", "abar", "series2", "series4", "err2", "err4"] {
        assert_eq!(v[key].as_array().unwrap().len(), 5, "{key}");
        assert_eq!(v["v1"][key].as_array().unwrap().len(), 5, "v1.{key}");
    }
    assert!(
        (v["slope2"].as_f64().unwrap() - 4.0).abs() < 0.3
            && (v["slope4"].as_f64().unwrap() - 6.0).abs() < 0.3
    );
    // orders 2, 4, 6, 8 against the exact formula and the simulation
    for c in [&v, &v["v1"]] {
        let orders = c["orders"].as_array().unwrap();
        assert_eq!(orders.len(), 4);
        for (o, order) in orders.iter().zip([2, 4, 6, 8]) {
            assert_eq!(o["order"], order);
            for key in ["slope_vs_exact", "slope_vs_simulation"] {
                let slope = o[key]
                    .as_f64()
                    .unwrap_or_else(|| panic!("order {order}: {key} null"));
                assert!(
                    (slope - (order + 2) as f64).abs() < 0.3,
                    "order {order}: {key} {slope}"
                );
            }
        }
    }
}

#[test]
fn meanacc_and_reversal_json_agree_with_independent_paths() {
    let landshark = [
        "--preset",
        "landshark",
        "--alpha",
        "0.57",
        "--kappa",
        "1.8",
        "--phi0",
        "pi",
    ];
    let m = json(
        &[
            &["meanacc"][..],
            &landshark,
            &[
                "--eps",
                "0.5,1.2",
                "--order",
                "6",
                "--simulate",
                "--velocity",
                "v",
                "--json",
            ],
        ]
        .concat(),
    );
    assert_eq!(m["velocity"], "v");
    assert_eq!(m["phi0_label"], "pi");
    assert_eq!(m["phi0"].as_f64(), Some(std::f64::consts::PI));
    let rows = m["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for row in rows {
        let exact = row["exact"].as_f64().unwrap();
        let simulated = row["simulated"].as_f64().unwrap();
        assert!((exact - simulated).abs() < 1e-8 * exact.abs(), "{row}");
        for order in ["2", "4", "6"] {
            assert!(row["series"][order].as_f64().is_some(), "{row}");
        }
    }
    // the Cauchy series to order 4 against the closed forms a2, a4 (an independent path)
    use twistcar::asymptotics::coefficients::Coefficients;
    use twistcar::asymptotics::{exact, reversal::Velocity};
    use twistcar::params::Phi0;
    let p = twistcar::scenarios::landshark(0.57, 1.8);
    let c = Coefficients::new(&p, Phi0::Pi);
    for row in rows {
        let eps = row["eps"].as_f64().unwrap();
        let closed = c.a2 * eps.powi(2) + c.a4 * eps.powi(4);
        let cauchy = row["series"]["4"].as_f64().unwrap();
        assert!((cauchy - closed).abs() < 1e-8 * closed.abs(), "{row}");
    }
    let r = json(
        &[
            &["reversal"][..],
            &landshark,
            &["--order", "8", "--velocity", "v", "--json"],
        ]
        .concat(),
    );
    let roots = r["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 1, "{r}");
    // the root is a sign change of the library's exact mean acceleration
    let root = roots[0].as_f64().unwrap();
    let at = |e: f64| {
        exact::mean_acceleration(&p, Phi0::Pi, e, Velocity::V)
            .unwrap()
            .value
    };
    assert!(at(root - 1e-6) * at(root + 1e-6) < 0.0, "root {root}");
    // the order-4 estimate is eq (25)'s eps0 with the closed forms
    let eps0 = r["estimates"]["4"].as_f64().unwrap();
    assert!(
        (eps0 - c.critical_amplitude().unwrap()).abs() < 1e-6 * eps0,
        "{r}"
    );
    for order in ["6", "8"] {
        assert!(r["estimates"][order].as_f64().is_some(), "{r}");
    }
    assert!(r["radius"].as_f64().unwrap() > roots[0].as_f64().unwrap());
    // the robot does not reverse: its truncated series have no positive root
    let robot = json(&["reversal", "--preset", "robot", "--json"]);
    assert!(robot["roots"].as_array().unwrap().is_empty());
    assert!(robot["estimates"]["4"].is_null());
    for (args, flag) in [
        (
            &["meanacc", "--preset", "robot", "--eps", "-1"][..],
            "--eps",
        ),
        (
            &["meanacc", "--preset", "robot", "--eps", "1", "--order", "5"][..],
            "--order",
        ),
        (
            &["reversal", "--preset", "robot", "--eps-max", "0"][..],
            "--eps-max",
        ),
        (
            &["coeffs", "--preset", "robot", "--order", "60"][..],
            "--order",
        ),
    ] {
        assert_refused(args, flag);
    }
}

#[test]
fn the_series_commands_echo_their_parameters_and_mark_amplitudes_past_the_radius() {
    let landshark = [
        "--preset",
        "landshark",
        "--alpha",
        "0.57",
        "--kappa",
        "1.8",
        "--phi0",
        "pi",
    ];
    let text = |command: &[&str]| {
        let r = twistcar(command);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        String::from_utf8_lossy(&r.stdout).into_owned()
    };
    let line = "alpha = 0.57, beta1 = 0, beta2 = 0, eta1 = 1, eta2 = 1, kappa = 1.8";
    for command in ["meanacc", "reversal", "verify"] {
        let mut args = vec![command];
        args.extend(landshark);
        if command == "meanacc" {
            args.extend(["--eps", "0.5,4"]);
        }
        if command == "verify" {
            args.extend(["--eps", "0.2,0.1"]);
        }
        assert!(
            text(&args).contains(line),
            "{command} does not echo its parameters"
        );
    }
    let mut args = vec!["dets", "--phi", "0.4"];
    args.extend(&landshark[..6]);
    assert!(text(&args).contains(&format!("eq (31) at phi = 0.4 rad; {line}")));
    args.push("--json");
    let d = json(&args);
    assert_eq!(
        (d["phi"].as_f64(), d["parameters"]["kappa"].as_f64()),
        (Some(0.4), Some(1.8))
    );
    // phi0 as a number beside its label in every series command's JSON
    for command in ["coeffs", "meanacc", "reversal", "verify"] {
        let mut args = vec![command];
        args.extend(landshark);
        args.extend(match command {
            "meanacc" => &["--eps", "0.5", "--json"][..],
            "verify" => &["--eps", "0.2,0.1", "--json"][..],
            _ => &["--json"][..],
        });
        let v = json(&args);
        assert_eq!(v["phi0"].as_f64(), Some(std::f64::consts::PI), "{command}");
        assert_eq!(v["phi0_label"], "pi", "{command}");
        assert_eq!(v["parameters"]["alpha"].as_f64(), Some(0.57), "{command}");
    }
    // the Landshark's series converge within 3.19 about pi: eps = 4 lies beyond, 0.5 within
    let mut args = vec!["meanacc"];
    args.extend(landshark);
    args.extend(["--eps", "0.5,4"]);
    let out = text(&args);
    let marked: Vec<&str> = out
        .lines()
        .filter(|l| l.contains("beyond the radius of convergence 3.19"))
        .collect();
    assert_eq!(marked.len(), 1, "{out}");
    assert!(marked[0].trim_start().starts_with("4 "), "{out}");
    args.push("--json");
    let m = json(&args);
    let beyond: Vec<bool> = m["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["beyond_radius"].as_bool().unwrap())
        .collect();
    assert_eq!(beyond, [false, true], "{m}");
}

/// `reversal`'s radius verdict names the radius to use, as its two estimates imply.
#[test]
fn the_radius_verdict_follows_the_two_estimates() {
    for (preset, phi0) in [("robot", "0"), ("robot", "pi")] {
        let r = json(&["reversal", "--preset", preset, "--phi0", phi0, "--json"]);
        let radius = r["radius"].as_f64().unwrap();
        let verdict = r["radius_verdict"].as_str().unwrap();
        match r["radius_ratio_test"].as_f64() {
            Some(ratio) if (ratio - radius).abs() <= 0.1 * radius => assert!(
                verdict.starts_with(&format!("the ratio test ({ratio:.6}) agrees")),
                "{verdict}"
            ),
            _ => assert!(
                verdict.starts_with(&format!("use {radius:.6}")),
                "{verdict}"
            ),
        }
    }
}

/// `coeffs --latex --only`: the blocks asked for, in the report's order, each ending in the
/// value `coeffs --json` gives; a name not in the list and `--only` without `--latex` refused,
/// naming what would do.
#[test]
fn coeffs_latex_only_prints_the_coefficients_asked_for() {
    let base = ["coeffs", "--preset", "robot", "--phi0", "pi", "--latex"];
    let out = twistcar(&[&base[..], &["--only", "v1_a2,a4"]].concat());
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8(out.stdout).unwrap();
    let blocks: Vec<&str> = text.split("\\begin{aligned}\n").skip(1).collect();
    assert_eq!(blocks.len(), 2, "{text}");
    assert!(
        blocks[0].starts_with("a_4 ={}& ") && blocks[1].starts_with("a_2^{(v_1)} ={}& "),
        "{text}"
    );
    let all = String::from_utf8(twistcar(&base).stdout).unwrap();
    assert_eq!(all.matches("\\begin{aligned}").count(), 6);
    // each block of the selection is the full report's block
    for b in &blocks {
        assert!(all.contains(b), "{b}");
    }
    let refused = twistcar(&[&base[..], &["--only", "b4"]].concat());
    let err = String::from_utf8_lossy(&refused.stderr);
    assert!(
        !refused.status.success() && err.contains("(valid: a2, a4, a6, v1_a2, v1_a4, v1_a6)"),
        "{err}"
    );
    let without = twistcar(&["coeffs", "--preset", "robot", "--only", "a4"]);
    let err = String::from_utf8_lossy(&without.stderr);
    assert!(
        !without.status.success() && err.contains("required arguments were not provided: --latex"),
        "{err}"
    );
}

/// `reverses` as its meaning states it: by the 4th-order series a2 eps^2 + a4 eps^4 (and v1's)
/// the sign changes as eps grows, checked by evaluating that series at a small and a large
/// amplitude, and `eps0` is its root; both outcomes occur on the Landshark's grid.
#[test]
fn coeffs_reverses_where_the_fourth_order_series_changes_sign() {
    let mut outcomes = std::collections::BTreeSet::new();
    for (alpha, kappa) in [("0.2", "5"), ("0.5", "1"), ("0.8", "1")] {
        for phi0 in ["0", "pi"] {
            let v = json(&[
                "coeffs",
                "--preset",
                "landshark",
                "--alpha",
                alpha,
                "--kappa",
                kappa,
                "--phi0",
                phi0,
                "--json",
            ]);
            for (a2, a4, flag, eps0) in [
                ("a2", "a4", "v", "eps0"),
                ("v1_a2", "v1_a4", "v1", "v1_eps0"),
            ] {
                let (a2, a4) = (v[a2].as_f64().unwrap(), v[a4].as_f64().unwrap());
                let series = |eps: f64| a2 * eps * eps + a4 * eps.powi(4);
                let scale = (a2 / a4).abs().sqrt();
                let changes = series(1e-3 * scale).signum() != series(10.0 * scale).signum();
                assert_eq!(v["reverses"][flag].as_bool(), Some(changes), "{flag}: {v}");
                if changes {
                    let root = v[eps0].as_f64().unwrap();
                    assert!(
                        series(root).abs() <= 1e-12 * a2.abs() * root * root,
                        "{eps0}"
                    );
                }
                outcomes.insert(changes);
            }
        }
    }
    assert_eq!(outcomes.len(), 2, "both outcomes");
}
