//! The Twistcar's hybrid dynamics (Section 4) on the body-frame velocities
//! z = (v_x, v_y, theta'), the rear link's velocity in its own frame and its turning rate, as a
//! [`PiecewiseSmooth`] system, and its Poincare map over one steering period.
//!
//! The equations of motion do not depend on the position (x, y) or on the heading theta (the
//! SE(2) symmetry: the normal forces depend on phi only, and the friction acts in the body
//! frame), so z alone evolves by its own equation: at theta = 0, where z = (x', y', theta'),
//!
//! ```text
//!   v_x' = x'' + theta' v_y,   v_y' = y'' - theta' v_x,   theta'' = theta''
//! ```
//!
//! with (x'', y'', theta'') from eq (7) in the skid state's closure (eqs 9, 30). A motion that
//! repeats in the body frame is periodic here; in (x, y, theta) it is a relative periodic motion,
//! and the three multipliers 1 of the position and heading directions (SE(2)) are left out by
//! working in z. The input phi(t) makes the system non-autonomous with period t_p, and the
//! Poincare map is the stroboscopic one z(0) -> z(t_p): the time direction contributes no
//! trivial multiplier either. So all multipliers reported are physical.
//!
//! The section t = 0 lies in the skid state the motion has there. An axle that sticks at the
//! section holds its skid velocity at zero, sigma_k = w_k . q' = 0, an affine constraint on z:
//! a perturbation across it is removed at once (a brief skid that friction stops), so the map's
//! image lies on the constraint and that direction's multiplier is 0. Those directions are
//! counted (`collapsed`) and the multipliers are those of the map on the constraint.

use super::{Crossing, Monodromy, MonodromyError, PiecewiseSmooth, eigenvalues, monodromy};
use crate::model::dynamics;
use crate::simulation::dynamics::AxleRow;
use crate::simulation::hybrid::{
    Axle, HybridError, HybridModel, HybridRun, MODE_NAMES, Mode, Recording, body_velocity,
    mode_index, simulate_from,
};
use crate::simulation::integrator::Tolerances;
use crate::simulation::noskid::Configuration;
use crate::simulation::state::N;
use nalgebra::{DMatrix, SMatrix, Vector3};

/// Body-frame velocities (v_x, v_y, theta'): m/s, m/s, rad/s.
pub type BodyState = [f64; 3];

/// The state of the full model at theta = 0 (and x = y = 0, no work done yet) with body-frame
/// velocities z.
pub fn lift(z: &BodyState) -> [f64; N] {
    let mut y = [0.0; N];
    y[3..6].copy_from_slice(z);
    y
}

/// The hybrid model on z.
pub struct BodyFrame<'a> {
    pub model: &'a HybridModel,
}

/// A smooth piece of a hybrid motion: its skid state, and the axle whose event function ends it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyPiece {
    pub mode: Mode,
    pub ends_by: usize,
}

impl PiecewiseSmooth<3, 12> for BodyFrame<'_> {
    type Piece = BodyPiece;

    fn flow(&self, piece: &BodyPiece, t: f64, z: &BodyState) -> BodyState {
        match self.at_time(piece, t, z) {
            Some((mut c, rows)) => body_flow(self.model, &mut c, rows, z),
            None => [f64::NAN; 3],
        }
    }

    /// The configuration (phi(t), theta = 0) and the skid state's rows (the normal forces
    /// depend on phi(t) only) are the same at every difference point: computed once.
    fn flow_with_jacobian(
        &self,
        piece: &BodyPiece,
        t: f64,
        z: &BodyState,
    ) -> (BodyState, SMatrix<f64, 3, 3>) {
        let Some((mut c, rows)) = self.at_time(piece, t, z) else {
            return ([f64::NAN; 3], SMatrix::from_element(f64::NAN));
        };
        let f = body_flow(self.model, &mut c, rows, z);
        let j = super::difference_jacobian(&self.scales(), z, |x| {
            body_flow(self.model, &mut c, rows, x)
        });
        (f, j)
    }

    fn guard(&self, piece: &BodyPiece, t: f64, z: &BodyState) -> f64 {
        self.model
            .evaluate(t, &lift(z), piece.mode)
            .map_or(f64::NAN, |e| {
                self.model.event_values(&e, piece.mode)[piece.ends_by]
            })
    }

    fn scales(&self) -> [f64; 3] {
        let v = self.model.speed_scale();
        [v, v, v / self.model.vehicle.p.l1]
    }

    fn time_scale(&self) -> f64 {
        1.0 / self.model.vehicle.steering.omega.abs()
    }
}

impl BodyFrame<'_> {
    /// The configuration at time t with body-frame velocities z, and the rows of `piece`'s
    /// skid state there.
    fn at_time(
        &self,
        piece: &BodyPiece,
        t: f64,
        z: &BodyState,
    ) -> Option<(Configuration, [AxleRow; 2])> {
        let rows = self.model.rows(t, piece.mode)?;
        Some((self.model.vehicle.configuration(t, &lift(z)), rows))
    }
}

/// z' at the configuration c (theta = 0) with its velocities replaced by z.
fn body_flow(
    model: &HybridModel,
    c: &mut Configuration,
    rows: [AxleRow; 2],
    z: &BodyState,
) -> BodyState {
    c.qd[..3].copy_from_slice(z);
    let mut dydt = [0.0; N];
    if model.vehicle.derivative_at(c, rows, &mut dydt).is_none() {
        return [f64::NAN; 3];
    }
    [dydt[3] + z[2] * z[1], dydt[4] - z[2] * z[0], dydt[5]]
}

/// One steering period of the hybrid model from z at t = 0.
pub struct PoincareImage {
    /// z after the contact problem at t = 0 (an axle in contact has sigma set to zero).
    pub start: BodyState,
    pub end: BodyState,
    pub start_mode: Mode,
    pub end_mode: Mode,
    pub run: HybridRun,
}

/// The Poincare map z(0) -> z(t_p), by the audited hybrid simulation (every transition located,
/// the contact law checked along the way), with `samples` grid samples in the period (1: the
/// ends only; [`crate::simulation::periodic::SAMPLES_PER_PERIOD`] for
/// [`crate::simulation::periodic::analyze`]).
pub fn poincare_map(
    model: &HybridModel,
    z: &BodyState,
    tol: Tolerances,
    samples: usize,
) -> Result<PoincareImage, HybridError> {
    let tp = model.vehicle.steering.period();
    let dt = tp / samples.max(1) as f64;
    let run = simulate_from(model, lift(z), tp, dt, tol, None, Recording::Everything)?;
    let (first, last) = (run.period_states[0], run.period_states[1]);
    Ok(PoincareImage {
        start: body_velocity(&first.y),
        end: body_velocity(&last.y),
        start_mode: first.mode,
        end_mode: last.mode,
        run,
    })
}

/// The smooth pieces of one period of a run from t = 0, each with the time it ends.
pub fn pieces(image: &PoincareImage, period: f64) -> Vec<(BodyPiece, f64)> {
    let mut mode = image.start_mode;
    let mut out = vec![];
    for s in image.run.switches.iter().filter(|s| s.t < period) {
        out.push((
            BodyPiece {
                mode,
                ends_by: s.fired,
            },
            s.t,
        ));
        mode = s.to;
    }
    out.push((BodyPiece { mode, ends_by: 0 }, period));
    out
}

/// The section's free directions at t = 0 in `mode`: an orthonormal basis (3 x d) of the
/// directions in z that keep every sticking axle's skid velocity at zero.
pub fn section_basis(model: &HybridModel, mode: Mode) -> DMatrix<f64> {
    scaled_section_basis(model, mode, &[1.0; 3])
}

/// As [`section_basis`], in the coordinates z_i / scales_i.
pub fn scaled_section_basis(model: &HybridModel, mode: Mode, scales: &[f64; 3]) -> DMatrix<f64> {
    let phi = model.vehicle.steering.at(0.0).0;
    let w = dynamics::constraint_rows(&[0.0, 0.0, 0.0, phi], &model.vehicle.p);
    let rows: Vec<[f64; 3]> = (0..2)
        .filter(|&k| mode[k] == Axle::Stick)
        .map(|k| [0, 1, 2].map(|i| w[k][i] * scales[i]))
        .collect();
    let unit = |v: Vector3<f64>| v / v.norm();
    let columns: Vec<Vector3<f64>> = match rows.as_slice() {
        [] => return DMatrix::identity(3, 3),
        [w] => {
            let w = unit(Vector3::from(*w));
            // the coordinate axis least along w, made orthogonal to it, and their cross product
            let i = (0..3)
                .min_by(|&a, &b| w[a].abs().total_cmp(&w[b].abs()))
                .unwrap();
            let u = unit(Vector3::ith(i, 1.0) - w * w[i]);
            vec![u, w.cross(&u)]
        }
        _ => vec![unit(Vector3::from(rows[0]).cross(&Vector3::from(rows[1])))],
    };
    DMatrix::from_fn(3, columns.len(), |i, j| columns[j][i])
}

/// z moved onto the section's constraints in `mode` (the nearest point with sigma_k = 0 for
/// each sticking axle).
pub fn onto_section(model: &HybridModel, mode: Mode, z: &BodyState) -> BodyState {
    let y = model
        .zero_slip(0.0, &lift(z), mode.map(|a| a == Axle::Stick))
        .unwrap_or(lift(z));
    body_velocity(&y)
}

/// A Floquet multiplier.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Multiplier {
    pub re: f64,
    pub im: f64,
    pub modulus: f64,
}

/// Whether the motion attracts its neighbours.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// Every multiplier inside the unit circle.
    Stable,
    /// One outside.
    Unstable,
    /// The largest within [`NEUTRAL_BAND`] of 1: the monodromy's accuracy cannot tell.
    Neutral,
}

impl Verdict {
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Stable => "stable",
            Verdict::Unstable => "unstable",
            Verdict::Neutral => "neutral",
        }
    }
}

/// |mu| - 1 within this counts as on the unit circle.
pub const NEUTRAL_BAND: f64 = 1e-6;

/// The linear stability of a periodic motion.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Stability {
    /// The skid state at the section t = 0.
    pub section_mode: &'static str,
    /// The multipliers of the map on the section's free directions, by decreasing modulus.
    pub multipliers: Vec<Multiplier>,
    /// Directions removed by axles that stick at the section: multiplier 0 each, not listed.
    pub collapsed: usize,
    pub verdict: Verdict,
    /// The largest modulus (0 when no direction is free).
    pub largest_modulus: f64,
    /// ln(largest modulus) / t_p: the rate (1/s) at which the slowest perturbation decays
    /// (negative) or grows.
    pub growth_rate: f64,
    /// The switches crossed, with their transversality (dg/dt times 1/omega).
    pub crossings: Vec<Crossing>,
    /// The 3 x 3 monodromy matrix in z (row-major).
    pub monodromy: [[f64; 3]; 3],
}

impl Stability {
    /// The monodromy matrix in z.
    pub fn matrix(&self) -> SMatrix<f64, 3, 3> {
        SMatrix::from_fn(|i, j| self.monodromy[i][j])
    }
}

/// The monodromy matrix of the period that `image` ran.
pub fn monodromy_of(
    model: &HybridModel,
    image: &PoincareImage,
    tol: Tolerances,
) -> Result<Monodromy<3>, MonodromyError> {
    let tp = model.vehicle.steering.period();
    monodromy(
        &BodyFrame { model },
        0.0,
        image.start,
        &pieces(image, tp),
        tol,
    )
}

/// The multipliers and verdict from a monodromy matrix, on the section of `mode`.
pub fn stability(model: &HybridModel, mode: Mode, m: &Monodromy<3>) -> Stability {
    let basis = section_basis(model, mode);
    let full = DMatrix::from_column_slice(3, 3, m.matrix.as_slice());
    let restricted = basis.transpose() * full * &basis;
    let values = eigenvalues(&restricted);
    let largest = values.first().map_or(0.0, |v| v.norm());
    let verdict = if (largest - 1.0).abs() <= NEUTRAL_BAND {
        Verdict::Neutral
    } else if largest < 1.0 {
        Verdict::Stable
    } else {
        Verdict::Unstable
    };
    let matrix: SMatrix<f64, 3, 3> = m.matrix;
    Stability {
        section_mode: MODE_NAMES[mode_index(mode)],
        multipliers: values
            .iter()
            .map(|v| Multiplier {
                re: v.re,
                im: v.im,
                modulus: v.norm(),
            })
            .collect(),
        collapsed: 3 - basis.ncols(),
        verdict,
        largest_modulus: largest,
        growth_rate: largest.ln() / model.vehicle.steering.period(),
        crossings: m.crossings.clone(),
        monodromy: std::array::from_fn(|i| std::array::from_fn(|j| matrix[(i, j)])),
    }
}
