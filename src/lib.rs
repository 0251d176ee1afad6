//! Twistcar: the nonholonomic two-link vehicle of "Nonholonomic dynamics of the Twistcar vehicle:
//! asymptotic analysis and hybrid dynamics of frictional skidding", derived symbolically at build
//! time and simulated numerically at run time.
//!
//! The pipeline, one module per stage, each importing only the stages before it
//! (`tests/layering/` reads this list and the source and checks it, that the faces `figures`
//! and `cli` use only `params`, `results` and `output`, and that no two files refer to each
//! other):
//!
//! 0. `derive/`, the generator, a crate of its own (build time only, Symbolica, run by
//!    `build.rs`): Lagrangian -> body-frame reduction -> perturbation expansion (and the steady
//!    speed with rolling resistance) -> determinants -> emitted Rust in `generated/`.
//! 1. [`params`]: the vehicle (dimensional and nondimensional, eq 10), the steering input, the
//!    friction contact, the rolling resistance, the paper's presets.
//! 2. [`model`]: what `generated/` provides (M, B, W of eqs 6-9; M_b, S, g, f1, f2, f3 of eqs
//!    12-16; the series coefficients; the determinants of eq 31).
//! 3. [`asymptotics`]: the closed-form coefficients and series for a vehicle, the exact mean
//!    acceleration, reversal maps, the exact steady motion with rolling resistance.
//! 4. [`simulation`]: the no-skid DAE, the reduced ODE, the hybrid friction model, steady
//!    periodic motion and frequency sweeps, on an integrator with event location.
//! 5. [`scenarios`]: the paper's worked examples (Sections 2, 3.3 and 5), built once from
//!    presets; Section 5's sweeps and runs.
//! 6. [`crosscheck`]: independent numerical checks of every coefficient and the errata report.
//! 7. [`results`]: the library's API: one typed request and one function per task (a run, a
//!    periodic orbit, a sweep, a branch, a map, a verification, the series and the figures'
//!    numbers), each with an example; the types a request is built from are named here too.
//! 8. [`output`]: the one output layer: CSV tables (header, rows and sidecar from one column
//!    specification), whole-file writing, the inputs behind each output, the text reports, the
//!    README's summary.
//! 9. [`figures`]: the paper's figures drawn from the results, with their data and
//!    `figures/summary.json`.
//! 10. [`cli`]: the `twistcar` command line (clap arguments -> typed options -> one module per
//!     subcommand, each a request to [`results`] and its result handed to [`output`]).
//!
//! The bench (`cargo bench --bench twistcar`) lives in `benches/`, outside the product.
//!
//! Below the stages, any of them may use two utilities that know nothing of the model:
//! [`parallel`] (a map over all cores) and [`csv`] (CSV fields, rows and tables as text).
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
//! // the series' errors against simulation and the exact formula shrink as eps^(2k+2)
//! let report = verify(&robot, Phi0::Pi, &DEFAULT_EPS, |_, _| {}).unwrap();
//! assert!(report.v.slopes_ok(0.3));
//! ```

pub mod asymptotics;
pub mod cli;
pub mod crosscheck;
pub mod csv;
pub mod figures;
pub mod model;
pub mod output;
pub mod parallel;
pub mod params;
pub mod results;
pub mod scenarios;
pub mod simulation;
