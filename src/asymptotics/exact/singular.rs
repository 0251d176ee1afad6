//! The singular angles of f1, f2, f3 (zeros of g and of w_v^T M_b w_v) and the radius of
//! convergence they give the series.

use super::*;

/// Which denominator of f1, f2, f3 vanishes at a singular angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SingularSource {
    /// g(phi) of eq (14), in the denominators of f1 and f2.
    G,
    /// w_v^T M_b w_v, the denominator of F (eq 16) and so of f1, f2 and f3.
    Inertia,
}

#[derive(Clone, Copy, Debug)]
pub struct SingularAngle {
    pub angle: Complex64,
    pub source: SingularSource,
}

/// The complex angles where f1, f2, f3 are singular: the zeros of their denominators g(phi)
/// (eq 14) and w_v^T M_b w_v, both quadratics in cos(phi), nearest to phi0 first.
pub fn singular_angles(p: &Nondimensional, phi0: Phi0) -> Vec<SingularAngle> {
    let distance = |z: &Complex64| (z - phi0.radians()).norm();
    let mut angles = vec![];
    // both denominators are quadratics in cos(phi), their coefficients derived at build time
    for (quadratic, source) in [
        (reduced::g_cos_quadratic(p), SingularSource::G),
        (reduced::inertia_cos_quadratic(p), SingularSource::Inertia),
    ] {
        let [a, b, d] = quadratic.map(|x| Complex64::new(x, 0.0));
        let roots = if a.norm() > 1e-14 * (b.norm() + d.norm()) {
            let disc = (b * b - a * d * 4.0).sqrt();
            vec![(-b + disc) / (a * 2.0), (-b - disc) / (a * 2.0)]
        } else if b.norm() > 0.0 {
            vec![-d / b]
        } else {
            vec![]
        };
        for c in roots {
            // phi = +-acos(c) + 2 pi n, Re acos in [0, pi]: nearest phi0 = 0 is +-acos(c),
            // nearest phi0 = pi is acos(c) or 2 pi - acos(c)
            let principal = c.acos();
            let candidates = [principal, -principal, TAU - principal];
            let angle = candidates
                .into_iter()
                .min_by(|x, y| distance(x).total_cmp(&distance(y)))
                .unwrap();
            angles.push(SingularAngle { angle, source });
        }
    }
    angles.sort_by(|x, y| distance(&x.angle).total_cmp(&distance(&y.angle)));
    angles
}

/// |phi* - phi0| for the nearest singular angle phi*: a_bar(eps) is analytic for |eps| below it
/// (the input phi0 + eps sin t reaches phi* first at |eps| = |phi* - phi0|).
pub fn singular_distance(p: &Nondimensional, phi0: Phi0) -> f64 {
    singular_angles(p, phi0)
        .first()
        .map_or(f64::INFINITY, |a| (a.angle - phi0.radians()).norm())
}

/// The radius of convergence of a_bar's series: the distance to the nearest zero of
/// w_v^T M_b w_v. The zeros of g, although poles of f1 and f2, were removable for a_bar where
/// checked (numerically, not proved; compare [`ratio_radius`] for a new vehicle): the
/// Cauchy integral on a circle around them gives the same coefficients as one inside them
/// (tests/exact.rs), and the ratio test agrees with this radius, not with [`singular_distance`]
/// (`twistcar reversal --preset robot --phi0 0` shows both).
pub fn convergence_radius(p: &Nondimensional, phi0: Phi0) -> f64 {
    singular_angles(p, phi0)
        .iter()
        .find(|a| a.source == SingularSource::Inertia)
        .map_or(f64::INFINITY, |a| (a.angle - phi0.radians()).norm())
}

/// A Taylor coefficient counts as resolved when its error estimate is below this part of it.
pub const RESOLVED: f64 = 0.1;

/// Whether a coefficient `a` with error estimate `error` is known to one digit.
pub fn resolved(a: f64, error: f64) -> bool {
    error < RESOLVED * a.abs()
}

/// The radius of convergence from the coefficients (Domb-Sykes): |a_2k / a_2k+2|^(1/2) for the
/// last pair whose error estimates are below a tenth of their values; None if there is none.
pub fn ratio_radius(series: &SeriesCoefficients) -> Option<f64> {
    series
        .terms
        .windows(2)
        .filter(|w| resolved(w[0].1, w[0].2) && resolved(w[1].1, w[1].2) && w[1].1 != 0.0)
        .map(|w| (w[0].1 / w[1].1).abs().sqrt())
        .next_back()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The ratio test reads only resolved coefficients (error below a tenth of the value): the
    /// last such pair gives |a_2k / a_2k+2|^(1/2).
    #[test]
    fn the_ratio_test_skips_unresolved_coefficients() {
        let series = |terms: Vec<(usize, f64, f64)>| SeriesCoefficients { terms, circle: 1.0 };
        // a_2k = 4^-k: radius 2; the last pair is unresolved (error half its value)
        let s = series(vec![(2, 0.25, 1e-18), (4, 0.0625, 1e-18), (6, 1e-3, 5e-4)]);
        assert_eq!(ratio_radius(&s), Some(2.0));
        // no resolved pair at all
        let s = series(vec![(2, 0.25, 0.05), (4, 0.0625, 1e-18)]);
        assert_eq!(ratio_radius(&s), None);
    }
}
