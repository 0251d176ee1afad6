//! The bench's peer checks (`benches/twistcar/peers.rs`, compiled here as they are there): a
//! peer that reaches another final state or another sweep gets no ratio, the peer folder is
//! found or refused naming `--peers`, and the peer's report is read from its stdout.

#[path = "../benches/twistcar/peers.rs"]
mod peers;

use std::os::unix::fs::PermissionsExt;

/// A stand-in "python" that prints a peer report with the vehicle left at the origin.
fn fake_python(dir: &std::path::Path) -> std::path::PathBuf {
    let fake = dir.join("python");
    std::fs::write(
        &fake,
        "#!/bin/sh\necho '{\"seconds\": 1.0, \"final\": {\"x\": 0.0, \"y\": 0.0, \"theta\": 0.0}}'\n",
    )
    .unwrap();
    std::fs::set_permissions(&fake, std::fs::Permissions::from_mode(0o755)).unwrap();
    fake
}

#[test]
fn a_peer_that_computes_another_motion_gets_no_ratio() {
    let dir = std::env::temp_dir().join(format!("twistcar-bench-peers-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let report = peers::run_peer(&fake_python(&dir), &dir.join("noskid_dae.py"), 1).unwrap();
    let err = peers::dae_peer_seconds(&report, [1.5, -0.2, 0.3])
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("the SciPy peer ends at (x, y, theta) = [0.0, 0.0, 0.0]")
            && err.contains("they do not compute the same motion"),
        "{err}"
    );
    // the same final state gives the peer's time
    assert_eq!(
        peers::dae_peer_seconds(&report, [0.0; 3]).unwrap(),
        Some(1.0)
    );
    // a sweep of another length is refused before any row is compared
    let err = peers::sweep_peer_seconds(
        &serde_json::json!({"seconds": 1.0, "rows": [{"S": 0.1}]}),
        &[],
    )
    .unwrap_err()
    .to_string();
    assert!(
        err.contains("the SciPy sweep has 1 rows, the Rust one 0"),
        "{err}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_peer_folder_is_found_or_refused_naming_the_flag() {
    let peers_dir = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/peers");
    let found = peers::peer_folder(Some(std::path::Path::new(peers_dir))).unwrap();
    assert!(found.join("hybrid_sweep.py").is_file());
    let elsewhere = std::env::temp_dir();
    let err = peers::peer_folder(Some(&elsewhere))
        .unwrap_err()
        .to_string();
    assert!(
        err.contains("`--peers`") && err.contains("twistcar_model.py"),
        "{err}"
    );
    // without the flag it is searched above the current folder (the tests run in the package)
    assert!(
        peers::peer_folder(None)
            .unwrap()
            .join("twistcar_model.py")
            .is_file()
    );
}
