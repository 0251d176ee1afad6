//! The derivation's own unit test: a small model through the same machinery (Lagrange's
//! equations of [`lagrangian::equations_of_motion`], the trig rules of [`algebra`], the emitter
//! of [`emit`] and the plain-text display), emitted as Rust that `tests/derivation.rs` compares
//! with the committed `tests/fixtures/cart_pendulum.rs` and evaluates against the equations
//! typed by hand.
//!
//! The model: a cart of mass `cart` on a line (x) carrying a pendulum of length `length` with
//! a point mass `bob` (angle theta from the downward vertical), gravity `gravity`:
//! T = 1/2 (cart + bob) x'^2 + bob length x' theta' cos theta + 1/2 bob length^2 theta'^2,
//! V = -bob gravity length cos theta, so M q'' + B = -dV/dq.

use super::algebra::{self, Coordinate, int, rational};
use super::display::checked_plain;
use super::emit::{self, RustFile};
use super::lagrangian;
use symbolica::prelude::*;

/// The emitted fixture file.
pub fn cart_pendulum() -> String {
    let coords = [Coordinate::new("x", false), Coordinate::new("theta", true)];
    let [cart, bob, length, gravity] =
        ["cart", "bob", "length", "gravity"].map(|n| Atom::var(symbol!(n)));
    let (x, theta) = (&coords[0], &coords[1]);
    // the bob at (x + length sin theta, -length cos theta)
    let position = [
        Atom::var(x.q) + &length * theta.sin(),
        -(&length * theta.cos()),
    ];
    let velocity = position
        .each_ref()
        .map(|p| algebra::time_derivative(p, &coords));
    let half = rational(1, 2);
    let kinetic_energy = &half * &cart * x.velocity().pow(int(2))
        + &half * &bob * (velocity[0].pow(int(2)) + velocity[1].pow(int(2)));
    let potential = &bob * &gravity * &position[1];
    let pairs = [theta.trig.expect("an angle")];
    let reduce = |a: &Atom| algebra::reduce_trig_polynomial(a, &pairs);
    let (mass_matrix, velocity_terms) =
        lagrangian::equations_of_motion(&kinetic_energy, &coords, reduce);
    let generalized_force: Vec<Atom> = coords
        .iter()
        .map(|c| reduce(&-c.partial(&potential)))
        .collect();

    let mut f = RustFile::new(
        "Fixture of the derivation's unit test (src/derivation/fixture.rs): a cart-pendulum.",
    );
    let args = "theta: f64, thetad: f64, cart: f64, bob: f64, length: f64, gravity: f64";
    let prelude = "let (stheta, ctheta) = theta.sin_cos();";
    let flat: Vec<Atom> = mass_matrix.iter().flatten().cloned().collect();
    f.append_computed(
        &format!("M(theta); M[0][1] = {}.", checked_plain(&mass_matrix[0][1])),
        "mass_matrix",
        args,
        "[[f64; 2]; 2]",
        prelude,
        &flat,
        |o| emit::matrix_of(o, 2),
    );
    f.append_computed(
        &format!(
            "B(theta, theta'); B[0] = {}.",
            checked_plain(&velocity_terms[0])
        ),
        "velocity_terms",
        args,
        "[f64; 2]",
        prelude,
        &velocity_terms,
        emit::vector_of,
    );
    f.append_computed(
        &format!(
            "-dV/dq; the second entry is {}.",
            checked_plain(&generalized_force[1])
        ),
        "generalized_force",
        args,
        "[f64; 2]",
        prelude,
        &generalized_force,
        emit::vector_of,
    );
    f.finish()
}
