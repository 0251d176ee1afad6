//! The reversal amplitudes from the expansion, polished on the quadrature, and the scan beyond
//! its reach.

use super::*;

/// How the reversal amplitudes of a vehicle were found.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Method {
    /// The expansion's degree and the amplitude it reached (None: unresolved at every reach
    /// tried).
    pub expansion: Option<(usize, f64)>,
    /// Why the quadrature scanned the amplitudes beyond the expansion's reach, if it did.
    pub scanned: Option<Unresolved>,
}

/// The first sign changes of the exact mean acceleration and how they were found.
#[derive(Clone, Debug, PartialEq)]
pub struct Reversals {
    pub amplitudes: Vec<f64>,
    pub method: Method,
}

/// The fractions of eps_max tried in turn when the expansion is unresolved over all of it (a
/// singular angle just beyond the reach slows the decay most).
pub const REACHES: [f64; 5] = [1.0, 0.95, 0.8, 0.5, 0.25];

/// The first `limit` sign changes of `velocity`'s exact mean acceleration in (0, eps_max], each
/// to `tolerance` (1 + eps), from the [`Expansion`] over the largest of [`REACHES`] at which it
/// is resolved, each root polished on the quadrature where its error estimate exceeds the
/// tolerance. If fewer than `limit` lie within that reach, the quadrature scans the rest on
/// steps of eps_max / `scan` ([`sign_changes`]), as it does where the quadrature does not
/// confirm a polished root's bracket.
pub fn reversals(
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    eps_max: f64,
    tolerance: f64,
    limit: usize,
    scan: usize,
) -> Result<Reversals, ExactError> {
    // `found` (the sign changes up to `from`) and those the quadrature's scan finds beyond it
    let scanned = |from: f64, mut found: Vec<f64>, method: Method| {
        let first = ((from * scan as f64 / eps_max).floor() as usize).max(1);
        let rest = sign_changes_on(p, phi0, velocity, eps_max, scan, first, tolerance, limit)?;
        found.extend(rest.into_iter().filter(|r| *r > from));
        found.truncate(limit);
        Ok(Reversals {
            amplitudes: found,
            method,
        })
    };
    let mut why = Unresolved::Singular;
    for fraction in REACHES {
        let reach = fraction * eps_max;
        let expansion = match Expansion::resolved_to(p, phi0, velocity, reach, root_tail(tolerance))
        {
            Ok(e) => e,
            Err(u) => {
                why = u;
                continue;
            }
        };
        let method = |scanned| Method {
            expansion: Some((expansion.degree, reach)),
            scanned,
        };
        let mut amplitudes = vec![];
        for (root, error) in expansion.sign_changes(limit) {
            if error <= tolerance * (1.0 + root) {
                amplitudes.push(root);
                continue;
            }
            match polish(&expansion, p, phi0, velocity, root, error, tolerance)? {
                Some(r) => amplitudes.push(r),
                None => return scanned(0.0, vec![], method(Some(Unresolved::Unconfirmed))),
            }
        }
        if amplitudes.len() >= limit || fraction == 1.0 {
            return Ok(Reversals {
                amplitudes,
                method: method(None),
            });
        }
        return scanned(reach, amplitudes, method(Some(why)));
    }
    scanned(
        0.0,
        vec![],
        Method {
            expansion: None,
            scanned: Some(why),
        },
    )
}

/// The sign change near `root` on the quadrature, to `tolerance` (1 + eps): one Newton step
/// with the expansion's slope, confirmed by the quadrature's signs at both ends of the
/// tolerance's bracket about it; failing that, by bisection from the bracket root -+ 2 `error`.
/// None if the quadrature does not confirm that bracket either.
#[allow(clippy::too_many_arguments)]
fn polish(
    expansion: &Expansion,
    p: &Nondimensional,
    phi0: Phi0,
    velocity: Velocity,
    root: f64,
    error: f64,
    tolerance: f64,
) -> Result<Option<f64>, ExactError> {
    let at = |eps: f64| mean_acceleration(p, phi0, eps, velocity).map(|m| m.value);
    let h = error.max(tolerance);
    let slope = (expansion.mean_acceleration((root + h).min(expansion.eps_max))
        - expansion.mean_acceleration(root - h))
        / ((root + h).min(expansion.eps_max) - (root - h));
    if slope != 0.0 {
        let newton = root - at(root)? / slope;
        let half = 0.5 * tolerance * (1.0 + newton);
        if (newton - root).abs() <= 2.0 * h && at(newton - half)? * at(newton + half)? < 0.0 {
            return Ok(Some(newton));
        }
    }
    let (lo, hi) = ((root - 2.0 * h).max(0.5 * root), root + 2.0 * h);
    let sign = at(lo)?.signum();
    if sign == 0.0 || at(hi)?.signum() != -sign {
        return Ok(None);
    }
    bisect(&at, lo, hi, sign, tolerance).map(Some)
}
