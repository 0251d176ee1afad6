//! The steady motion with rolling resistance (issue 22), computed once for `twistcar steady`,
//! the rolling figure and the README: the exact quadrature of `asymptotics::steady` in SI units,
//! with the order-eps^2 series where it exists (phi0 = 0 or pi).
//!
//! ```
//! use twistcar::params::{Preset, Rolling};
//! use twistcar::results::rolling::steady_report;
//! use twistcar::results::run::{MeanMotion, RunRequest, simulate};
//! use twistcar::results::{Steering, Tolerances, Vehicle};
//!
//! let preset = Preset::Robot;
//! let rolling = Rolling { k1: 0.5, k2: 0.5, d1: 0.0, d2: 0.0 };
//! let vehicle = Vehicle {
//!     p: preset.physical().unwrap(),
//!     steering: Steering::from_input(&preset.input(), preset.input().omega),
//!     rolling,
//! };
//! let exact = steady_report(&vehicle).unwrap();
//! // the no-skid DAE from rest (an independent path), run past the settling time: its mean
//! // v1 over the last whole period is the exact steady one
//! let t_end = exact.settle_time_s + 3.0 * vehicle.steering.period();
//! let request = RunRequest { vehicle, friction: None, t_end, dt: 0.1, tolerances: Tolerances::default() };
//! let MeanMotion::Resisted { last_period_mean_v1: Some(run), .. } = simulate(&request).unwrap().mean
//! else {
//!     panic!()
//! };
//! assert!((run - exact.mean_v1_si).abs() < 1e-6 * exact.mean_v1_si.abs());
//! ```

use crate::asymptotics::steady::{self, SteadyError, SteadyMotion};
use crate::model::expansion as series;
use crate::params::{Phi0, Resistance};

pub use crate::asymptotics::steady::SETTLE_FACTOR;
use crate::simulation::noskid::Vehicle;

/// The order-eps^2 steady speeds V2 eps^2 of v and v1 (derive/src/steady.rs).
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct SteadySeries {
    pub phi0: Phi0,
    pub v2: f64,
    pub v1_v2: f64,
    /// V2 eps^2 of v1, m/s.
    pub mean_v1_si: f64,
}

#[derive(Clone, Debug, serde::Serialize)]
pub struct SteadyReport {
    pub resistance: Resistance,
    /// l1 omega, m/s: the unit of the nondimensional speeds.
    pub speed_unit: f64,
    /// The exact steady motion, nondimensional.
    pub motion: SteadyMotion,
    /// `<v1>` and `<v>` in m/s.
    pub mean_v1_si: f64,
    pub mean_v_si: f64,
    /// The settling time in s and in periods.
    pub settle_time_s: f64,
    pub settle_periods: f64,
    pub series: Option<SteadySeries>,
    /// Which way the steady motion goes: the sign of `<v1>` beyond its error estimate.
    pub direction: crate::results::direction::Direction,
    /// Where the input leaves the model's validity ([`super::validity`]).
    pub warnings: Vec<super::validity::Warning>,
}

/// The order-eps^2 coefficients (V2 of v, V2 of v1) about `phi0`.
pub fn series_v2(p: &crate::params::Nondimensional, r: &Resistance, phi0: Phi0) -> (f64, f64) {
    match phi0 {
        Phi0::Zero => (
            series::steady_v2_phi0_0(p, r),
            series::steady_v1_v2_phi0_0(p, r),
        ),
        Phi0::Pi => (
            series::steady_v2_phi0_pi(p, r),
            series::steady_v1_v2_phi0_pi(p, r),
        ),
    }
}

pub fn steady_report(vehicle: &Vehicle) -> Result<SteadyReport, SteadyError> {
    let (p, s) = (vehicle.p.nondimensional(), &vehicle.steering);
    let resistance = vehicle.rolling.nondimensional(&vehicle.p, s.omega);
    let motion = steady::steady_motion(&p, &resistance, &s.oscillation())?;
    let speed_unit = vehicle.p.l1 * s.omega;
    let series = Phi0::expansion_point(s.phi0).map(|phi0| {
        let (v2, v1_v2) = series_v2(&p, &resistance, phi0);
        SteadySeries {
            phi0,
            v2,
            v1_v2,
            mean_v1_si: v1_v2 * s.eps * s.eps * speed_unit,
        }
    });
    Ok(SteadyReport {
        resistance,
        speed_unit,
        mean_v1_si: motion.mean_v1 * speed_unit,
        mean_v_si: motion.mean_v * speed_unit,
        settle_time_s: motion.settle_time / s.omega,
        settle_periods: motion.settle_time / std::f64::consts::TAU,
        series,
        direction: crate::results::direction::Direction::of_forward(motion.mean_v1, motion.error),
        motion,
        warnings: super::validity::of_steering(&vehicle.steering),
    })
}

/// The rolling figure's resistance levels k1 = k2, N s/m, on Section 2's robot.
pub const FIGURE_LEVELS: [f64; 3] = [0.2, 0.5, 2.0];
/// Its amplitudes for the steady speed against eps, rad.
pub const FIGURE_EPS: (f64, f64, usize) = (0.02, 1.2, 60);

/// One resistance level of the rolling figure.
pub struct RollingLevel {
    pub k: f64,
    /// The input's period, s.
    pub period: f64,
    /// The DAE from rest, phi = pi + 0.6 sin t (Section 2's input), and its exact steady motion.
    pub run: crate::simulation::noskid::Run,
    pub steady: SteadyReport,
    /// (eps, exact `<v1>` in m/s or the quadrature's failure, V2 eps^2 in m/s).
    pub speeds: Vec<(f64, Result<f64, SteadyError>, f64)>,
}

/// The rolling figure: Section 2's robot with three levels of rolling resistance.
pub struct RollingFigure {
    pub levels: Vec<RollingLevel>,
    pub summary: Vec<RollingSummary>,
}

/// What the README quotes of one resistance level.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct RollingSummary {
    pub k: f64,
    /// The exact steady `<v1>` and its order-eps^2 series (m/s).
    pub mean_v1: f64,
    pub series_mean_v1: Option<f64>,
    pub multiplier: f64,
    pub settle_time_s: f64,
    /// The run's mean v1 over its last whole period, and its difference from the exact one.
    pub run_last_period_mean_v1: f64,
    pub run_minus_exact: f64,
    /// Amplitudes of the speed curve whose quadrature failed.
    pub failed_amplitudes: usize,
}

impl RollingFigure {
    pub fn compute() -> anyhow::Result<Self> {
        use crate::results::section2::{NO_SKID_TOLERANCES, SECTION2_DT, SECTION2_T_END};
        let robot = crate::params::Preset::Robot
            .physical()
            .expect("the robot is dimensional");
        let mut levels = vec![];
        for &k in &FIGURE_LEVELS {
            let vehicle = Vehicle {
                rolling: crate::params::Rolling {
                    k1: k,
                    k2: k,
                    d1: 0.0,
                    d2: 0.0,
                },
                ..crate::scenarios::section2_vehicle(robot, std::f64::consts::PI)
            };
            let run = crate::simulation::noskid::simulate(
                &vehicle,
                SECTION2_T_END,
                SECTION2_DT,
                NO_SKID_TOLERANCES,
            )?;
            let steady = steady_report(&vehicle)?;
            let (from, to, n) = FIGURE_EPS;
            let v1_v2 = steady.series.expect("Section 2's input is about pi").v1_v2;
            let speeds = (0..n)
                .map(|i| {
                    let eps = from + (to - from) * i as f64 / (n - 1) as f64;
                    let v = Vehicle {
                        steering: crate::simulation::input::Steering {
                            eps,
                            ..vehicle.steering
                        },
                        ..vehicle
                    };
                    let exact = steady_report(&v).map(|r| r.mean_v1_si);
                    (eps, exact, v1_v2 * eps * eps * steady.speed_unit)
                })
                .collect();
            levels.push(RollingLevel {
                k,
                period: vehicle.steering.period(),
                run,
                steady,
                speeds,
            });
        }
        let summary = levels
            .iter()
            .map(|l| {
                // the run's last whole period against the exact steady motion
                let run_mean = l
                    .run
                    .last_period_mean_v1(l.period)
                    .expect("the rolling figure's runs span several periods");
                RollingSummary {
                    k: l.k,
                    mean_v1: l.steady.mean_v1_si,
                    series_mean_v1: l.steady.series.map(|s| s.mean_v1_si),
                    multiplier: l.steady.motion.multiplier,
                    settle_time_s: l.steady.settle_time_s,
                    run_last_period_mean_v1: run_mean,
                    run_minus_exact: run_mean - l.steady.mean_v1_si,
                    failed_amplitudes: l.speeds.iter().filter(|s| s.1.is_err()).count(),
                }
            })
            .collect();
        Ok(RollingFigure { levels, summary })
    }
}
