//! The command-line contract that scripts depend on.
use std::process::{Command, Output};

fn twistcar(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_twistcar"))
        .args(args)
        .output()
        .unwrap()
}

/// The folder `twistcar-<name>-<pid>` in the temp dir, created if missing.
fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("twistcar-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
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

/// The command fails with one line on stderr that names `flag`.
fn assert_refused(args: &[&str], flag: &str) {
    let r = twistcar(args);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success(), "{args:?} succeeded");
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(flag), "{args:?}: {err}");
}

/// Nothing is left in `dir`; then it is removed.
fn assert_no_file_left(dir: &std::path::Path) {
    assert_eq!(
        std::fs::read_dir(dir).unwrap().count(),
        0,
        "a partial file was left"
    );
    std::fs::remove_dir_all(dir).unwrap();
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
    for id in [
        "table1.a2",
        "eq12",
        "eq13",
        "eq14",
        "eq15",
        "eq16",
        "eq17",
        "table3.D",
        "table3.D4",
        "table3.D5",
        "table3.D6",
        "table3.D45",
        "table3.D46",
        "table3.D56",
        "table3.D456",
        "eq29",
        "sec3.3.fig5c",
        "sec3.3.condition",
    ] {
        assert!(ids.contains(&id), "{id} missing from {ids:?}");
    }
    assert_eq!(ids.len(), 33);
}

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
        Some("t,x,y,theta,phi,v1,sigma1,sigma2,lambda1,lambda2,residual")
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
fn map_writes_png_and_csv() {
    let dir = scratch_dir("map");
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
        "--marker",
        "4,0.5",
        "--out",
        png.to_str().unwrap(),
    ]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    assert!(
        String::from_utf8_lossy(&r.stdout).contains(
            "coefficients of v about phi0 = pi over kappa in [0, 3] and alpha in [0.01, 0.99], 60 x 40 cells; fixed: beta1 = 0, beta2 = 0, eta1 = 1, eta2 = 1"
        ),
        "{}",
        String::from_utf8_lossy(&r.stdout)
    );
    // a marker beyond the plotted range is reported, not drawn at the edge
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(
        err.contains("warning: marker at (4, 0.5) lies outside the plotted range"),
        "{err}"
    );
    assert!(!err.contains("(1.8, 0.57)"), "{err}");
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
    assert!(
        text.starts_with(
            "t,x,y,theta,phi,v1,sigma1,sigma2,lambda1,lambda2,residual,mode,N1,N2,tau\n"
        )
    );
    assert!(text.contains(",front_skid,") && text.contains(",both_skid,"));
    std::fs::remove_file(&path).unwrap();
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
        ["x", "y", "theta"].map(|k| v[k].as_f64().unwrap())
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
fn more_bad_input_is_refused_naming_the_flag_and_leaves_no_file() {
    let dir = scratch_dir("bad2");
    let (png, csv, summary) = (dir.join("m.png"), dir.join("s.csv"), dir.join("s.json"));
    let (png, csv) = (png.to_str().unwrap(), csv.to_str().unwrap());
    let file = dir.join("a-file");
    std::fs::write(&file, "x").unwrap();
    let landshark = [
        "map",
        "--preset",
        "landshark",
        "--phi0",
        "pi",
        "--x",
        "kappa",
        "--y",
        "alpha",
    ];
    let with = |extra: &[&'static str]| -> Vec<String> {
        landshark
            .iter()
            .chain(extra)
            .map(|s| s.to_string())
            .collect()
    };
    let cases: Vec<(Vec<String>, &str)> = vec![
        // the midpoint is inside, an end is not: the cell centres reach alpha > 1
        (
            with(&["--x-range", "0:3", "--y-range", "0.5:1.4", "--out"]),
            "--y-range",
        ),
        (
            with(&["--x-range", "0:3", "--y-range", "0:1", "--nx", "0", "--out"]),
            "--nx",
        ),
        (
            with(&["--x-range", "0:inf", "--y-range", "0:1", "--out"]),
            "--x-range",
        ),
        (
            with(&[
                "--x-range",
                "0:3",
                "--y-range",
                "0:1",
                "--marker",
                "inf,0.5",
                "--out",
            ]),
            "--marker",
        ),
        (
            [
                "coeffs", "--l1", "0.5", "--l2", "0.1", "--b1", "0.3", "--b2", "0.05", "--m1", "1",
                "--m2", "0", "--j1", "0", "--j2", "0.01", "--phi0", "pi",
            ]
            .map(String::from)
            .to_vec(),
            "--j2",
        ),
        (
            [
                "sweep",
                "--preset",
                "robot-hybrid",
                "--omega-min",
                "2",
                "--omega-max",
                "2.1",
                "--out",
                csv,
                "--summary",
                "/nonexistent-folder/s.json",
            ]
            .map(String::from)
            .to_vec(),
            "--summary",
        ),
        (
            ["figures", "--out", file.to_str().unwrap()]
                .map(String::from)
                .to_vec(),
            "--out",
        ),
    ];
    for (mut args, flag) in cases {
        if args.last().is_some_and(|a| a == "--out") {
            args.push(png.to_string());
        }
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        assert_refused(&refs, flag);
    }
    std::fs::remove_file(&file).unwrap();
    assert!(!summary.exists());
    assert_no_file_left(&dir);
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

/// A peer that reaches another final state gets no ratio: the bench stops with the states it
/// compared (a stand-in "python" prints a peer report with the vehicle left at the origin). The
/// peer scripts' folder is taken from `--peers`, or found above the current folder, never
/// compiled in; a folder without them is refused, naming the flag.
#[test]
fn bench_refuses_a_ratio_against_a_peer_that_computes_another_motion() {
    use std::os::unix::fs::PermissionsExt;
    let dir = scratch_dir("fake-peer");
    let fake = dir.join("python");
    std::fs::write(
        &fake,
        "#!/bin/sh\necho '{\"seconds\": 1.0, \"final\": {\"x\": 0.0, \"y\": 0.0, \"theta\": 0.0}}'\n",
    )
    .unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    let peers = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/peers");
    let out = twistcar(&[
        "bench",
        "--peer-python",
        fake.to_str().unwrap(),
        "--peers",
        peers,
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        err.contains("the SciPy peer ends at (x, y, theta) = [0.0, 0.0, 0.0]")
            && err.contains("they do not compute the same motion"),
        "{err}"
    );
    // the peer folder must hold the peer scripts
    assert_refused(
        &[
            "bench",
            "--peer-python",
            fake.to_str().unwrap(),
            "--peers",
            dir.to_str().unwrap(),
        ],
        "--peers",
    );
    // no build machine's path is compiled into the help
    let help = String::from_utf8_lossy(&twistcar(&["bench", "--help"]).stdout).to_string();
    assert!(!help.contains(env!("CARGO_MANIFEST_DIR")), "{help}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn meanacc_and_reversal_json_have_the_contract_keys() {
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
            &["--eps", "0.5,1.2", "--order", "6", "--simulate", "--json"],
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
    let r = json(&[&["reversal"][..], &landshark, &["--order", "8", "--json"]].concat());
    let roots = r["roots"].as_array().unwrap();
    assert_eq!(roots.len(), 1, "{r}");
    for order in ["4", "6", "8"] {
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
fn exact_maps_write_png_and_csv_beside_the_series_map() {
    let dir = scratch_dir("exact-map");
    let base = [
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
        "12",
        "--ny",
        "10",
        "--exact",
    ];
    for (extra, column) in [
        (&["--eps", "1"][..], "exact_mean_acceleration"),
        (&["--reversal", "--scan", "16"][..], "exact_reversal_eps"),
    ] {
        let png = dir.join(format!("{column}.png"));
        let args: Vec<&str> = base
            .iter()
            .copied()
            .chain(extra.iter().copied())
            .chain(["--out", png.to_str().unwrap()])
            .collect();
        let r = twistcar(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let csv = std::fs::read_to_string(png.with_extension("csv")).unwrap();
        let header = csv.lines().next().unwrap();
        assert_eq!(
            header,
            format!("kappa,alpha,a2,a4,series_reverses,{column},status")
        );
        assert_eq!(csv.lines().count(), 1 + 12 * 10);
        assert!(std::fs::metadata(&png).unwrap().len() > 1000);
    }
    let plane = [
        "map",
        "--preset",
        "landshark",
        "--x",
        "kappa",
        "--y",
        "alpha",
        "--x-range",
        "0:3",
        "--y-range",
        "0.1:0.9",
    ];
    for (extra, flag) in [
        (&["--exact"][..], "--exact"),
        (&["--eps", "1"][..], "--exact"),
        (&["--exact", "--eps", "-1"][..], "--eps"),
    ] {
        assert_refused(&[&plane[..], extra].concat(), flag);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_flag_of_every_command_has_a_help_line() {
    assert_eq!(twistcar::cli::undocumented_flags(), Vec::<String>::new());
}

#[test]
fn a_mistyped_flag_gets_the_nearest_one_and_a_pointer_to_help() {
    let r = twistcar(&["coeffs", "--preset", "robot", "--alpah", "0.3"]);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success());
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("--alpah") && err.contains("--alpha"), "{err}");
    assert!(err.contains("--help"), "{err}");
}

#[test]
fn every_missing_vehicle_parameter_is_named_in_one_error() {
    assert_names_missing(
        &["coeffs", "--alpha", "0.5", "--phi0", "pi"],
        &["--beta1", "--beta2", "--eta1", "--eta2", "--kappa"],
        "--alpha",
    );
}

/// `args` fails with one error line that names every flag of `missing`, and not `given`.
fn assert_names_missing(args: &[&str], missing: &[&str], given: &str) {
    let r = twistcar(args);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success(), "{args:?}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    for flag in missing {
        assert!(err.contains(flag), "{args:?}: {flag} not named: {err}");
    }
    assert!(!err.contains(&format!("{given}`")), "{err}");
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
fn map_and_exact_map_csvs_have_sidecars_matching_their_headers() {
    let dir = scratch_dir("mapsidecar");
    for extra in [&[][..], &["--exact", "--eps", "1"][..]] {
        let png = dir.join("m.png");
        let mut args = vec![
            "map",
            "--preset",
            "landshark",
            "--alpha",
            "0.5",
            "--kappa",
            "1",
            "--x",
            "kappa",
            "--y",
            "alpha",
            "--x-range",
            "0:3",
            "--y-range",
            "0.1:0.9",
            "--nx",
            "8",
            "--ny",
            "6",
            "--out",
            png.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let r = twistcar(&args);
        assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
        let header = std::fs::read_to_string(dir.join("m.csv")).unwrap();
        let header = header.lines().next().unwrap();
        let (sidecar, names) = read_sidecar(&dir.join("m.json"));
        assert_eq!(names, header, "{extra:?}");
        assert_eq!(sidecar["parameters"]["x"]["cells"], 8);
        assert_eq!(sidecar["parameters"]["phi0_label"], "pi");
    }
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

/// A CSV sidecar and its column names joined as a CSV header.
fn read_sidecar(path: &std::path::Path) -> (serde_json::Value, String) {
    let sidecar: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let names: Vec<String> = sidecar["columns"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c["name"].as_str().unwrap().to_string())
        .collect();
    (sidecar, names.join(","))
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
