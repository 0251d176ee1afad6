//! Our model against a published one: Bizyaev, Borisov and Mamaev's roller racer
//! (*Regular and Chaotic Dynamics* 23, 2018, Section 2, eqs 2.6-2.7), an independent derivation
//! of the same vehicle by other authors, in their own coordinates, with viscous wheels.
//!
//! Their equations are typed in [`published`] from the article, as the oracle they are; the
//! map between their parameters and ours, for both labelings, is [`Labeling`] and
//! `docs/roller-racer.md`. Their (2.6)-(2.7) are integrated with the `differential-equations`
//! crate's DOP853 (not our integrator), restarted at every output time so that its dense output
//! is never used, beside our reduced ODE.
//!
//! Without resistance their A and B test our body-frame reduction (eqs 12-16, v1 from eq 13);
//! with resistance their C and D test the derived c(phi), e(phi), and their equation's periodic
//! solution tests the steady motion and Floquet multiplier of [`crate::asymptotics::steady`].
//! `tests/bizyaev_borisov_mamaev.rs` asserts the agreement; [`Agreement`] is what
//! `figures/summary.json` reports of it.

use super::Sequence;
use crate::asymptotics::exact;
use crate::asymptotics::reversal::Velocity;
use crate::asymptotics::steady::{self, Oscillation};
use crate::model::reduced as emitted;
use crate::params::{Phi0, Physical, Rolling};
use crate::simulation::input::{Phase, Steering};
use crate::simulation::integrator::Tolerances;
use crate::simulation::reduced;
use anyhow::Context;
use differential_equations::prelude::*;
use std::f64::consts::PI;

pub mod published;

use published::RollerRacer;

/// Which of our links is their platform 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Labeling {
    /// Their platform 1 is our rear link 1: c1 = l1 > c2 = l2, e1 = -tau1, e2 = tau2.
    RearFirst,
    /// Their platform 1 is our front link 2: c1 = l2 < c2 = l1, e2 = -tau1, e1 = tau2.
    FrontFirst,
}

pub const LABELINGS: [Labeling; 2] = [Labeling::RearFirst, Labeling::FrontFirst];

impl Labeling {
    /// Their vehicle for ours. Their Rayleigh function has no 1/2, so their k_i is half ours.
    pub fn roller_racer(self, p: &Physical, r: &Rolling) -> RollerRacer {
        let (near, far) = match self {
            Labeling::RearFirst => ((p.l1, p.b1, p.m1, p.j1), (p.l2, p.b2, p.m2, p.j2)),
            Labeling::FrontFirst => ((p.l2, p.b2, p.m2, p.j2), (p.l1, p.b1, p.m1, p.j1)),
        };
        let (k, d) = match self {
            Labeling::RearFirst => ((r.k1, r.k2), (r.d1, r.d2)),
            Labeling::FrontFirst => ((r.k2, r.k1), (r.d2, r.d1)),
        };
        RollerRacer {
            c1: near.0,
            c2: far.0,
            // platform 1's centre lies towards the hinge from its wheels (e = -tau1), platform
            // 2's away from it (e = tau2)
            a1: -near.1,
            a2: far.1,
            m1: near.2,
            m2: far.2,
            i1: near.3,
            i2: far.3,
            k1: k.0 / 2.0,
            k2: k.1 / 2.0,
            b1: d.0,
            b2: d.1,
        }
    }

    /// Their (phi, phi', phi'') for our steering angle and its derivatives.
    pub fn angle(self, (phi, dphi, ddphi): (f64, f64, f64)) -> (f64, f64, f64) {
        match self {
            Labeling::RearFirst => (phi + PI, dphi, ddphi),
            Labeling::FrontFirst => (PI - phi, -dphi, -ddphi),
        }
    }

    /// Our v1 = p1' . e1 from their v1 at their angle: -v1 when C1 is our rear axle; else our
    /// rear axle is their C2 and v1 = r_P' . tau2 = v1 cos phi + v2 sin phi, v2 = -c1 psi'.
    pub fn our_v1(self, rr: &RollerRacer, v1: f64, phi: f64, dphi: f64) -> f64 {
        match self {
            Labeling::RearFirst => -v1,
            Labeling::FrontFirst => v1 * phi.cos() - rr.c1 * rr.psi_dot(v1, phi, dphi) * phi.sin(),
        }
    }

    /// Our heading theta (link 1's) minus their psi (platform 1's), up to a constant: 0 when
    /// platform 1 is link 1, their phi when it is link 2 (whose heading is psi + phi).
    pub fn heading_offset(self, phi: f64) -> f64 {
        match self {
            Labeling::RearFirst => 0.0,
            Labeling::FrontFirst => phi,
        }
    }
}

/// Their (2.6)-(2.7) driven by our steering, with int (our v1) dt and the exponent of the
/// homogeneous part, int (A - C) dt: y = (v1, psi, int v1 dt, int (A - C) dt).
struct Oracle {
    rr: RollerRacer,
    labeling: Labeling,
    steering: Steering,
}

impl ODE<f64, [f64; 4]> for Oracle {
    fn diff(&self, t: f64, y: &[f64; 4], dydt: &mut [f64; 4]) {
        let (phi, dphi, ddphi) = self.labeling.angle(self.steering.at(t));
        dydt[0] = self.rr.v1_dot(y[0], phi, dphi, ddphi);
        dydt[1] = self.rr.psi_dot(y[0], phi, dphi);
        dydt[2] = self.labeling.our_v1(&self.rr, y[0], phi, dphi);
        let [a, _, c, _] = self.rr.coefficients(phi, dphi, ddphi);
        dydt[3] = a - c;
    }
}

/// Their integration's tolerances, a decade below ours.
const ORACLE_RTOL: f64 = 1e-13;
const ORACLE_ATOL: f64 = 1e-15;
/// Our reduced ODE's.
const OURS: Tolerances = Tolerances {
    rtol: 1e-12,
    atol: 1e-15,
};

impl Oracle {
    fn new(case: &Case, labeling: Labeling) -> Self {
        Oracle {
            rr: labeling.roller_racer(&case.p, &case.rolling),
            labeling,
            steering: case.steering(),
        }
    }

    /// The state at each of `times` from `y0` at times[0], one DOP853 solve per interval.
    fn run(&self, y0: [f64; 4], times: &[f64]) -> anyhow::Result<Vec<[f64; 4]>> {
        let mut out = vec![y0];
        for w in times.windows(2) {
            let y = *out.last().expect("y0");
            let solution = IVP::ode(self, w[0], w[1], y)
                .method(
                    ExplicitRungeKutta::dop853()
                        .rtol(ORACLE_RTOL)
                        .atol(ORACLE_ATOL),
                )
                .solve()
                .map_err(|e| anyhow::anyhow!("their (2.6) did not integrate: {e:?}"))?;
            out.push(*solution.last().map_err(|e| anyhow::anyhow!("{e}"))?.1);
        }
        Ok(out)
    }

    fn our_v1_at(&self, t: f64, y: &[f64; 4]) -> f64 {
        let (phi, dphi, _) = self.labeling.angle(self.steering.at(t));
        self.labeling.our_v1(&self.rr, y[0], phi, dphi)
    }
}

/// One vehicle, resistance and input phi = phi0 + eps cos(omega t) (SI).
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Case {
    pub p: Physical,
    pub rolling: Rolling,
    pub phi0: f64,
    pub eps: f64,
    pub omega: f64,
}

impl Case {
    pub fn steering(&self) -> Steering {
        Steering {
            phi0: self.phi0,
            eps: self.eps,
            omega: self.omega,
            phase: Phase::Cos,
        }
    }

    /// Whether their equations are regular along the input in both labelings: S1 (their v1 is
    /// fixed by phi' alone where it vanishes) and, front first, S2 (where our v1 does not depend
    /// on theirs) stay beyond [`REGULAR_MARGIN`] l1 from zero.
    pub fn is_regular(&self) -> bool {
        let nodes = 256;
        (0..=nodes).all(|j| {
            let phi = self.phi0 + self.eps * (PI * j as f64 / nodes as f64).cos();
            LABELINGS.iter().all(|l| {
                let rr = l.roller_racer(&self.p, &self.rolling);
                let (s1, s2) = rr.s1_s2(l.angle((phi, 0.0, 0.0)).0);
                let margin = REGULAR_MARGIN * self.p.l1;
                s1.abs() > margin && (*l == Labeling::RearFirst || s2.abs() > margin)
            })
        })
    }
}

/// How far from zero S1 and S2 must stay, in units of l1.
pub const REGULAR_MARGIN: f64 = 0.05;

/// `n` cases from the seeded sequence: vehicles over the admissible box (l2/l1 in (0.1, 0.9),
/// b_i/l_i in (0.05, 0.95), J_i/(m_i l_i^2) in (0.01, 0.5), m2/m1 in (0.01, 6)), omega in
/// (0.5, 3) rad/s, phi0 = 0 and pi in turn, an amplitude from `amplitudes`; with `resisted`,
/// k_i/(m1 omega) in (0.2, 1.5) and half-tracks d_i/l1 in (0.02, 0.5). Cases where their
/// equations are not regular ([`Case::is_regular`]) are drawn again.
pub fn cases(seed: u64, n: usize, amplitudes: &[f64], resisted: bool) -> Vec<Case> {
    let mut s = Sequence(seed);
    let mut out = vec![];
    while out.len() < n {
        let l1 = s.next(0.2, 1.0);
        let l2 = l1 * s.next(0.1, 0.9);
        let (m1, m2) = (s.next(0.5, 5.0), s.next(0.05, 3.0));
        let p = Physical {
            l1,
            l2,
            b1: l1 * s.next(0.05, 0.95),
            b2: l2 * s.next(0.05, 0.95),
            m1,
            m2,
            j1: m1 * l1 * l1 * s.next(0.01, 0.5),
            j2: m2 * l2 * l2 * s.next(0.01, 0.5),
        };
        let omega = s.next(0.5, 3.0);
        let pick = (s.next(0.0, amplitudes.len() as f64) as usize).min(amplitudes.len() - 1);
        let rolling = if resisted {
            Rolling {
                k1: s.next(0.2, 1.5) * m1 * omega,
                k2: s.next(0.2, 1.5) * m1 * omega,
                d1: s.next(0.02, 0.5) * l1,
                d2: s.next(0.02, 0.5) * l1,
            }
        } else {
            Rolling::NONE
        };
        let case = Case {
            p,
            rolling,
            phi0: if out.len() % 2 == 0 { 0.0 } else { PI },
            eps: amplitudes[pick],
            omega,
        };
        if case.is_regular() {
            out.push(case);
        }
    }
    out
}

/// The largest differences of a run from rest, relative to the run's largest |v1| and largest
/// |theta - theta(0)|.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct FromRest {
    pub v1: f64,
    pub heading: f64,
}

/// From rest over `periods`: phi'(0) = 0 for the cosine input, so v = 0 in our reduction and
/// v1 = 0 in theirs are the same start. Our reduced ODE's v1(t) and heading against their
/// (2.6)-(2.7) at 16 samples a period.
pub fn from_rest(case: &Case, labeling: Labeling, periods: f64) -> anyhow::Result<FromRest> {
    let (p, omega) = (case.p, case.omega);
    let per_period = 16.0;
    let run = reduced::simulate_resisted(
        &p.nondimensional(),
        &case.rolling.nondimensional(&p, omega),
        Steering {
            omega: 1.0,
            ..case.steering()
        },
        0.0,
        2.0 * PI * periods,
        2.0 * PI / per_period,
        OURS,
    )?;
    let oracle = Oracle::new(case, labeling);
    let times: Vec<f64> = run.t.iter().map(|t| t / omega).collect();
    let states = oracle.run([0.0; 4], &times)?;
    let heading = |j: usize| {
        let (phi, _, _) = labeling.angle(case.steering().at(times[j]));
        states[j][1] + labeling.heading_offset(phi)
    };
    let (mut v1, mut turn, mut v1_scale, mut turn_scale) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for j in 0..times.len() {
        let ours = run.v1[j] * p.l1 * omega;
        v1 = v1.max((ours - oracle.our_v1_at(times[j], &states[j])).abs());
        v1_scale = v1_scale.max(ours.abs());
        let our_turn = run.theta[j] - run.theta[0];
        turn = turn.max((our_turn - (heading(j) - heading(0))).abs());
        turn_scale = turn_scale.max(our_turn.abs());
    }
    Ok(FromRest {
        v1: v1 / v1_scale,
        heading: turn / turn_scale,
    })
}

/// (theirs, ours) for one quantity.
pub type Pair = (f64, f64);

/// The mean acceleration of our v1 without resistance (m/s^2): theirs from two periods, ours
/// by the exact quadrature. Their v1' = A v1 - B with A = G(phi)' (a derivative of a periodic
/// function): over each period the integrating factor's bracket grows by the same amount, so
/// the per-period means of v1 (ours, a linear function of theirs) are exactly linear in the
/// period's index.
pub fn mean_acceleration(case: &Case, labeling: Labeling) -> anyhow::Result<Pair> {
    let phi0 = if case.phi0 == 0.0 {
        Phi0::Zero
    } else {
        Phi0::Pi
    };
    let ours = exact::mean_acceleration(&case.p.nondimensional(), phi0, case.eps, Velocity::V1)?
        .value
        * case.p.l1
        * case.omega
        * case.omega;
    let oracle = Oracle::new(case, labeling);
    let period = case.steering().period();
    let y = oracle.run([0.0; 4], &[0.0, period, 2.0 * period])?;
    let means = [y[1][2] / period, (y[2][2] - y[1][2]) / period];
    Ok(((means[1] - means[0]) / period, ours))
}

/// With resistance: the steady mean of our v1 (m/s) and the Floquet multiplier.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct SteadyPairs {
    pub mean_v1: Pair,
    pub multiplier: Pair,
}

/// (2.6) is linear in v1: over one period v1(T) = Lambda v1(0) + r with their multiplier
/// Lambda = exp(int_0^T (A - C) dt) (integrated as such, so that a small Lambda keeps its
/// digits), so their periodic solution starts at r / (1 - Lambda). Ours from the exact
/// quadrature of [`steady::steady_motion`].
pub fn steady(case: &Case, labeling: Labeling) -> anyhow::Result<SteadyPairs> {
    let (p, omega) = (case.p, case.omega);
    let ours = steady::steady_motion(
        &p.nondimensional(),
        &case.rolling.nondimensional(&p, omega),
        &Oscillation {
            phi0: case.phi0,
            eps: case.eps,
            cosine: true,
        },
    )
    .context("our steady motion")?;
    let oracle = Oracle::new(case, labeling);
    let period = case.steering().period();
    let from_rest = oracle.run([0.0; 4], &[0.0, period])?[1];
    let (r, multiplier) = (from_rest[0], from_rest[3].exp());
    let periodic = oracle.run([r / (1.0 - multiplier), 0.0, 0.0, 0.0], &[0.0, period])?;
    Ok(SteadyPairs {
        mean_v1: (periodic[1][2] / period, ours.mean_v1 * p.l1 * omega),
        multiplier: (multiplier, ours.multiplier),
    })
}

/// Their C (1/s) and D (m/s^2) against ours at our (phi, phi') in rad and rad/s, with D's
/// scale (the larger of our phi' term and c l1 |phi'|); None where S1 or S2 is within
/// [`REGULAR_MARGIN`] l1 of zero. Our drag enters v' as -c v + e phi' (nondimensional); with
/// v1 = c_u u + c_v v, u = phi'/g (eq 13) it enters v1' as -c v1 + (c c_u/g + c_v e) phi'.
/// Rear first their v1 is -ours; front first ours is (S2/S1) theirs + c1 c2 sin(phi) phi'/S1
/// (their angle): their C is c in both, and D follows from c, e and that map.
pub fn drag_terms(
    p: &Physical,
    rolling: &Rolling,
    omega: f64,
    (phi, dphi): (f64, f64),
    labeling: Labeling,
) -> Option<(Pair, Pair, f64)> {
    let (nd, res) = (p.nondimensional(), rolling.nondimensional(p, omega));
    let [c, e] = emitted::rolling_coefficients(phi, &nd, &res);
    let c_u = emitted::forward_speed_uv(phi, 1.0, 0.0, &nd);
    let c_v = emitted::forward_speed_uv(phi, 0.0, 1.0, &nd);
    let g = emitted::g(phi, &nd);
    let rate = c * omega;
    let phi_term = (c * c_u / g + c_v * e) * (dphi / omega) * p.l1 * omega * omega;
    let rr = labeling.roller_racer(p, rolling);
    let (phi_b, dphi_b, _) = labeling.angle((phi, dphi, 0.0));
    let (s1, s2) = rr.s1_s2(phi_b);
    if s1.abs() < REGULAR_MARGIN * p.l1 || s2.abs() < REGULAR_MARGIN * p.l1 {
        return None;
    }
    let [_, _, their_c, their_d] = rr.coefficients(phi_b, dphi_b, 0.0);
    let our_d = match labeling {
        Labeling::RearFirst => -phi_term,
        Labeling::FrontFirst => {
            let beta = rr.c1 * rr.c2 * phi_b.sin() / s1;
            (phi_term - rate * beta * dphi_b) * s1 / s2
        }
    };
    let scale = phi_term.abs().max(rate * p.l1 * dphi.abs());
    Some(((their_c, rate), (their_d, our_d), scale))
}
