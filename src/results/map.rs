//! Maps over two nondimensional parameters (`twistcar map`, Figure 5b and beyond): the signs of
//! the series coefficients a2, a4 in each cell, or with an exact kind the exact mean
//! acceleration's sign at an amplitude, the first reversal amplitude, or the steady mean speed
//! with rolling resistance, beside a2; with the share of the map each shows.
//!
//! ```
//! use twistcar::params::{Phi0, Preset};
//! use twistcar::results::map::{MapRequest, MapResult, compute};
//! use twistcar::results::{Axis, MapSpec, Velocity};
//!
//! let spec = MapSpec {
//!     base: Preset::Robot.physical().unwrap().nondimensional(),
//!     phi0: Phi0::Pi,
//!     velocity: Velocity::V1,
//!     x: Axis::ALPHA,
//!     y: Axis::KAPPA,
//!     x_range: (0.2, 3.0),
//!     y_range: (0.2, 3.0),
//!     nx: 8,
//!     ny: 8,
//! };
//! let request = MapRequest { spec, exact: None, rows: 0..8 };
//! let MapResult::Signs(map) = compute(&request, |_, _| {}) else { panic!() };
//! assert_eq!(map.cells.len(), 64);
//! ```

use crate::asymptotics::exact::{self, ExactMapKind};
use crate::asymptotics::reversal::{self, MapSpec};

pub use crate::asymptotics::exact::{BRACKET_POINTS, ExactMap};
pub use crate::asymptotics::reversal::ReversalMap;

/// The map, the exact kind (`None`: the signs of a2, a4 only) and the rows (y indices) to
/// compute (a shard computes a block of them).
#[derive(Clone, Debug)]
pub struct MapRequest {
    pub spec: MapSpec,
    pub exact: Option<ExactMapKind>,
    pub rows: std::ops::Range<usize>,
}

pub enum MapResult {
    Signs(ReversalMap),
    Exact(ExactMap),
}

/// `progress(done, total)` after each row of an exact map.
pub fn compute(request: &MapRequest, progress: impl Fn(usize, usize) + Sync) -> MapResult {
    match request.exact {
        None => MapResult::Signs(reversal::compute_rows(&request.spec, request.rows.clone())),
        Some(kind) => MapResult::Exact(exact::compute_map_rows(
            &request.spec,
            kind,
            request.rows.clone(),
            progress,
        )),
    }
}

/// What an exact map shows, as a share of its cells, and how many cells failed.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct MapShare {
    /// What the share counts ("a_bar > 0", ...), as a sentence's subject.
    pub shows: &'static str,
    /// Percent of the map's cells.
    pub percent: f64,
    pub failed: usize,
}

/// The share of `m`'s cells where the mean acceleration is positive (`SignAt`), where the
/// steady motion goes against the sign of a2 (`SteadyAt`), or where the direction reverses in
/// range (`Reversal`).
pub fn share(kind: ExactMapKind, m: &ExactMap) -> MapShare {
    let (shows, count) = match kind {
        ExactMapKind::SignAt(_) => (
            "a_bar > 0 on",
            m.cells
                .iter()
                .filter(|c| matches!(c.exact, Ok(Some(a)) if a > 0.0))
                .count(),
        ),
        ExactMapKind::SteadyAt { .. } => (
            "the steady motion goes against the sign of a2 on",
            m.cells
                .iter()
                .filter(|c| matches!(c.exact, Ok(Some(v)) if (v > 0.0) != (c.a2 > 0.0)))
                .count(),
        ),
        ExactMapKind::Reversal { .. } => (
            "the direction reverses in range on",
            m.cells
                .iter()
                .filter(|c| matches!(c.exact, Ok(Some(_))))
                .count(),
        ),
    };
    MapShare {
        shows,
        percent: 100.0 * count as f64 / m.cells.len() as f64,
        failed: m.failed(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::asymptotics::exact::ExactCell;
    use crate::asymptotics::reversal::{Axis, Velocity};
    use crate::params::{Phi0, Preset};

    /// Each share counts its cells out of all of them: of eight cells, two positive, two
    /// against the sign of a2, one failed, one without a sign change.
    #[test]
    fn a_share_is_the_percentage_of_the_cells_it_counts() {
        let spec = MapSpec {
            base: Preset::Robot.physical().unwrap().nondimensional(),
            phi0: Phi0::Pi,
            velocity: Velocity::V,
            x: Axis::ALPHA,
            y: Axis::KAPPA,
            x_range: (0.2, 0.8),
            y_range: (0.5, 2.0),
            nx: 4,
            ny: 2,
        };
        let cell = |a2: f64, exact: Result<Option<f64>, ()>| ExactCell {
            x: 0.5,
            y: 1.0,
            a2,
            a4: 0.0,
            exact,
            failure: None,
        };
        let cells = vec![
            cell(1.0, Ok(Some(2.0))),
            cell(-1.0, Ok(Some(3.0))),
            cell(1.0, Ok(Some(-1.0))),
            cell(1.0, Err(())),
            cell(-1.0, Ok(Some(-1.0))),
            cell(-1.0, Ok(Some(-2.0))),
            cell(-1.0, Ok(None)),
            cell(-1.0, Ok(Some(-0.5))),
        ];
        let map = |kind| ExactMap {
            spec: spec.clone(),
            kind,
            cells: cells.clone(),
        };
        let sign = share(ExactMapKind::SignAt(1.0), &map(ExactMapKind::SignAt(1.0)));
        assert_eq!((sign.percent, sign.failed), (25.0, 1));
        let steady = ExactMapKind::SteadyAt {
            eps: 1.0,
            resistance: crate::params::Resistance {
                rho1: 0.5,
                rho2: 0.5,
                delta1: 0.0,
                delta2: 0.0,
            },
        };
        // against a2: the second (a2 < 0, positive) and the third (a2 > 0, negative)
        assert_eq!(share(steady, &map(steady)).percent, 25.0);
        let reversal = ExactMapKind::Reversal {
            eps_max: 1.0,
            scan: 64,
        };
        // a sign change in range: every converged cell but the one with none
        assert_eq!(share(reversal, &map(reversal)).percent, 75.0);
    }
}
