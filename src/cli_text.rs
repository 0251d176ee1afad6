//! Definitions printed beside every number they apply to.

pub const MEAN_ACCELERATION: &str = "mean acceleration: slope of the per-period average of the velocity, a_bar = a2 eps^2 + a4 eps^4 + O(eps^6)";
