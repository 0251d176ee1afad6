//! A sweep and an exact map as Slurm job arrays on a real Slurm (`.ci/run` starts a one-node
//! cluster with `.ci/slurm-cluster`): `contrib/slurm/submit.sh` runs 4 shards and the dependent
//! merge job; the merged CSV, sidecar and summary (the map's picture) must equal the same run
//! as one process byte for byte.
//! Then one shard's output is removed: `merge` must refuse, naming its frequencies and shard,
//! `merge --missing` must print its number, and rerunning only that shard as the README says
//! must complete the merge. Skipped, saying why, where `sbatch` is not on the PATH or no Slurm
//! controller answers; with TWISTCAR_REQUIRE_SLURM=1 (set by `.ci/run`) it fails instead.

mod common;

use std::path::Path;
use std::process::Command;

/// A small two-parameter sweep (mu x omega, 3 x 11 points) whose lines cross skid-state
/// transitions, so the merged summary bisects across shard boundaries.
const SWEEP: [&str; 10] = [
    "--preset",
    "robot-hybrid",
    "--omega-min",
    "0.5",
    "--omega-max",
    "3",
    "--step",
    "0.25",
    "--mu",
    "0.2:0.4:0.1",
];

/// A small exact reversal map on [`common::cli::LANDSHARK_PLANE`].
const EXACT_MAP: [&str; 6] = ["--nx", "24", "--ny", "16", "--exact", "--reversal"];

fn slurm_missing() -> Option<String> {
    let sbatch = Command::new("sbatch").arg("--version").output();
    if sbatch.is_err() {
        return Some(
            "sbatch is not on the PATH (Debian: slurm-wlm; .ci/run starts a one-node cluster)"
                .into(),
        );
    }
    let ping = Command::new("scontrol").arg("ping").output();
    match ping {
        Ok(o) if String::from_utf8_lossy(&o.stdout).contains("UP") => None,
        _ => Some("no Slurm controller answers `scontrol ping` (see .ci/slurm-cluster)".into()),
    }
}

fn run(cmd: &mut Command) -> std::process::Output {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{cmd:?}: {}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

fn same_bytes(a: &Path, b: &Path) {
    assert!(
        std::fs::read(a).unwrap() == std::fs::read(b).unwrap(),
        "{} differs from {}",
        a.display(),
        b.display()
    );
}

#[test]
fn a_sweep_and_an_exact_map_as_slurm_arrays_merge_to_the_single_process_results() {
    if let Some(why) = slurm_missing() {
        assert!(
            std::env::var("TWISTCAR_REQUIRE_SLURM").is_err(),
            "TWISTCAR_REQUIRE_SLURM is set but {why}"
        );
        eprintln!("skipped: {why}");
        return;
    }
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let bin = env!("CARGO_BIN_EXE_twistcar");
    let dir = common::cli::scratch_dir("slurm");
    let (single, shards) = (dir.join("single"), dir.join("shards"));
    std::fs::create_dir_all(&single).unwrap();

    let start = std::time::Instant::now();
    run(Command::new(bin)
        .arg("sweep")
        .args(SWEEP)
        .args(["--out", "sweep.csv", "--summary", "sweep_summary.json"])
        .current_dir(&single));
    let one_process = start.elapsed().as_secs_f64();

    let start = std::time::Instant::now();
    run(Command::new(root.join("contrib/slurm/submit.sh"))
        .arg("4")
        .arg(&shards)
        .arg("sweep")
        .args(SWEEP)
        .env("SBATCH_WAIT", "1")
        .env("TWISTCAR", bin)
        .current_dir(&dir));
    let array = start.elapsed().as_secs_f64();
    eprintln!(
        "one process {one_process:.2} s, 4-task array and merge {array:.2} s (Slurm's scheduling included)"
    );
    for name in ["sweep.csv", "sweep.json", "sweep_summary.json"] {
        same_bytes(&single.join(name), &shards.join(name));
    }
    for k in 1..=4 {
        let sidecar = std::fs::read_to_string(shards.join(format!("shard_{k}.json"))).unwrap();
        assert!(
            sidecar.contains(&format!("\"shard\": \"{k}/4\"")),
            "shard {k}'s sidecar"
        );
        assert!(
            sidecar.contains("Slurm array task"),
            "shard {k} took its shard from Slurm"
        );
    }

    // a lost shard is named, and rerunning only it completes the merge
    std::fs::remove_file(shards.join("shard_3.csv")).unwrap();
    let listed: Vec<String> = (1..=4)
        .filter(|&k| k != 3)
        .map(|k| shards.join(format!("shard_{k}.csv")).display().to_string())
        .collect();
    let refused = Command::new(bin)
        .arg("merge")
        .args(&listed)
        .args(["--out", dir.join("merged.csv").to_str().unwrap()])
        .output()
        .unwrap();
    let why = String::from_utf8_lossy(&refused.stderr);
    assert_eq!(refused.status.code(), Some(2), "{why}");
    assert!(why.contains("incomplete") && why.contains("3/4"), "{why}");
    assert!(!dir.join("merged.csv").exists(), "nothing written");
    let missing = run(Command::new(bin)
        .arg("merge")
        .arg("--missing")
        .args(&listed));
    assert_eq!(String::from_utf8_lossy(&missing.stdout).trim(), "3");
    std::fs::remove_file(shards.join("sweep.csv")).unwrap();
    run(Command::new("sbatch")
        .args(["--wait", "--array=3"])
        .arg(root.join("contrib/slurm/shard.sbatch"))
        .arg(&shards)
        .arg("sweep")
        .args(SWEEP)
        .env("TWISTCAR_SHARDS", "4")
        .env("TWISTCAR", bin)
        .current_dir(&dir));
    run(Command::new("sbatch")
        .arg("--wait")
        .arg(root.join("contrib/slurm/merge.sbatch"))
        .arg(&shards)
        .arg("sweep")
        .env("TWISTCAR", bin)
        .current_dir(&dir));
    for name in ["sweep.csv", "sweep.json", "sweep_summary.json"] {
        same_bytes(&single.join(name), &shards.join(name));
    }

    // an exact reversal map as a 4-task array: CSV, sidecar and picture as one process's
    let maps = dir.join("maps");
    run(Command::new(bin)
        .arg("map")
        .args(common::cli::LANDSHARK_PLANE)
        .args(EXACT_MAP)
        .args(["--out", "map.png", "--csv", "map.csv"])
        .current_dir(&single));
    run(Command::new(root.join("contrib/slurm/submit.sh"))
        .arg("4")
        .arg(&maps)
        .arg("map")
        .args(common::cli::LANDSHARK_PLANE)
        .args(EXACT_MAP)
        .env("SBATCH_WAIT", "1")
        .env("TWISTCAR", bin)
        .current_dir(&dir));
    for name in ["map.csv", "map.json", "map.png"] {
        same_bytes(&single.join(name), &maps.join(name));
    }
    std::fs::remove_dir_all(dir).unwrap();
}
