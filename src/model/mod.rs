//! The emitted model. With the `derive` feature the files come fresh from `build.rs`
//! (`$OUT_DIR/generated/`); without it, from the committed `generated/`.

pub mod series;

use std::ops::{Add, Mul, Neg};

/// (sin x, cos x), as every model function and the steering input compute them: the `libm`
/// crate's pure-Rust port of the fdlibm kernels (error below 1 ulp). It is inlined into the
/// right-hand sides (about 14 ns latency here against 18 ns for the platform's `sin_cos`, three
/// calls per right-hand side) and gives the same bits on every platform, so the committed
/// figures do not depend on the system's maths library.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// A number the emitted expressions evaluate in: f64 for real angles, `Complex64` for the
/// complex angles of the mean acceleration's analytic continuation (`asymptotics::exact`). One
/// emitted body serves both: it keeps a `Number` on the left of every operation with the f64
/// parameters, and inverts and raises it through these methods (each the same operation the
/// concrete type's operators perform).
pub trait Number:
    Copy
    + Add<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Mul<f64, Output = Self>
{
    fn from_f64(x: f64) -> Self;
    /// 1 / self.
    fn recip(self) -> Self;
    fn powi(self, n: i32) -> Self;
}

impl Number for f64 {
    fn from_f64(x: f64) -> Self {
        x
    }
    fn recip(self) -> Self {
        1.0 / self
    }
    fn powi(self, n: i32) -> Self {
        f64::powi(self, n)
    }
}

impl Number for num_complex::Complex64 {
    fn from_f64(x: f64) -> Self {
        num_complex::Complex64::new(x, 0.0)
    }
    fn recip(self) -> Self {
        1.0 / self
    }
    fn powi(self, n: i32) -> Self {
        num_complex::Complex64::powi(&self, n)
    }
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
pub const DERIVED_FILES: [(&str, &str); 6] = [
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
    (
        "closed_forms.tex",
        include_str!(concat!(env!("OUT_DIR"), "/generated/closed_forms.tex")),
    ),
];
