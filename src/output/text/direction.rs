//! The direction of travel in words, first in every report of a mean motion.

use crate::results::direction::{Direction, DirectionOver};

const FROM_V1: &str =
    "from the sign of the forward speed v1 = p1' . e1, e1 pointing from the rear axle to the joint";

/// One line per amplitude: (eps, direction, v1's and v's mean accelerations).
pub fn directions(rows: impl IntoIterator<Item = (f64, Direction, f64, f64)>) -> String {
    let mut text = format!("direction of travel from rest ({FROM_V1}):");
    for (eps, direction, v1, v) in rows {
        text += &format!(
            "\n  eps = {}: moves {} (mean acceleration of v1 {v1:+.6e}, of v {v:+.6e})",
            super::human(eps),
            direction.words()
        );
    }
    text
}

/// The direction over each interval of amplitudes between v1's reversals.
pub fn direction_intervals(over: &[DirectionOver]) -> String {
    let mut text = format!("direction of travel from rest ({FROM_V1}):");
    if let [only] = over {
        return text
            + &format!(
                "\n  moves {} for every eps in (0, {}]: it never reverses there",
                only.direction.words(),
                super::human(only.eps_to)
            );
    }
    let last = over.len() - 1;
    for (k, d) in over.iter().enumerate() {
        // the reversal amplitudes with the digits `reversal` prints them with
        let from = if k == 0 {
            "0".to_string()
        } else {
            format!("{:.12}", d.eps_from)
        };
        let (to, close) = if k == last {
            (super::human(d.eps_to), "]")
        } else {
            (format!("{:.12}", d.eps_to), ")")
        };
        text += &format!(
            "\n  eps in ({from}, {to}{close}: moves {}",
            d.direction.words()
        );
    }
    text
}

/// `reversal --plot`'s title: what the curve shows, as the sign changes found say.
pub fn reversal_title(velocity: crate::results::Velocity, roots: &[f64], eps_max: f64) -> String {
    use crate::results::Velocity;
    let what = match velocity {
        Velocity::V1 => "the direction of travel (v1)",
        Velocity::V => "the mean acceleration of v (not the direction of travel)",
    };
    match roots {
        [] => format!(
            "{what} keeps its sign for eps in (0, {}]",
            super::human(eps_max)
        ),
        [one] => format!("{what} changes sign at eps = {one:.4}"),
        many => format!(
            "{what} changes sign {} times in (0, {}]",
            many.len(),
            super::human(eps_max)
        ),
    }
}
