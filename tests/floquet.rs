//! Floquet multipliers by variational equations and saltation matrices, checked on hybrid
//! problems whose multipliers are known in closed form, and on the Twistcar against finite
//! differences of its Poincare map.

use nalgebra::{Complex, DMatrix, SMatrix};
use twistcar::scenarios::section5_model;
use twistcar::simulation::floquet::body_frame::{
    BodyFrame, PoincareImage, Verdict, poincare_map, section_basis,
};
use twistcar::simulation::floquet::shooting::{SHOOTING_TOLERANCES, shoot};
use twistcar::simulation::floquet::{PiecewiseSmooth, eigenvalues, monodromy};
use twistcar::simulation::hybrid::body_velocity;
use twistcar::simulation::integrator::Tolerances;
use twistcar::simulation::normal_forces::Variant;
use twistcar::simulation::periodic::periodic;

const TIGHT: Tolerances = Tolerances {
    rtol: 1e-12,
    atol: 1e-14,
};

/// A ball in free fall onto a floor at height 0 that restitutes e; state (h, v).
struct BouncingBall {
    g: f64,
    e: f64,
}

#[derive(Clone, Copy)]
enum Ball {
    Falling,
    Rising,
}

impl PiecewiseSmooth<2, 6> for BouncingBall {
    type Piece = Ball;
    fn flow(&self, _: &Ball, _t: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[1], -self.g]
    }
    fn guard(&self, _: &Ball, _t: f64, x: &[f64; 2]) -> f64 {
        x[0]
    }
    fn reset(&self, _: &Ball, _t: f64, x: &[f64; 2]) -> [f64; 2] {
        [x[0], -self.e * x[1]]
    }
    fn scales(&self) -> [f64; 2] {
        [1.0, 1.0]
    }
    fn time_scale(&self) -> f64 {
        1.0
    }
}

impl BouncingBall {
    fn impact_time(&self, x: [f64; 2]) -> f64 {
        (x[1] + (x[1] * x[1] + 2.0 * self.g * x[0]).sqrt()) / self.g
    }

    /// The state at time t (after one bounce) from x at 0, in closed form.
    fn map(&self, x: [f64; 2], t: f64) -> [f64; 2] {
        let ti = self.impact_time(x);
        let up = -self.e * (x[1] - self.g * ti);
        let s = t - ti;
        [up * s - 0.5 * self.g * s * s, up - self.g * s]
    }
}

/// Through one impact the monodromy is the closed-form map's Jacobian, and its determinant is
/// e^2 (each free flight keeps area, the impact's saltation matrix has eigenvalues -e, -e).
#[test]
fn a_bounce_composes_the_flights_with_the_impacts_saltation_matrix() {
    let ball = BouncingBall { g: 9.81, e: 0.8 };
    let (x0, t_end) = ([1.0, 0.5], 0.8);
    let ti = ball.impact_time(x0);
    let m = monodromy(
        &ball,
        0.0,
        x0,
        &[(Ball::Falling, ti), (Ball::Rising, t_end)],
        TIGHT,
    )
    .unwrap();
    let exact = ball.map(x0, t_end);
    assert!((m.end[0] - exact[0]).abs() < 1e-12 && (m.end[1] - exact[1]).abs() < 1e-12);
    let h = 1e-6;
    for c in 0..2 {
        let (mut up, mut down) = (x0, x0);
        up[c] += h;
        down[c] -= h;
        let (a, b) = (ball.map(up, t_end), ball.map(down, t_end));
        for r in 0..2 {
            let fd = (a[r] - b[r]) / (2.0 * h);
            assert!(
                (m.matrix[(r, c)] - fd).abs() < 1e-7 * (1.0 + fd.abs()),
                "M[{r}][{c}] = {} against {fd}",
                m.matrix[(r, c)]
            );
        }
    }
    assert!((m.matrix.determinant() - 0.64).abs() < 1e-9);
    assert!(m.crossings[0].transversality < 0.0);
}

/// A block on a belt moving at vb, held by a spring k, with static friction mu_s N above the
/// kinetic mu_k N; state (x, v). It sticks (v = vb) until k x = mu_s N, then slips and swings
/// about mu_k N / k until v = vb again.
struct StickSlip {
    k: f64,
    static_force: f64,
    kinetic_force: f64,
    vb: f64,
}

#[derive(Clone, Copy)]
enum Belt {
    Stick,
    Slip,
}

impl PiecewiseSmooth<2, 6> for StickSlip {
    type Piece = Belt;
    fn flow(&self, p: &Belt, _t: f64, x: &[f64; 2]) -> [f64; 2] {
        match p {
            Belt::Stick => [x[1], 0.0],
            Belt::Slip => [x[1], -self.k * x[0] + self.kinetic_force],
        }
    }
    fn guard(&self, p: &Belt, _t: f64, x: &[f64; 2]) -> f64 {
        match p {
            Belt::Stick => self.static_force - self.k * x[0],
            Belt::Slip => self.vb - x[1],
        }
    }
    fn scales(&self) -> [f64; 2] {
        [1.0, self.vb]
    }
    fn time_scale(&self) -> f64 {
        1.0
    }
}

/// The stick-slip cycle of an autonomous system has the multipliers 1 (the time direction: the
/// flow direction is mapped onto itself) and 0 (the stick phase collapses the velocity: every
/// nearby motion joins the belt), exactly as the theory says, although the map is rank
/// deficient.
#[test]
fn a_stick_slip_cycle_has_the_multipliers_one_and_zero() {
    // m = k = 1; the slip swings about x0 = 0.3 from x = 0.5 with v = vb = 0.1, and returns to
    // v = vb at x = 0.1 after 2 pi - 2 atan 2
    let block = StickSlip {
        k: 1.0,
        static_force: 0.5,
        kinetic_force: 0.3,
        vb: 0.1,
    };
    let slip = std::f64::consts::TAU - 2.0 * 2f64.atan();
    let x0 = [0.3, 0.1];
    let pieces = [
        (Belt::Stick, 2.0),
        (Belt::Slip, 2.0 + slip),
        (Belt::Stick, 4.0 + slip),
    ];
    let m = monodromy(&block, 0.0, x0, &pieces, TIGHT).unwrap();
    assert!((m.end[0] - x0[0]).abs() < 1e-10 && (m.end[1] - x0[1]).abs() < 1e-12);
    let values = eigenvalues(&DMatrix::from_column_slice(2, 2, m.matrix.as_slice()));
    assert!(
        (values[0] - Complex::new(1.0, 0.0)).norm() < 1e-8,
        "{values:?}"
    );
    assert!(values[1].norm() < 1e-8, "{values:?}");
    // the flow direction is the eigenvector of 1
    let f = SMatrix::<f64, 2, 1>::new(0.1, 0.0);
    assert!((m.matrix * f - f).norm() < 1e-9);
}

/// Finite differences of the Poincare map on the section's free directions, central with step
/// 1e-4 of the speed scale: the map is smooth to about 1e-13 (relative), so the difference's
/// rounding error is 1e-13 / h and its truncation error h^2; 1e-4 balances them (at 1e-6 the
/// rounding alone is 1e-7, at 1e-8 it is 1e-5, as measured).
fn finite_difference_monodromy(
    model: &twistcar::simulation::hybrid::HybridModel,
    image: &PoincareImage,
) -> DMatrix<f64> {
    let basis = section_basis(model, image.start_mode);
    let scales = BodyFrame { model }.scales();
    let h = 1e-4 * scales[0];
    let mut fd = DMatrix::zeros(3, basis.ncols());
    for j in 0..basis.ncols() {
        let shifted = |sign: f64| {
            let z = [0, 1, 2].map(|i| image.start[i] + sign * h * basis[(i, j)]);
            poincare_map(model, &z, SHOOTING_TOLERANCES, 1).unwrap()
        };
        let (up, down) = (shifted(1.0), shifted(-1.0));
        assert_eq!(up.run.switches.len(), image.run.switches.len());
        for i in 0..3 {
            fd[(i, j)] = (up.end[i] - down.end[i]) / (2.0 * h);
        }
    }
    fd
}

/// At five frequencies of each normal-force variant: shooting from the run from rest's settled
/// state converges in a few Newton steps; the monodromy from the variational equations and
/// saltation matrices matches finite differences of the audited Poincare map to 1e-6; the run
/// from rest approaches the orbit at the rate of the largest multiplier (the ratio of its
/// successive period-to-period gaps, an independent measurement); and where the period has a
/// no-skid phase the other multiplier is 0.
#[test]
fn twistcar_multipliers_match_finite_differences_of_the_poincare_map() {
    for variant in [Variant::Vector, Variant::Printed] {
        for omega in [1.0, 2.5, 4.0, 6.0, 8.0] {
            let model = section5_model(omega, variant);
            let (report, run) = periodic(&model, twistcar::simulation::periodic::TOLERANCES)
                .unwrap_or_else(|e| panic!("{omega}: {e}"));
            assert!(report.converged, "{omega}");
            let settled = run.period_states[report.periods_to_converge.unwrap()];
            let orbit = shoot(&model, &body_velocity(&settled.y))
                .unwrap_or_else(|e| panic!("{variant:?} omega {omega}: {e}"));
            assert!(orbit.steps <= 4, "{omega}: {} steps", orbit.steps);
            // the monodromy that `periodic` reports
            let m = orbit.stability.matrix();
            let basis = section_basis(&model, orbit.image.start_mode);
            let full = DMatrix::from_column_slice(3, 3, m.as_slice());
            let analytic = full * &basis;
            let fd = finite_difference_monodromy(&model, &orbit.image);
            let error = (&analytic - &fd).norm() / fd.norm();
            println!(
                "{variant:?} omega {omega}: {} steps, multipliers {:?}, {:?}, FD error {error:e}",
                orbit.steps, orbit.stability.multipliers, orbit.stability.verdict
            );
            assert!(error < 1e-6, "{variant:?} omega {omega}: {error:e}");
            // a motion a run from rest settles onto attracts it, at the rate of its largest
            // multiplier: the ratio of successive period-to-period gaps of the run
            assert_eq!(orbit.stability.verdict, Verdict::Stable, "{omega}");
            let gaps: Vec<f64> = run
                .period_states
                .windows(2)
                .map(|w| {
                    let (a, b) = (body_velocity(&w[0].y), body_velocity(&w[1].y));
                    (0..3).map(|i| (a[i] - b[i]).powi(2)).sum::<f64>().sqrt()
                })
                .collect();
            let ratios: Vec<f64> = gaps
                .windows(2)
                .filter(|g| g[1] > 1e-8 * gaps[0])
                .map(|g| g[1] / g[0])
                .collect();
            let last = *ratios.last().expect("the run took more than two periods");
            let largest = orbit.stability.largest_modulus;
            println!("  gap ratio {last} against the largest multiplier modulus {largest}");
            assert!(
                (last - largest).abs() < 1e-2 * largest,
                "{omega}: {last} against {largest}"
            );
            // a period with both axles sticking confines every motion to the no-skid constraint
            // there, a curve in z: the map has rank 1, and the second multiplier is 0
            if orbit.report.fraction.no_skid > 0.0 {
                let smallest = orbit.stability.multipliers.last().unwrap().modulus;
                assert!(
                    orbit.stability.multipliers.len() + orbit.stability.collapsed == 3
                        && smallest < 1e-8 * largest.max(1e-3),
                    "{omega}: {:?}",
                    orbit.stability.multipliers
                );
            }
            println!("  no-skid fraction {}", orbit.report.fraction.no_skid);
        }
    }
}
