//! The emitted model. With the `derive` feature the files come fresh from `build.rs`
//! (`$OUT_DIR/generated/`); without it, from the committed `generated/`.

pub mod series;

/// (sin x, cos x), as every model function and the steering input compute them: the `libm`
/// crate's pure-Rust port of the fdlibm kernels (error below 1 ulp). It is inlined into the
/// right-hand sides (about 14 ns latency here against 18 ns for the platform's `sin_cos`, three
/// calls per right-hand side) and gives the same bits on every platform, so the committed
/// figures do not depend on the system's maths library.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

macro_rules! generated {
    ($file:literal) => {
        #[cfg(feature = "derive")]
        include!(concat!(env!("OUT_DIR"), "/generated/", $file));
        #[cfg(not(feature = "derive"))]
        include!(concat!(env!("CARGO_MANIFEST_DIR"), "/generated/", $file));
    };
}

/// Dimensional equations of motion in inertial coordinates: M, B, W, W' q', T, v1.
pub mod dynamics {
    generated!("model.rs");
}

/// Nondimensional body-frame model and the reduced ODE v' = F.
pub mod reduced {
    generated!("reduced.rs");
}

/// Closed forms of the perturbation expansion about phi0 = 0 and pi.
pub mod expansion {
    generated!("expansion.rs");
}

/// Determinants of eq (31)'s matrix A and its principal minors.
pub mod determinants {
    generated!("determinants.rs");
}

/// The freshly derived files, for the bootstrap test that compares them with `generated/`.
#[cfg(feature = "derive")]
pub const DERIVED_FILES: [(&str, &str); 5] = [
    (
        "model.rs",
        include_str!(concat!(env!("OUT_DIR"), "/generated/model.rs")),
    ),
    (
        "reduced.rs",
        include_str!(concat!(env!("OUT_DIR"), "/generated/reduced.rs")),
    ),
    (
        "expansion.rs",
        include_str!(concat!(env!("OUT_DIR"), "/generated/expansion.rs")),
    ),
    (
        "determinants.rs",
        include_str!(concat!(env!("OUT_DIR"), "/generated/determinants.rs")),
    ),
    (
        "closed_forms.md",
        include_str!(concat!(env!("OUT_DIR"), "/generated/closed_forms.md")),
    ),
];
