//! The committed `generated/` must be what a fresh derivation produces (prost's bootstrap test).
//! With the `derive` feature the build script has just run the derivation; on a mismatch the
//! fresh file is written into `generated/` so that `git diff` shows the change, and the test fails.

#[cfg(feature = "derive")]
#[test]
fn committed_generated_code_matches_a_fresh_derivation() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("generated");
    let mut stale = vec![];
    for (name, fresh) in twistcar::model::DERIVED_FILES {
        let path = dir.join(name);
        if std::fs::read_to_string(&path).ok().as_deref() != Some(fresh) {
            std::fs::write(&path, fresh).unwrap();
            stale.push(name);
        }
    }
    assert!(
        stale.is_empty(),
        "generated/ was stale and has been rewritten: {stale:?}; review `git diff generated/` and commit"
    );
}
