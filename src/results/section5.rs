//! Section 5's robot with friction: its sweeps over omega for both normal-force variants, the
//! runs of Figures 6 and 7 with their contacts, the branch and its bifurcations, computed once by
//! [`Section5::compute`] inside [`super::PaperResults`].

pub use crate::scenarios::{
    FIG6_OMEGA, FIG7_OMEGA, SECTION5_SWEEP, Section5, Section5Variant, section5_vehicle,
};
