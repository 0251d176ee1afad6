//! Independent numerical checks of the closed forms, and the errata report built on them.

pub mod body_frame_errata;
pub mod errata;
pub mod mean_acceleration;
pub mod paper;
pub mod table3_errata;
pub mod verify;
