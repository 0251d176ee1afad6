//! A researcher's own vehicle: angles in every spelling, answers that mean nothing marked as
//! such, likely unit mistakes warned of, and the refusal of a longer front link explained.
#[path = "../common/mod.rs"]
mod common;
use common::cli::*;

fn stderr_of(args: &[&str]) -> String {
    let out = twistcar(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn every_spelling_of_an_expansion_point_is_the_same_run() {
    for spellings in [["pi", "straight", "180deg"], ["0", "folded", "0deg"]] {
        let runs: Vec<serde_json::Value> = spellings
            .iter()
            .map(|s| json(&["coeffs", "--preset", "robot", "--phi0", s, "--json"]))
            .collect();
        assert!(runs.iter().all(|r| r == &runs[0]), "{spellings:?}");
    }
    assert_refused(&["coeffs", "--preset", "robot", "--phi0", "1.2"], "--phi0");
    assert_refused(
        &["coeffs", "--preset", "robot", "--phi0", "90deg"],
        "--phi0",
    );
}

#[test]
fn every_angle_flag_reads_pi_and_degrees() {
    let dets = |phi: &str| json(&["dets", "--preset", "robot", "--phi", phi, "--json"]);
    assert_eq!(dets("pi"), dets("3.141592653589793"));
    assert_eq!(dets("pi/2"), dets("90deg"));
    assert_eq!(dets("-pi/4"), dets("-45deg"));
    let meanacc = |eps: &str| {
        json(&[
            "meanacc", "--preset", "robot", "--phi0", "pi", "--eps", eps, "--json",
        ])
    };
    assert_eq!(meanacc("pi/6,pi/4"), meanacc("30deg,45deg"));
    let reversal = |eps_max: &str| {
        json(&[
            "reversal",
            "--preset",
            "robot",
            "--phi0",
            "0",
            "--eps-max",
            eps_max,
            "--json",
        ])
    };
    assert_eq!(reversal("pi/2"), reversal("90deg"));
}

/// A series root beyond the radius of convergence (or pi) is marked, in JSON and in text; one
/// within is not.
#[test]
fn series_roots_beyond_the_radius_are_marked_meaningless() {
    let mut marked = 0;
    for (preset, phi0) in [
        ("robot", "0"),
        ("robot", "pi"),
        ("disc", "0"),
        ("disc", "pi"),
    ] {
        let c = json(&["coeffs", "--preset", preset, "--phi0", phi0, "--json"]);
        let radius = c["radius_of_convergence"].as_f64().unwrap();
        for (root, caveat) in [("eps0", "eps0_caveat"), ("v1_eps0", "v1_eps0_caveat")] {
            let beyond = c[root]
                .as_f64()
                .is_some_and(|e| e > radius || e > std::f64::consts::PI);
            assert_eq!(c[caveat].is_string(), beyond, "{preset} {phi0} {root}: {c}");
            marked += beyond as usize;
        }
        let r = json(&[
            "reversal", "--preset", preset, "--phi0", phi0, "--order", "16", "--json",
        ]);
        let radius = r["radius"].as_f64().unwrap();
        for (order, estimate) in r["estimates"].as_object().unwrap() {
            let beyond = estimate.as_f64().is_some_and(|e| e > radius);
            assert_eq!(
                r["estimate_caveats"].get(order).is_some(),
                beyond,
                "{order}: {r}"
            );
            marked += beyond as usize;
        }
    }
    assert!(
        marked > 0,
        "no case had a root beyond the radius: the test checks nothing"
    );
    // the text says so for the robot's v1 about 0, whose eps0 lies beyond the radius (JSON)
    let c = json(&["coeffs", "--preset", "robot", "--phi0", "0", "--json"]);
    let eps0 = c["v1_eps0"].as_f64().unwrap();
    assert!(eps0 > c["radius_of_convergence"].as_f64().unwrap(), "{c}");
    let text = twistcar(&["coeffs", "--preset", "robot", "--phi0", "0"]);
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(
        text.contains(&format!(
            "v1 changes sign at eps0 = {eps0:.6}: MEANINGLESS, beyond the series' radius"
        )) && text.contains("`twistcar reversal`"),
        "{text}"
    );
}

/// `reversal` states the other velocity's sign changes too: the same as asking for it.
#[test]
fn reversal_states_both_velocities() {
    let base = ["reversal", "--preset", "robot", "--phi0", "0", "--json"];
    // v1 by default
    let v1 = json(&base);
    let mut args = base.to_vec();
    args.extend(["--velocity", "v"]);
    let v = json(&args);
    assert_eq!(v1["velocity"], "v1");
    assert_eq!(v["other_velocity"], "v1");
    assert_eq!(v["other_velocity_roots"], v1["roots"]);
    assert_eq!(v1["other_velocity_roots"], v["roots"]);
    assert!(
        v1["roots"].as_array().is_some_and(|r| !r.is_empty()),
        "v1 reverses here: {v1}"
    );
}

/// A coefficient counts as resolved exactly when its error is below a tenth of it, and the
/// text marks the others.
#[test]
fn unresolved_coefficients_are_marked() {
    let args = [
        "coeffs",
        "--alpha",
        "0.9563534346576094",
        "--beta1",
        "0.30954791767795276",
        "--beta2",
        "0.35658391701398706",
        "--eta1",
        "0.0010086516476959565",
        "--eta2",
        "0.02166172924299443",
        "--kappa",
        "0.2654183116085222",
        "--phi0",
        "0",
        "--order",
        "24",
    ];
    let mut with_json = args.to_vec();
    with_json.push("--json");
    let c = json(&with_json);
    let mut unresolved = 0;
    for t in c["series"]["v"].as_array().unwrap() {
        let (a, e) = (t["a"].as_f64().unwrap(), t["error"].as_f64().unwrap());
        assert_eq!(t["resolved"].as_bool(), Some(e < 0.1 * a.abs()), "{t}");
        unresolved += (e >= 0.1 * a.abs()) as usize;
    }
    assert!(
        unresolved > 0,
        "this vehicle's high orders are unresolved: {c}"
    );
    let text = String::from_utf8_lossy(&twistcar(&args).stdout).into_owned();
    assert!(text.contains("* unresolved"), "{text}");
}

#[test]
fn likely_unit_mistakes_are_warned_of_in_one_line_naming_the_flag() {
    // the Section 2 robot in cm with its inertias in kg m^2
    let cm = [
        "coeffs", "--l1", "36", "--l2", "19", "--b1", "20.6", "--b2", "9.5", "--m1", "2.3", "--m2",
        "0.23", "--j1", "0.02484", "--j2", "0.000692", "--phi0", "pi",
    ];
    let err = stderr_of(&cm);
    assert!(
        err.lines().any(|l| l.starts_with("warning: `--eta1`")),
        "{err}"
    );
    assert!(
        err.lines().any(|l| l.starts_with("warning: `--eta2`")),
        "{err}"
    );
    for (args, flag) in [
        (
            vec![
                "simulate", "--model", "noskid", "--preset", "robot", "--phi0", "180",
            ],
            "--phi0",
        ),
        (
            vec![
                "meanacc", "--preset", "robot", "--phi0", "pi", "--eps", "0.5,30",
            ],
            "--eps",
        ),
    ] {
        let dir = scratch_dir(&format!("warn-{flag}"));
        let out = dir.join("run.csv");
        let mut args = args.clone();
        if args[0] == "simulate" {
            args.extend(["--t-end", "0.5", "--out", out.to_str().unwrap()]);
        }
        let err = stderr_of(&args);
        // a flag's warning names it in backquotes; eps = 30 rad also folds the links, whose
        // warning (tests/cli_validity.rs) is a line of its own
        let warnings: Vec<&str> = err
            .lines()
            .filter(|l| l.starts_with("warning: `"))
            .collect();
        assert_eq!(warnings.len(), 1, "{args:?}: {err}");
        assert!(
            warnings[0].contains(flag) && warnings[0].contains("deg"),
            "{err}"
        );
        std::fs::remove_dir_all(dir).unwrap();
    }
    // plausible input: no warning
    let err = stderr_of(&["coeffs", "--preset", "robot", "--phi0", "pi"]);
    assert!(!err.contains("warning"), "{err}");
}

#[test]
fn a_longer_front_link_is_refused_with_how_to_relabel() {
    let swapped = [
        "coeffs", "--l1", "0.19", "--l2", "0.36", "--b1", "0.095", "--b2", "0.206", "--m1", "0.23",
        "--m2", "2.3", "--j1", "0.00069", "--j2", "0.0248", "--phi0", "pi",
    ];
    assert_refused(&swapped, "--l2");
    let err = String::from_utf8_lossy(&twistcar(&swapped).stderr).into_owned();
    assert!(
        err.contains("relabelled") && err.contains("phi changes sign"),
        "{err}"
    );
    assert_refused(
        &[
            "coeffs", "--preset", "robot", "--alpha", "1.5", "--phi0", "pi",
        ],
        "--alpha",
    );
}

/// The static axle loads from the derived eq (28) system against the moment balance about the
/// rear axle's line typed here: N2 (l1 - l2 cos phi) = g (m1 b1 + m2 (l1 - h2 cos phi)), the
/// rear pair's total independent of the half-track.
#[test]
fn axle_loads_are_the_moment_balance_about_the_rear_axle() {
    use twistcar::simulation::normal_forces::{Variant, normal_forces};
    use twistcar::simulation::noskid::axle_loads;
    let mut r = common::rng(23);
    for _ in 0..50 {
        let p = common::random_physical(&mut r);
        let phi: f64 = rand::Rng::random_range(&mut r, -3.0..3.0);
        let g = 9.81;
        let [n1, n2] = axle_loads(&p, phi, g).unwrap();
        let h2 = p.l2 - p.b2;
        let expected =
            g * (p.m1 * p.b1 + p.m2 * (p.l1 - h2 * phi.cos())) / (p.l1 - p.l2 * phi.cos());
        assert!(common::rel(n2, expected) < 1e-12, "{n2} vs {expected}");
        assert!(common::rel(n1 + n2, (p.m1 + p.m2) * g) < 1e-12);
        for d in [0.01, 0.3] {
            let [a, b, _] = normal_forces(Variant::Vector, phi.cos(), phi.sin(), &p, d, g).unwrap();
            assert!(common::rel(a + b, n1) < 1e-12, "half-track {d}");
        }
    }
}

/// `simulate --model noskid` reports the friction its motion needs: the largest |lambda_i| /
/// N_i over the CSV's own samples, with the loads of the moment balance; above 1 it says so.
#[test]
fn simulate_reports_the_friction_the_no_skid_motion_needs() {
    let dir = scratch_dir("friction-needed");
    for (eps, omega) in [("0.3", "2"), ("1", "6")] {
        let csv = dir.join(format!("run-{omega}.csv"));
        let args = [
            "simulate",
            "--model",
            "noskid",
            "--preset",
            "robot",
            "--eps",
            eps,
            "--omega",
            omega,
            "--t-end",
            "10",
            "--dt",
            "0.01",
            "--out",
            csv.to_str().unwrap(),
        ];
        let mut with_json = args.to_vec();
        with_json.push("--json");
        let needed = json(&with_json)["required_friction"].clone();
        let text = String::from_utf8_lossy(&twistcar(&args).stdout).into_owned();
        let p = twistcar::params::Preset::Robot.physical().unwrap();
        let (g, h2) = (needed["gravity"].as_f64().unwrap(), p.l2 - p.b2);
        let body = std::fs::read_to_string(&csv).unwrap();
        let mut lines = body.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
        let (phi, l1, l2) = (col("phi"), col("lambda1"), col("lambda2"));
        let mut worst = 0.0f64;
        for line in lines {
            let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
            let n2 = g * (p.m1 * p.b1 + p.m2 * (p.l1 - h2 * v[phi].cos()))
                / (p.l1 - p.l2 * v[phi].cos());
            let n1 = (p.m1 + p.m2) * g - n2;
            worst = worst.max(v[l1].abs() / n1).max(v[l2].abs() / n2);
        }
        let mu = needed["mu"].as_f64().unwrap();
        assert!(common::rel(mu, worst) < 1e-9, "{mu} vs {worst}");
        assert_eq!(text.contains("exceeds 1"), worst > 1.0, "{text}");
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// `meanacc --simulate`'s friction scale K is the dimensional run's mu divided by l1 omega^2/g:
/// the robot steered at 2 rad/s over the same ten periods, sampled as often per period.
#[test]
fn meanacc_friction_scale_is_the_dimensional_runs_over_l1_omega2_over_g() {
    let r = json(&[
        "meanacc",
        "--preset",
        "robot",
        "--phi0",
        "pi",
        "--eps",
        "0.4",
        "--simulate",
        "--json",
    ]);
    let k = r["rows"][0]["friction_per_l1_omega2_over_g"]
        .as_f64()
        .unwrap();
    let dir = scratch_dir("friction-scale");
    let omega = 2.0f64;
    let period = std::f64::consts::TAU / omega;
    let (t_end, dt) = (format!("{}", 10.0 * period), format!("{}", period / 200.0));
    let csv = dir.join("run.csv");
    let s = json(&[
        "simulate",
        "--model",
        "noskid",
        "--preset",
        "robot",
        "--phi0",
        "pi",
        "--eps",
        "0.4",
        "--omega",
        "2",
        "--phase",
        "sin",
        "--t-end",
        &t_end,
        "--dt",
        &dt,
        "--out",
        csv.to_str().unwrap(),
        "--json",
    ]);
    let mu = s["required_friction"]["mu"].as_f64().unwrap();
    let g = s["required_friction"]["gravity"].as_f64().unwrap();
    let l1 = twistcar::params::Preset::Robot.physical().unwrap().l1;
    assert!(
        common::rel(mu, k * l1 * omega * omega / g) < 1e-6,
        "{mu} vs {k}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

mod plots_and_checks;
