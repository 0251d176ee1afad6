//! The hybrid model's skid states and a recorded state with its contact, as the faces read
//! them (the runs themselves are in [`super::run`], [`super::periodic`], [`super::section5`]).

pub use crate::simulation::hybrid::{ContactSample, MODE_NAMES, mode_index};
