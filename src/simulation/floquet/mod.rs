//! Floquet multipliers of periodic motions of piecewise-smooth systems: the monodromy matrix
//! from the variational equations along each smooth piece, composed with the saltation matrix
//! at every switch, and the periodic orbit itself by Newton's method on the Poincare map
//! ([`shooting`]). [`body_frame`] states the Twistcar's hybrid dynamics in this form.
//!
//! Along a piece in mode m the state x(t) follows x' = F_m(t, x), and a perturbation follows the
//! variational equation Phi' = DF_m(t, x) Phi, Phi(t_start) = I. A piece ends where the event
//! function g of the switch it makes reaches zero (positive before); the state then jumps by the
//! reset R (the identity for the Twistcar) and the flow changes to F+. A perturbation crosses
//! the switch by the saltation matrix (Aizerman and Gantmacher 1958; Kong, Payne, Zhu and
//! Johnson 2023, arXiv 2306.06862)
//!
//! ```text
//!   Xi = DR + (F+ - DR F-) Dg / (dg/dt),   dg/dt = Dg F- + dg/dt|_x   (the transversality)
//! ```
//!
//! F- and F+ evaluated at the switch, before and after the reset. The monodromy matrix of a
//! period is Phi_n Xi_{n-1} ... Xi_1 Phi_1, and its eigenvalues are the Floquet multipliers. A
//! switch onto a sticking constraint makes Xi singular: it removes the perturbation across the
//! constraint, so the monodromy has a multiplier 0 (the map is rank deficient as a physical
//! fact: every nearby motion joins the constraint). A switch with dg/dt = 0 is a grazing one
//! and has no saltation matrix; the denominators are reported so that a near-grazing orbit shows.
//!
//! DF_m is a fourth-order central difference of the flow ([`difference_jacobian`]), and Dg and
//! dg/dt|_x are central differences of the event functions with the steps [`DIFFERENCE_STEP`]
//! times the system's own scales: the Twistcar's flow is emitted as f64 code only (no dual
//! numbers). Both are accurate to about 1e-10 relative, well below the 1e-6 to which the
//! monodromy is checked against finite differences of the Poincare map itself.
//! The variational equations are integrated with the runtime's Verner 9(8) integrator
//! ([`crate::simulation::integrator`]) on the state and Phi together.

pub mod body_frame;
pub mod shooting;

use crate::simulation::integrator::{
    IntegrationError, Observer, StepOutcome, System, Tolerances, integrate,
};
use nalgebra::{Complex, DMatrix, SMatrix};

/// Relative step of the central differences of event functions and resets.
pub const DIFFERENCE_STEP: f64 = 1e-6;

/// A piecewise-smooth system of dimension D, with A = D (D + 1) the size of the state with its
/// variational matrix (Rust cannot compute A from D in a generic type yet).
pub trait PiecewiseSmooth<const D: usize, const A: usize> {
    /// What a piece of the motion needs to know: its flow, and the switch that ends it.
    type Piece;
    /// x' in `piece` at (t, x).
    fn flow(&self, piece: &Self::Piece, t: f64, x: &[f64; D]) -> [f64; D];
    /// The event function whose zero ends `piece` (positive during it), at (t, x).
    fn guard(&self, piece: &Self::Piece, t: f64, x: &[f64; D]) -> f64;
    /// The state after the switch that ends `piece` (the identity unless overridden).
    fn reset(&self, _piece: &Self::Piece, _t: f64, x: &[f64; D]) -> [f64; D] {
        *x
    }
    /// x' and its Jacobian in x at (t, x); by default by [`flow_jacobian`], and a system may
    /// share the work that depends on t alone between the difference points.
    fn flow_with_jacobian(
        &self,
        piece: &Self::Piece,
        t: f64,
        x: &[f64; D],
    ) -> ([f64; D], SMatrix<f64, D, D>)
    where
        Self: Sized,
    {
        (self.flow(piece, t, x), flow_jacobian(self, piece, t, x))
    }
    /// The size of each coordinate, for the difference steps.
    fn scales(&self) -> [f64; D];
    /// A time over which the flow changes appreciably, for the difference step in t.
    fn time_scale(&self) -> f64;
}

/// One switch crossed by a perturbation.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Crossing {
    pub t: f64,
    /// dg/dt along the flow before the switch, times [`PiecewiseSmooth::time_scale`]: a value
    /// near zero is a near-grazing switch, whose saltation matrix is large.
    pub transversality: f64,
}

/// The monodromy matrix over a sequence of pieces, and the state it ends at.
#[derive(Clone, Debug)]
pub struct Monodromy<const D: usize> {
    pub matrix: SMatrix<f64, D, D>,
    pub end: [f64; D],
    pub crossings: Vec<Crossing>,
}

#[derive(Debug, thiserror::Error)]
pub enum MonodromyError {
    #[error("the switch at t = {t:.9} is grazing (dg/dt = {rate:e}): it has no saltation matrix")]
    Grazing { t: f64, rate: f64 },
    #[error(transparent)]
    Integration(#[from] IntegrationError),
}

/// The Jacobian of the flow of `piece` at (t, x) by central differences.
pub fn flow_jacobian<const D: usize, const A: usize, S: PiecewiseSmooth<D, A>>(
    system: &S,
    piece: &S::Piece,
    t: f64,
    x: &[f64; D],
) -> SMatrix<f64, D, D> {
    difference_jacobian(&system.scales(), x, |y| system.flow(piece, t, y))
}

/// The Jacobian of f at x by the fourth-order central difference
/// (8 f(x + h) - 8 f(x - h) - f(x + 2h) + f(x - 2h)) / 12h, h = [`JACOBIAN_STEP`] times each
/// coordinate's scale. Its error is smooth in x (h^4, about 1e-12) and its rounding small
/// (1e-16 / h): the variational equations' step control sees no noise, whereas the
/// second-order difference's rounding at a step small enough for its own accuracy made the
/// integrator's steps collapse below a tolerance of 1e-9 (a period took 40 times longer at
/// 1e-10 than at 1e-8).
pub fn difference_jacobian<const D: usize>(
    scales: &[f64; D],
    x: &[f64; D],
    mut f: impl FnMut(&[f64; D]) -> [f64; D],
) -> SMatrix<f64, D, D> {
    let mut j = SMatrix::<f64, D, D>::zeros();
    for c in 0..D {
        let h = JACOBIAN_STEP * scales[c];
        let at = |k: f64| {
            let mut y = *x;
            y[c] += k * h;
            y
        };
        let (p1, m1, p2, m2) = (f(&at(1.0)), f(&at(-1.0)), f(&at(2.0)), f(&at(-2.0)));
        for r in 0..D {
            j[(r, c)] = (8.0 * (p1[r] - m1[r]) - (p2[r] - m2[r])) / (12.0 * h);
        }
    }
    j
}

/// Relative step of [`difference_jacobian`].
pub const JACOBIAN_STEP: f64 = 1e-3;

/// The gradient of the guard of `piece` in x, and its partial derivative in t, by central
/// differences.
pub fn guard_gradient<const D: usize, const A: usize, S: PiecewiseSmooth<D, A>>(
    system: &S,
    piece: &S::Piece,
    t: f64,
    x: &[f64; D],
) -> ([f64; D], f64) {
    let scales = system.scales();
    let dx = std::array::from_fn(|c| {
        let h = DIFFERENCE_STEP * scales[c];
        let (mut up, mut down) = (*x, *x);
        up[c] += h;
        down[c] -= h;
        (system.guard(piece, t, &up) - system.guard(piece, t, &down)) / (2.0 * h)
    });
    let h = DIFFERENCE_STEP * system.time_scale();
    let dt = (system.guard(piece, t + h, x) - system.guard(piece, t - h, x)) / (2.0 * h);
    (dx, dt)
}

/// The saltation matrix Xi = DR + (F+ - DR F-) Dg / (Dg F- + dg/dt|_x) and the denominator.
pub fn saltation<const D: usize>(
    reset_jacobian: &SMatrix<f64, D, D>,
    flow_before: &[f64; D],
    flow_after: &[f64; D],
    guard_x: &[f64; D],
    guard_t: f64,
) -> (SMatrix<f64, D, D>, f64) {
    let before = SMatrix::<f64, D, 1>::from_column_slice(flow_before);
    let after = SMatrix::<f64, D, 1>::from_column_slice(flow_after);
    let dg = SMatrix::<f64, 1, D>::from_row_slice(guard_x);
    let rate = (dg * before)[(0, 0)] + guard_t;
    (
        reset_jacobian + (after - reset_jacobian * before) * dg / rate,
        rate,
    )
}

/// The reset's Jacobian at (t, x) by central differences.
fn reset_jacobian<const D: usize, const A: usize, S: PiecewiseSmooth<D, A>>(
    system: &S,
    piece: &S::Piece,
    t: f64,
    x: &[f64; D],
) -> SMatrix<f64, D, D> {
    let scales = system.scales();
    let mut j = SMatrix::<f64, D, D>::zeros();
    for c in 0..D {
        let h = DIFFERENCE_STEP * scales[c];
        let (mut up, mut down) = (*x, *x);
        up[c] += h;
        down[c] -= h;
        let (ru, rd) = (system.reset(piece, t, &up), system.reset(piece, t, &down));
        for r in 0..D {
            j[(r, c)] = (ru[r] - rd[r]) / (2.0 * h);
        }
    }
    j
}

/// The state and its variational matrix in one piece, as one system for the integrator.
struct Variational<'a, const D: usize, const A: usize, S: PiecewiseSmooth<D, A>> {
    system: &'a S,
    piece: &'a S::Piece,
}

impl<const D: usize, const A: usize, S: PiecewiseSmooth<D, A>> System<A>
    for Variational<'_, D, A, S>
{
    fn rhs(&self, t: f64, y: &[f64; A], dydt: &mut [f64; A]) {
        let x: [f64; D] = std::array::from_fn(|i| y[i]);
        let (f, j) = self.system.flow_with_jacobian(self.piece, t, &x);
        dydt[..D].copy_from_slice(&f);
        let phi = SMatrix::<f64, D, D>::from_column_slice(&y[D..]);
        dydt[D..].copy_from_slice((j * phi).as_slice());
    }
}

/// Keeps the last state of an integration.
struct LastState<const A: usize>([f64; A]);

impl<const A: usize> Observer<A> for LastState<A> {
    fn step(
        &mut self,
        _t_prev: f64,
        _t_curr: f64,
        y: &[f64; A],
        _dense: &mut dyn FnMut(f64) -> [f64; A],
    ) -> StepOutcome<A> {
        self.0 = *y;
        StepOutcome::Continue
    }
}

/// The monodromy matrix from (t0, x0) through `pieces`, each with the time it ends: the
/// variational equations along each piece, and the saltation matrix at the end of every piece
/// but the last.
pub fn monodromy<const D: usize, const A: usize, S: PiecewiseSmooth<D, A>>(
    system: &S,
    t0: f64,
    x0: [f64; D],
    pieces: &[(S::Piece, f64)],
    tol: Tolerances,
) -> Result<Monodromy<D>, MonodromyError> {
    const { assert!(A == D * (D + 1), "A must be D (D + 1)") };
    let mut matrix = SMatrix::<f64, D, D>::identity();
    let (mut t, mut x) = (t0, x0);
    let mut crossings = vec![];
    for (i, (piece, t_end)) in pieces.iter().enumerate() {
        if *t_end > t {
            let mut y = [0.0; A];
            y[..D].copy_from_slice(&x);
            y[D..].copy_from_slice(SMatrix::<f64, D, D>::identity().as_slice());
            let mut last = LastState(y);
            integrate(&Variational { system, piece }, t, *t_end, y, tol, &mut last)?;
            x = std::array::from_fn(|k| last.0[k]);
            matrix = SMatrix::<f64, D, D>::from_column_slice(&last.0[D..]) * matrix;
            t = *t_end;
        }
        let Some((next, _)) = pieces.get(i + 1) else {
            break;
        };
        let before = system.flow(piece, t, &x);
        let (dg, dg_t) = guard_gradient(system, piece, t, &x);
        let dr = reset_jacobian(system, piece, t, &x);
        let x_after = system.reset(piece, t, &x);
        let after = system.flow(next, t, &x_after);
        let (xi, rate) = saltation(&dr, &before, &after, &dg, dg_t);
        let transversality = rate * system.time_scale();
        if transversality.is_nan() || transversality.abs() <= GRAZING_TRANSVERSALITY {
            return Err(MonodromyError::Grazing { t, rate });
        }
        crossings.push(Crossing { t, transversality });
        matrix = xi * matrix;
        x = x_after;
    }
    Ok(Monodromy {
        matrix,
        end: x,
        crossings,
    })
}

/// |dg/dt| times the time scale below which a switch counts as grazing.
pub const GRAZING_TRANSVERSALITY: f64 = 1e-9;

/// The eigenvalues of a square matrix, by decreasing modulus.
pub fn eigenvalues(m: &DMatrix<f64>) -> Vec<Complex<f64>> {
    if m.nrows() == 0 {
        return vec![];
    }
    let mut values: Vec<Complex<f64>> = m.clone().complex_eigenvalues().iter().copied().collect();
    values.sort_by(|a, b| b.norm().total_cmp(&a.norm()));
    values
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A ball falling onto a flat floor that restitutes e: at the impact the saltation matrix
    /// has both eigenvalues -e.
    #[test]
    fn the_bouncing_balls_saltation_matrix_has_the_eigenvalues_minus_e() {
        let (e, g, v) = (0.7, 9.81, -3.0);
        let reset = SMatrix::<f64, 2, 2>::new(1.0, 0.0, 0.0, -e);
        let (xi, rate) = saltation(&reset, &[v, -g], &[-e * v, -g], &[1.0, 0.0], 0.0);
        assert_eq!(rate, v);
        let values = eigenvalues(&DMatrix::from_column_slice(2, 2, xi.as_slice()));
        for value in values {
            assert!((value - Complex::new(-e, 0.0)).norm() < 1e-7, "{value}");
        }
    }
}
