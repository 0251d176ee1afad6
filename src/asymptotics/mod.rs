//! Stage 3, asymptotics: the closed-form series of Section 3 evaluated for a vehicle. Takes the
//! nondimensional parameters and phi0; gives the coefficients a2, b2, a4, ... and the series
//! v(t) they define ([`coefficients`]), the exact averaged dynamics at any amplitude with its
//! series to any order, radius of convergence and true reversal amplitudes ([`exact`]), and maps
//! of where the mean acceleration changes sign over two parameters ([`reversal`]).

pub mod coefficients;
pub mod exact;
mod quadrature;
pub mod reversal;
pub mod steady;

/// The definition printed beside every mean acceleration.
pub const MEAN_ACCELERATION: &str = "mean acceleration: slope of the per-period average of the velocity, a_bar = a2 eps^2 + a4 eps^4 + a6 eps^6 + O(eps^8)";
