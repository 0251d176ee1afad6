//! Twistcar: the nonholonomic two-link vehicle of "Nonholonomic dynamics of the Twistcar vehicle:
//! asymptotic analysis and hybrid dynamics of frictional skidding", derived symbolically at build
//! time and simulated numerically at run time.
//!
//! Pipeline: `src/derivation` (build time, Symbolica: Lagrangian -> reduction -> expansion ->
//! determinants -> emitted code) -> [`model`] (the emitted code) -> [`coefficients`] ->
//! [`crosscheck`] (independent numerical checks, errata) -> [`figures`] -> [`cli`].
//!
//! ```
//! use twistcar::{coefficients::Coefficients, params::{Phi0, Preset}};
//! let robot = Preset::Robot.physical().unwrap().nondimensional();
//! let c = Coefficients::new(&robot, Phi0::Pi);
//! // Section 3.3: with the robot's inertias the vehicle moves backwards (v1 decreases).
//! assert!(c.v1_a2 < 0.0);
//! ```

pub mod bench;
pub mod cli;
mod cli_text;
pub mod coefficients;
pub mod crosscheck;
pub mod figures;
pub mod model;
pub mod output;
pub mod params;
pub mod reversal;
pub mod series;
pub mod simulation;
