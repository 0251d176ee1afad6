//! The derivation's unit test (prost-build's way): `src/derivation/fixture.rs` runs a
//! cart-pendulum through the derivation's machinery and the build step emits it; the committed
//! `tests/fixtures/cart_pendulum.rs` must be what a fresh derivation emits (with the `derive`
//! feature; on a mismatch the fresh file is written there so that `git diff` shows the change),
//! and it must evaluate to the cart-pendulum's equations typed here by hand.

#[allow(dead_code)]
mod fixture {
    include!("fixtures/cart_pendulum.rs");
}

#[cfg(feature = "derive")]
#[test]
fn the_committed_fixture_is_what_the_derivation_emits() {
    let fresh = include_str!(concat!(env!("OUT_DIR"), "/fixture/cart_pendulum.rs"));
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/cart_pendulum.rs"
    );
    if std::fs::read_to_string(path).ok().as_deref() != Some(fresh) {
        std::fs::write(path, fresh).unwrap();
        panic!("tests/fixtures/cart_pendulum.rs was stale and has been rewritten: review the diff");
    }
}

/// M = [[cart + bob, bob l cos], [bob l cos, bob l^2]], B = (-bob l sin theta'^2, 0),
/// -dV/dq = (0, -bob g l sin).
#[test]
fn the_emitted_fixture_is_the_cart_pendulum() {
    for (theta, thetad) in [(0.3, -1.2), (2.9, 0.4), (-1.7, 2.5)] {
        let (cart, bob, l, g) = (1.7, 0.6, 0.45, 9.81);
        let (s, c) = f64::sin_cos(theta);
        let m = fixture::mass_matrix(theta, thetad, cart, bob, l, g);
        let expected_m = [[cart + bob, bob * l * c], [bob * l * c, bob * l * l]];
        let b = fixture::velocity_terms(theta, thetad, cart, bob, l, g);
        let expected_b = [-bob * l * s * thetad * thetad, 0.0];
        let force = fixture::generalized_force(theta, thetad, cart, bob, l, g);
        let expected_force = [0.0, -bob * g * l * s];
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-14 * (1.0 + b.abs());
        for i in 0..2 {
            for j in 0..2 {
                assert!(close(m[i][j], expected_m[i][j]), "M[{i}][{j}] at {theta}");
            }
            assert!(close(b[i], expected_b[i]), "B[{i}] at {theta}");
            assert!(close(force[i], expected_force[i]), "force[{i}] at {theta}");
        }
    }
}
