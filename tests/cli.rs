//! The command-line contract that scripts depend on.
use std::process::{Command, Output};

fn twistcar(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_twistcar"))
        .args(args)
        .output()
        .unwrap()
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = twistcar(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

const ROBOT: [&str; 12] = [
    "--alpha", "0.5277", "--beta1", "0.572", "--beta2", "0.5", "--eta1", "0.0833", "--eta2",
    "0.0833", "--kappa", "0.1",
];

#[test]
fn coeffs_json_has_the_contract_keys() {
    for phi0 in ["0", "pi"] {
        let mut args = vec!["coeffs"];
        args.extend(ROBOT);
        args.extend(["--phi0", phi0, "--json"]);
        let v = json(&args);
        for key in ["a2", "b2", "a4", "b4", "d4", "v1_a2", "v1_a4"] {
            assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key} in {v}");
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

#[test]
fn dets_json_has_every_minor() {
    let mut args = vec!["dets"];
    args.extend(ROBOT);
    args.extend(["--phi", "0.4", "--json"]);
    let v = json(&args);
    for key in ["D", "D4", "D5", "D6", "D45", "D46", "D56", "D456"] {
        assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key}");
    }
}

#[test]
fn bad_input_gets_one_line_naming_the_parameter() {
    let cases: [(&[&str], &str); 7] = [
        (
            &["coeffs", "--preset", "robot", "--alpha", "1.5", "--json"],
            "--alpha",
        ),
        (
            &["coeffs", "--preset", "robot", "--m1", "-2", "--json"],
            "--m1",
        ),
        (
            &["coeffs", "--preset", "robot", "--j2", "-0.1", "--json"],
            "--j2",
        ),
        (
            &["coeffs", "--preset", "robot", "--phi0", "1", "--json"],
            "--phi0",
        ),
        (
            &["coeffs", "--preset", "robot", "--kappa", "abc", "--json"],
            "--kappa",
        ),
        (
            &["coeffs", "--alpha", "0.5", "--phi0", "0", "--json"],
            "--beta1",
        ),
        (
            &["coeffs", "--preset", "landshark", "--phi0", "pi"],
            "--alpha",
        ),
    ];
    for (args, flag) in cases {
        let out = twistcar(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded");
        assert!(
            out.stdout.is_empty(),
            "{args:?} printed {:?}",
            String::from_utf8_lossy(&out.stdout)
        );
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(!err.contains("panicked") && !err.contains("NaN"), "{err}");
    }
    let nan = twistcar(&["coeffs", "--preset", "robot", "--eta1", "NaN", "--json"]);
    assert!(!nan.status.success());
}

#[test]
fn errata_json_lists_the_required_ids() {
    let v = json(&["errata", "--json"]);
    let ids: Vec<&str> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["id"].as_str().unwrap())
        .collect();
    assert!(ids.contains(&"table1.a2") && ids.contains(&"eq29") && ids.len() == 18);
}

#[test]
fn simulate_writes_csv_and_json() {
    let dir = std::env::temp_dir().join(format!("twistcar-sim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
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
        Some("t,x,y,theta,phi,v1,sigma1,sigma2,lambda1,lambda2,residual")
    );
    assert_eq!(lines.count(), 26);
    assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_simulation_input_is_refused_and_leaves_no_file() {
    let dir = std::env::temp_dir().join(format!("twistcar-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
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
        let r = twistcar(args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success(), "{args:?} succeeded");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
    }
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "a partial file was left"
    );
    std::fs::remove_dir_all(&dir).unwrap();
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
}

#[test]
fn map_writes_png_and_csv() {
    let dir = std::env::temp_dir().join(format!("twistcar-map-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let png = dir.join("m.png");
    let r = twistcar(&[
        "map",
        "--preset",
        "landshark",
        "--phi0",
        "pi",
        "--x",
        "kappa",
        "--y",
        "alpha",
        "--x-range",
        "0:3",
        "--y-range",
        "0.01:0.99",
        "--nx",
        "60",
        "--ny",
        "40",
        "--marker",
        "1.8,0.57",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let csv = std::fs::read_to_string(dir.join("m.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 60 * 40);
    assert!(
        csv.lines().skip(1).any(|l| l.ends_with(",1")),
        "no reversal cell on the Landshark map"
    );
    let bad = twistcar(&[
        "map",
        "--preset",
        "landshark",
        "--phi0",
        "pi",
        "--x",
        "kappa",
        "--y",
        "nope",
        "--x-range",
        "0:3",
        "--y-range",
        "0:1",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(!bad.status.success() && String::from_utf8_lossy(&bad.stderr).contains("--y"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn periodic_json_has_the_contract_keys() {
    let v = json(&[
        "periodic",
        "--preset",
        "robot-hybrid",
        "--omega",
        "2.5",
        "--json",
    ]);
    for key in [
        "delta_theta_deg",
        "S",
        "v",
        "W",
        "cot",
        "psi",
        "periods_to_converge",
        "energy_residual",
    ] {
        assert!(v[key].as_f64().is_some_and(f64::is_finite), "{key} in {v}");
    }
    for key in ["no_skid", "rear_skid", "front_skid", "both_skid"] {
        assert!(v["fraction"][key].as_f64().is_some(), "fraction.{key}");
    }
}

#[test]
fn sweep_shards_concatenate_to_the_whole() {
    let dir = std::env::temp_dir().join(format!("twistcar-sweep-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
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
        let r = twistcar(args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert!(!r.status.success(), "{args:?} succeeded");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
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
    assert!(
        text.starts_with(
            "t,x,y,theta,phi,v1,sigma1,sigma2,lambda1,lambda2,residual,mode,N1,N2,tau\n"
        )
    );
    assert!(text.contains(",front_skid,") && text.contains(",both_skid,"));
    std::fs::remove_file(&path).unwrap();
}
