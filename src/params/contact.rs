//! Friction and contact geometry for the hybrid model of Sections 4-5.

/// Standard gravity (m/s^2), Section 5's value and the default of `--g`.
pub const STANDARD_GRAVITY: f64 = 9.81;

/// Friction and contact geometry of a preset (Section 5): mu, half track d (m), g (m/s^2).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Contact {
    pub mu: f64,
    pub d: f64,
    /// Gravitational acceleration, m/s^2 (not eq (14)'s g(phi)).
    pub gravity: f64,
}
