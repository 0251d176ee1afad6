//! The SciPy peers of `benches/peers/`: found, run, and checked to compute the same motion as
//! the Rust code before their time is set beside it.

use std::path::{Path, PathBuf};
use twistcar::simulation::sweep::SweepRow;

/// The file every peer folder holds (the model the peer scripts share).
const PEER_MARKER: &str = "twistcar_model.py";

/// The folder of the peer scripts, found at run time: `--peers` if given, else `benches/peers`
/// of the repository that holds the current folder (searched upwards), else an error saying
/// how to name it.
pub fn peer_folder(explicit: Option<&Path>) -> anyhow::Result<PathBuf> {
    if let Some(dir) = explicit {
        anyhow::ensure!(
            dir.join(PEER_MARKER).is_file(),
            "`--peers` {} holds no {PEER_MARKER}: not the peer scripts' folder",
            dir.display()
        );
        return Ok(dir.to_path_buf());
    }
    let here = std::env::current_dir()
        .map_err(|e| anyhow::anyhow!("`--peers`: the current folder is unreadable ({e})"))?;
    here.ancestors()
        .map(|d| d.join("benches/peers"))
        .find(|d| d.join(PEER_MARKER).is_file())
        .ok_or_else(|| {
            anyhow::anyhow!(
                "`--peers`: no benches/peers/{PEER_MARKER} in {} or a folder above it: run from the twistcar repository or pass --peers DIR",
                here.display()
            )
        })
}

/// Runs `python script --repeats N` and reads its one-line JSON report (which has `seconds`).
pub fn run_peer(
    python: &std::path::Path,
    script: &std::path::Path,
    repeats: usize,
) -> anyhow::Result<serde_json::Value> {
    use anyhow::Context;
    let out = std::process::Command::new(python)
        .arg(script)
        .args(["--repeats", &repeats.to_string()])
        .output()
        .with_context(|| format!("`--peer-python` {}: cannot run it", python.display()))?;
    anyhow::ensure!(
        out.status.success(),
        "peer {} failed: {}",
        script.display(),
        String::from_utf8_lossy(&out.stderr).trim()
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout)
        .with_context(|| format!("peer {} printed no JSON", script.display()))?;
    anyhow::ensure!(
        v["seconds"].as_f64().is_some(),
        "peer {} reports no `seconds`",
        script.display()
    );
    Ok(v)
}

/// Relative gap of S beyond which a frequency counts as a different motion in the peer.
pub const PEER_S_TOLERANCE: f64 = 1e-5;
/// The share of frequencies on which the peer may reach another steady motion (near skid-state
/// transitions nearby frequencies reach different motions from rest) before no ratio is shown.
pub const PEER_MAX_MISMATCH: f64 = 0.1;

/// The peer's no-skid run against the Rust run's final (x, y, theta): the peer's seconds, or
/// an error when the two end apart (1e-6 relative).
pub fn dae_peer_seconds(peer: &serde_json::Value, ours: [f64; 3]) -> anyhow::Result<Option<f64>> {
    let f = &peer["final"];
    let fin = ["x", "y", "theta"].map(|k| f[k].as_f64().unwrap_or(f64::NAN));
    let gap = (0..3).map(|i| (fin[i] - ours[i]).abs()).fold(0.0, f64::max)
        / ours.iter().fold(1e-300f64, |m, v| m.max(v.abs()));
    anyhow::ensure!(
        gap < 1e-6,
        "the SciPy peer ends at (x, y, theta) = {fin:?}, the Rust run at {ours:?}: they do not compute the same motion (relative gap {gap:.1e})"
    );
    Ok(peer["seconds"].as_f64())
}

/// The peer's sweep against ours: its seconds and the rows where it reaches another S, or an
/// error when more than [`PEER_MAX_MISMATCH`] of them do.
pub fn sweep_peer_seconds(
    peer: &serde_json::Value,
    ours: &[SweepRow],
) -> anyhow::Result<(Option<f64>, usize)> {
    let peer_rows = peer["rows"].as_array().cloned().unwrap_or_default();
    anyhow::ensure!(
        peer_rows.len() == ours.len(),
        "the SciPy sweep has {} rows, the Rust one {}",
        peer_rows.len(),
        ours.len()
    );
    let differ = ours
        .iter()
        .zip(&peer_rows)
        .filter(|(ours, theirs)| {
            match (
                ours.steady().map(|r| r.distance_per_cycle),
                theirs["S"].as_f64(),
            ) {
                (Some(a), Some(b)) => (a - b).abs() > PEER_S_TOLERANCE * a.abs().max(b.abs()),
                (None, None) => false,
                _ => true,
            }
        })
        .count();
    anyhow::ensure!(
        differ as f64 <= PEER_MAX_MISMATCH * ours.len() as f64,
        "the SciPy sweep reaches another S (beyond {PEER_S_TOLERANCE:e} relative) at {differ} of {} frequencies: they do not compute the same motions",
        ours.len()
    );
    Ok((peer["seconds"].as_f64(), differ))
}
