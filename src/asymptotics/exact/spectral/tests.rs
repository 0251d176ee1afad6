use super::*;

/// Vehicles spread over the admissible box (a fixed linear congruential sequence).
fn vehicles(count: usize) -> Vec<Nondimensional> {
    let mut state = 0x2026_1219u64;
    let mut next = move || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..count)
        .map(|_| {
            Nondimensional::from_values([
                0.01 + 0.98 * next(),
                next(),
                next(),
                3.0 * next(),
                3.0 * next(),
                5.0 * next(),
            ])
        })
        .collect()
}

/// The mirror symmetry the expansion uses: phi0 + y -> phi0 - y turns f1 and f3 into their
/// negatives and keeps f2 and c_v, about both phi0.
#[test]
fn f1_f3_are_odd_and_f2_c_v_even_about_phi0() {
    for p in vehicles(20) {
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            for y in [0.1, 0.7, 1.9, 2.8] {
                let (plus, c_plus) = f64::model(phi0.radians(), y, 1.0, &p, true);
                let (minus, c_minus) = f64::model(phi0.radians(), y, -1.0, &p, true);
                let scale = plus
                    .iter()
                    .chain([&c_plus])
                    .fold(1.0f64, |m, v| m.max(v.abs()));
                for (a, b) in [
                    (plus[0], -minus[0]),
                    (plus[1], minus[1]),
                    (plus[2], -minus[2]),
                    (c_plus, c_minus),
                ] {
                    assert!(
                        (a - b).abs() <= 1e-13 * scale,
                        "{p:?} {phi0:?} y {y}: {a} {b}"
                    );
                }
            }
        }
    }
}

/// The expansion against the quadrature at 20 amplitudes of (0, eps_max], at 20 vehicles,
/// both phi0 and both velocities: to 1e-11 of the largest |a_bar| there, and at eps = 0
/// against a2, wherever the expansion is resolved (most of them).
#[test]
fn the_expansion_is_the_quadrature() {
    let (mut resolved, mut cases) = (0, 0);
    for (i, p) in vehicles(20).into_iter().enumerate() {
        let eps_max = [0.5, 2.0, std::f64::consts::PI][i % 3];
        for phi0 in [Phi0::Zero, Phi0::Pi] {
            for velocity in [Velocity::V, Velocity::V1] {
                cases += 1;
                let Ok(e) = Expansion::new(&p, phi0, velocity, eps_max) else {
                    continue;
                };
                let amplitudes: Vec<f64> = (1..=20).map(|k| eps_max * k as f64 / 20.0).collect();
                let Ok(exact): Result<Vec<f64>, _> = amplitudes
                    .iter()
                    .map(|&eps| mean_acceleration(&p, phi0, eps, velocity).map(|m| m.value))
                    .collect()
                else {
                    continue;
                };
                resolved += 1;
                let scale = exact.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for (&eps, &a) in amplitudes.iter().zip(&exact) {
                    let value = e.mean_acceleration(eps);
                    assert!(
                        (value - a).abs() <= 1e-11 * scale,
                        "{p:?} {phi0:?} {velocity:?} eps {eps} (degree {}): {value} against {a}",
                        e.degree
                    );
                }
                // at eps = 0 it is the series' a2, from the build step's closed form
                let c = crate::asymptotics::coefficients::Coefficients::new(&p, phi0);
                let a2 = if velocity == Velocity::V {
                    c.a2
                } else {
                    c.v1_a2
                };
                let at_zero = e.scaled_mean(0.0);
                assert!(
                    (at_zero - a2).abs() <= 1e-11 * (a2.abs() + scale / (eps_max * eps_max)),
                    "{p:?} {phi0:?} {velocity:?}: {at_zero} against a2 = {a2}"
                );
            }
        }
    }
    assert!(resolved * 10 >= 9 * cases, "{resolved} of {cases}");
}
