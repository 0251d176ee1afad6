//! The command-line tests' helpers: run the binary, scratch folders, JSON, refusals, sidecars.
#![allow(dead_code)]

use std::process::{Command, Output};

pub fn twistcar(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_twistcar"))
        .args(args)
        .output()
        .unwrap()
}

/// The folder `twistcar-<name>-<pid>` in the temp dir, created if missing.
pub fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("twistcar-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

pub fn json(args: &[&str]) -> serde_json::Value {
    let out = twistcar(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The command fails with one line on stderr that names `flag`.
pub fn assert_refused(args: &[&str], flag: &str) {
    let r = twistcar(args);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success(), "{args:?} succeeded");
    assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
    assert!(err.contains(flag), "{args:?}: {err}");
}

/// Nothing is left in `dir`; then it is removed.
pub fn assert_no_file_left(dir: &std::path::Path) {
    assert_eq!(
        std::fs::read_dir(dir).unwrap().count(),
        0,
        "a partial file was left"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

pub const ROBOT: [&str; 12] = [
    "--alpha", "0.5277", "--beta1", "0.572", "--beta2", "0.5", "--eta1", "0.0833", "--eta2",
    "0.0833", "--kappa", "0.1",
];

/// The vehicle of [`ROBOT`]'s flags.
pub fn robot_parameters() -> twistcar::params::Nondimensional {
    let value = |name: &str| {
        let i = ROBOT
            .iter()
            .position(|a| *a == format!("--{name}"))
            .unwrap();
        ROBOT[i + 1].parse::<f64>().unwrap()
    };
    twistcar::params::Nondimensional::from_values(
        twistcar::params::Nondimensional::NAMES.map(value),
    )
}

/// `args` fails with one error line that names every flag of `missing`, and not `given`.
pub fn assert_names_missing(args: &[&str], missing: &[&str], given: &str) {
    let r = twistcar(args);
    let err = String::from_utf8_lossy(&r.stderr);
    assert!(!r.status.success(), "{args:?}");
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    for flag in missing {
        assert!(err.contains(flag), "{args:?}: {flag} not named: {err}");
    }
    assert!(!err.contains(&format!("{given}`")), "{err}");
}

/// A CSV sidecar and its column names joined as a CSV header.
pub fn read_sidecar(path: &std::path::Path) -> (serde_json::Value, String) {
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

/// The Landshark's (kappa, alpha) plane about pi, where about half the exact map reverses
/// (append `--nx`, `--ny` and the kind of map).
pub const LANDSHARK_PLANE: [&str; 12] = [
    "--preset",
    "landshark",
    "--phi0",
    "pi",
    "--x",
    "kappa",
    "--x-range",
    "0.1:5",
    "--y",
    "alpha",
    "--y-range",
    "0.05:0.95",
];
