//! `simulate` (no-skid): its files, predictions, inputs and refusals.
mod common;
use common::cli::*;

#[test]
fn simulate_writes_csv_and_json() {
    let dir = scratch_dir("sim");
    let csv = dir.join("run.csv");
    let png = dir.join("run.png");
    let v = json(&[
        "simulate",
        "--model",
        "noskid",
        "--preset",
        "robot",
        "--t-end",
        "12.5",
        "--dt",
        "0.5",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        png.to_str().unwrap(),
        "--json",
    ]);
    assert!((v["t"].as_f64().unwrap() - 12.5).abs() < 1e-12, "{v}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("t,c1_x,c1_y,theta,phi,v1,sigma1,sigma2,lambda1,lambda2,residual")
    );
    assert_eq!(lines.count(), 26);
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    // the plot as SVG by its extension, the run's inputs as its subtitle
    let svg = dir.join("run.svg");
    let r = twistcar(&[
        "simulate",
        "--preset",
        "robot",
        "--t-end",
        "2",
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"), "{}", &text[..80]);
    for echoed in ["l₁ = 0.36 m", "φ = π + 0.6 sin(1 t) rad", "rtol = 1e-10"] {
        assert!(text.contains(echoed), "no `{echoed}` in the subtitle");
    }
    // and as PDF, the labels as text in the embedded font
    let pdf = dir.join("run.pdf");
    let r = twistcar(&[
        "simulate",
        "--preset",
        "robot",
        "--t-end",
        "2",
        "--plot",
        pdf.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let bytes = std::fs::read(&pdf).unwrap();
    assert!(bytes.starts_with(b"%PDF-"), "not a PDF");
    assert!(
        bytes.windows(10).any(|w| w == b"DejaVuSans"),
        "the PDF does not embed the bundled font"
    );
    let r = twistcar(&["simulate", "--preset", "robot", "--plot", "run.jpg"]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        !r.status.success() && err.contains("--plot") && err.contains(".svg, .png or .pdf"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_simulation_input_is_refused_and_leaves_no_file() {
    let dir = scratch_dir("bad");
    let out = dir.join("x.csv");
    let o = out.to_str().unwrap();
    let cases: [(&[&str], &str); 6] = [
        (
            &["simulate", "--preset", "robot", "--t-end", "-1", "--out", o],
            "--t-end",
        ),
        (
            &["simulate", "--preset", "robot", "--omega", "0", "--out", o],
            "--omega",
        ),
        (
            &["simulate", "--preset", "robot", "--dt", "0", "--out", o],
            "--dt",
        ),
        (
            &[
                "simulate",
                "--preset",
                "robot",
                "--out",
                "/nonexistent-folder/x.csv",
            ],
            "--out",
        ),
        (&["verify", "--preset", "robot", "--eps", "0.1,0"], "--eps"),
        (&["verify", "--preset", "robot", "--eps=-0.2,0.1"], "--eps"),
    ];
    for (args, flag) in cases {
        assert_refused(args, flag);
    }
    assert_no_file_left(&dir);
}

/// A nondimensional flag on a dimensional preset is converted by eq (10) keeping l1 and m1, and
/// the header says so: `--preset robot --kappa 0.3` simulates the robot with m2 = 0.3 m1 (and
/// J2 = eta2 m2 l2^2), the same motion as those dimensional values given directly.
#[test]
fn nondimensional_flags_on_a_dimensional_preset_are_converted_and_announced() {
    let common = ["--t-end", "6", "--dt", "0.5"];
    let mut converted = vec!["simulate", "--preset", "robot", "--kappa", "0.3"];
    converted.extend(common);
    let out = twistcar(&converted);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let header = text.lines().next().unwrap();
    assert!(
        header.starts_with(
            "parameters: --kappa converted by eq (10) keeping l1 = 0.36 m, m1 = 2.3 kg"
        ) && header.contains("m2 = 0.69"),
        "{header}"
    );
    let last = |args: &[&str]| {
        let mut a = args.to_vec();
        a.push("--json");
        let v = json(&a);
        ["c1_x", "c1_y", "theta"].map(|k| v[k].as_f64().unwrap())
    };
    let (m2, j2) = (0.3 * 2.3, 0.3 * 2.3 * 0.19 * 0.19 / 12.0);
    let (m2, j2) = (m2.to_string(), j2.to_string());
    let mut direct = vec![
        "simulate",
        "--preset",
        "robot",
        "--m2",
        m2.as_str(),
        "--j2",
        j2.as_str(),
    ];
    direct.extend(common);
    let (a, b) = (last(&converted), last(&direct));
    for i in 0..3 {
        assert!(
            (a[i] - b[i]).abs() <= 1e-9 * a[i].abs().max(1e-3),
            "{a:?} vs {b:?}"
        );
    }
    let mut unchanged = vec!["simulate", "--preset", "robot"];
    unchanged.extend(common);
    assert!(
        (last(&unchanged)[0] - a[0]).abs() > 1e-6,
        "--kappa was ignored"
    );
    // the same conversion reaches the friction model
    let p = json(&[
        "periodic",
        "--preset",
        "robot-hybrid",
        "--kappa",
        "0.3",
        "--json",
    ]);
    let q = json(&["periodic", "--preset", "robot-hybrid", "--json"]);
    assert_ne!(p["S"], q["S"], "--kappa was ignored by periodic");
}

#[test]
fn csv_numbers_are_shortest_round_trip_and_grid_times_exact() {
    let dir = scratch_dir("csvnum");
    let csv = dir.join("run.csv");
    let r = twistcar(&[
        "simulate",
        "--preset",
        "robot",
        "--t-end",
        "1",
        "--dt",
        "0.05",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    let times: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(times[3], "0.15", "{times:?}");
    for line in text.lines().skip(1) {
        for field in line.split(',') {
            let x: f64 = field.parse().unwrap();
            // no field longer than the shortest form that reads back to the same number
            assert_eq!(field, format!("{x:?}"), "{line}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_simulation_takes_any_steering_centre() {
    let r = twistcar(&[
        "simulate", "--preset", "robot", "--phi0", "pi/2", "--t-end", "0.1", "--json",
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let v: serde_json::Value = serde_json::from_slice(&r.stdout).unwrap();
    // 0.1 s into phi = pi/2 + 0.6 sin(t)
    let phi = v["phi"].as_f64().unwrap();
    assert_eq!(
        v["parameters"]["steering"]["phi0"].as_f64(),
        Some(std::f64::consts::FRAC_PI_2)
    );
    assert!(
        (phi - (std::f64::consts::FRAC_PI_2 + 0.6 * 0.1f64.sin())).abs() < 1e-12,
        "{v}"
    );
    // the series commands keep their two expansion points
    assert_refused(&["coeffs", "--preset", "robot", "--phi0", "pi/2"], "--phi0");
}

#[test]
fn simulate_prints_the_exact_and_series_predictions_beside_the_simulated_value() {
    // ten periods of the robot (omega = 1 rad/s) from rest
    let r = twistcar(&["simulate", "--preset", "robot", "--t-end", "62.84"]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let out = String::from_utf8_lossy(&r.stdout);
    let number_after = |key: &str| -> f64 {
        let rest = &out[out
            .find(key)
            .unwrap_or_else(|| panic!("no `{key}` in {out}"))
            + key.len()..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    let simulated = number_after("mean acceleration of v1:");
    let exact = number_after("predicted: exact");
    let series = number_after("series to eps^6");
    assert!((simulated - exact).abs() < 1e-5 * exact.abs(), "{out}");
    // eps = 0.6 about pi: the series to eps^6 is close but not exact
    assert!(
        (series - exact).abs() < 1e-2 * exact.abs() && series != exact,
        "{out}"
    );
    // `coeffs`' SI coefficients give the DAE's mean acceleration in m/s^2 at eps = 0.6, omega = 1
    let c = json(&["coeffs", "--preset", "robot", "--json"]);
    assert_eq!(c["parameters_si"]["l1"], 0.36, "{c}");
    let si = |k: &str| {
        c["si"][k]
            .as_f64()
            .unwrap_or_else(|| panic!("no si.{k}: {c}"))
    };
    let eps: f64 = 0.6;
    let from_si =
        si("v1_a2_l1") * eps.powi(2) + si("v1_a4_l1") * eps.powi(4) + si("v1_a6_l1") * eps.powi(6);
    assert!(
        (from_si - simulated).abs() < 1e-3 * simulated.abs(),
        "{from_si} vs {simulated}"
    );
    // a nondimensional vehicle has no SI form
    let n = json(&[
        "coeffs",
        "--preset",
        "landshark",
        "--alpha",
        "0.5",
        "--kappa",
        "1",
        "--json",
    ]);
    assert!(n["si"].is_null() && n["parameters_si"].is_null(), "{n}");
}

#[test]
fn a_simulation_names_every_missing_vehicle_and_input_flag_at_once() {
    assert_names_missing(
        &["simulate", "--alpha", "0.5", "--eps", "0.3"],
        &["--beta1", "--kappa", "--phi0", "--omega"],
        "--eps",
    );
}

#[test]
fn a_simulation_csv_has_a_sidecar_with_its_inputs_and_column_units() {
    let dir = scratch_dir("sidecar");
    let csv = dir.join("run.csv");
    let r = twistcar(&[
        "simulate",
        "--preset",
        "robot",
        "--t-end",
        "0.5",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let header = std::fs::read_to_string(&csv)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_string();
    let (sidecar, names) = read_sidecar(&dir.join("run.json"));
    assert_eq!(names, header);
    assert!(
        sidecar["columns"]
            .as_array()
            .unwrap()
            .iter()
            .all(|c| !c["unit"].as_str().unwrap().is_empty())
    );
    let p = &sidecar["parameters"];
    assert_eq!(p["steering"]["phi0"].as_f64(), Some(std::f64::consts::PI));
    assert_eq!(p["steering"]["phi0_label"], "pi");
    assert_eq!(p["steering"]["eps"].as_f64(), Some(0.6));
    assert_eq!(p["vehicle_si"]["l1"].as_f64(), Some(0.36));
    assert!(p["nondimensional"]["alpha"].as_f64().is_some());
    assert_eq!(p["tolerances"]["rtol"].as_f64(), Some(1e-10));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn text_outputs_echo_their_inputs_rounded_for_people() {
    let r = twistcar(&["simulate", "--preset", "robot", "--t-end", "0.2"]);
    let out = String::from_utf8_lossy(&r.stdout);
    assert!(r.status.success());
    // the robot's b2 = l2/2 = 0.095 m, eta1 = 1/12 rounded to ten digits
    for shown in [
        "l1 = 0.36 m",
        "b2 = 0.095 m",
        "eta1 = 0.08333333333,",
        "phi = pi + 0.6 sin(1 t)",
        "rtol = 1e-10",
    ] {
        assert!(out.contains(shown), "`{shown}` missing in:\n{out}");
    }
    let r = twistcar(&["coeffs", "--preset", "robot"]);
    let out = String::from_utf8_lossy(&r.stdout);
    assert!(
        out.contains("beta2 = 0.5,") && !out.contains("0.08333333333333334"),
        "{out}"
    );
}

#[test]
fn a_run_whose_steering_passes_the_folded_configuration_says_so() {
    let out = |eps: &str| {
        let r = twistcar(&[
            "simulate", "--preset", "robot", "--eps", eps, "--t-end", "1",
        ]);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        String::from_utf8_lossy(&r.stdout).into_owned()
    };
    // about phi0 = pi the links lie over each other once eps reaches pi
    assert!(
        out("3.5")
            .contains("note: phi(t) passes 0 (mod 2 pi), where the links lie over each other")
    );
    assert!(!out("0.6").contains("links lie over each other"));
    let v = json(&[
        "simulate", "--preset", "robot", "--eps", "3.5", "--t-end", "1", "--json",
    ]);
    assert_eq!(v["parameters"]["steering"]["links_fold"], true, "{v}");
}

/// The series prediction is marked meaningless exactly where eps lies beyond the radius of
/// convergence `reversal` reports (1.1245 for the robot about 0).
#[test]
fn the_prediction_is_marked_beyond_the_radius_only_there() {
    let radius = json(&["reversal", "--preset", "robot", "--phi0", "0", "--json"])["radius"]
        .as_f64()
        .unwrap();
    for (eps, beyond) in [
        (0.5, false),
        (radius - 0.05, false),
        (radius + 0.05, true),
        (1.5, true),
    ] {
        let out = twistcar(&[
            "simulate",
            "--preset",
            "robot",
            "--phi0",
            "0",
            "--eps",
            &eps.to_string(),
            "--t-end",
            "40",
        ]);
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success());
        assert_eq!(
            text.contains("eps lies beyond the series' radius of convergence"),
            beyond,
            "eps = {eps} against the radius {radius}: {text}"
        );
    }
}
