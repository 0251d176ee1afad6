//! Reversal-region maps: the signs of a2 and a4 over a grid of two parameters, the rest fixed.
//! Where a2 a4 < 0 the mean acceleration a2 eps^2 + a4 eps^4 changes sign at
//! eps0 = sqrt(|a2/a4|): the direction of net motion reverses with the amplitude.

use crate::model::expansion as ex;
use crate::params::{Nondimensional, Phi0};

/// Which velocity's coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Velocity {
    /// v, the constraint-free velocity of eq (13)
    V,
    /// v1, the rear-axle forward speed
    V1,
}

impl Velocity {
    /// The velocity's name in text, CSV and JSON ("v" or "v1", as serde writes it).
    pub fn name(self) -> &'static str {
        match self {
            Velocity::V => "v",
            Velocity::V1 => "v1",
        }
    }
}

impl std::fmt::Display for Velocity {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// One of the six nondimensional parameters, by index into [`Nondimensional::NAMES`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Axis(pub usize);

impl Axis {
    pub const ALPHA: Axis = Axis(0);
    pub const KAPPA: Axis = Axis(5);

    pub fn parse(name: &str) -> Result<Self, String> {
        Nondimensional::NAMES
            .iter()
            .position(|n| *n == name)
            .map(Axis)
            .ok_or_else(|| {
                format!(
                    "unknown parameter `{name}`; one of {}",
                    Nondimensional::NAMES.join(", ")
                )
            })
    }
    pub fn name(self) -> &'static str {
        Nondimensional::NAMES[self.0]
    }
    pub fn set(self, p: &mut Nondimensional, value: f64) {
        p.set(self.0, value);
    }
}

/// The unit of the nondimensional mean-acceleration coefficients in CSV sidecars.
pub const COEFFICIENT_UNIT: &str = "l1 omega^2 (nondimensional mean-acceleration coefficient)";
/// The unit of a nondimensional parameter in CSV sidecars.
pub const PARAMETER_UNIT: &str = "1 (nondimensional parameter, eq 10)";

#[derive(Clone, Debug)]
pub struct MapSpec {
    pub base: Nondimensional,
    pub phi0: Phi0,
    pub velocity: Velocity,
    pub x: Axis,
    pub y: Axis,
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
    pub nx: usize,
    pub ny: usize,
}

pub struct ReversalMap {
    pub spec: MapSpec,
    /// Row-major, y outer: (x, y, a2, a4).
    pub cells: Vec<(f64, f64, f64, f64)>,
}

/// (a2, a4) of the chosen velocity.
pub fn a2_a4(p: &Nondimensional, phi0: Phi0, velocity: Velocity) -> (f64, f64) {
    match (phi0, velocity) {
        (Phi0::Zero, Velocity::V) => (ex::a2_phi0_0(p), ex::a4_phi0_0(p)),
        (Phi0::Pi, Velocity::V) => (ex::a2_phi0_pi(p), ex::a4_phi0_pi(p)),
        (Phi0::Zero, Velocity::V1) => (ex::v1_a2_phi0_0(p), ex::v1_a4_phi0_0(p)),
        (Phi0::Pi, Velocity::V1) => (ex::v1_a2_phi0_pi(p), ex::v1_a4_phi0_pi(p)),
    }
}

/// Cell centres of the grid.
/// The centre of cell `i` of `n` across `range`: where the map evaluates.
pub fn centre(range: (f64, f64), n: usize, i: usize) -> f64 {
    range.0 + (range.1 - range.0) * (i as f64 + 0.5) / n as f64
}

pub fn compute(spec: &MapSpec) -> ReversalMap {
    compute_rows(spec, 0..spec.ny)
}

/// [`compute`] on the rows `rows` of the grid only (a shard of the map).
pub fn compute_rows(spec: &MapSpec, rows: std::ops::Range<usize>) -> ReversalMap {
    let mut cells = Vec::with_capacity(spec.nx * rows.len());
    let mut p = spec.base;
    for j in rows {
        let y = centre(spec.y_range, spec.ny, j);
        spec.y.set(&mut p, y);
        for i in 0..spec.nx {
            let x = centre(spec.x_range, spec.nx, i);
            spec.x.set(&mut p, x);
            let (a2, a4) = a2_a4(&p, spec.phi0, spec.velocity);
            cells.push((x, y, a2, a4));
        }
    }
    ReversalMap {
        spec: spec.clone(),
        cells,
    }
}

impl ReversalMap {
    /// Fraction of cells with a2 a4 < 0.
    pub fn reversal_fraction(&self) -> f64 {
        self.cells.iter().filter(|c| c.2 * c.3 < 0.0).count() as f64 / self.cells.len() as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The grid's cell centres, and the fraction of cells where a2 a4 < 0 counted from the cells.
    #[test]
    fn a_map_counts_its_reversing_cells_at_the_cell_centres() {
        assert_eq!(centre((0.0, 1.0), 4, 0), 0.125);
        assert_eq!(centre((1.0, 3.0), 2, 1), 2.5);
        let map = ReversalMap {
            spec: MapSpec {
                base: Nondimensional::from_values([0.5, 0.0, 0.0, 1.0, 1.0, 1.0]),
                phi0: Phi0::Pi,
                velocity: Velocity::V,
                x: Axis::KAPPA,
                y: Axis::ALPHA,
                x_range: (0.0, 1.0),
                y_range: (0.0, 1.0),
                nx: 2,
                ny: 2,
            },
            cells: vec![
                (0.0, 0.0, 1.0, -1.0),
                (0.0, 0.0, 1.0, 1.0),
                (0.0, 0.0, -1.0, -2.0),
                (0.0, 0.0, -1.0, 3.0),
            ],
        };
        assert_eq!(map.reversal_fraction(), 0.5);
    }
}
