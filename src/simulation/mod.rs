//! The numeric runtime: integrator, the constrained (no-skid) simulation, the reduced ODE.

pub mod dynamics;
pub mod input;
pub mod integrator;
pub mod noskid;
pub mod reduced;
