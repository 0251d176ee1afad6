//! The Coulomb contact problem that decides the skid state: at a state, with the normal forces
//! given, which axles stick and which skid, and which way.
//!
//! The axles in contact are those with zero skid velocity (sigma_k = 0): every sticking axle,
//! and a skidding axle whose skid velocity has just reached zero. Each axle already skidding
//! keeps its force -mu N_k s_k. The lateral accelerations are affine in the contact forces,
//! sigma' = A Lambda + c, with A = W M^-1 W^T the contact-space inverse inertia
//! ([`contact_space`]), symmetric positive definite. Coulomb's law at an axle in contact is
//!
//! ```text
//!   stick:  sigma_k' = 0,  |lambda_k| <= mu N_k
//!   skid:   lambda_k = -mu N_k s,  s sigma_k' > 0   (the slip grows in its own direction)
//! ```
//!
//! which are the optimality conditions of the box-constrained quadratic programme
//!
//! ```text
//!   minimise 1/2 Lambda^T A Lambda + c^T Lambda  subject to |lambda_k| <= mu N_k
//! ```
//!
//! (the gradient A Lambda + c = sigma' vanishes where the bound is inactive and points out of the
//! box where it is active). A is positive definite, so the programme is strictly convex: the
//! forces, and with them sigma', are **unique**; and the normal forces of the flat model depend
//! on phi only, not on the lateral forces, so no Painleve-type inconsistency can arise: a
//! solution always exists. [`solve_box_qp`] finds it exactly by its active set (at most 3^2 sets
//! for two axles). The skid state follows, except at a **degenerate** axle, whose force sits on
//! its bound with sigma_k' = 0: there stick and skid are both consistent to first order. This
//! is the ordinary case at a transition (the sticking force reaches the bound continuously), and
//! the grazing start sigma = sigma' = 0. There the second-order rule decides: the problem is
//! solved again a short time later, at the state advanced along the first-order solution's flow
//! (1e-6, then 1e-4 of the period), where the sign of the force's excess over the bound, or of
//! the slip acceleration, has become visible. An axle still degenerate then touches its bound at
//! second order and sticks.

use super::modes::Axle;
use super::modes::Mode;
use crate::simulation::dynamics::solve_on_axles;

/// The solution of the contact problem at the axles in contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Contact {
    Stick,
    /// On the bound with the slip acceleration in direction s (lambda = -mu N s).
    Skid(i8),
    /// On the bound with zero slip acceleration: decided by the second-order rule.
    Degenerate(i8),
}

/// Relative size of a slip acceleration below which an axle on its bound counts as degenerate:
/// |sigma_k'| <= this * A_kk mu N_k (the acceleration the full friction force would produce).
pub const DEGENERATE_SLIP: f64 = 1e-10;

/// Which variables of the programme sit on which bound.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Bound {
    Free,
    Lower,
    Upper,
}

/// The box-constrained QP min 1/2 x^T A x + c^T x, |x_k| <= bound_k, over the variables with
/// `active[k]` (the others are fixed at zero here: their forces are already in c). Returns x and
/// the gradient g = A x + c. A must be symmetric positive definite on the active variables.
pub fn solve_box_qp(
    a: &[[f64; 2]; 2],
    c: &[f64; 2],
    bound: &[f64; 2],
    active: [bool; 2],
) -> ([f64; 2], [f64; 2]) {
    let sets = [Bound::Free, Bound::Lower, Bound::Upper];
    let mut best: Option<(f64, [f64; 2])> = None;
    for s0 in sets {
        for s1 in sets {
            let set = [s0, s1];
            if (0..2).any(|k| !active[k] && set[k] != Bound::Free) {
                continue;
            }
            let Some(x) = stationary_point(a, c, bound, active, set) else {
                continue;
            };
            let g = gradient(a, c, &x);
            // the KKT violation of this active set, in units of A_kk bound_k
            let violation = (0..2)
                .filter(|&k| active[k])
                .map(|k| {
                    let scale = (a[k][k] * bound[k]).max(f64::MIN_POSITIVE);
                    match set[k] {
                        Bound::Free => {
                            (x[k].abs() - bound[k]).max(0.0) / bound[k].max(f64::MIN_POSITIVE)
                        }
                        // at x = -bound the gradient must point down (g >= 0), at +bound up
                        Bound::Lower => (-g[k]).max(0.0) / scale,
                        Bound::Upper => g[k].max(0.0) / scale,
                    }
                })
                .fold(0.0, f64::max);
            if best.is_none_or(|(v, _)| violation < v) {
                best = Some((violation, x));
            }
        }
    }
    let x = best.map_or([0.0; 2], |(_, x)| x);
    (x, gradient(a, c, &x))
}

fn gradient(a: &[[f64; 2]; 2], c: &[f64; 2], x: &[f64; 2]) -> [f64; 2] {
    [0, 1].map(|k| a[k][0] * x[0] + a[k][1] * x[1] + c[k])
}

/// The stationary point of the programme with the bounded variables of `set` fixed.
fn stationary_point(
    a: &[[f64; 2]; 2],
    c: &[f64; 2],
    bound: &[f64; 2],
    active: [bool; 2],
    set: [Bound; 2],
) -> Option<[f64; 2]> {
    let fixed = [0, 1].map(|k| match set[k] {
        Bound::Lower => -bound[k],
        Bound::Upper => bound[k],
        Bound::Free => 0.0,
    });
    let free = [0, 1].map(|k| active[k] && set[k] == Bound::Free);
    // the free variables zero the gradient: (A x)_free = -c_free with the fixed ones in place
    let r = [0, 1].map(|k| {
        -(c[k]
            + (0..2)
                .filter(|&j| !free[j])
                .map(|j| a[k][j] * fixed[j])
                .sum::<f64>())
    });
    let x = solve_on_axles(a, r, free)?;
    Some([0, 1].map(|k| if free[k] { x[k] } else { fixed[k] }))
}

/// The contact state of each axle in contact from the programme's solution.
pub fn classify(
    a: &[[f64; 2]; 2],
    c: &[f64; 2],
    bound: &[f64; 2],
    in_contact: [bool; 2],
) -> [Option<Contact>; 2] {
    let (x, g) = solve_box_qp(a, c, bound, in_contact);
    [0, 1].map(|k| {
        in_contact[k].then(|| {
            if x[k].abs() < bound[k] {
                return Contact::Stick;
            }
            // lambda = -mu N s: at the upper bound s = -1
            let s: i8 = if x[k] > 0.0 { -1 } else { 1 };
            if g[k].abs() <= DEGENERATE_SLIP * a[k][k] * bound[k] {
                Contact::Degenerate(s)
            } else {
                Contact::Skid(s)
            }
        })
    })
}

/// The mode from a classification: axles not in contact keep `old`; a degenerate axle sticks
/// (its first-order solution).
pub fn first_order_mode(old: Mode, contact: [Option<Contact>; 2]) -> Mode {
    [0, 1].map(|k| match contact[k] {
        None => old[k],
        Some(Contact::Stick | Contact::Degenerate(_)) => Axle::Stick,
        Some(Contact::Skid(s)) => Axle::Skid(s),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_axle_sticks_inside_its_bound_and_skids_beyond_it() {
        let a = [[2.0, 0.0], [0.0, 1.0]];
        // free acceleration 1: the sticking force -1/2 is inside a bound of 1
        assert_eq!(
            classify(&a, &[1.0, 0.0], &[1.0, 1.0], [true, false]),
            [Some(Contact::Stick), None]
        );
        // free acceleration 4 needs -2: beyond the bound, the force is -1 and sigma' = 2 > 0,
        // so the axle skids with s = +1 (lambda = -mu N s)
        assert_eq!(
            classify(&a, &[4.0, 0.0], &[1.0, 1.0], [true, false]),
            [Some(Contact::Skid(1)), None]
        );
        // exactly on the bound: degenerate
        assert_eq!(
            classify(&a, &[2.0, 0.0], &[1.0, 1.0], [true, false]),
            [Some(Contact::Degenerate(1)), None]
        );
    }

    #[test]
    fn the_qp_solution_satisfies_coulomb_at_both_axles() {
        let a = [[2.0, 0.9], [0.9, 1.0]];
        for c in [
            [0.3, -0.2],
            [5.0, 0.1],
            [-3.0, 3.0],
            [0.5, -4.0],
            [9.0, 9.0],
        ] {
            let bound = [1.0, 0.7];
            let (x, g) = solve_box_qp(&a, &c, &bound, [true, true]);
            for k in 0..2 {
                assert!(x[k].abs() <= bound[k] * (1.0 + 1e-15), "{c:?}: {x:?}");
                if x[k].abs() < bound[k] {
                    assert!(g[k].abs() < 1e-12, "{c:?}: sticking axle slips, {g:?}");
                } else {
                    // the slip opposes the force
                    assert!(x[k] * g[k] <= 1e-12, "{c:?}: {x:?} {g:?}");
                }
            }
        }
    }
}
