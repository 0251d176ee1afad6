//! A researcher's own vehicle through `sweep`'s frequencies and plot, `meanacc` and `reversal` plots, and `verify`.

use super::*;

/// Sweep frequencies are written as a person would type them, never pass `--omega-max`, and
/// `--count` gives that many from min to max.
#[test]
fn sweep_frequencies_are_tidy_and_bounded() {
    let dir = scratch_dir("sweep-tidy");
    let csv = dir.join("sweep.csv");
    let omegas = |extra: &[&str]| -> Vec<String> {
        let mut args = vec![
            "sweep",
            "--preset",
            "robot-hybrid",
            "--omega-min",
            "0.3",
            "--out",
            csv.to_str().unwrap(),
        ];
        args.extend(extra);
        let out = twistcar(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let body = std::fs::read_to_string(&csv).unwrap();
        body.lines()
            .skip(1)
            .map(|l| l.split(',').next().unwrap().to_string())
            .collect()
    };
    let stepped = omegas(&["--omega-max", "1.02", "--step", "0.05"]);
    let expected: Vec<String> = (0..15)
        .map(|i| format!("{:?}", (30 + 5 * i) as f64 / 100.0))
        .collect();
    assert_eq!(stepped, expected);
    let counted = omegas(&["--omega-max", "1.2", "--count", "4"]);
    assert_eq!(counted, ["0.3", "0.6", "0.9", "1.2"]);
    assert_refused(
        &[
            "sweep",
            "--preset",
            "robot-hybrid",
            "--count",
            "0",
            "--out",
            csv.to_str().unwrap(),
        ],
        "--count",
    );
    std::fs::remove_dir_all(dir).unwrap();
}

/// `sweep --plot` draws W/|S| as log10 exactly when its range spans more than two decades:
/// a sweep that ends just past the zero of S (robot-hybrid's S changes sign near 0.3125 rad/s)
/// spans them, the same sweep ending at 0.35 does not. The CSV's cot column decides which.
#[test]
fn sweep_plot_draws_the_cost_of_transport_on_a_log_scale_beyond_two_decades() {
    let dir = scratch_dir("sweep-log");
    let (csv, svg) = (dir.join("sweep.csv"), dir.join("sweep.svg"));
    let mut drawn = vec![];
    for (omega_max, count) in [("0.3125", "2"), ("0.35", "6")] {
        let out = twistcar(&[
            "sweep",
            "--preset",
            "robot-hybrid",
            "--omega-min",
            "0.3",
            "--omega-max",
            omega_max,
            "--count",
            count,
            "--out",
            csv.to_str().unwrap(),
            "--plot",
            svg.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let body = std::fs::read_to_string(&csv).unwrap();
        let header: Vec<&str> = body.lines().next().unwrap().split(',').collect();
        let cot = header.iter().position(|h| *h == "cot").unwrap();
        let costs: Vec<f64> = body
            .lines()
            .skip(1)
            .map(|l| l.split(',').nth(cot).unwrap().parse().unwrap())
            .collect();
        let span = costs.iter().cloned().fold(0.0, f64::max)
            / costs.iter().cloned().fold(f64::INFINITY, f64::min);
        let picture = std::fs::read_to_string(&svg).unwrap();
        let logarithmic = picture.contains("W / |S| (log scale)");
        assert_eq!(
            logarithmic,
            span > 100.0,
            "omega-max {omega_max}: W/|S| spans a factor {span}, log scale drawn: {logarithmic}"
        );
        assert_eq!(logarithmic, picture.contains("log₁₀ (W / |S| in J/m)"));
        drawn.push(logarithmic);
    }
    assert_eq!(drawn, [true, false], "both cases are exercised");
    std::fs::remove_dir_all(dir).unwrap();
}

fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let body = std::fs::read_to_string(path).unwrap();
    let mut lines = body.lines();
    let header = lines.next().unwrap().split(',').map(String::from).collect();
    let rows = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    (header, rows)
}

/// `meanacc --plot` and `reversal --plot` write the picture with the curve's CSV and sidecar:
/// the series columns are the JSON's coefficients summed, and the exact curve changes sign
/// between the rows that bracket each reported reversal.
#[test]
fn meanacc_and_reversal_plot_with_their_curves() {
    let dir = scratch_dir("series-plots");
    let vehicle = [
        "--preset",
        "landshark",
        "--alpha",
        "0.57",
        "--kappa",
        "1.8",
        "--phi0",
        "pi",
    ];
    let picture = dir.join("meanacc.svg");
    let mut args = vec!["meanacc", "--eps", "0.5,1.5"];
    args.extend(vehicle);
    args.extend(["--plot", picture.to_str().unwrap(), "--json"]);
    let r = json(&args);
    for ext in ["svg", "csv", "json"] {
        assert!(picture.with_extension(ext).is_file(), "{ext}");
    }
    let (header, rows) = read_csv(&picture.with_extension("csv"));
    let coefficients: Vec<f64> = r["series_coefficients"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["a"].as_f64().unwrap())
        .collect();
    let order10 = header.iter().position(|h| h == "order10").unwrap();
    for row in &rows {
        let sum: f64 = (0..5)
            .map(|j| coefficients[j] * row[0].powi(2 * j as i32 + 2))
            .sum();
        assert!(
            (row[order10] - sum).abs() <= 1e-12 * sum.abs().max(1e-300),
            "{row:?}"
        );
    }
    assert_eq!(rows.last().unwrap()[0], 1.5);
    let picture = dir.join("reversal.png");
    let mut args = vec!["reversal"];
    args.extend(vehicle);
    args.extend(["--plot", picture.to_str().unwrap(), "--json"]);
    let r = json(&args);
    let (_, rows) = read_csv(&picture.with_extension("csv"));
    let roots = r["roots"].as_array().unwrap();
    assert!(!roots.is_empty());
    for root in roots {
        let root = root.as_f64().unwrap();
        let k = rows.iter().position(|row| row[0] > root).unwrap();
        assert!(
            rows[k - 1][1] * rows[k][1] < 0.0,
            "no sign change around {root}"
        );
    }
    let mut bad = vec!["reversal"];
    bad.extend(vehicle);
    let text_file = dir.join("r.txt");
    bad.extend(["--plot", text_file.to_str().unwrap()]);
    assert_refused(&bad, "--plot");
    std::fs::remove_dir_all(dir).unwrap();
}

/// `verify` passes at random admissible vehicles: a slope is judged only where the truncation
/// error is in its asymptotic regime, so the self-check fails on a wrong series only (the
/// library test `the_slope_check_fails_a_wrong_series_and_passes_the_right_one` shows it does).
#[test]
fn verify_passes_at_random_vehicles() {
    let mut r = common::rng(2023);
    for _ in 0..12 {
        let p = common::random_nondimensional(&mut r);
        let flags: Vec<String> = twistcar::params::Nondimensional::NAMES
            .iter()
            .zip(p.values())
            .flat_map(|(name, v)| [format!("--{name}"), v.to_string()])
            .collect();
        for phi0 in ["0", "pi"] {
            let mut args = vec!["verify", "--phi0", phi0, "--json"];
            args.extend(flags.iter().map(String::as_str));
            let out = twistcar(&args);
            assert!(
                out.status.success(),
                "{args:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
    }
}

/// `verify` reports the same friction scale as `meanacc --simulate` at each amplitude (the
/// latter is checked against a dimensional run above).
#[test]
fn verify_reports_the_friction_the_motion_needs() {
    let v = json(&[
        "verify", "--preset", "robot", "--phi0", "pi", "--eps", "0.4,0.2", "--json",
    ]);
    let m = json(&[
        "meanacc",
        "--preset",
        "robot",
        "--phi0",
        "pi",
        "--eps",
        "0.4,0.2",
        "--simulate",
        "--json",
    ]);
    for i in 0..2 {
        assert_eq!(
            v["friction_per_l1_omega2_over_g"][i], m["rows"][i]["friction_per_l1_omega2_over_g"],
            "amplitude {i}"
        );
    }
    assert!(v["friction_per_l1_omega2_over_g"][0].as_f64().unwrap() > 0.0);
}
