//! Bad input and help: one line naming the flag, nothing half-written, a help line on every flag.
mod common;
use common::cli::*;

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

/// A refused value of a flag with a fixed set names the set.
#[test]
fn a_refused_value_names_the_valid_ones() {
    let out =
        common::cli::twistcar(&["simulate", "--preset", "robot", "--normal-forces", "matrix"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        stderr.contains(
            "invalid value 'matrix' for '--normal-forces <NORMAL_FORCES>' (valid: vector, printed)"
        ),
        "{stderr}"
    );
}

/// Floquet multipliers are never printed as mu (the friction coefficient's name).
#[test]
fn floquet_multipliers_are_not_named_mu() {
    let out = common::cli::twistcar(&["periodic", "--preset", "robot-hybrid", "--omega", "2.5"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains("  multiplier 1 = ") && text.contains("largest multiplier modulus"),
        "{text}"
    );
    assert!(!text.contains("mu1") && !text.contains("|mu|"), "{text}");
}
