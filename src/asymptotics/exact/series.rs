//! The Taylor coefficients of the exact mean acceleration, by a Cauchy integral of the same
//! quadrature over complex amplitudes.

use super::*;

/// Points on the Cauchy circle.
pub const CAUCHY_POINTS: usize = 128;
/// The Cauchy circle's radius as a fraction of the distance to the nearest singular angle.
pub const CAUCHY_RADIUS_FRACTION: f64 = 0.5;

/// The Taylor coefficients a_2, a_4, ... of a_bar(eps) = sum_k a_2k eps^2k.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SeriesCoefficients {
    /// (order 2k, a_2k, error estimate: the change from a circle of 0.8 the radius, or the
    /// error the quadrature's values carry into it where larger).
    pub terms: Vec<(usize, f64, f64)>,
    /// The Cauchy circle's radius.
    pub circle: f64,
}

/// a_m = (1/M) sum_l a_bar(r w_l) (r w_l)^-m over the M-th roots of unity w_l, for even m,
/// each with the error the values carry into it: a_m is an average of a_bar / r^m, so its error
/// is at most (the largest quadrature error estimate + rounding of the largest |a_bar|) / r^m.
///
/// The nodes are turned by `offset` steps (0 <= offset < 1): a test puts them off the rays
/// through the zeros of g, where the input's path meets a pole of f1 and f2.
pub fn cauchy_on_circle(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    max_order: usize,
    r: f64,
    offset: f64,
) -> Result<Vec<(f64, f64)>, ExactError> {
    let angle = |l: usize| TAU * (l as f64 + offset) / CAUCHY_POINTS as f64;
    let values: Vec<(Complex64, f64)> = (0..CAUCHY_POINTS)
        .map(|l| {
            mean_at(p, phi0, Complex64::from_polar(r, angle(l)), velocity)
                .map(|(v, error, _)| (v, error))
        })
        .collect::<Result<_, _>>()?;
    let largest = values.iter().fold(0f64, |m, (v, _)| m.max(v.norm()));
    let value_error = values.iter().fold(0f64, |m, (_, e)| m.max(*e))
        + f64::EPSILON * CAUCHY_POINTS as f64 * largest;
    Ok((1..=max_order / 2)
        .map(|k| {
            let m = 2 * k;
            let sum: Complex64 = values
                .iter()
                .enumerate()
                .map(|(l, (v, _))| v * Complex64::from_polar(1.0, -(m as f64) * angle(l)))
                .sum();
            let scale = r.powi(m as i32);
            (sum.re / CAUCHY_POINTS as f64 / scale, value_error / scale)
        })
        .collect())
}

/// a_2 .. a_max_order of the exact mean acceleration by Cauchy integrals on two circles inside
/// the disc of convergence ([`singular_distance`]); each error estimate is their difference, or
/// the error the values carry into the coefficient where that is larger.
pub fn series_coefficients(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    max_order: usize,
) -> Result<SeriesCoefficients, ExactError> {
    let r = CAUCHY_RADIUS_FRACTION * singular_distance(p, phi0).min(std::f64::consts::PI);
    let (a, b) = (
        cauchy_on_circle(p, phi0, velocity, max_order, r, 0.0)?,
        cauchy_on_circle(p, phi0, velocity, max_order, 0.8 * r, 0.0)?,
    );
    Ok(SeriesCoefficients {
        terms: a
            .iter()
            .zip(&b)
            .enumerate()
            .map(|(k, ((x, floor_x), (y, floor_y)))| {
                (2 * k + 2, *x, (x - y).abs().max(*floor_x).max(*floor_y))
            })
            .collect(),
        circle: r,
    })
}
