//! `--rtol`/`--atol` on the commands that integrate (`simulate`, `periodic`, `sweep`): one
//! default, recorded where the results are, reaching the integrator, and refused out of bounds.
mod common;
use common::cli::*;

const PERIODIC: [&str; 6] = [
    "periodic",
    "--preset",
    "robot-hybrid",
    "--omega",
    "2.5",
    "--json",
];

fn periodic_at(tolerances: &[&str]) -> serde_json::Value {
    let mut args = PERIODIC.to_vec();
    args.extend(tolerances);
    json(&args)
}

/// The default is the library's `RUN_TOLERANCES` (rtol 1e-10, atol rtol / 100), recorded in the
/// JSON; a tighter pair reaches the integrator (S changes in its last digits) and S converges:
/// the default and the tighter run agree far better than the default and a looser one.
#[test]
fn periodic_records_and_uses_its_tolerances() {
    let default = periodic_at(&[]);
    let tolerances = &default["parameters"]["tolerances"];
    assert_eq!(tolerances["rtol"].as_f64(), Some(1e-10), "{tolerances}");
    assert_eq!(tolerances["atol"].as_f64(), Some(1e-12), "{tolerances}");
    let tight = periodic_at(&["--rtol", "1e-12", "--atol", "1e-15"]);
    let tolerances = &tight["parameters"]["tolerances"];
    assert_eq!(tolerances["rtol"].as_f64(), Some(1e-12), "{tolerances}");
    assert_eq!(tolerances["atol"].as_f64(), Some(1e-15), "{tolerances}");
    let loose = periodic_at(&["--rtol", "1e-6"]);
    assert_eq!(
        loose["parameters"]["tolerances"]["atol"].as_f64(),
        Some(1e-8)
    );
    let s = |v: &serde_json::Value| v["S"].as_f64().unwrap();
    assert_ne!(s(&default), s(&tight), "--rtol did not reach the runs");
    let (near, far) = (
        (s(&default) - s(&tight)).abs(),
        (s(&loose) - s(&tight)).abs(),
    );
    assert!(
        near < 1e-6 * s(&tight).abs() && near < far,
        "S {} (1e-10), {} (1e-12), {} (1e-6)",
        s(&default),
        s(&tight),
        s(&loose)
    );
}

/// A sweep's text header and its sidecar name the tolerances its runs used.
#[test]
fn sweep_records_its_tolerances() {
    let dir = scratch_dir("tolerances-sweep");
    let csv = dir.join("sweep.csv");
    let out = twistcar(&[
        "sweep",
        "--preset",
        "robot-hybrid",
        "--omega-min",
        "2.5",
        "--omega-max",
        "2.6",
        "--count",
        "2",
        "--rtol",
        "1e-9",
        "--out",
        csv.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let sidecar: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sweep.json")).unwrap()).unwrap();
    let tolerances = &sidecar["parameters"]["tolerances"];
    assert_eq!(tolerances["rtol"].as_f64(), Some(1e-9), "{tolerances}");
    // rtol / 100 up to the rounding of the product
    let atol = tolerances["atol"].as_f64().unwrap();
    assert!(
        (atol - 1e-11).abs() <= 4.0 * f64::EPSILON * 1e-11,
        "{tolerances}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn tolerances_out_of_bounds_are_refused_by_name() {
    for command in [
        &["periodic", "--preset", "robot-hybrid"][..],
        &[
            "sweep",
            "--preset",
            "robot-hybrid",
            "--out",
            "/tmp/never.csv",
        ],
        &["simulate", "--preset", "robot"],
    ] {
        for (bad, flag) in [
            (["--rtol", "1"], "--rtol"),
            (["--rtol", "1e-15"], "--rtol"),
            (["--atol", "0"], "--atol"),
            (["--atol", "-1"], "--atol"),
        ] {
            let mut args = command.to_vec();
            args.extend(bad);
            assert_refused(&args, flag);
        }
    }
}
