//! Periodic motions of the hybrid model by shooting: Newton's method on the Poincare map's fixed
//! point z = P(z), on the section's free directions, with the monodromy matrix as the map's
//! Jacobian ([`super::body_frame`]).
//!
//! With B the section's orthonormal free directions (the skid state at t = 0 fixes the sticking
//! axles' sigma_k = 0) and z = z_0 + B u, each step solves (B^T M B - I) du = -B^T (P(z) - z).
//! Every evaluation of P is a full audited hybrid run over one period, so an orbit found here
//! satisfies the contact law along its whole period, and it is kept only if it ends in the skid
//! state it started in and the whole residual |P(z) - z| (across the constraints too) meets the
//! tolerance.

use super::body_frame::{
    BodyFrame, BodyState, PoincareImage, Stability, monodromy_of, onto_section, poincare_map,
    section_basis, stability,
};
use super::{Monodromy, MonodromyError, PiecewiseSmooth};
use crate::simulation::hybrid::{HybridError, HybridModel, MODE_NAMES, mode_index};
use crate::simulation::integrator::Tolerances;
use crate::simulation::periodic::{PeriodicReport, SAMPLES_PER_PERIOD, analyze};
use nalgebra::{DMatrix, DVector, SMatrix};

/// The integration tolerances of the Poincare map in shooting and continuation: tighter than a
/// run from rest's, so that the map is smooth to well below [`RESIDUAL_TOLERANCE`].
pub const SHOOTING_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-12,
    atol: 1e-14,
};

/// The integration tolerances of the variational equations: the columns of Phi have size 1, and
/// an absolute tolerance on the scale of Phi keeps the step control from chasing the entries
/// that start at zero (at 1e-14 it took 20 000 times a period's steps). 1e-10 on Phi is far
/// below what Newton's method and the stability verdict need.
pub const MONODROMY_TOLERANCES: Tolerances = Tolerances {
    rtol: 1e-10,
    atol: 1e-10,
};

/// |P(z) - z| per coordinate, relative to the coordinate's scale (l1 eps omega for the
/// velocities, eps omega for theta'), at which the orbit counts as found.
pub const RESIDUAL_TOLERANCE: f64 = 1e-12;

/// Newton steps before shooting gives up.
pub const MAX_NEWTON_STEPS: usize = 12;

/// A periodic motion found by shooting, with its stability.
pub struct PeriodicOrbit {
    /// z at t = 0.
    pub state: BodyState,
    /// max |P(z) - z| per coordinate, relative to its scale.
    pub residual: f64,
    /// Newton steps taken.
    pub steps: usize,
    pub stability: Stability,
    /// The period run from `state`.
    pub image: PoincareImage,
    /// That period measured as a run from rest's steady period is ([`analyze`]); its
    /// `converged` and `periods_to_converge` refer to no run from rest and are false and None.
    pub report: PeriodicReport,
}

#[derive(Debug, thiserror::Error)]
pub enum ShootingError {
    #[error("shooting: {0}")]
    Hybrid(#[from] HybridError),
    #[error("shooting: {0}")]
    Monodromy(#[from] MonodromyError),
    #[error(
        "shooting did not converge in {steps} Newton steps (relative residual {residual:e}, tolerance {RESIDUAL_TOLERANCE:e})"
    )]
    NotConverged { steps: usize, residual: f64 },
    #[error(
        "the period that shooting converged to starts in skid state {start} and ends in {end}: not a periodic motion"
    )]
    ModeMismatch {
        start: &'static str,
        end: &'static str,
    },
    #[error("shooting: the Newton system is singular (a multiplier 1)")]
    Singular,
}

/// max |a_i - b_i| / scale_i.
pub fn relative_gap(a: &BodyState, b: &BodyState, scales: &[f64; 3]) -> f64 {
    (0..3)
        .map(|i| (a[i] - b[i]).abs() / scales[i])
        .fold(0.0, f64::max)
}

/// The orbit through z, whose period `image` ran with relative residual `residual` and has the
/// monodromy `m`: refused unless it ends in the skid state it started in; its stability and the
/// measures of its period (run once more with grid samples).
pub fn finish(
    model: &HybridModel,
    z: BodyState,
    residual: f64,
    steps: usize,
    image: PoincareImage,
    m: &Monodromy<3>,
) -> Result<PeriodicOrbit, ShootingError> {
    if image.end_mode != image.start_mode {
        return Err(ShootingError::ModeMismatch {
            start: MODE_NAMES[mode_index(image.start_mode)],
            end: MODE_NAMES[mode_index(image.end_mode)],
        });
    }
    let stability = stability(model, image.start_mode, m);
    let sampled = poincare_map(model, &z, SHOOTING_TOLERANCES, SAMPLES_PER_PERIOD)?;
    let report = analyze(model, &sampled.run);
    Ok(PeriodicOrbit {
        state: z,
        residual,
        steps,
        stability,
        image,
        report,
    })
}

/// Newton's method on z = P(z) from `guess` (the body-frame state at a period boundary of a run
/// that has settled, say), with the monodromy at each iterate as the Jacobian.
pub fn shoot(model: &HybridModel, guess: &BodyState) -> Result<PeriodicOrbit, ShootingError> {
    let fixed = solve(model, guess, None)?;
    let m = monodromy_of(model, &fixed.image, MONODROMY_TOLERANCES)?;
    finish(
        model,
        fixed.state,
        fixed.residual,
        fixed.steps,
        fixed.image,
        &m,
    )
}

/// A fixed point of the Poincare map without its stability.
pub struct FixedPoint {
    pub state: BodyState,
    pub residual: f64,
    pub steps: usize,
    pub image: PoincareImage,
}

/// The chord method on z = P(z): Newton's iteration with the Jacobian of a nearby orbit's
/// monodromy `m` (3 x 3, in z) held fixed; it converges linearly, at a rate of the order of the
/// change in M, and costs one period per step instead of one period and its variational
/// equations. With `None`, the monodromy at each iterate (Newton's method).
pub fn solve(
    model: &HybridModel,
    guess: &BodyState,
    fixed: Option<&SMatrix<f64, 3, 3>>,
) -> Result<FixedPoint, ShootingError> {
    let tol = SHOOTING_TOLERANCES;
    let scales = BodyFrame { model }.scales();
    let mut image = poincare_map(model, guess, tol, 1)?;
    let mut z = image.start;
    let steps_allowed = if fixed.is_some() {
        2 * MAX_NEWTON_STEPS
    } else {
        MAX_NEWTON_STEPS
    };
    for steps in 0..=steps_allowed {
        let residual = relative_gap(&image.end, &z, &scales);
        if residual <= RESIDUAL_TOLERANCE {
            return Ok(FixedPoint {
                state: z,
                residual,
                steps,
                image,
            });
        }
        if steps == steps_allowed {
            return Err(ShootingError::NotConverged { steps, residual });
        }
        let m = match fixed {
            Some(m) => *m,
            None => monodromy_of(model, &image, MONODROMY_TOLERANCES)?.matrix,
        };
        let basis = section_basis(model, image.start_mode);
        let full = DMatrix::from_column_slice(3, 3, m.as_slice());
        let d = basis.ncols();
        let jacobian = basis.transpose() * full * &basis - DMatrix::identity(d, d);
        let r = DVector::from_iterator(3, (0..3).map(|i| image.end[i] - z[i]));
        let du = jacobian
            .lu()
            .solve(&(-(basis.transpose() * r)))
            .ok_or(ShootingError::Singular)?;
        let dz = &basis * du;
        let next = [0, 1, 2].map(|i| z[i] + dz[i]);
        z = onto_section(model, image.start_mode, &next);
        image = poincare_map(model, &z, tol, 1)?;
        z = image.start;
    }
    unreachable!("the loop returns at its last step")
}

/// What `periodic` and `continue` report of an orbit found by shooting.
#[derive(Clone, Debug, serde::Serialize)]
pub struct OrbitReport {
    /// (v_x, v_y, theta') at t = 0: m/s, m/s, rad/s.
    pub state: BodyState,
    pub residual: f64,
    pub newton_steps: usize,
    pub stability: Stability,
}

impl From<&PeriodicOrbit> for OrbitReport {
    fn from(o: &PeriodicOrbit) -> Self {
        OrbitReport {
            state: o.state,
            residual: o.residual,
            newton_steps: o.steps,
            stability: o.stability.clone(),
        }
    }
}

/// An orbit found by shooting, or why none was.
#[derive(Clone, Debug, serde::Serialize)]
#[serde(untagged)]
pub enum OrbitOutcome {
    Found(OrbitReport),
    Failed { error: String },
}

impl From<Result<PeriodicOrbit, ShootingError>> for OrbitOutcome {
    fn from(r: Result<PeriodicOrbit, ShootingError>) -> Self {
        match r {
            Ok(o) => OrbitOutcome::Found((&o).into()),
            Err(e) => OrbitOutcome::Failed {
                error: e.to_string(),
            },
        }
    }
}

/// Shooting from the state at which a run from rest was found periodic (its period state at
/// `converged_at`); None if the run did not converge.
pub fn from_settled_run(
    model: &HybridModel,
    run: &crate::simulation::hybrid::HybridRun,
) -> Option<Result<PeriodicOrbit, ShootingError>> {
    let k = run.converged_at?;
    let settled = crate::simulation::hybrid::body_velocity(&run.period_states[k].y);
    Some(shoot(model, &settled))
}
