//! The lines a figure's subtitle is made of: the vehicle and the steering input.

use super::style::significant;
use crate::params::{Input, Physical};

/// A vehicle's SI parameters for a subtitle, leaving out the `varied` ones.
pub fn vehicle_line(p: &Physical, varied: &[&str]) -> String {
    crate::output::text::vehicle_with(p, |v| significant(v, 4), varied)
}

/// A steering input for a subtitle: phi = phi0 + eps cos(omega t) (or sin).
pub fn input_line(phi0: &str, input: &Input) -> String {
    format!(
        "phi = {}{} {}(omega t), omega = {} rad/s",
        if phi0 == "0" {
            String::new()
        } else {
            format!("{phi0} + ")
        },
        significant(input.eps, 4),
        if input.cosine { "cos" } else { "sin" },
        significant(input.omega, 4)
    )
}
