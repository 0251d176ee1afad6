//! `twistcar merge` without a cluster: shards taken from `--shard` and from the Slurm array
//! variables merge to the bytes of the whole sweep; shards of different sweeps, a shard given
//! twice and a missing shard are refused with what is wrong named, and nothing is written.

mod common;

use common::cli::scratch_dir;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const SWEEP: [&str; 8] = [
    "--preset",
    "robot-hybrid",
    "--omega-min",
    "0.5",
    "--omega-max",
    "3",
    "--step",
    "0.25",
];

fn twistcar(args: &[&str], env: &[(&str, String)], dir: &Path) -> Output {
    let mut c = Command::new(env!("CARGO_BIN_EXE_twistcar"));
    c.args(args).current_dir(dir);
    for (k, v) in env {
        c.env(k, v);
    }
    // the environment of a test run inside a Slurm job must not leak into the shards
    for k in [
        "SLURM_ARRAY_TASK_ID",
        "SLURM_ARRAY_TASK_MIN",
        "SLURM_ARRAY_TASK_MAX",
        "SLURM_ARRAY_TASK_COUNT",
        "SLURM_ARRAY_TASK_STEP",
    ] {
        if !env.iter().any(|(name, _)| name == &k) {
            c.env_remove(k);
        }
    }
    c.output().unwrap()
}

fn ok(out: Output) -> Output {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// The sweep run whole in `dir/whole` and as `n` shards in `dir/shards` (Slurm variables for
/// array indices starting at 5); returns the shards' CSVs.
fn whole_and_shards(dir: &Path, n: usize, extra: &[&str]) -> Vec<PathBuf> {
    let (whole, shards) = (dir.join("whole"), dir.join("shards"));
    std::fs::create_dir_all(&whole).unwrap();
    std::fs::create_dir_all(&shards).unwrap();
    let mut args: Vec<&str> = vec!["sweep"];
    args.extend(SWEEP);
    args.extend(extra);
    let mut whole_args = args.clone();
    whole_args.extend(["--out", "sweep.csv", "--summary", "sweep_summary.json"]);
    ok(twistcar(&whole_args, &[], &whole));
    (1..=n)
        .map(|k| {
            let name = format!("shard_{k}.csv");
            let mut shard_args = args.clone();
            shard_args.extend(["--out", &name]);
            let env = [
                ("SLURM_ARRAY_TASK_ID", (4 + k).to_string()),
                ("SLURM_ARRAY_TASK_MIN", "5".to_string()),
                ("SLURM_ARRAY_TASK_MAX", (4 + n).to_string()),
                ("SLURM_ARRAY_TASK_COUNT", n.to_string()),
            ];
            ok(twistcar(&shard_args, &env, &shards));
            shards.join(name)
        })
        .collect()
}

fn paths(shards: &[PathBuf]) -> Vec<&str> {
    shards.iter().map(|p| p.to_str().unwrap()).collect()
}

#[test]
fn shards_from_slurm_variables_merge_to_the_whole_sweep_byte_for_byte() {
    let dir = scratch_dir("merge-whole");
    // one frequency per shard: every pair of neighbouring rows lies in two shards, so the
    // transition the summary bisects (rear skid appears near 2.88 rad/s) crosses a boundary
    let shards = whole_and_shards(&dir, 11, &[]);
    let merged = dir.join("merged");
    std::fs::create_dir_all(&merged).unwrap();
    // given out of order
    let mut args = vec!["merge"];
    args.extend(paths(&shards).into_iter().rev());
    args.extend(["--out", "sweep.csv", "--summary", "sweep_summary.json"]);
    ok(twistcar(&args, &[], &merged));
    for name in ["sweep.csv", "sweep.json", "sweep_summary.json"] {
        assert!(
            std::fs::read(dir.join("whole").join(name)).unwrap()
                == std::fs::read(merged.join(name)).unwrap(),
            "{name} differs from the whole sweep's"
        );
    }
    // each shard says which part it ran and where that came from
    let sidecar = std::fs::read_to_string(dir.join("shards/shard_2.json")).unwrap();
    assert!(sidecar.contains("\"shard\": \"2/11\""), "{sidecar}");
    assert!(sidecar.contains("Slurm array task 6"), "{sidecar}");
    // the merged summary located the transition between two shards' rows
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(merged.join("sweep_summary.json")).unwrap())
            .unwrap();
    assert!(!summary["transitions"].as_array().unwrap().is_empty());
    std::fs::remove_dir_all(dir).unwrap();
}

/// A grid over mu and eps besides omega: rows in the documented order with a column per ranged
/// axis, one summary per line, and the shards merge to it.
#[test]
fn a_grid_over_mu_and_eps_runs_in_order_and_merges() {
    let dir = scratch_dir("merge-grid");
    let shards = whole_and_shards(&dir, 4, &["--mu", "0.2:0.4:0.1", "--eps", "0.5:0.6:0.1"]);
    let whole = dir.join("whole");
    let body = std::fs::read_to_string(whole.join("sweep.csv")).unwrap();
    assert!(body.starts_with("mu,eps,omega,psi,"), "{}", &body[..40]);
    let points: Vec<Vec<String>> = body
        .lines()
        .skip(1)
        .map(|l| l.split(',').take(3).map(String::from).collect())
        .collect();
    assert_eq!(points.len(), 3 * 2 * 11);
    // mu outermost, then eps, omega innermost
    assert_eq!(points[0], ["0.2", "0.5", "0.5"]);
    assert_eq!(points[1], ["0.2", "0.5", "0.75"]);
    assert_eq!(points[11], ["0.2", "0.6", "0.5"]);
    assert_eq!(points[22], ["0.3", "0.5", "0.5"]);
    assert_eq!(points[65], ["0.4", "0.6", "3.0"]);
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(whole.join("sweep_summary.json")).unwrap())
            .unwrap();
    assert_eq!(summary["axes"], serde_json::json!(["mu", "eps"]));
    let lines = summary["lines"].as_array().unwrap();
    assert_eq!(lines.len(), 6);
    assert_eq!(
        (lines[1]["mu"].as_f64(), lines[1]["eps"].as_f64()),
        (Some(0.2), Some(0.6))
    );
    assert_eq!(lines[1]["summary"]["rows"], 11);
    let merged = dir.join("merged");
    std::fs::create_dir_all(&merged).unwrap();
    let mut args = vec!["merge"];
    args.extend(paths(&shards));
    args.extend(["--out", "sweep.csv", "--summary", "sweep_summary.json"]);
    ok(twistcar(&args, &[], &merged));
    for name in ["sweep.csv", "sweep.json", "sweep_summary.json"] {
        assert!(
            std::fs::read(whole.join(name)).unwrap() == std::fs::read(merged.join(name)).unwrap(),
            "{name} differs from the whole grid's"
        );
    }
    // a range is refused where one value is meant, and a bad range names its flag
    let refused = twistcar(
        &[
            "periodic",
            "--preset",
            "robot-hybrid",
            "--mu",
            "0.2:0.4:0.1",
        ],
        &[],
        &dir,
    );
    let e = String::from_utf8_lossy(&refused.stderr);
    assert!(
        !refused.status.success() && e.contains("`--mu` takes one value here"),
        "{e}"
    );
    let mut args = vec!["sweep"];
    args.extend(SWEEP);
    args.extend(["--d", "0.2:0.1:0.05", "--out", "x.csv"]);
    let refused = twistcar(&args, &[], &dir);
    let e = String::from_utf8_lossy(&refused.stderr);
    assert!(
        !refused.status.success() && e.contains("`--d` range 0.2:0.1:0.05"),
        "{e}"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn merge_refuses_missing_doubled_and_foreign_shards_naming_them() {
    let dir = scratch_dir("merge-refused");
    let shards = whole_and_shards(&dir, 4, &[]);
    let out = dir.join("merged.csv");
    let merge = |list: &[&str], extra: &[&str]| {
        let mut args = vec!["merge"];
        args.extend(list);
        args.extend(["--out", out.to_str().unwrap()]);
        args.extend(extra);
        twistcar(&args, &[], &dir)
    };
    let refused = |list: &[&str], words: &[&str]| {
        let o = merge(list, &[]);
        let e = String::from_utf8_lossy(&o.stderr).to_string();
        assert_eq!(o.status.code(), Some(2), "{e}");
        for w in words {
            assert!(e.contains(w), "`{w}` not in: {e}");
        }
        assert!(!out.exists(), "nothing written");
    };
    let all = paths(&shards);
    // shard 2 of 4 holds omega 1.0 .. 1.5 of the 11 frequencies
    refused(
        &[all[0], all[2], all[3]],
        &[
            "incomplete",
            "3 of 11",
            "omega = 1.0, omega = 1.25, omega = 1.5",
            "2/4",
        ],
    );
    let missing = merge(&[all[0], all[2]], &["--missing"]);
    assert_eq!(String::from_utf8_lossy(&missing.stdout).trim(), "2,4");
    assert!(!out.exists());
    refused(
        &[all[0], all[1], all[1], all[2], all[3]],
        &["more than one shard", "1.0"],
    );
    // a shard of another sweep (another friction coefficient)
    let foreign_dir = dir.join("foreign");
    std::fs::create_dir_all(&foreign_dir).unwrap();
    let mut args = vec!["sweep"];
    args.extend(SWEEP);
    args.extend(["--mu", "0.4", "--shard", "3/4", "--out", "shard_3.csv"]);
    ok(twistcar(&args, &[], &foreign_dir));
    let foreign = foreign_dir.join("shard_3.csv");
    refused(
        &[all[0], all[1], foreign.to_str().unwrap(), all[3]],
        &["not shards of one run", "--mu 0.4"],
    );
    // a CSV that is not a sweep's
    std::fs::write(dir.join("other.csv"), "x\n1\n").unwrap();
    std::fs::write(dir.join("other.json"), "{\"parameters\": {}}").unwrap();
    let other = dir.join("other.csv");
    refused(&[all[0], other.to_str().unwrap()], &["is not a shard"]);
    std::fs::remove_dir_all(dir).unwrap();
}

/// Maps shard by rows: the plain and the exact map's shards merge to the whole run's CSV,
/// sidecar and picture, byte for byte; a missing shard is named by its cells and number.
#[test]
fn map_shards_merge_to_the_whole_map_and_its_picture() {
    let dir = scratch_dir("merge-map");
    let mut plane = common::cli::LANDSHARK_PLANE.to_vec();
    plane.extend(["--nx", "12", "--ny", "10"]);
    for (name, extra) in [
        ("plain", &[][..]),
        ("exact", &["--exact", "--reversal"][..]),
        (
            "steady",
            &["--exact", "--eps", "1", "--rolling", "0.5,0.5"][..],
        ),
    ] {
        let (whole, shards) = (dir.join(name).join("whole"), dir.join(name).join("shards"));
        std::fs::create_dir_all(&whole).unwrap();
        std::fs::create_dir_all(&shards).unwrap();
        let mut args = vec!["map"];
        args.extend(&plane);
        args.extend(extra);
        let mut whole_args = args.clone();
        whole_args.extend(["--out", "map.svg", "--csv", "map.csv"]);
        ok(twistcar(&whole_args, &[], &whole));
        let mut csvs = vec![];
        for k in 1..=3 {
            let csv = format!("shard_{k}.csv");
            let shard = format!("{k}/3");
            let mut shard_args = args.clone();
            shard_args.extend(["--shard", &shard, "--csv", &csv]);
            let out = ok(twistcar(&shard_args, &[], &shards));
            assert!(String::from_utf8_lossy(&out.stdout).contains("no picture"));
            assert!(!shards.join("map.png").exists(), "a shard draws no picture");
            csvs.push(shards.join(csv).display().to_string());
        }
        let list: Vec<&str> = csvs.iter().map(String::as_str).collect();
        let mut merge = vec!["merge"];
        merge.extend(&list);
        merge.extend(["--out", "map.csv", "--picture", "map.svg"]);
        ok(twistcar(&merge, &[], &shards));
        for file in ["map.csv", "map.json", "map.svg"] {
            assert!(
                std::fs::read(whole.join(file)).unwrap()
                    == std::fs::read(shards.join(file)).unwrap(),
                "{name}: {file} differs from the whole map's"
            );
        }
        // rows 3..6 of 10 are shard 2's
        let mut partial = vec!["merge", list[0], list[2], "--out", "again.csv"];
        let refused = twistcar(&partial, &[], &shards);
        let e = String::from_utf8_lossy(&refused.stderr);
        assert_eq!(refused.status.code(), Some(2), "{e}");
        assert!(
            e.contains("36 of 120 grid points") && e.contains("2/3"),
            "{e}"
        );
        partial.push("--summary");
        partial.push("s.json");
        let refused = twistcar(&partial, &[], &shards);
        assert!(String::from_utf8_lossy(&refused.stderr).contains("`--summary` is a sweep's"));
        // a row that lost its last field is named, not read
        let third = std::fs::read_to_string(&csvs[2]).unwrap();
        let (first, rest) = third.split_once('\n').unwrap();
        let cut = first.rsplit_once(',').unwrap().0;
        std::fs::write(&csvs[2], format!("{cut}\n{rest}")).unwrap();
        let refused = twistcar(&merge, &[], &shards);
        let e = String::from_utf8_lossy(&refused.stderr);
        assert_eq!(refused.status.code(), Some(2), "{e}");
        assert!(
            e.contains("shard_3.csv` row 1") && e.contains("fields, the header has"),
            "{e}"
        );
    }
    std::fs::remove_dir_all(dir).unwrap();
}

/// A shard's header says which values of a ranged axis its rows hold: the header's contact
/// line shows the grid's first mu, the grid line what the shard itself runs (its CSV's rows).
#[test]
fn a_shards_header_describes_the_shard() {
    let dir = scratch_dir("merge-header");
    let grid_line = |shard: &str| {
        let csv = dir.join(format!("sweep-{}.csv", shard.replace('/', "of")));
        let out = twistcar(
            &[
                "sweep",
                "--preset",
                "robot-hybrid",
                "--omega-min",
                "2.5",
                "--omega-max",
                "2.6",
                "--count",
                "2",
                "--mu",
                "0.4:0.5:0.1",
                "--shard",
                shard,
                "--out",
                csv.to_str().unwrap(),
            ],
            &[],
            &dir,
        );
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        let rows = std::fs::read_to_string(&csv).unwrap();
        let line = text
            .lines()
            .find(|l| l.starts_with("grid: mu"))
            .unwrap()
            .to_string();
        (line, rows)
    };
    let (first, rows) = grid_line("1/2");
    assert!(
        first.contains("this shard's rows hold mu = 0.4;"),
        "{first}"
    );
    assert!(
        rows.lines().skip(1).all(|r| r.starts_with("0.4,")),
        "{rows}"
    );
    let (second, rows) = grid_line("2/2");
    assert!(
        second.contains("this shard's rows hold mu = 0.5;"),
        "{second}"
    );
    assert!(rows.lines().all(|r| r.starts_with("0.5,")), "{rows}");
    assert!(second.contains("the lines above show mu = 0.4, the grid's first"));
    std::fs::remove_dir_all(&dir).unwrap();
}
