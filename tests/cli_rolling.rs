//! Rolling resistance through the command line (issue 22): the flags reach the DAE, the hybrid
//! model and the map; the ideal model's outputs do not mention it; bad input is refused.

mod common;

use common::cli::{assert_refused, json, scratch_dir, twistcar};
use std::f64::consts::TAU;

#[test]
fn bad_resistance_is_refused_naming_the_flag() {
    for (args, flag) in [
        (&["steady", "--preset", "robot"][..], "--rolling"),
        (
            &["steady", "--preset", "robot", "--rolling", "1"][..],
            "--rolling",
        ),
        (
            &["steady", "--preset", "robot", "--rolling", "1,-1"][..],
            "--rolling",
        ),
        (
            &["steady", "--preset", "robot", "--rolling", "0,0"][..],
            "--rolling",
        ),
        (
            &["steady", "--preset", "robot", "--track", "0.1,0.1"][..],
            "--track",
        ),
        (
            &[
                "simulate",
                "--preset",
                "robot",
                "--rolling",
                "1,1",
                "--track",
                "0.1",
            ][..],
            "--track",
        ),
        (
            &[
                "map",
                "--preset",
                "robot",
                "--phi0",
                "pi",
                "--x",
                "kappa",
                "--y",
                "alpha",
                "--x-range",
                "0:3",
                "--y-range",
                "0.1:0.9",
                "--rolling",
                "0.5,0.5",
            ][..],
            "--rolling",
        ),
        (
            &[
                "map",
                "--preset",
                "robot",
                "--phi0",
                "pi",
                "--x",
                "kappa",
                "--y",
                "alpha",
                "--x-range",
                "0:3",
                "--y-range",
                "0.1:0.9",
                "--track",
                "0.1,0.1",
            ][..],
            "--track",
        ),
    ] {
        assert_refused(args, flag);
    }
    // a map's resistance is nondimensional, and its refusal says so
    let map = [
        "map",
        "--preset",
        "robot",
        "--phi0",
        "pi",
        "--x",
        "kappa",
        "--y",
        "alpha",
        "--x-range",
        "0:3",
        "--y-range",
        "0.1:0.9",
        "--exact",
        "--eps",
        "1",
    ];
    for (extra, says) in [
        (&["--rolling", "0.5,-1"][..], "RHO2 = k2/(m1 omega)"),
        (&["--track", "0.1,0.1"][..], "needs `--rolling RHO1,RHO2`"),
        (&["--rolling", "0,0"][..], "RHO1 + RHO2 > 0"),
    ] {
        let args: Vec<&str> = map.iter().chain(extra).copied().collect();
        assert_refused(&args, says);
        let err = String::from_utf8_lossy(&twistcar(&args).stderr).into_owned();
        assert!(!err.contains("N s/m"), "{err}");
    }
}

#[test]
fn a_resisted_dae_run_ends_on_the_exact_steady_motion() {
    // Section 2's robot at k = 2 N s/m settles to 1e-6 within 1.4 periods; after 10 the run's
    // last sample is v1_p(0), the first node of `steady --csv`
    let dir = scratch_dir("rolling-steady");
    let csv = dir.join("steady.csv");
    let steady = json(&[
        "steady",
        "--preset",
        "robot",
        "--rolling",
        "2,2",
        "--track",
        "0.05,0.1",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert!(steady["settle_periods"].as_f64().unwrap() < 2.0);
    let t_end = format!("{}", 10.0 * TAU);
    let run = json(&[
        "simulate",
        "--preset",
        "robot",
        "--rolling",
        "2,2",
        "--track",
        "0.05,0.1",
        "--t-end",
        &t_end,
        "--dt",
        &t_end,
        "--rtol",
        "1e-12",
        "--json",
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let first: Vec<f64> = text
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let (t0, v1_exact) = (first[0], first[2]);
    assert_eq!(t0, 0.0);
    // the report's SI means are those of the CSV's nodes (v in l1 omega, v1 in m/s)
    let nodes: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let mean = |k: usize| nodes.iter().map(|n| n[k]).sum::<f64>() / nodes.len() as f64;
    let speed_unit = steady["speed_unit"].as_f64().unwrap();
    for (mean, key) in [(mean(1) * speed_unit, "mean_v_si"), (mean(2), "mean_v1_si")] {
        let reported = steady[key].as_f64().unwrap();
        assert!(
            (mean - reported).abs() <= 1e-12 * reported.abs(),
            "{key}: {reported} against the nodes' {mean}"
        );
    }
    let v1_run = run["v1"].as_f64().unwrap();
    assert!(
        (v1_run - v1_exact).abs() < 1e-9 * v1_exact.abs().max(1e-3),
        "DAE {v1_run} vs exact {v1_exact}"
    );
    assert!(run["parameters"]["rolling"]["si"]["k1"] == 2.0);
    // its text compares the run with the steady motion, not with the ideal mean acceleration
    let text = twistcar(&[
        "simulate",
        "--preset",
        "robot",
        "--rolling",
        "2,2",
        "--track",
        "0.05,0.1",
        "--t-end",
        "30",
    ]);
    let text = String::from_utf8_lossy(&text.stdout);
    let exact = format!(
        "exact steady motion (twistcar steady): <v1> = {:.9} m/s",
        steady["mean_v1_si"].as_f64().unwrap()
    );
    assert!(text.contains(&exact), "{text}");
    assert!(!text.contains("mean acceleration"), "{text}");
    // and the run's own last whole period (the DAE, an independent path) has that mean v1
    let run_mean: f64 = text
        .lines()
        .find_map(|l| l.strip_prefix("mean v1 over the last whole period: "))
        .and_then(|l| l.strip_suffix(" m/s"))
        .unwrap()
        .parse()
        .unwrap();
    let exact_mean = steady["mean_v1_si"].as_f64().unwrap();
    assert!(
        (run_mean - exact_mean).abs() < 1e-6 * exact_mean.abs(),
        "DAE {run_mean} vs exact {exact_mean}"
    );
    // the ideal model's run records no resistance
    let ideal = json(&["simulate", "--preset", "robot", "--t-end", "1", "--json"]);
    assert!(ideal["parameters"].get("rolling").is_none());
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn the_hybrid_model_with_rolling_audits_its_contact_and_energy() {
    let resisted = json(&[
        "periodic",
        "--preset",
        "robot-hybrid",
        "--omega",
        "2.5",
        "--rolling",
        "0.5,0.5",
        "--json",
    ]);
    let ideal = json(&[
        "periodic",
        "--preset",
        "robot-hybrid",
        "--omega",
        "2.5",
        "--json",
    ]);
    for r in [&resisted, &ideal] {
        assert_eq!(r["converged"], true);
        assert!(r["energy_residual"].as_f64().unwrap() < 1e-9);
        for ratio in r["friction_ratio"].as_array().unwrap() {
            if let Some(x) = ratio.as_f64() {
                assert!(x <= 1.0 + 1e-9, "a sticking axle beyond its bound: {x}");
            }
        }
    }
    // the drag takes work: the same input costs more and goes less far per cycle
    let f = |r: &serde_json::Value, k: &str| r[k].as_f64().unwrap();
    assert!(f(&resisted, "W") > f(&ideal, "W"));
    assert!(f(&resisted, "S").abs() < f(&ideal, "S").abs());
    assert!(
        resisted["parameters"]["rolling"]["nondimensional"]["rho1"]
            .as_f64()
            .unwrap()
            > 0.0
    );
    assert!(ideal["parameters"].get("rolling").is_none());
    // a sweep's sidecar records the resistance its rows were computed with
    let dir = scratch_dir("rolling-sweep");
    let csv = dir.join("sweep.csv");
    let out = twistcar(&[
        "sweep",
        "--preset",
        "robot-hybrid",
        "--omega-min",
        "2",
        "--omega-max",
        "3",
        "--step",
        "0.5",
        "--rolling",
        "0.5,0.5",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (sidecar, _) = common::cli::read_sidecar(&dir.join("sweep.json"));
    assert_eq!(sidecar["parameters"]["rolling"]["si"]["k2"], 0.5);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn with_rolling_a_sticking_axle_stays_within_its_friction_bound_and_a_skidding_one_slips_against_its_force()
 {
    // the contact law audited on every output sample of a resisted hybrid run: the events and
    // the contact problem see the same drag as the dynamics
    let dir = scratch_dir("rolling-hybrid");
    let csv = dir.join("h.csv");
    let out = twistcar(&[
        "simulate",
        "--model",
        "hybrid",
        "--preset",
        "robot-hybrid",
        "--omega",
        "4",
        "--rolling",
        "1,1",
        "--t-end",
        "8",
        "--dt",
        "0.0005",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let (sidecar, header) = common::cli::read_sidecar(&dir.join("h.json"));
    let mu = sidecar["parameters"]["contact"]["mu"].as_f64().unwrap();
    let names: Vec<&str> = header.split(',').collect();
    let col = |name: &str| names.iter().position(|n| *n == name).unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    let (mut sticking, mut skidding) = (0, 0);
    for line in text.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let num = |name: &str| f[col(name)].parse::<f64>().unwrap();
        let mode = f[col("mode")];
        let skids = [
            mode == "rear_skid" || mode == "both_skid",
            mode == "front_skid" || mode == "both_skid",
        ];
        for (k, skid) in skids.iter().enumerate() {
            let (lambda, n, sigma) = (
                num(&format!("lambda{}", k + 1)),
                num(&format!("N{}", k + 1)),
                num(&format!("sigma{}", k + 1)),
            );
            if *skid {
                skidding += 1;
                assert!(
                    lambda * sigma <= 0.0,
                    "axle {k} at {line}: force along its slip"
                );
                assert!((lambda.abs() - mu * n).abs() <= 1e-9 * mu * n, "{line}");
            } else {
                sticking += 1;
                assert!(
                    lambda.abs() <= mu * n * (1.0 + 1e-9),
                    "axle {k} beyond its bound: {line}"
                );
            }
        }
    }
    assert!(sticking > 1000 && skidding > 1000, "{sticking} {skidding}");
    std::fs::remove_dir_all(dir).unwrap();
}
