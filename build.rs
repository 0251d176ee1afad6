//! Runs the symbolic derivation (the generator crate `derive/`, feature `derive`) and writes the
//! emitted files to `$OUT_DIR/generated/` and the generator's fixtures to `$OUT_DIR/fixtures/`.
//! The library compiles the former; without the feature it compiles the committed copies in
//! `generated/`, and `tests/bootstrap.rs` checks that the two agree.
//!
//! Symbolica runs only here, on one thread (its unlicensed mode allows one per machine).

#[cfg(feature = "derive")]
use twistcar_derive as derivation;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    #[cfg(feature = "derive")]
    derive();
}

/// The derivation thread's stack: 512 MiB, reserved, not used.
#[cfg(feature = "derive")]
const DERIVATION_STACK: usize = 512 << 20;

#[cfg(feature = "derive")]
fn derive() {
    use std::path::PathBuf;
    // SAFETY: the build script is single-threaded at this point.
    unsafe { std::env::set_var("SYMBOLICA_HIDE_BANNER", "1") };
    let out = PathBuf::from(std::env::var("OUT_DIR").unwrap()).join("generated");
    std::fs::create_dir_all(&out).unwrap();
    // One thread touches Symbolica (its unlicensed mode allows one). It gets a large stack as a
    // precaution: the build dependencies are unoptimised, and unoptimised code uses more stack.
    let ((files, stages), fixture_files) = std::thread::Builder::new()
        .name("derivation".into())
        .stack_size(DERIVATION_STACK)
        .spawn(|| (derivation::run(), derivation::fixtures::all()))
        .unwrap()
        .join()
        .expect("the derivation failed");
    for (name, contents) in files {
        let path = out.join(name);
        if std::fs::read_to_string(&path).ok().as_deref() != Some(contents.as_str()) {
            std::fs::write(&path, contents).unwrap();
        }
    }
    // the generator's fixture tests (tests/derivation.rs) compare these with derive/fixtures/;
    // they ran above, on the derivation's thread, because Symbolica may run on only one
    let fixtures = out.join("../fixtures");
    std::fs::create_dir_all(&fixtures).unwrap();
    for (name, contents) in fixture_files {
        std::fs::write(fixtures.join(name), contents).unwrap();
    }
    // Not part of the generated sources (it varies from run to run): the total, then each stage.
    let total: f64 = stages.iter().map(|(_, s)| s).sum();
    let mut times = format!("{total:.3} total\n");
    for (stage, seconds) in stages {
        times += &format!("{seconds:.3} {stage}\n");
    }
    std::fs::write(out.join("../derivation_seconds.txt"), times).unwrap();
}
