//! The friction commands (`simulate --model hybrid`, `periodic`, `sweep`).
mod common;
use common::cli::*;

#[test]
fn periodic_json_reports_the_steady_motion_under_its_names() {
    use twistcar::scenarios::section5_model;
    use twistcar::simulation::normal_forces::Variant;
    use twistcar::simulation::periodic::{TOLERANCES, periodic};
    let v = json(&[
        "periodic",
        "--preset",
        "robot-hybrid",
        "--omega",
        "2.5",
        "--json",
    ]);
    let (r, _) = periodic(&section5_model(2.5, Variant::Vector), TOLERANCES).unwrap();
    for (key, expected) in [
        ("delta_theta_deg", r.delta_theta_deg),
        ("S", r.distance_per_cycle),
        ("v", r.mean_speed),
        ("W", r.work_per_cycle),
        ("cot", r.cot),
        ("psi", r.psi),
        ("energy_residual", r.energy_residual),
    ] {
        assert_eq!(v[key].as_f64(), Some(expected), "{key} in {v}");
    }
    assert_eq!(
        v["periods_to_converge"].as_u64(),
        r.periods_to_converge.map(|k| k as u64)
    );
    let f = r.fraction;
    for (key, expected) in [
        ("no_skid", f.no_skid),
        ("rear_skid", f.rear_skid),
        ("front_skid", f.front_skid),
        ("both_skid", f.both_skid),
    ] {
        assert_eq!(
            v["fraction"][key].as_f64(),
            Some(expected),
            "fraction.{key}"
        );
    }
    // the run from rest at 2.5 rad/s: the rear never skids (Section 5.1)
    assert_eq!(f.rear_skid + f.both_skid, 0.0);
}

/// `periodic --starts N` runs rest and N seeded starts: the motion that rest reaches is the
/// plain run's, the fractions count the starts, and the friction ratios are within the bound.
#[test]
fn periodic_starts_group_the_runs_into_motions() {
    let base = [
        "periodic",
        "--preset",
        "robot-hybrid",
        "--omega",
        "2.5",
        "--json",
    ];
    let plain = json(&base);
    let mut args = base.to_vec();
    args.extend(["--starts", "3"]);
    let v = json(&args);
    let starts = &v["starts"];
    assert_eq!(starts["starts"], 4);
    let motions = starts["motions"].as_array().unwrap();
    let counted: usize = motions
        .iter()
        .map(|m| m["starts"].as_array().unwrap().len())
        .sum();
    let failed = starts["failed"].as_array().unwrap().len()
        + starts["not_converged"].as_array().unwrap().len();
    assert_eq!(counted + failed, 4, "{starts}");
    let from_rest = motions
        .iter()
        .find(|m| m["starts"].as_array().unwrap().contains(&0.into()))
        .expect("rest reaches a motion");
    assert_eq!(from_rest["S"], plain["S"]);
    assert_eq!(from_rest["report"]["S"], plain["S"]);
    // at 2.5 rad/s the rear axle always sticks and the front sticks part of the period
    let ratio = |k: usize| plain["friction_ratio"][k].as_f64().unwrap();
    assert!(
        ratio(0) < 1.0 && ratio(1) <= 1.0 + 1e-9 && ratio(1) > 0.999,
        "{}",
        plain["friction_ratio"]
    );
}

/// `sweep --starts N` runs N seeded starts besides rest at each frequency and counts the
/// distinct steady motions; the other columns stay those of the run from rest.
#[test]
fn sweep_starts_count_the_motions_per_frequency() {
    let dir = scratch_dir("sweep-starts");
    let path = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let base = [
        "sweep",
        "--preset",
        "robot-hybrid",
        "--omega-min",
        "2.5",
        "--omega-max",
        "2.6",
        "--step",
        "0.1",
    ];
    let run = |extra: &[&str], out: &str| {
        let mut args = base.to_vec();
        args.extend(extra);
        args.extend(["--out", out]);
        let r = twistcar(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        std::fs::read_to_string(out).unwrap()
    };
    let (plain, seeded) = (path("plain.csv"), path("seeded.csv"));
    let (plain, seeded) = (run(&[], &plain), run(&["--starts", "2"], &seeded));
    let header: Vec<&str> = plain.lines().next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (starts, motions, s) = (column("starts"), column("motions"), column("S"));
    for (a, b) in plain.lines().zip(seeded.lines()).skip(1) {
        let (a, b): (Vec<&str>, Vec<&str>) = (a.split(',').collect(), b.split(',').collect());
        assert_eq!((a[starts], a[motions]), ("1", "1"));
        assert_eq!(b[starts], "3");
        assert!(b[motions].parse::<usize>().unwrap() >= 1);
        assert_eq!(a[s], b[s], "S from rest changed with --starts");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sweep_shards_concatenate_to_the_whole() {
    let dir = scratch_dir("sweep");
    let p = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let base = [
        "sweep",
        "--preset",
        "robot-hybrid",
        "--omega-min",
        "2.0",
        "--omega-max",
        "2.5",
        "--step",
        "0.1",
    ];
    let run = |extra: &[&str]| {
        let mut args: Vec<&str> = base.to_vec();
        args.extend(extra);
        let r = twistcar(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    };
    let (whole, a, b) = (p("whole.csv"), p("a.csv"), p("b.csv"));
    run(&["--out", &whole]);
    run(&["--shard", "1/2", "--out", &a]);
    run(&["--shard", "2/2", "--out", &b]);
    let joined = std::fs::read_to_string(&a).unwrap() + &std::fs::read_to_string(&b).unwrap();
    let whole = std::fs::read_to_string(&whole).unwrap();
    assert_eq!(joined, whole);
    assert!(whole.starts_with("omega,psi,no_skid,rear_skid,front_skid,both_skid,delta_theta_deg,S,v,W,cot,periods_to_converge"));
    assert_eq!(whole.lines().count(), 1 + 6);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_friction_input_is_refused() {
    let cases: [(&[&str], &str); 5] = [
        (
            &["periodic", "--preset", "robot-hybrid", "--mu", "0"],
            "--mu",
        ),
        (
            &["periodic", "--preset", "robot-hybrid", "--d", "-0.1"],
            "--d",
        ),
        (
            &["periodic", "--preset", "robot-hybrid", "--omega", "0"],
            "--omega",
        ),
        (
            &[
                "sweep",
                "--preset",
                "robot-hybrid",
                "--shard",
                "3/2",
                "--out",
                "/tmp/never.csv",
            ],
            "--shard",
        ),
        (
            &[
                "simulate", "--model", "hybrid", "--preset", "robot", "--phi0", "0",
            ],
            "--mu",
        ),
    ];
    for (args, flag) in cases {
        assert_refused(args, flag);
    }
    assert!(!std::path::Path::new("/tmp/never.csv").exists());
}

#[test]
fn hybrid_simulation_csv_has_the_mode_columns() {
    let path = std::env::temp_dir().join(format!("twistcar-hyb-{}.csv", std::process::id()));
    let r = twistcar(&[
        "simulate",
        "--model",
        "hybrid",
        "--preset",
        "robot-hybrid",
        "--omega",
        "6",
        "--t-end",
        "5",
        "--dt",
        "0.01",
        "--out",
        path.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let text = std::fs::read_to_string(&path).unwrap();
    assert!(text.starts_with(
        "t,c1_x,c1_y,theta,phi,v1,sigma1,sigma2,lambda1,lambda2,residual,mode,N1,N2,tau\n"
    ));
    assert!(text.contains(",front_skid,") && text.contains(",both_skid,"));
    std::fs::remove_file(&path).unwrap();
}

/// `sweep --summary`: every requested frequency is a CSV row, and the summary has the located
/// transitions, the optima inside the practical range and the failed frequencies.
#[test]
fn sweep_summary_has_transitions_optima_and_failures() {
    let dir = scratch_dir("sum");
    // s.json is the CSV's sidecar: a summary there is refused
    let (csv, summary) = (dir.join("s.csv"), dir.join("s.json"));
    assert_refused(
        &[
            "sweep",
            "--preset",
            "robot-hybrid",
            "--omega-min",
            "2",
            "--omega-max",
            "2.1",
            "--out",
            csv.to_str().unwrap(),
            "--summary",
            summary.to_str().unwrap(),
        ],
        "--summary",
    );
    let summary = dir.join("s-summary.json");
    for variant in ["vector", "printed"] {
        let out = twistcar(&[
            "sweep",
            "--preset",
            "robot-hybrid",
            "--omega-min",
            "2.8",
            "--omega-max",
            "3.4",
            "--step",
            "0.1",
            "--normal-forces",
            variant,
            "--out",
            csv.to_str().unwrap(),
            "--summary",
            summary.to_str().unwrap(),
        ]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let rows = std::fs::read_to_string(&csv).unwrap();
        assert_eq!(rows.lines().count(), 1 + 7, "{rows}");
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&summary).unwrap()).unwrap();
        assert_eq!(s["normal_forces"], variant);
        let transitions = s["transitions"].as_array().unwrap();
        assert!(!transitions.is_empty(), "{s}");
        let omegas: Vec<f64> = transitions
            .iter()
            .map(|t| t["omega"].as_f64().unwrap())
            .collect();
        assert!(
            omegas.windows(2).all(|w| w[0] <= w[1]),
            "not sorted: {omegas:?}"
        );
        for t in transitions {
            assert!(
                ["no_skid", "rear_skid", "front_skid", "both_skid"]
                    .contains(&t["state"].as_str().unwrap())
            );
            assert!(["appears", "disappears"].contains(&t["change"].as_str().unwrap()));
        }
        for key in ["max_S", "max_v", "min_cot"] {
            let w = s["optima"][key]["omega"].as_f64().unwrap();
            assert!((2.8..=3.4 + 1e-9).contains(&w), "{key}: {w}");
        }
        assert!(
            s["optima"]["range"]
                .as_str()
                .unwrap()
                .starts_with("omega in")
        );
        assert!(s["failed"].is_array());
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_hybrid_run_names_the_missing_friction_flags_with_the_vehicle_ones() {
    for command in ["periodic", "sweep"] {
        assert_names_missing(
            &[command, "--alpha", "0.5", "--eps", "0.3", "--mu", "0.3"],
            &["--beta1", "--kappa", "--phi0", "--d"],
            "--mu",
        );
    }
}

#[test]
fn sweep_plot_draws_the_sweep_with_its_inputs() {
    let dir = scratch_dir("sweep-plot");
    let (csv, svg) = (dir.join("s.csv"), dir.join("s.svg"));
    let r = twistcar(&[
        "sweep",
        "--preset",
        "robot-hybrid",
        "--omega-min",
        "2",
        "--omega-max",
        "3",
        "--step",
        "0.5",
        "--out",
        csv.to_str().unwrap(),
        "--plot",
        svg.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let stdout = String::from_utf8_lossy(&r.stdout);
    for echoed in [
        "input: phi = 0 + 0.6 cos(omega t) rad, omega swept: 3 frequencies from 2 to 3 rad/s",
        "contact: mu = 0.3, d = 0.1 m, g = 9.81 m/s^2, normal forces: vector",
        "tolerances: rtol = ",
    ] {
        assert!(stdout.contains(echoed), "no `{echoed}` in {stdout}");
    }
    let text = std::fs::read_to_string(&svg).unwrap();
    for shown in [
        "3 frequencies from 2 to 3 rad/s",
        "μ = 0.3",
        "normal forces: vector",
        "(a) time in each skid state",
        "Δθ",
        "(d) cost of transport W / |S|",
    ] {
        assert!(text.contains(shown), "no `{shown}` in the sweep plot");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `continue` refuses a range it cannot follow, naming the flag, and writes nothing; a run
/// writes the CSV with its sidecar, whose rows are the JSON's points, and the periodic
/// command's multipliers at the branch's first point are the branch's.
#[test]
fn continue_follows_a_branch_and_refuses_bad_ranges() {
    let dir = scratch_dir("continue");
    let csv = dir.join("branch.csv");
    let out = csv.to_str().unwrap();
    let base = ["continue", "--preset", "robot-hybrid", "--out", out];
    assert_refused(&[&base[..], &["--from", "0"]].concat(), "--from");
    assert_refused(&[&base[..], &["--from", "2", "--to", "2"]].concat(), "--to");
    assert_refused(&[&base[..], &["--parameter", "mu"]].concat(), "--from");
    assert_refused(
        &[
            &base[..],
            &["--parameter", "mu", "--from", "0.3", "--to", "-1"],
        ]
        .concat(),
        "--to",
    );
    assert_no_file_left(&dir);
    let dir = scratch_dir("continue");
    let v = json(&[&base[..], &["--from", "2.8", "--to", "2.9", "--json"]].concat());
    let points = v["points"].as_array().unwrap();
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().count(), points.len() + 1, "one row per point");
    let (sidecar, names) = read_sidecar(&csv.with_extension("json"));
    assert_eq!(text.lines().next(), Some(names.as_str()));
    assert_eq!(sidecar["parameters"]["continuation"]["parameter"], "omega");
    let bifurcations = v["bifurcations"].as_array().unwrap();
    assert_eq!(bifurcations.len(), 1, "{bifurcations:?}");
    assert_eq!(bifurcations[0]["kind"], "grazing");
    let first = &points[0];
    let periodic = json(&[
        "periodic",
        "--preset",
        "robot-hybrid",
        "--omega",
        "2.8",
        "--json",
    ]);
    let (a, b) = (
        first["stability"]["largest_modulus"].as_f64().unwrap(),
        periodic["orbit"]["stability"]["largest_modulus"]
            .as_f64()
            .unwrap(),
    );
    assert!((a - b).abs() < 1e-9 * b, "{a} against {b}");
    // the text names the followed range in place of a single frequency
    let text = twistcar(&[&base[..], &["--from", "2.8", "--to", "2.85"]].concat());
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(
        text.contains("(omega t) rad, omega followed from 2.8 to 2.85 rad/s"),
        "{text}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
