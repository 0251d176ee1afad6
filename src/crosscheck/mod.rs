//! Independent numerical checks of the closed forms, and the errata report built on them.

pub mod errata;
pub mod mean_acceleration;
pub mod paper;
pub mod verify;
