//! Twistcar: the nonholonomic two-link vehicle of "Nonholonomic dynamics of the Twistcar vehicle:
//! asymptotic analysis and hybrid dynamics of frictional skidding", derived symbolically at build
//! time and simulated numerically at run time.
//!
//! Pipeline: `src/derivation` (build time, Symbolica: Lagrangian -> reduction -> expansion ->
//! determinants -> emitted code) -> [`model`] (the emitted code) -> [`coefficients`] ->
//! [`crosscheck`] (independent numerical checks, errata) -> [`figures`] -> [`cli`].
//!
//! From a vehicle's parameters to its closed-form coefficients, checked against simulation:
//!
//! ```
//! use twistcar::asymptotics::coefficients::Coefficients;
//! use twistcar::crosscheck::mean_acceleration::fitted_a2_a4;
//! use twistcar::crosscheck::verify::{DEFAULT_EPS, verify};
//! use twistcar::params::{Phi0, Preset};
//!
//! // Section 2's robot in the nondimensional parameters of eq (10)
//! let robot = Preset::Robot.physical().unwrap().nondimensional();
//! let c = Coefficients::new(&robot, Phi0::Pi);
//! // Section 3.3: with the robot's inertias it moves backwards (the forward speed v1 decreases)
//! assert!(c.v1_a2 < 0.0);
//!
//! // a2 and a4 recovered from simulations of v' = F alone, without the series
//! let (a2, a4) = fitted_a2_a4(&robot, Phi0::Pi);
//! assert!((a2 - c.a2).abs() < 1e-7 * c.a2.abs() && (a4 - c.a4).abs() < 1e-4 * c.a4.abs());
//!
//! // the series' errors against simulation shrink as eps^4 and eps^6
//! let report = verify(&robot, Phi0::Pi, &DEFAULT_EPS, |_, _| {});
//! assert!(report.v.slopes_ok(0.3));
//! ```

pub mod params;
pub mod model;
pub mod asymptotics;
pub mod simulation;
pub mod scenarios;
pub mod crosscheck;
pub mod io;
pub mod report;
pub mod figures;
pub mod cli;
