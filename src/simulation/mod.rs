//! The numeric runtime: integrator, the constrained (no-skid) simulation, the reduced ODE.

pub mod continuation;
pub mod dynamics;
pub mod events;
pub mod floquet;
pub mod hybrid;
pub mod input;
pub mod integrator;
pub mod mean_motion;
pub mod normal_forces;
pub mod noskid;
pub mod periodic;
pub mod reduced;
pub mod starts;
pub mod state;
pub mod sweep;
