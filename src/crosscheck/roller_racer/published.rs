//! Bizyaev, Borisov and Mamaev (2018), eqs (2.6)-(2.7), typed from the article: the published
//! oracle of [`super`].
//!
//! The published oracle, in their symbols. Platform 1 carries wheel pair 1 at
//! C1 = P + c1 tau1, platform 2 wheel pair 2 at C2 = P - c2 tau2; centres of mass at
//! P + (c1 + a1) tau1 and P + (a2 - c2) tau2, I_i about them; phi from tau1 to tau2, psi
//! platform 1's heading; v1 = r_P' . tau1; their Rayleigh function, without a factor 1/2,
//! R = k1 (b1^2 psi'^2 + (tau1 . r_P')^2) + k2 (b2^2 (psi' + phi')^2 + (tau2 . r_P')^2).

#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RollerRacer {
    pub c1: f64,
    pub c2: f64,
    pub a1: f64,
    pub a2: f64,
    pub m1: f64,
    pub m2: f64,
    pub i1: f64,
    pub i2: f64,
    pub k1: f64,
    pub k2: f64,
    pub b1: f64,
    pub b2: f64,
}

impl RollerRacer {
    /// S1 = c1 cos phi + c2, S2 = c1 + c2 cos phi.
    pub fn s1_s2(&self, phi: f64) -> (f64, f64) {
        let c = phi.cos();
        (self.c1 * c + self.c2, self.c1 + self.c2 * c)
    }

    /// (A, B, C, D) of (2.6) at phi, phi', phi''.
    pub fn coefficients(&self, phi: f64, dphi: f64, ddphi: f64) -> [f64; 4] {
        let RollerRacer {
            c1,
            c2,
            a1,
            a2,
            m1,
            m2,
            i1,
            i2,
            k1,
            k2,
            b1,
            b2,
        } = *self;
        let j1 = i1 + i2 + m1 * a1 * a1 + m2 * (a2 * a2 + c1 * c1 - c2 * c2);
        let j2 = i2 + m2 * (a2 * a2 - c2 * c2);
        let m = m1 + m2;
        let delta = c1 * a2 * m2 - c2 * a1 * m1;
        let epsilon = m1 * a1 - c1 * m2;
        let (s, c) = phi.sin_cos();
        let (s1, s2) = self.s1_s2(phi);
        let den = j1 * s * s + m * s1 * s1;
        let a = -dphi * s * (j1 * s2 + delta * s1) / (s1 * den);
        let b = (ddphi * s * s1 * (j1 * c2 - j2 * s1)
            + dphi * dphi * (j1 * c1 * c2 * s * s - s1 * (c1 * delta * c + epsilon * c2 * s1)))
            / (s1 * den);
        let drag =
            2.0 * ((b1 * b1 * k1 + b2 * b2 * k2) * s * s + k1 * s1 * s1 + k2 * s2 * s2) / den;
        let d = 2.0
            * dphi
            * s
            * (c1 * k2 * (b2 * b2 - c2 * c2) * c - c2 * (b1 * b1 * k1 + c1 * c1 * k2))
            / den;
        [a, b, drag, d]
    }

    /// v1' = (A - C) v1 - B + D, (2.6).
    pub fn v1_dot(&self, v1: f64, phi: f64, dphi: f64, ddphi: f64) -> f64 {
        let [a, b, c, d] = self.coefficients(phi, dphi, ddphi);
        (a - c) * v1 - b + d
    }

    /// psi' = -(v1 sin phi + c2 phi') / (c1 cos phi + c2), (2.7).
    pub fn psi_dot(&self, v1: f64, phi: f64, dphi: f64) -> f64 {
        -(v1 * phi.sin() + self.c2 * dphi) / self.s1_s2(phi).0
    }
}
