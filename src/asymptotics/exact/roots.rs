//! The amplitudes where the exact mean acceleration, or a truncated series, changes sign.

use super::*;

/// Amplitudes scanned for sign changes of the exact mean acceleration per unit of eps.
pub const ROOT_SCAN_PER_RAD: usize = 200;
/// The sign changes are located to this in eps.
pub const ROOT_TOLERANCE: f64 = 1e-12;

/// Every sign change of the exact mean acceleration in (0, eps_max], located to
/// [`ROOT_TOLERANCE`] by [`reversals`] (the quadrature scans 1/[`ROOT_SCAN_PER_RAD`] rad steps
/// where the expansion in the angle is unresolved); sign changes closer than the bracketing
/// step can be missed in pairs.
pub fn reversal_amplitudes(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    eps_max: f64,
) -> Result<Vec<f64>, ExactError> {
    let scan = ((eps_max * ROOT_SCAN_PER_RAD as f64).ceil() as usize).max(8);
    reversals(p, phi0, velocity, eps_max, ROOT_TOLERANCE, usize::MAX, scan).map(|r| r.amplitudes)
}

/// The first `limit` sign changes of the exact mean acceleration on `scan` equal steps of
/// (0, eps_max], each refined by bisection to `tolerance` (1 + eps); sign changes closer than
/// one step can be missed in pairs.
pub fn sign_changes(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    eps_max: f64,
    scan: usize,
    tolerance: f64,
    limit: usize,
) -> Result<Vec<f64>, ExactError> {
    sign_changes_on(p, phi0, velocity, eps_max, scan, 1, tolerance, limit)
}

/// [`sign_changes`] on the steps `first`..=`scan` only.
#[allow(clippy::too_many_arguments)]
pub(super) fn sign_changes_on(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    eps_max: f64,
    scan: usize,
    first: usize,
    tolerance: f64,
    limit: usize,
) -> Result<Vec<f64>, ExactError> {
    let at = |eps: f64| mean_acceleration(p, phi0, eps, velocity).map(|m| m.value);
    let step = |i: usize| eps_max * i as f64 / scan as f64;
    let mut roots = vec![];
    let mut previous = (step(first), at(step(first))?);
    for i in first + 1..=scan {
        if roots.len() >= limit {
            break;
        }
        let (e, a) = (step(i), at(step(i))?);
        if previous.1 == 0.0 {
            roots.push(previous.0);
        } else if previous.1 * a < 0.0 {
            roots.push(bisect(&at, previous.0, e, previous.1.signum(), tolerance)?);
        }
        previous = (e, a);
    }
    Ok(roots)
}

/// The sign change of `at` in [lo, hi] (`sign` at lo), by bisection to `tolerance` (1 + eps).
pub(super) fn bisect(
    at: &impl Fn(f64) -> Result<f64, ExactError>,
    mut lo: f64,
    mut hi: f64,
    sign: f64,
    tolerance: f64,
) -> Result<f64, ExactError> {
    while hi - lo > tolerance * (1.0 + hi) {
        let mid = 0.5 * (lo + hi);
        if at(mid)?.signum() == sign {
            lo = mid
        } else {
            hi = mid
        }
    }
    Ok(0.5 * (lo + hi))
}

/// The smallest positive root eps of the series truncated after a_order: sum_k a_2k eps^2k = 0
/// with eps > 0 (None if it has none).
pub fn truncated_root(coefficients: &[f64]) -> Option<f64> {
    // sum_{k>=1} a_2k x^k = x P(x), P(x) = a_2 + a_4 x + ..., x = eps^2
    let mut c: Vec<f64> = coefficients.to_vec();
    while c.last().is_some_and(|x| *x == 0.0) {
        c.pop();
    }
    let degree = c.len().checked_sub(1)?;
    if degree == 0 {
        return None;
    }
    let lead = c[degree];
    let companion = nalgebra::DMatrix::from_fn(degree, degree, |i, j| {
        if j == degree - 1 {
            -c[i] / lead
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    companion
        .complex_eigenvalues()
        .iter()
        .filter(|z| z.re > 0.0 && z.im.abs() <= 1e-9 * z.re)
        .map(|z| z.re.sqrt())
        .min_by(f64::total_cmp)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Roots in closed form: a2 eps^2 + a4 eps^4 = 0 at eps^2 = -a2/a4; a series that keeps its
    /// sign, or whose only root is eps = 0, has none.
    #[test]
    fn truncated_roots_in_closed_form() {
        let root = truncated_root(&[1.0, -4.0]).unwrap();
        assert!((root - 0.5).abs() < 1e-15, "{root}");
        // (eps^2 - 1)(eps^2 - 4) / eps^2 ... : a2 = 4, a4 = -5, a6 = 1, roots eps = 1 and 2
        let root = truncated_root(&[4.0, -5.0, 1.0]).unwrap();
        assert!((root - 1.0).abs() < 1e-12, "{root}");
        assert_eq!(truncated_root(&[1.0, 4.0]), None);
        assert_eq!(truncated_root(&[0.0, 1.0]), None);
        assert_eq!(truncated_root(&[2.0, 0.0]), None);
    }
}
