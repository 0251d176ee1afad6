//! Runs the symbolic derivation (`src/derivation`, feature `derive`) and writes the emitted files
//! to `$OUT_DIR/generated/`. The library compiles those; without the feature it compiles the
//! committed copies in `generated/`, and `tests/bootstrap.rs` checks that the two agree.
//!
//! Symbolica runs only here, on one thread (its unlicensed mode allows one per machine).

#[cfg(feature = "derive")]
#[path = "src/derivation/mod.rs"]
mod derivation;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    println!("cargo:rerun-if-changed=src/derivation");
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
    let (files, stages) = std::thread::Builder::new()
        .name("derivation".into())
        .stack_size(DERIVATION_STACK)
        .spawn(derivation::run)
        .unwrap()
        .join()
        .expect("the derivation failed");
    for (name, contents) in files {
        let path = out.join(name);
        if std::fs::read_to_string(&path).ok().as_deref() != Some(contents.as_str()) {
            std::fs::write(&path, contents).unwrap();
        }
    }
    // the derivation's unit test (tests/derivation.rs) compares this with its committed fixture
    let fixture = out.join("../fixture");
    std::fs::create_dir_all(&fixture).unwrap();
    std::fs::write(
        fixture.join("cart_pendulum.rs"),
        derivation::fixture::cart_pendulum(),
    )
    .unwrap();
    // Not part of the generated sources (it varies from run to run): the total, then each stage.
    let total: f64 = stages.iter().map(|(_, s)| s).sum();
    let mut times = format!("{total:.3} total\n");
    for (stage, seconds) in stages {
        times += &format!("{seconds:.3} {stage}\n");
    }
    std::fs::write(out.join("../derivation_seconds.txt"), times).unwrap();
}
