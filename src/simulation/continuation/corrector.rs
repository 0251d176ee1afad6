//! The pseudo-arclength corrector and the tangent of a branch, in the scaled coordinates
//! X = (zeta, p / p_scale) of [`super`].

use super::cycles::scales;
use crate::simulation::floquet::body_frame::{
    BodyState, PoincareImage, monodromy_of, poincare_map, scaled_section_basis,
};
use crate::simulation::floquet::shooting::{
    MONODROMY_TOLERANCES, PeriodicOrbit, RESIDUAL_TOLERANCE, SHOOTING_TOLERANCES, ShootingError,
    finish, shoot,
};
use crate::simulation::hybrid::HybridModel;
use nalgebra::{DMatrix, DVector, SMatrix};

/// Corrector steps (chord iterations) before a step is refused (and retried shorter).
pub const MAX_CORRECTOR_STEPS: usize = 10;

/// Relative step in p of the forward difference dP/dp.
pub const PARAMETER_STEP: f64 = 1e-7;

/// A converged point of a branch with its unit tangent.
pub struct BranchState {
    pub parameter: f64,
    /// The natural size of p (|p| at the branch's start).
    pub parameter_scale: f64,
    pub zeta: BodyState,
    /// d(zeta, p / parameter_scale)/ds, unit length.
    pub tangent: [f64; 4],
    pub orbit: PeriodicOrbit,
    /// The Jacobian at this point, the chord for the next step's corrector.
    linearisation: Linearisation,
}

/// A corrected point and the corrector steps it took.
pub struct Corrected {
    pub state: BranchState,
    pub corrector_steps: usize,
}

type Make<'a> = &'a (dyn Fn(f64) -> HybridModel + Sync);

/// The Jacobian [B^T M B - I, B^T dR/dp] of the scaled residual R = P(zeta, p) - zeta on the
/// section's free directions, at the point `image` ran, and the basis B.
#[derive(Clone)]
struct Linearisation {
    mode: crate::simulation::hybrid::Mode,
    basis: DMatrix<f64>,
    jacobian: DMatrix<f64>,
}

fn scaled_residual(image: &PoincareImage, s: &[f64; 3]) -> [f64; 3] {
    [0, 1, 2].map(|i| (image.end[i] - image.start[i]) / s[i])
}

/// The linearisation at the point `image` ran, whose monodromy in z is `m`.
fn linearise(
    make: Make,
    model: &HybridModel,
    image: &PoincareImage,
    m: &SMatrix<f64, 3, 3>,
    parameter: f64,
    parameter_scale: f64,
) -> Result<Linearisation, ShootingError> {
    let s = scales(model);
    let basis = scaled_section_basis(model, image.start_mode, &s);
    // M in scaled coordinates: S^-1 M S
    let scaled = DMatrix::from_fn(3, 3, |i, j| m[(i, j)] * s[j] / s[i]);
    let d = basis.ncols();
    let mut jacobian = DMatrix::zeros(d, d + 1);
    let a = basis.transpose() * scaled * &basis - DMatrix::identity(d, d);
    jacobian.view_mut((0, 0), (d, d)).copy_from(&a);
    // dR/dp at fixed zeta by a forward difference
    let dp = PARAMETER_STEP * parameter_scale;
    let shifted = make(parameter + dp);
    let s_shifted = scales(&shifted);
    let zeta: BodyState = [0, 1, 2].map(|i| image.start[i] / s[i]);
    let z_shifted = [0, 1, 2].map(|i| zeta[i] * s_shifted[i]);
    let image_shifted = poincare_map(&shifted, &z_shifted, SHOOTING_TOLERANCES, 1)?;
    let (r0, r1) = (
        scaled_residual(image, &s),
        scaled_residual(&image_shifted, &s_shifted),
    );
    let dr = DVector::from_iterator(3, (0..3).map(|i| (r1[i] - r0[i]) / PARAMETER_STEP));
    jacobian
        .view_mut((0, d), (d, 1))
        .copy_from(&(basis.transpose() * dr));
    Ok(Linearisation {
        mode: image.start_mode,
        basis,
        jacobian,
    })
}

/// The bordered matrix [J; T_u, T_p]: the Jacobian with the row of a tangent `t` (in
/// (zeta, p) coordinates) on the section's free directions.
fn bordered(lin: &Linearisation, t: &[f64; 4]) -> DMatrix<f64> {
    let d = lin.basis.ncols();
    let t_u = lin.basis.transpose() * DVector::from_column_slice(&t[..3]);
    let mut m = DMatrix::zeros(d + 1, d + 1);
    m.view_mut((0, 0), (d, d + 1)).copy_from(&lin.jacobian);
    for j in 0..d {
        m[(d, j)] = t_u[j];
    }
    m[(d, d)] = t[3];
    m
}

/// The unit tangent at a point: the null vector of the Jacobian, oriented along `previous`.
fn tangent(lin: &Linearisation, previous: &[f64; 4]) -> Option<[f64; 4]> {
    let d = lin.basis.ncols();
    let mut rhs = DVector::zeros(d + 1);
    rhs[d] = 1.0;
    let t = bordered(lin, previous).lu().solve(&rhs)?;
    let t_zeta = &lin.basis * t.rows(0, d);
    let mut out = [t_zeta[0], t_zeta[1], t_zeta[2], t[d]];
    let norm = out.iter().map(|x| x * x).sum::<f64>().sqrt();
    let along = out.iter().zip(previous).map(|(a, b)| a * b).sum::<f64>();
    let sign = if along < 0.0 { -1.0 } else { 1.0 };
    out.iter_mut().for_each(|x| *x *= sign / norm);
    Some(out)
}

impl BranchState {
    /// The branch's first point, with its tangent pointing to p increasing (direction 1) or
    /// decreasing (-1).
    pub fn new(
        parameter: f64,
        orbit: PeriodicOrbit,
        model: &HybridModel,
        direction: f64,
        make: Make,
    ) -> Result<Self, ShootingError> {
        let parameter_scale = parameter.abs().max(f64::MIN_POSITIVE);
        let s = scales(model);
        let lin = linearise(
            make,
            model,
            &orbit.image,
            &orbit.stability.matrix(),
            parameter,
            parameter_scale,
        )?;
        let tangent = tangent(&lin, &[0.0, 0.0, 0.0, direction]).ok_or(ShootingError::Singular)?;
        Ok(BranchState {
            parameter,
            parameter_scale,
            zeta: [0, 1, 2].map(|i| orbit.state[i] / s[i]),
            tangent,
            orbit,
            linearisation: lin,
        })
    }

    /// dp/ds in units of the parameter's scale.
    pub fn tangent_parameter(&self) -> f64 {
        self.tangent[3]
    }

    /// The angle (rad) between this point's tangent and another's.
    pub fn tangent_angle(&self, other: &BranchState) -> f64 {
        let dot: f64 = self
            .tangent
            .iter()
            .zip(&other.tangent)
            .map(|(a, b)| a * b)
            .sum();
        dot.clamp(-1.0, 1.0).acos()
    }

    /// The scaled state a distance h along the tangent, as (zeta, p).
    fn predict(&self, h: f64) -> (BodyState, f64) {
        (
            [0, 1, 2].map(|i| self.zeta[i] + h * self.tangent[i]),
            self.parameter + h * self.tangent[3] * self.parameter_scale,
        )
    }

    /// The state on the branch's linear extrapolation at parameter p (in z).
    pub fn extrapolate_to(&self, model: &HybridModel, p: f64) -> BodyState {
        let h = (p - self.parameter) / (self.tangent[3] * self.parameter_scale);
        let (zeta, _) = self.predict(h);
        let s = scales(model);
        [0, 1, 2].map(|i| zeta[i] * s[i])
    }
}

/// One pseudo-arclength step of length h from `from`.
pub fn arclength_step(make: Make, from: &BranchState, h: f64) -> Result<Corrected, ShootingError> {
    let (predicted_zeta, predicted_p) = from.predict(h);
    let pscale = from.parameter_scale;
    let (mut zeta, mut p) = (predicted_zeta, predicted_p);
    let mut chord = from.linearisation.clone();
    for steps in 0..=MAX_CORRECTOR_STEPS {
        let model = make(p);
        let s = scales(&model);
        let image = poincare_map(
            &model,
            &[0, 1, 2].map(|i| zeta[i] * s[i]),
            SHOOTING_TOLERANCES,
            1,
        )?;
        zeta = [0, 1, 2].map(|i| image.start[i] / s[i]);
        let r = scaled_residual(&image, &s);
        let residual = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let arc: f64 = (0..3)
            .map(|i| from.tangent[i] * (zeta[i] - predicted_zeta[i]))
            .sum::<f64>()
            + from.tangent[3] * (p - predicted_p) / pscale;
        if residual <= RESIDUAL_TOLERANCE && arc.abs() <= 1e-9 * h.abs().max(1e-12) {
            let m = monodromy_of(&model, &image, MONODROMY_TOLERANCES)?;
            let lin = linearise(make, &model, &image, &m.matrix, p, pscale)?;
            let tangent = tangent(&lin, &from.tangent).ok_or(ShootingError::Singular)?;
            let z = image.start;
            let orbit = finish(&model, z, residual, steps, image, &m)?;
            return Ok(Corrected {
                state: BranchState {
                    parameter: p,
                    parameter_scale: pscale,
                    zeta,
                    tangent,
                    orbit,
                    linearisation: lin,
                },
                corrector_steps: steps,
            });
        }
        if steps == MAX_CORRECTOR_STEPS {
            return Err(ShootingError::NotConverged { steps, residual });
        }
        // the chord: the last point's Jacobian while the section is the same
        if chord.mode != image.start_mode {
            let m = monodromy_of(&model, &image, MONODROMY_TOLERANCES)?;
            chord = linearise(make, &model, &image, &m.matrix, p, pscale)?;
        }
        let lin = &chord;
        let d = lin.basis.ncols();
        let system = bordered(lin, &from.tangent);
        let r_u = lin.basis.transpose() * DVector::from_column_slice(&r);
        let mut rhs = DVector::zeros(d + 1);
        for i in 0..d {
            rhs[i] = -r_u[i];
        }
        rhs[d] = -arc;
        let delta = system.lu().solve(&rhs).ok_or(ShootingError::Singular)?;
        let dzeta = &lin.basis * delta.rows(0, d);
        zeta = [0, 1, 2].map(|i| zeta[i] + dzeta[i]);
        p += delta[d] * pscale;
    }
    unreachable!("the loop returns at its last step")
}

/// The point of the branch at the parameter p exactly (a fixed-p shooting from the tangent's
/// extrapolation), with its tangent.
pub fn at_parameter(make: Make, from: &BranchState, p: f64) -> Result<Corrected, ShootingError> {
    let model = make(p);
    let orbit = shoot(&model, &from.extrapolate_to(&model, p))?;
    let s = scales(&model);
    let lin = linearise(
        make,
        &model,
        &orbit.image,
        &orbit.stability.matrix(),
        p,
        from.parameter_scale,
    )?;
    let tangent = tangent(&lin, &from.tangent).ok_or(ShootingError::Singular)?;
    let corrector_steps = orbit.steps;
    Ok(Corrected {
        state: BranchState {
            parameter: p,
            parameter_scale: from.parameter_scale,
            zeta: [0, 1, 2].map(|i| orbit.state[i] / s[i]),
            tangent,
            orbit,
            linearisation: lin,
        },
        corrector_steps,
    })
}
