//! The curves of `meanacc --plot` and `reversal --plot`: the exact mean acceleration and its
//! truncated series on a fine grid of amplitudes.

use crate::asymptotics::coefficients::series_sum;
use crate::asymptotics::exact::{self, ExactError};
use crate::asymptotics::reversal::Velocity;
use crate::params::{Nondimensional, Phi0};
use crate::results::series::Term;

/// Points of [`MeanAccelerationCurve`] on (0, eps_max].
pub const CURVE_POINTS: usize = 200;

/// The exact mean acceleration and the series truncated at each order on [`CURVE_POINTS`]
/// equal steps of (0, eps_max]: what `meanacc --plot` and `reversal --plot` draw, and the CSV
/// beside the picture.
#[derive(Clone, Debug, serde::Serialize)]
pub struct MeanAccelerationCurve {
    pub eps: Vec<f64>,
    pub exact: Vec<f64>,
    /// (order, values) for each order of the series.
    pub series: Vec<(usize, Vec<f64>)>,
}

impl MeanAccelerationCurve {
    pub fn compute(
        p: &Nondimensional,
        phi0: Phi0,
        velocity: Velocity,
        eps_max: f64,
        terms: &[Term],
    ) -> Result<Self, ExactError> {
        let eps: Vec<f64> = (1..=CURVE_POINTS)
            .map(|i| eps_max * i as f64 / CURVE_POINTS as f64)
            .collect();
        let exact = eps
            .iter()
            .map(|&e| exact::mean_acceleration(p, phi0, e, velocity).map(|m| m.value))
            .collect::<Result<Vec<_>, _>>()?;
        let coefficients: Vec<f64> = terms.iter().map(|t| t.a).collect();
        let series = terms
            .iter()
            .map(|t| {
                let values = eps
                    .iter()
                    .map(|&e| series_sum(&coefficients, e, t.order))
                    .collect();
                (t.order, values)
            })
            .collect();
        Ok(MeanAccelerationCurve { eps, exact, series })
    }
}
